// One live-flight worker (web/worker/live-worker.mjs) with the page's side of "latest edit
// wins": at most one request is in flight; a request made meanwhile waits in a single slot,
// and a newer one replaces it there (the older one is dropped, never sent). A worker that
// dies is replaced and given the request it was working on again.

/// `onReply(reply, job)` gets each answer; `trace(kind, job)` records 'send' and 'drop'.
/// Returns { request(job), setAero(json), busy() }; job: { seq, design (text), options, ... }.
export function createLane({ onReply, onProblem, trace }) {
  let worker = null;
  let inFlight = null;
  let waiting = null;
  let aeroJson = null;

  function spawn() {
    worker = new Worker(new URL('../../worker/live-worker.mjs', import.meta.url), { type: 'module' });
    worker.addEventListener('message', (event) => {
      const reply = event.data;
      if (reply.type === 'error') {
        onProblem(reply.message);
        return;
      }
      const job = inFlight;
      inFlight = null;
      onReply(reply, job);
      sendNext();
    });
    worker.addEventListener('error', (event) => {
      event.preventDefault();
      // start again with a fresh worker and the same request
      const job = inFlight;
      worker.terminate();
      worker = null;
      inFlight = null;
      if (job && !waiting) waiting = job;
      onProblem(event.message || 'the live flight stopped unexpectedly');
      sendNext();
    });
    if (aeroJson !== null) worker.postMessage({ type: 'aero', json: aeroJson });
  }

  function sendNext() {
    if (inFlight || !waiting) return;
    if (!worker) spawn();
    inFlight = waiting;
    waiting = null;
    trace('send', inFlight);
    worker.postMessage({
      type: 'flight',
      seq: inFlight.seq,
      design: inFlight.design,
      options: inFlight.options,
    });
  }

  return {
    request(job) {
      if (waiting) trace('drop', waiting);
      waiting = job;
      sendNext();
    },
    /// The coefficient model for every later flight (null = the default).
    setAero(json) {
      aeroJson = json;
      worker?.postMessage({ type: 'aero', json });
    },
    busy: () => inFlight !== null || waiting !== null,
  };
}
