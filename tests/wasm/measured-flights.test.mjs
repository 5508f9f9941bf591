// The Measure panel's arithmetic (web/app/panels/measure/marks.mjs) on closed-form marks, and its
// flights file (flights-set.mjs) through the core's reader and a small fit in the wasm module.
// Mirrors tests/core/fit_test.cpp (FlightsFormatTest) for the reading side.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';

import { measuredFlightsFile, mergedWithExample } from '../../web/app/panels/measure/flights-set.mjs';
import {
  framePair,
  heightOf,
  readFrame,
  snapshotValues,
  turn_rad,
} from '../../web/app/panels/measure/marks.mjs';
import { bamboo, DATA } from './support.mjs';

const kExact = 1e-12;
const kFps = 240;
// a camera rolled by 10 degrees: the scale line and every mark are turned alike
const kRoll_rad = (10 * Math.PI) / 180;
const kPerMetre_px = 250;
const roll = ({ x, y }) => ({
  x: 300 + x * Math.cos(kRoll_rad) - y * Math.sin(kRoll_rad),
  y: 400 + x * Math.sin(kRoll_rad) + y * Math.cos(kRoll_rad),
});
const scale = {
  low: { ...roll({ x: 0, y: 0 }), height_m: 0 },
  high: { ...roll({ x: 0, y: -kPerMetre_px }), height_m: 1 },
};
// the copter rises at 2 m/s from 1 m and drifts sideways; the blade turns at 150 rad/s
const at = (k) => {
  const t = k / kFps;
  const centre = roll({ x: 40 * t, y: -kPerMetre_px * (1 + 2 * t) });
  const angle = 0.5 + 150 * t;
  return { centre, tip: { x: centre.x + 60 * Math.cos(angle), y: centre.y - 60 * Math.sin(angle) } };
};
const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} against ${b}`);

test('heights come from the projection on the scale line, so a rolled camera reads true', () => {
  near(heightOf(scale, roll({ x: 123, y: -kPerMetre_px * 1.7 })), 1.7, kExact, 'height');
});

test('the two-frame method takes the nearest marks around a frame, or the frame and one side', () => {
  const marks = new Map([
    [2, {}],
    [5, {}],
    [9, {}],
  ]);
  assert.deepEqual(framePair(marks, 5), [2, 9]);
  assert.deepEqual(framePair(marks, 2), [2, 5]);
  assert.deepEqual(framePair(marks, 9), [5, 9]);
  assert.deepEqual(framePair(marks, 7), [5, 9]);
  assert.deepEqual(framePair(marks, 5, 4), [5, 9]);
  assert.equal(framePair(marks, 0), null);
  assert.equal(framePair(new Map([[3, {}]]), 3), null);
});

test('the turn wraps to half a revolution either way, counter-clockwise on screen positive', () => {
  const c = { x: 0, y: 0 };
  near(turn_rad(c, { x: 1, y: 0 }, c, { x: 0, y: -1 }), Math.PI / 2, kExact, 'quarter turn');
  near(turn_rad(c, { x: 0, y: 1 }, c, { x: 1, y: 0 }), Math.PI / 2, kExact, 'across the cut');
  near(turn_rad(c, { x: 1, y: 0 }, c, { x: 1, y: 0.1 }), -Math.atan(0.1), kExact, 'clockwise');
});

test('marked frames give the height, the upward speed and the spin of a closed-form flight', () => {
  const copter = new Map([0, 10, 20, 30].map((k) => [k, at(k).centre]));
  // tips on frames without a centre mark: the centre is interpolated
  const tip = new Map([9, 11, 21].map((k) => [k, at(k).tip]));
  const read = readFrame(10, { copter, tip }, scale, kFps);
  near(read.height_m, 1 + 2 * (10 / kFps), 1e-9, 'height');
  near(read.velocity_m_s, 2, 1e-9, 'upward speed');
  near(read.omega_rad_s, 150, 1e-9, 'spin');
  assert.deepEqual(read.spinPair, [9, 11]);
  // around frame 20 the tips are on 11 and 21: too far apart to be sure of the turn
  assert.equal(readFrame(20, { copter, tip }, scale, kFps).omega_rad_s, null);
  const values = snapshotValues(
    [
      { frame: 20, edits: { omega_rad_s: 140 } },
      { frame: 10, edits: {} },
    ],
    { copter, tip },
    scale,
    kFps,
  );
  assert.deepEqual(
    values.map((v) => v.frame),
    [10, 20],
  );
  near(values[1].t_s, 10 / kFps, kExact, 't_s from the first snapshot');
  assert.equal(values[1].omega_rad_s, 140, 'a typed value wins');
});

test('a measured flights file reads back in the core and a one-centre fit runs on it', async () => {
  const b = await bamboo();
  const design = JSON.parse(readFileSync(`${DATA}designs/classic-two-blade.bamboo.json`, 'utf8'));
  const measured = [
    {
      name: 'filmed #1',
      design,
      snapshots: [
        { t_s: 0, height_m: 1.5, velocity_m_s: 0.3, omega_rad_s: 160 },
        { t_s: 0.2, height_m: 1.6, velocity_m_s: null, omega_rad_s: 120 },
        { t_s: 0.4, height_m: 1.55, velocity_m_s: -0.5, omega_rad_s: null },
      ],
    },
  ];
  const text = JSON.stringify(measuredFlightsFile(measured));
  const set = await b.readFlights(text);
  assert.deepEqual(set.flights, [
    { name: 'filmed #1', role: 'training', design_name: 'Classic two-blade', snapshots: 3 },
  ]);
  const fit = b.fitFlights(text, { centers: 1 });
  const [flight] = fit.flights;
  assert.deepEqual(Array.from(flight.measured.height_m), [1.5, 1.6, 1.55]);
  assert.ok(Number.isNaN(flight.measured.spin_rad_s[2]), 'a spin not measured stays unknown');
  assert.equal(typeof fit.aero, 'string');

  // with the example set: its designs stay paths, the measured one is embedded
  const example = JSON.parse(readFileSync(`${DATA}flights/synthetic.flights.json`, 'utf8'));
  const merged = await b.readFlights(JSON.stringify(mergedWithExample(example, measured)), {
    loadDesign: (path) => readFileSync(`${DATA}flights/${path}`, 'utf8'),
  });
  assert.equal(merged.flights.length, example.flights.length + 1);
  assert.equal(merged.flights.at(-1).name, 'filmed #1');
});
