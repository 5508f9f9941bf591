// Fitting the coefficients (paper 5.3) in a module worker, so the page stays responsive
// while the flights are replayed hundreds of times. It loads the wasm module on the first
// message (worker-host.mjs).
//
// Protocol (page -> worker):
//   {type: 'fit', flights, csv?, designs?, centers?, cancel?}
//     flights: the text of a *.flights.json (or of the CSV import, csv: true); designs: the
//     design files it names by path, as Bamboo.readFlights returns them; centers: how many
//     RBF centres (default FIT_DEFAULTS.centers); cancel: optional Int32Array over a
//     SharedArrayBuffer, set [0] to 1 to stop with the best model so far.
// Worker -> page:
//   {type: 'progress', stage, centers, evaluations, misfit, fraction}
//   {type: 'done', ...Bamboo.fitFlights result}   (cancelled: true after a cancel)
//   {type: 'error', message}
//
// Cancel. The fit is one synchronous wasm call, so the worker reads no message until it
// returns. A page that can share memory (cross-origin isolated) passes `cancel`: the progress
// callback reads it and the core returns its best model so far. Otherwise the page can only
// terminate() the worker, which keeps nothing, and start a fresh one for the next fit.
import { createJobHandler, createProgressPoster, hostInWorker } from './worker-host.mjs';

const kThrottle_ms = 50; // at most one progress message per this many ms

/// Handles one message with a loaded Bamboo API (`getBamboo` resolves it); posts replies.
export function createFitHandler(getBamboo, post) {
  return createJobHandler(
    {
      type: 'fit',
      what: 'fit',
      run(message, bamboo) {
        const cancel = message.cancel instanceof Int32Array ? message.cancel : null;
        const progress = createProgressPoster(post, kThrottle_ms);
        const onProgress = (p) => progress(p) && !(cancel && Atomics.load(cancel, 0) !== 0);
        const { flights, csv, designs, centers } = message;
        return bamboo.fitFlights(flights, { csv, designs, centers, onProgress });
      },
    },
    getBamboo,
    post,
  );
}

hostInWorker('fitting', createFitHandler);
