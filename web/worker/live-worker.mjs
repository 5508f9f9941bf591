// The live flight in a module worker, so the page never waits for the simulator while a wing
// is dragged. The page (web/app/sim/live-lane.mjs) keeps at most one request in flight per worker
// and drops stale ones itself, so this side answers each message in turn.
//
// Protocol (page -> worker):
//   {type: 'aero', json}   the session's coefficient model (*.aero.json text; null = default)
//   {type: 'flight', seq, design, options}
//     design: the *.bamboo.json text; options: bamboo.simulate options (elements_per_wing,
//     tolerance for the coarse flight)
// Worker -> page:
//   {type: 'flight', seq, mass, result, problem, simulate_ms}
//     result: bamboo.simulate's object, its typed arrays transferred; problem: the core's
//     message when the design cannot fly (mass and result null)
//   {type: 'error', message}   the simulator could not load

import { createMessageHandler, hostInWorker } from './worker-host.mjs';

/// Handles one message with a loaded Bamboo API (`getBamboo` resolves it); posts replies.
export function createLiveHandler(getBamboo, post) {
  return createMessageHandler(
    'live',
    {
      aero(message, bamboo) {
        try {
          bamboo.setAero(message.json ?? null);
        } catch (err) {
          throw new Error(`the air model could not be used: ${err.message}`, { cause: err });
        }
      },
      flight(message, bamboo) {
        const started = performance.now();
        const reply = { type: 'flight', seq: message.seq, mass: null, result: null, problem: '' };
        try {
          reply.mass = bamboo.massProperties(message.design);
          reply.result = bamboo.simulate(message.design, message.options ?? {});
        } catch (err) {
          reply.mass = null;
          reply.problem = err instanceof Error ? err.message : String(err?.message ?? err);
        }
        reply.simulate_ms = performance.now() - started;
        post(reply, transferables(reply.result));
      },
    },
    getBamboo,
    post,
  );
}

// the result's typed arrays move to the page instead of being copied
function transferables(result) {
  if (!result) return [];
  return Object.values(result)
    .filter((v) => ArrayBuffer.isView(v))
    .map((v) => v.buffer);
}

hostInWorker('live flight', createLiveHandler);
