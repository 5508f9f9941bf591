// The optimise worker's protocol (web/worker/optimize-worker.mjs) over the real wasm module,
// driven through its handler as the browser worker drives it. Mirrors
// tests/core/optimize_test.cpp (FailingExample.BecomesAlignedAndFliesWithoutFailing,
// OptimizeTest.CancelReturnsAValidDesignAtEveryPoint, OptimizeTest.RejectsAnInvalidDesign) and
// tests/core/optimize_flight_test.cpp (the flight goal, OptimizeFlightTest.BadSettingsAreNamed).
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { createOptimizeHandler } from '../../web/worker/optimize-worker.mjs';
import { bamboo, exampleDesigns } from './support.mjs';

const kCenterTol_m = 0.0005; // the optimised COM within 0.5 mm of the stick
const design = (name) => exampleDesigns().find((d) => d.name === name).text;

async function optimiser() {
  const b = await bamboo();
  return typeof b.module.optimizeDesign === 'function' ? b : null;
}
const notBuilt = 'the wasm module was built without wasm-bindings/optimize.cpp (run scripts/build-wasm.sh)';

// runs one message through the handler; resolves with every reply
async function run(b, message) {
  const replies = [];
  await createOptimizeHandler(
    async () => b,
    (reply) => replies.push(structuredClone(reply)),
  )(message);
  return replies;
}

test('a run posts progress, then done with an aligned design and both flights', async (t) => {
  const b = await optimiser();
  if (!b) return t.skip(notBuilt);
  const replies = await run(b, { type: 'optimize', design: design('off-axis') });
  const progress = replies.filter((r) => r.type === 'progress');
  const done = replies.at(-1);
  assert.equal(done.type, 'done', JSON.stringify(done));
  assert.equal(replies.filter((r) => r.type === 'done').length, 1);

  assert.ok(progress.length >= 3, `${progress.length} progress messages`);
  for (const p of progress) {
    assert.equal(typeof p.stage, 'string');
    assert.ok(Number.isFinite(p.cost) && Number.isInteger(p.iteration), JSON.stringify(p));
    assert.ok(p.fraction >= 0 && p.fraction <= 1);
  }
  for (let i = 1; i < progress.length; ++i) assert.ok(progress[i].fraction >= progress[i - 1].fraction);
  const stages = new Set(progress.map((p) => p.stage));
  assert.ok(stages.has('translational alignment') && stages.has('flight goal'), [...stages].join());
  // the flight goal reports its best flight so far
  const flying = progress.filter((p) => p.stage === 'flight goal');
  assert.ok(
    flying.every((p) => p.time_aloft_s > 0 && p.max_height_m > 0),
    JSON.stringify(flying[0]),
  );
  assert.ok(progress.filter((p) => p.stage !== 'flight goal').every((p) => p.time_aloft_s === undefined));

  assert.equal(done.cancelled, false);
  assert.equal(done.design.format, 'bamboo-copter-design');
  assert.deepEqual(b.parseDesign(done.design), done.design, 'the result is a valid design');
  assert.ok(b.massProperties(done.design).com_to_stick_axis_m < kCenterTol_m);
  assert.ok(done.before.cost.center_m > kCenterTol_m, 'the example starts off-centre');
  for (const side of [done.before, done.after]) {
    assert.ok(Number.isFinite(side.cost.total));
    assert.ok(side.flight.t instanceof Float64Array && side.flight.t.length === side.flight.height_m.length);
    assert.equal(typeof side.flight.failed, 'boolean');
  }
  assert.equal(done.before.flight.failed, true);
  assert.equal(done.after.flight.failed, false);
  assert.equal(done.stages.length, 3);
  assert.equal(done.goal, 'flight');
  assert.ok(done.flights_simulated > 2, `${done.flights_simulated} flights`);
});

test('the paper goal runs eq. 11-15, and a bad goal, preference or air is named', async (t) => {
  const b = await optimiser();
  if (!b) return t.skip(notBuilt);
  const paper = (await run(b, { type: 'optimize', design: design('classic-two-blade'), goal: 'paper' })).at(
    -1,
  );
  assert.equal(paper.type, 'done', JSON.stringify(paper));
  assert.equal(paper.goal, 'paper');
  assert.equal(paper.stages[2].stage, 'spin and flight quality');
  const [badGoal] = await run(b, { type: 'optimize', design: design('classic-two-blade'), goal: 'fastest' });
  assert.equal(badGoal.type, 'error');
  assert.match(badGoal.message, /goal: must be flight or paper/);
  for (const prefer of [3, Number.NaN, 'high']) {
    const [bad] = await run(b, {
      type: 'optimize',
      design: design('classic-two-blade'),
      prefer_height: prefer,
    });
    assert.equal(bad.type, 'error', String(prefer));
    assert.match(bad.message, /prefer_height/);
  }
  const [badAir] = await run(b, { type: 'optimize', design: design('classic-two-blade'), inflow: 'no' });
  assert.equal(badAir.type, 'error');
  assert.match(badAir.message, /inflow: must be true or false/);
});

test('cancelling during the flight goal keeps the best design so far', async (t) => {
  const b = await optimiser();
  if (!b) return t.skip(notBuilt);
  const cancel = new Int32Array(new SharedArrayBuffer(4));
  const replies = [];
  await createOptimizeHandler(
    async () => b,
    (reply) => {
      if (reply.type === 'progress' && reply.stage === 'flight goal') Atomics.store(cancel, 0, 1);
      replies.push(structuredClone(reply));
    },
  )({ type: 'optimize', design: design('three-blade'), cancel });
  const done = replies.at(-1);
  assert.equal(done.type, 'done');
  assert.equal(done.cancelled, true);
  assert.deepEqual(b.parseDesign(done.design), done.design);
  assert.equal(done.after.flight.failed, false);
});

test('a shared cancel flag stops the run with a valid best-so-far design', async (t) => {
  const b = await optimiser();
  if (!b) return t.skip(notBuilt);
  const cancel = new Int32Array(new SharedArrayBuffer(4));
  Atomics.store(cancel, 0, 1); // cancelled before the first report
  const replies = await run(b, { type: 'optimize', design: design('intermediate-axis'), cancel });
  const done = replies.at(-1);
  assert.equal(done.type, 'done');
  assert.equal(done.cancelled, true);
  assert.deepEqual(b.parseDesign(done.design), done.design);
  assert.ok(replies.filter((r) => r.type === 'progress').length <= 2, 'stops at the first report');
});

test('bad input and unknown messages give one error message, and the worker still works', async (t) => {
  const b = await optimiser();
  if (!b) return t.skip(notBuilt);
  const bad = JSON.parse(design('classic-two-blade'));
  bad.wing_height_mm = -5;
  const [error] = await run(b, { type: 'optimize', design: bad });
  assert.equal(error.type, 'error');
  assert.match(error.message, /wing_height_mm/);
  const [unknown] = await run(b, { type: 'frobnicate' });
  assert.equal(unknown.type, 'error');
  const [again] = (await run(b, { type: 'optimize', design: design('classic-two-blade') })).slice(-1);
  assert.equal(again.type, 'done');
});

test('a progress callback that throws cancels instead of unwinding through the wasm call', async (t) => {
  const b = await optimiser();
  if (!b) return t.skip(notBuilt);
  let posts = 0;
  const replies = [];
  // the first progress post throws (e.g. a closed port): the handler must report false, not throw
  await createOptimizeHandler(
    async () => b,
    (reply) => {
      if (reply.type === 'progress' && posts++ === 0) throw new Error('port closed');
      replies.push(reply);
    },
  )({ type: 'optimize', design: design('four-blade') });
  const done = replies.at(-1);
  assert.equal(done.type, 'done');
  assert.equal(done.cancelled, true);
  assert.deepEqual(b.parseDesign(done.design), done.design);
});

test('memory does not grow across repeated runs', async (t) => {
  const b = await optimiser();
  if (!b) return t.skip(notBuilt);
  const kLeakTol_bytes = 64 << 10;
  await run(b, { type: 'optimize', design: design('four-blade') });
  const before = b.heapInUseBytes();
  for (let i = 0; i < 2; ++i) await run(b, { type: 'optimize', design: design('four-blade') });
  assert.ok(b.heapInUseBytes() - before < kLeakTol_bytes, `${b.heapInUseBytes() - before} bytes`);
});
