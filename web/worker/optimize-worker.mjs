// The optimiser in a module worker (paper 6; docs/app.md "Layers"), so the page
// stays responsive while it runs. It loads the wasm module on the first message
// (worker-host.mjs).
//
// Protocol (page -> worker):
//   {type: 'optimize', design, aero?, goal?, prefer_height?, inflow?, cancel?}
//     design: the *.bamboo.json text or object; aero: *.aero.json text or object (default
//     model when absent); goal: 'flight' (default: the simulated flight) or 'paper' (paper
//     6.2); prefer_height: 0 (longest time aloft) .. 1 (highest climb), default 0.5;
//     inflow: false flies in the paper's still air (default true: the rotor's wake);
//     cancel: optional Int32Array over a SharedArrayBuffer, set [0] to 1 to stop the run
//     early with its best design so far.
// Worker -> page:
//   {type: 'progress', stage, iteration, evaluations, cost, fraction, time_aloft_s?, max_height_m?}
//     the last two in the flight goal: its best flight so far.
//   {type: 'done', design, before: {cost, flight}, after: {cost, flight}, stages, cancelled,
//    goal, flights_simulated}
//     design: the improved design object; cost: every cost term; flight: {t, height_m,
//     flight_time_s, max_height_m, failed, failure_time_s} of the paper's launch.
//   {type: 'error', message}   (the worker may be used again afterwards)
//
// Cancel. The optimiser runs as one synchronous wasm call, so the worker cannot read a
// message until it returns. The app cancels by terminate(): the run stops at once, the
// page keeps its design and starts a fresh worker for the next run. When the page shares a
// cancel flag (cross-origin isolated pages, Node tests), the progress callback reads it and
// returns false, and the core returns its best design so far, marked cancelled.
import { createJobHandler, createProgressPoster, hostInWorker } from './worker-host.mjs';

const kThrottle_ms = 30; // at most one progress message per this many ms (the last one always)

/// Handles one message with a loaded Bamboo API (`getBamboo` resolves it); posts replies.
export function createOptimizeHandler(getBamboo, post) {
  return createJobHandler(
    {
      type: 'optimize',
      what: 'optimize',
      run(message, bamboo) {
        const designText =
          typeof message.design === 'string' ? message.design : JSON.stringify(message.design);
        const aero = message.aero ?? '';
        const aeroText = typeof aero === 'string' ? aero : JSON.stringify(aero);
        const cancel = message.cancel instanceof Int32Array ? message.cancel : null;
        const options = {};
        if (message.goal !== undefined) options.goal = message.goal;
        if (message.prefer_height !== undefined) options.prefer_height = message.prefer_height;
        if (message.inflow !== undefined) options.inflow = message.inflow;
        const progress = createProgressPoster(post, kThrottle_ms);
        // the core checks this return value; it must never throw into the wasm call
        const onProgress = (p) => {
          const reply = {
            stage: p.stage,
            iteration: p.iteration,
            evaluations: p.evaluations,
            cost: p.cost,
            fraction: p.fraction,
          };
          if (p.time_aloft_s !== undefined)
            Object.assign(reply, { time_aloft_s: p.time_aloft_s, max_height_m: p.max_height_m });
          return progress(reply, p.fraction >= 0.95) && !(cancel && Atomics.load(cancel, 0) !== 0);
        };
        const r = bamboo.module.optimizeDesign(designText, aeroText, options, onProgress);
        if (r && typeof r === 'object' && '__bamboo_error' in r) throw new Error(r.__bamboo_error);
        return {
          design: JSON.parse(r.design),
          before: { cost: r.before, flight: r.flight_before },
          after: { cost: r.after, flight: r.flight_after },
          stages: r.stages,
          cancelled: r.cancelled,
          goal: r.goal,
          flights_simulated: r.flights_simulated,
        };
      },
    },
    getBamboo,
    post,
  );
}

hostInWorker('optimiser', createOptimizeHandler);
