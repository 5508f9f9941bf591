// The wasm module gives the native results: every example design's mass properties and
// default flight against `bamboo massprops` / `bamboo simulate` (build/native/bamboo).
//
// Both builds compile the same core with -ffp-contract=off and -fno-math-errno, so every
// arithmetic operation is the same IEEE double operation. They are not bit-identical: wasm
// uses musl's libm (sin, cos, atan2, acos may differ from glibc's by an ulp) and Eigen's
// reductions run in SSE2 lanes natively but scalar in wasm, which reorders a few sums. So:
//  - mass properties are a few dozen operations deep: relative 1e-9 of each quantity's
//    scale leaves six orders of margin over the ~1e-15 seen;
//  - a flight is hundreds of RK4 steps whose round-off differences can grow along the flight
//    (tumbling designs amplify them). Sample by sample it is compared on steps that are all
//    accepted at their full length (2.5 ms at a tolerance of 1e-2: no example retries a step,
//    where at 5 ms the tumbling one retries one), so both builds take the same steps: seen
//    5e-15 m on heights for stable designs and 5e-12 m, 4e-10 of the spin and 4e-8 degrees of
//    tilt for intermediate-axis. The
//    bounds, 1e-6 m on heights and positions, 1e-6 of the launch spin, 1e-6 degrees of tilt
//    and 1e-9 s on times, keep 25x margin on the worst case and are still far below anything
//    visible. A larger gap means the two builds run different code or settings (a stale
//    build, or a default restated on one side), which is what this test is for;
//  - at the default settings the step adapts, and a step whose error estimate lies within
//    round-off of the tolerance can be accepted by one build and retried shorter by the other
//    (the traditional toy: 798 steps in wasm, 799 natively). From there the two flights differ
//    by that step's error, at most the tolerance (1e-5 m, m/s, rad), carried on: measured
//    1.2e-6 s on its time aloft, 4e-6 m on heights and 0.007 degrees of tilt near touchdown.
//    So the default flight is held to its ending, its time aloft and failure within 1e-4 s
//    and its peak within 1e-4 m (ten step tolerances; the flights' own error against a far
//    finer step is up to 4e-4 s, docs/model.md).
// Mirrors tests/core/mass_test.cpp (MassTest.PrincipalAxesAreOrthonormalAndOrdered) and
// tests/core/flight_test.cpp, but across the native/wasm boundary.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { bamboo, cli, exampleDesigns, haveCli, maxAbsDiff, noCliReason } from './support.mjs';

const kMassRelTol = 1e-9; // relative to the quantity's largest entry
const kAxisTol = 1e-9; // 1 - |cos| between matching principal axes
const kDegenerateRel = 1e-9; // principal moments this close share an eigenspace
const kHeightTol_m = 1e-6;
const kSpinRelTol = 1e-6; // relative to the launch spin
const kTiltTol_deg = 1e-6;
// The intermediate-axis design flips over, exponentially unstable (a difference in its spin
// grows tenfold every 20 ms: tests/core/flight_test.cpp, ConvergesInTimeStep), so a last-bit
// difference between glibc's and Emscripten's sin and cos reaches its tumbling tilt as about
// 1e-5 deg (measured 9.9e-6 once its wake's gradient became quasi-steady and the flip sharper);
// its height, position and spin still meet the tolerances above.
const kTumblingTiltTol_deg = 1e-4;
const kTimeTol_s = 1e-9; // flight and failure times (interpolated within one step)
const kFixedSteps = { dt_s: 0.0025, tolerance: 1e-2 }; // every step accepted at its full length
const kAdaptiveTimeTol_s = 1e-4; // default settings: a step decision may differ (see above)
const kAdaptiveHeightTol_m = 1e-4;

function scale(values) {
  return Math.max(...values.flat().map(Math.abs), Number.MIN_VALUE);
}

// |actual - expected| <= relTol * the scale (by default the largest |entry| of expected)
function assertClose(actual, expected, relTol, what, reference = expected) {
  const a = [actual].flat(2);
  const e = [expected].flat(2);
  assert.equal(a.length, e.length, `${what}: length`);
  const diff = maxAbsDiff(a, e);
  const s = scale([reference].flat(2));
  assert.ok(diff <= relTol * s, `${what}: differs by ${diff} (scale ${s})`);
}

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

for (const design of exampleDesigns()) {
  test(
    `${design.name}: mass properties match bamboo massprops`,
    { skip: !haveCli && noCliReason },
    async () => {
      const native = cli('massprops', design.path);
      const wasm = (await bamboo()).massProperties(design.text);
      assertClose(wasm.mass_kg, native.mass_kg, kMassRelTol, 'mass_kg');
      assertClose(wasm.center_of_mass_m, native.center_of_mass_m, kMassRelTol, 'center_of_mass_m');
      assertClose(wasm.inertia_kg_m2, native.inertia_kg_m2, kMassRelTol, 'inertia_kg_m2');
      assertClose(
        wasm.principal_moments_kg_m2,
        native.principal_moments_kg_m2,
        kMassRelTol,
        'principal_moments',
      );
      // zero for a balanced rotor, so measured against the centre of mass's distance from the origin
      assertClose(
        wasm.com_to_stick_axis_m,
        native.com_to_stick_axis_m,
        kMassRelTol,
        'com_to_stick_axis_m',
        native.center_of_mass_m,
      );
      assert.equal(wasm.nearest_axis, native.stick_nearest_principal_axis, 'nearest_axis');

      // each axis is a unit vector; an axis is defined up to sign, and within a degenerate
      // pair of moments only the pair's plane is defined, so compare the axes that are unique
      const m = native.principal_moments_kg_m2;
      const top = scale(m);
      for (let k = 0; k < 3; ++k) {
        const axis = wasm.principal_axes[k];
        assert.ok(Math.abs(dot(axis, axis) - 1) < 1e-12, `principal_axes[${k}] is not a unit vector`);
        const shared = [0, 1, 2].some((j) => j !== k && Math.abs(m[j] - m[k]) <= kDegenerateRel * top);
        if (shared) continue;
        const cos = Math.abs(dot(axis, native.principal_axes[k]));
        assert.ok(1 - cos <= kAxisTol, `principal_axes[${k}]: 1 - |cos| = ${1 - cos}`);
      }
    },
  );

  test(
    `${design.name}: default flight ends as bamboo simulate's, at the same time and peak`,
    { skip: !haveCli && noCliReason },
    async () => {
      const native = cli('simulate', design.path);
      const wasm = (await bamboo()).simulate(design.text);
      for (const key of ['failed', 'landed', 'end_reason', 'model_limit'])
        assert.equal(wasm[key], native[key], key);
      const near = (key, tol) =>
        assert.ok(Math.abs(wasm[key] - native[key]) <= tol, `${key}: ${wasm[key]} vs ${native[key]}`);
      near('flight_time_s', kAdaptiveTimeTol_s);
      near('model_valid_until_s', kAdaptiveTimeTol_s);
      if (native.failed) near('failure_time_s', kAdaptiveTimeTol_s);
      near('max_height_m', kAdaptiveHeightTol_m);
    },
  );

  test(
    `${design.name}: flight on fixed steps matches bamboo simulate sample by sample`,
    { skip: !haveCli && noCliReason },
    async () => {
      const native = cli(
        'simulate',
        design.path,
        '--dt',
        String(kFixedSteps.dt_s),
        '--tolerance',
        String(kFixedSteps.tolerance),
      );
      const wasm = (await bamboo()).simulate(design.text, kFixedSteps);
      for (const key of ['failed', 'landed', 'end_reason']) assert.equal(wasm[key], native[key], key);
      assert.ok(Math.abs(wasm.flight_time_s - native.flight_time_s) <= kTimeTol_s, 'flight_time_s');
      assert.equal(wasm.failure_time_s === null, native.failure_time_s === null, 'failure_time_s null');
      if (native.failed)
        assert.ok(Math.abs(wasm.failure_time_s - native.failure_time_s) <= kTimeTol_s, 'failure_time_s');
      assert.ok(Math.abs(wasm.max_height_m - native.max_height_m) <= kHeightTol_m, 'max_height_m');

      const samples = native.trajectory;
      assert.equal(wasm.t.length, samples.length, 'sample count');
      const column = (key) => samples.map((s) => s[key]);
      // samples fall on the interval grid; the last one, at the flight's end, is interpolated
      assert.ok(maxAbsDiff(wasm.t, column('t')) <= kTimeTol_s, 'sample times');
      const launchSpin = Math.abs(samples[0].spin_rad_s);
      const worst = {
        height_m: maxAbsDiff(wasm.height_m, column('height_m')),
        position_m: maxAbsDiff(wasm.position_m, column('position_m').flat()),
        spin: maxAbsDiff(wasm.spin_rad_s, column('spin_rad_s')) / launchSpin,
        tilt_deg: maxAbsDiff(wasm.tilt_deg, column('tilt_deg')),
      };
      assert.ok(worst.height_m <= kHeightTol_m, `height differs by ${worst.height_m} m`);
      assert.ok(worst.position_m <= kHeightTol_m, `position differs by ${worst.position_m} m`);
      assert.ok(worst.spin <= kSpinRelTol, `spin differs by ${worst.spin} of the launch spin`);
      const tiltTol = design.name === 'intermediate-axis' ? kTumblingTiltTol_deg : kTiltTol_deg;
      assert.ok(worst.tilt_deg <= tiltTol, `tilt differs by ${worst.tilt_deg} deg`);
    },
  );
}

test(
  'forces and coefficients match bamboo forces / bamboo coefficients',
  { skip: !haveCli && noCliReason },
  async () => {
    const b = await bamboo();
    const design = exampleDesigns().find((d) => d.name === 'four-blade');
    const native = cli('forces', design.path, '--velocity', '0.1,-0.5,0.2', '--omega', '1,150,-2');
    const wasm = b.forces(design.text, { velocity_m_s: [0.1, -0.5, 0.2], omega_rad_s: [1, 150, -2] });
    assertClose(wasm.force_N, native.force_N, kMassRelTol, 'force_N');
    assertClose(wasm.torque_N_m, native.torque_N_m, kMassRelTol, 'torque_N_m');
    assert.equal(wasm.elements.length, native.elements.length, 'element count');
    for (const key of ['r_inner_m', 'r_outer_m', 'area_m2', 'alpha_deg', 'reynolds', 'cd', 'cl']) {
      assertClose(
        wasm.elements.map((e) => e[key]),
        native.elements.map((e) => e[key]),
        kMassRelTol,
        key,
      );
    }
    for (const [alpha, re] of [
      [0, 1e3],
      [12.5, 8000],
      [-45, 2e4],
      [90, 3e4],
    ]) {
      const n = cli('coefficients', '--alpha-deg', String(alpha), '--reynolds', String(re));
      const w = b.coefficients(alpha, re);
      assertClose([w.cd, w.cl], [n.cd, n.cl], kMassRelTol, `coefficients(${alpha}, ${re})`);
    }
  },
);
