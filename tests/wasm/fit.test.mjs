// The fitting binding (wasm-bindings/fit.cpp) and its worker (web/worker/fit-worker.mjs) over
// the real wasm module, on a few flights of data/flights/. Mirrors tests/core/fit_test.cpp
// (FitTest.CancelReturnsTheBestSoFar, FlightsFormatTest.RejectsBadFilesNamingTheField,
// FlightsFormatTest.RejectsBadCsvNamingLineAndColumn, FlightsFormatTest.ShippedCsvExampleReads).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';

import { createFitHandler } from '../../web/worker/fit-worker.mjs';
import { bamboo, DATA } from './support.mjs';

const FLIGHTS = `${DATA}flights/`;
const kSmall = ['classic-20 #1', 'paddle-20 #1', 'three-20 #1', 'swept-18 #1']; // 3 training, 1 held out

const haveFit = async () => typeof (await bamboo()).module.fitFlights === 'function';
const notBuilt = 'the wasm module was built without wasm-bindings/fit.cpp (run scripts/build-wasm.sh)';
const loadDesign = (path) => readFileSync(FLIGHTS + path, 'utf8');

// the shipped synthetic set cut down to `names` (its designs are embedded)
function smallSet(names = kSmall) {
  const set = JSON.parse(readFileSync(`${FLIGHTS}synthetic.flights.json`, 'utf8'));
  set.flights = set.flights.filter((f) => names.includes(f.name));
  assert.equal(set.flights.length, names.length);
  return JSON.stringify(set);
}

function assertLoadsAndFlies(b, aeroText) {
  const info = b.setAero(aeroText);
  try {
    assert.equal(JSON.parse(aeroText).model, 'rbf');
    const flight = b.simulate(readFileSync(`${FLIGHTS}designs/train-classic-20.bamboo.json`, 'utf8'));
    assert.ok(flight.t.length > 10 && Number.isFinite(flight.max_height_m), JSON.stringify(info));
  } finally {
    b.setAero(null);
  }
}

test('a small fit lowers the misfit and returns a coefficients file the simulator loads', async (t) => {
  if (!(await haveFit())) return t.skip(notBuilt);
  const b = await bamboo();
  const json = smallSet();
  const { flights } = await b.readFlights(json);
  assert.deepEqual(
    flights.map((f) => f.role),
    ['training', 'training', 'training', 'validation'],
  );

  const progress = [];
  const r = b.fitFlights(json, {
    centers: 2,
    onProgress: (p) => {
      progress.push(p);
    },
  });
  assert.equal(r.cancelled, false);
  assert.equal(r.centers, 2);
  assert.ok(
    r.totals.training_fitted < 0.5 * r.totals.training_default,
    `training misfit ${r.totals.training_default} -> ${r.totals.training_fitted}`,
  );
  assert.ok(Number.isFinite(r.totals.validation_fitted));
  assert.deepEqual(
    r.stages.map((s) => s.centers),
    [1, 2],
  );
  assert.ok(r.stages[1].training_misfit <= r.stages[0].training_misfit);
  assertLoadsAndFlies(b, r.aero);

  // progress: centres count up, evaluations grow, the misfit is the best so far
  assert.ok(progress.length >= 10, `${progress.length} reports`);
  assert.deepEqual([...new Set(progress.map((p) => p.centers))], [1, 2]);
  for (let i = 1; i < progress.length; ++i) {
    assert.ok(progress[i].evaluations > progress[i - 1].evaluations);
    if (progress[i].centers === progress[i - 1].centers)
      assert.ok(progress[i].misfit <= progress[i - 1].misfit);
  }
  assert.equal(progress.at(-1).evaluations, r.evaluations);

  // per flight: one value per snapshot under each model, the first the initial condition
  assert.equal(r.flights.length, 4);
  for (const f of r.flights) {
    const n = f.t_s.length;
    assert.equal(n, 3, f.name);
    for (const side of ['measured', 'default', 'fitted']) {
      for (const key of ['height_m', 'speed_m_s', 'spin_rad_s']) {
        assert.ok(
          f[side][key] instanceof Float64Array && f[side][key].length === n,
          `${f.name} ${side}.${key}`,
        );
      }
      assert.equal(f[side].height_m[0], f.measured.height_m[0]);
    }
    for (const curve of [f.curve_default, f.curve_fitted]) {
      assert.equal(curve.t[0], 0);
      assert.ok(Math.abs(curve.t.at(-1) - (f.t_s.at(-1) - f.t_s[0])) < 1e-9, 'the curve spans the snapshots');
      assert.equal(curve.height_m[0], f.measured.height_m[0]);
      assert.equal(curve.spin_rad_s.length, curve.t.length);
    }
    assert.ok(Number.isFinite(f.misfit_default) && Number.isFinite(f.misfit_fitted));
    assert.ok(f.noise_level > 0, 'the synthetic flights state their uncertainty');
  }
});

test('cancel through the worker returns a valid best-so-far coefficients file', async (t) => {
  if (!(await haveFit())) return t.skip(notBuilt);
  const b = await bamboo();
  const json = smallSet(kSmall.slice(0, 2));
  const cancel = new Int32Array(new SharedArrayBuffer(4));
  const replies = [];
  const handle = createFitHandler(
    async () => b,
    (reply) => {
      replies.push(structuredClone(reply));
      if (reply.type === 'progress') Atomics.store(cancel, 0, 1); // stop at the first report seen
    },
  );
  await handle({ type: 'fit', flights: json, centers: 4, cancel });
  const done = replies.at(-1);
  assert.equal(done.type, 'done', JSON.stringify(done));
  assert.equal(done.cancelled, true);
  assert.ok(done.centers >= 1 && done.centers < 4, `${done.centers} centres`);
  assert.ok(done.evaluations <= 2, `stops at the first report: ${done.evaluations} evaluations`);
  assert.equal(
    done.stages.at(-1).training_misfit,
    done.totals.training_fitted,
    'the best so far is what comes back',
  );
  assertLoadsAndFlies(b, done.aero);
});

test('a throwing progress callback cancels instead of unwinding through the wasm call', async (t) => {
  if (!(await haveFit())) return t.skip(notBuilt);
  const b = await bamboo();
  const json = smallSet(kSmall.slice(0, 2));
  let calls = 0;
  const r = b.fitFlights(json, {
    centers: 3,
    onProgress: () => {
      if (++calls === 3) throw new Error('port closed');
    },
  });
  assert.equal(r.cancelled, true);
  assert.equal(r.evaluations, 3);
  assertLoadsAndFlies(b, r.aero);
});

test('the hand-filled CSV imports, fetching the designs it names, and fits', async (t) => {
  if (!(await haveFit())) return t.skip(notBuilt);
  const b = await bamboo();
  const csv = readFileSync(`${FLIGHTS}example.csv`, 'utf8');
  const asked = [];
  const set = await b.readFlights(csv, {
    csv: true,
    loadDesign: (path) => {
      asked.push(path);
      return loadDesign(path);
    },
  });
  assert.deepEqual(asked, ['designs/train-classic-20.bamboo.json', 'designs/train-flat-wide-0.bamboo.json']);
  assert.deepEqual(
    set.flights.map((f) => [f.name, f.snapshots]),
    [
      ['classic-20 #1', 3],
      ['flat-wide-0 #1', 3],
    ],
  );
  // the designs it loaded come back, so that a fit needs no loader
  assert.deepEqual(Object.keys(set.designs), asked);
  // a design given up front is not asked for
  const pre = { 'designs/train-classic-20.bamboo.json': loadDesign('designs/train-classic-20.bamboo.json') };
  asked.length = 0;
  await b.readFlights(csv, {
    csv: true,
    designs: pre,
    loadDesign: (path) => {
      asked.push(path);
      return loadDesign(path);
    },
  });
  assert.deepEqual(asked, ['designs/train-flat-wide-0.bamboo.json']);

  const r = b.fitFlights(csv, { csv: true, designs: set.designs, centers: 1 });
  assert.ok(r.totals.training_fitted < r.totals.training_default);
  // only vx, vy and wy were filmed: speed over vx and vy, spin known, no z components
  const f = r.flights[0];
  assert.ok(Math.abs(f.measured.speed_m_s[1] - Math.hypot(-0.2, 0.7)) < 1e-12);
  assert.equal(f.measured.spin_rad_s[1], 74);
  assert.ok(Number.isFinite(f.fitted.spin_rad_s[1]) && Number.isFinite(f.fitted.speed_m_s[1]));
  assert.equal(f.noise_level, null, 'the CSV states no uncertainty');
});

test('bad flights files are refused with the field, line or design named', async (t) => {
  if (!(await haveFit())) return t.skip(notBuilt);
  const b = await bamboo();
  const good = JSON.parse(smallSet(kSmall.slice(0, 2)));
  const edit = (change) => {
    const copy = structuredClone(good);
    change(copy);
    return JSON.stringify(copy);
  };
  const json = [
    [
      edit((s) => {
        s.flights[0].snapshots[1].height_m = 'abc';
      }),
      /flights\[0\]\.snapshots\[1\]\.height_m: not a number/,
    ],
    [
      edit((s) => {
        s.flights[1].snapshots[2].omega_rad_s = [0, 1];
      }),
      /flights\[1\]\.snapshots\[2\]\.omega_rad_s: expected \[x, y, z\]/,
    ],
    [
      edit((s) => {
        s.flights[0].role = 'test';
      }),
      /flights\[0\]\.role: /,
    ],
    [
      edit((s) => {
        s.flights[0].snapshots.length = 1;
      }),
      /flights\[0\]\.snapshots: 1 snapshot/,
    ],
    [
      edit((s) => {
        s.flights[1].design.wings[0].mounting_angle_deg = 'steep';
      }),
      /flights\[1\]\.design.*mounting_angle_deg/,
    ],
    [
      edit((s) => {
        s.format = 'bamboo-copter-design';
      }),
      /format: /,
    ],
    [
      edit((s) => {
        s.flights[0].design = 'designs/train-classic-20.bamboo.json';
      }),
      /flights\[0\]\.design: design file "designs\/train-classic-20\.bamboo\.json" not loaded/,
    ],
    ['{"format": "bamboo-copter-flights", "version": 1, "flights": [', /json: /],
  ];
  for (const [text, expected] of json) await assert.rejects(b.readFlights(text), expected);

  const header = 'flight,design,t_s,height_m,vy_m_s,wy_rad_s\n';
  const row1 = 'a,designs/train-classic-20.bamboo.json,0,1.5,0,160\n';
  const csv = [
    [`${header}${row1}a,,0.2,abc,0,80\n`, /line 3, column height_m: not a number: 'abc'/],
    [`flight,design,height_m\n${row1}`, /line 1: missing column t_s/],
    [
      `${header}b,designs/none.bamboo.json,0,1.5,0,160\n`,
      /line 2, column design: design file "designs\/none\.bamboo\.json" not loaded/,
    ],
  ];
  const designs = {
    'designs/train-classic-20.bamboo.json': loadDesign('designs/train-classic-20.bamboo.json'),
  };
  for (const [text, expected] of csv)
    await assert.rejects(b.readFlights(text, { csv: true, designs }), expected);

  // a design that is not a design, from the loader, names the flight's design field
  await assert.rejects(
    b.readFlights(`${header}${row1}a,,0.2,1.6,0,80\n`, { csv: true, loadDesign: () => '{"format": 1}' }),
    /line 2, column design.*format/,
  );
  await assert.rejects(
    b.readFlights(`${header}${row1}a,,0.2,1.6,0,80\n`, { csv: true, loadDesign: () => null }),
    /design file "designs\/train-classic-20\.bamboo\.json": could not be loaded/,
  );

  // the fit itself refuses what it cannot do
  assert.throws(() => b.fitFlights(JSON.stringify(good), { centers: 0 }), /centers: must be within 1\.\.64/);
  const heldOutOnly = edit((s) => {
    for (const f of s.flights) f.role = 'validation';
  });
  assert.throws(() => b.fitFlights(heldOutOnly, { centers: 1 }), /flights: no flight has role "training"/);
  const named = '{"format": "bamboo-copter-flights", "version": 1, "flights": [{"design": "x.bamboo.json"}]}';
  assert.throws(() => b.fitFlights(named), /flights\[0\]\.design: design file "x\.bamboo\.json" not loaded/);
  assert.throws(() => b.fitFlights(named, { csv: 'no' }), /csv: expected true or false/);

  // and the worker answers with one error message, then works again
  const replies = [];
  const handle = createFitHandler(
    async () => b,
    (reply) => replies.push(reply),
  );
  await handle({ type: 'frobnicate' });
  await handle({ type: 'fit', flights: 'not json', centers: 1 });
  await handle({ type: 'fit', flights: JSON.stringify(good), centers: 1 });
  assert.deepEqual(
    replies.filter((r) => r.type !== 'progress').map((r) => r.type),
    ['error', 'error', 'done'],
  );
  assert.match(replies[1].message, /json/);
});

test('memory does not grow across repeated reads and fits', async (t) => {
  if (!(await haveFit())) return t.skip(notBuilt);
  const b = await bamboo();
  const kLeakTol_bytes = 64 << 10;
  const text = smallSet(kSmall.slice(0, 1));
  const cancelSoon = () => {
    let n = 0;
    return () => ++n < 5;
  };
  b.fitFlights(text, { centers: 1, onProgress: cancelSoon() });
  const before = b.heapInUseBytes();
  for (let i = 0; i < 20; ++i) {
    await b.readFlights(text);
    await b.readFlights('{"format": "bamboo-copter-flights"').catch(() => {});
    b.fitFlights(text, { centers: 1, onProgress: cancelSoon() });
  }
  assert.ok(b.heapInUseBytes() - before < kLeakTol_bytes, `${b.heapInUseBytes() - before} bytes`);
});
