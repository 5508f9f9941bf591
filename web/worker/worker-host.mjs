// What every worker (live-worker.mjs, fit-worker.mjs, optimize-worker.mjs) shares: messages
// answered by their type, the wasm module loaded on the first message, errors as 'error'
// replies, and the wiring to the worker's global scope, one message at a time and in order.
// The long jobs' page side is web/app/sim/worker-lifecycle.mjs.
//
// Every job is one synchronous wasm call, so the worker reads no message while it runs; its
// progress messages are the page's heartbeat (the page takes a long silence for a dead worker).
import { bambooLoader } from './worker-bamboo.mjs';

/// A progress poster: posts {type: 'progress', ...p} at most once per `throttle_ms`, and
/// always when `last` is true. It runs inside the wasm call, so it never throws: it returns
/// false when the message could not be sent (the job should stop), else true.
export function createProgressPoster(post, throttle_ms) {
  let lastPost = -Infinity;
  return (p, last = false) => {
    try {
      const now = Date.now();
      if (last || now - lastPost >= throttle_ms) {
        lastPost = now;
        post({ type: 'progress', ...p });
      }
      return true;
    } catch {
      return false;
    }
  };
}

/// A handler that answers each message by its type with `handlers[type](message, bamboo,
/// post)`. An unknown type, a simulator that cannot load and anything a handler throws become
/// one {type: 'error', message} reply. `getBamboo` resolves the API.
export function createMessageHandler(what, handlers, getBamboo, post) {
  return async function handle(message) {
    const handler = Object.hasOwn(handlers, message?.type ?? '') ? handlers[message.type] : null;
    if (!handler) {
      post({
        type: 'error',
        message: `${what} worker: unknown message type ${JSON.stringify(message?.type)}`,
      });
      return;
    }
    try {
      await handler(message, await getBamboo(), post);
    } catch (err) {
      post({ type: 'error', message: err instanceof Error ? err.message : String(err) });
    }
  };
}

/// A handler for the long jobs' messages of `type`: `run(message, bamboo)` returns the fields
/// of the 'done' reply; anything it throws becomes an 'error' reply.
export function createJobHandler({ type, what, run }, getBamboo, post) {
  const handlers = {
    [type]: async (message, bamboo) => post({ type: 'done', ...(await run(message, bamboo)) }),
  };
  return createMessageHandler(what, handlers, getBamboo, post);
}

/// Inside a browser worker only (Node tests call the handlers directly): answers each
/// message with `makeHandler(getBamboo, post)`, one at a time in order (an air model change
/// lands before the next flight); `post(reply, transfer)` moves the transferred buffers.
export function hostInWorker(what, makeHandler) {
  if (typeof WorkerGlobalScope === 'undefined' || !(globalThis instanceof WorkerGlobalScope)) return;
  const handle = makeHandler(bambooLoader(`the ${what}`), (reply, transfer = []) =>
    globalThis.postMessage(reply, transfer),
  );
  let queue = Promise.resolve();
  globalThis.addEventListener('message', (event) => {
    queue = queue.then(() => handle(event.data));
  });
}
