// The live-flight worker's protocol (web/worker/live-worker.mjs) over the real wasm module,
// driven through its handler as the browser worker drives it: a flight with its mass, the
// coarse options, a refusal in words, and a switch of the air model.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';

import { kCoarseOptions } from '../../web/app/sim/coarse-flight.mjs';
import { createLiveHandler } from '../../web/worker/live-worker.mjs';
import { DATA, bamboo, exampleDesigns, invalidDesigns } from './support.mjs';

const design = (name) => exampleDesigns().find((d) => d.name === name).text;

// runs messages through one handler in turn; resolves with every reply and its transfer list
async function run(b, ...messages) {
  const replies = [];
  const handle = createLiveHandler(
    async () => b,
    (reply, transfer = []) => replies.push({ reply, transfer }),
  );
  for (const message of messages) await handle(message);
  return replies;
}

test('a flight comes back with its sequence number, mass and result, the arrays transferred', async () => {
  const b = await bamboo();
  const [{ reply, transfer }] = await run(b, { type: 'flight', seq: 7, design: design('classic-two-blade') });
  assert.equal(reply.type, 'flight');
  assert.equal(reply.seq, 7);
  assert.equal(reply.problem, '');
  assert.deepEqual(reply.mass, b.massProperties(design('classic-two-blade')));
  const direct = b.simulate(design('classic-two-blade'));
  assert.deepEqual(Array.from(reply.result.height_m), Array.from(direct.height_m));
  assert.ok(transfer.includes(reply.result.t.buffer) && transfer.includes(reply.result.height_m.buffer));
});

test('the coarse options give the coarse flight', async () => {
  const b = await bamboo();
  const [{ reply }] = await run(b, {
    type: 'flight',
    seq: 1,
    design: design('four-blade'),
    options: kCoarseOptions,
  });
  const coarse = b.simulate(design('four-blade'), kCoarseOptions);
  assert.deepEqual(Array.from(reply.result.height_m), Array.from(coarse.height_m));
  assert.notDeepEqual(
    Array.from(reply.result.height_m),
    Array.from(b.simulate(design('four-blade')).height_m),
  );
});

test('a design the core refuses comes back as a problem naming the field, not an error', async () => {
  const b = await bamboo();
  const bad = invalidDesigns()[0];
  const [{ reply }] = await run(b, { type: 'flight', seq: 3, design: bad.text });
  assert.equal(reply.type, 'flight');
  assert.equal(reply.seq, 3);
  assert.equal(reply.result, null);
  assert.equal(reply.mass, null);
  assert.ok(reply.problem.includes(bad.field), `"${reply.problem}" names ${bad.field}`);
});

test('an air model switch applies to the next flight; an unknown message is refused in words', async () => {
  const b = await bamboo();
  try {
    const aero = JSON.parse(readFileSync(`${DATA}aero/default.aero.json`, 'utf8'));
    const before = b.simulate(design('classic-two-blade'));
    // a weaker plate (less lift) flies differently
    const weaker = { ...aero, name: 'weaker plate', parameters: { ...aero.parameters, cl_max: 1.2 } };
    const replies = await run(
      b,
      { type: 'aero', json: JSON.stringify(weaker) },
      { type: 'flight', seq: 1, design: design('classic-two-blade') },
      { type: 'nonsense' },
    );
    assert.equal(b.aeroInfo().name, 'weaker plate');
    assert.equal(replies[0].reply.type, 'flight');
    assert.notEqual(replies[0].reply.result.max_height_m, before.max_height_m);
    assert.equal(replies[1].reply.type, 'error');
    assert.match(replies[1].reply.message, /unknown message type "nonsense"/);
  } finally {
    b.setAero(null);
  }
});
