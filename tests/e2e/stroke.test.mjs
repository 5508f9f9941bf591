// The editor's stroke-to-wing conversion (paper 3, Figure 5), run in Node without a browser:
// the closing through the stick, the mounting direction, the frame convention of
// web/app/geometry/top-view.mjs and the kind refusals.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { findSelfCrossing, signedArea } from '../../web/app/geometry/polygon.mjs';
import { kMaxOutlinePoints, strokeToWing } from '../../web/app/geometry/stroke.mjs';
import { localToTop } from '../../web/app/geometry/top-view.mjs';

const kStickRadius_mm = 2;
const kAngleTol_deg = 0.5;
const kPointTol_mm = 1.5; // the simplification tolerance plus rounding

// a dense freehand-like stroke: out along direction `deg`, round the tip, back
function stroke(deg, { reach = 80, half = 12, n = 400, wobble = 0.2 } = {}) {
  const c = Math.cos((deg * Math.PI) / 180);
  const s = Math.sin((deg * Math.PI) / 180);
  const pts = [];
  for (let i = 0; i <= n; i++) {
    const a = Math.PI * (i / n); // half an ellipse from below the axis to above it
    const x = 3 + (reach - 3) * Math.sin(a);
    const y = -half * Math.cos(a) + wobble * Math.sin(37 * a);
    pts.push([x * c - y * s, x * s + y * c]);
  }
  return pts;
}

test('a stroke becomes a closed wing through the stick centre, Phi at the mounting point', () => {
  for (const deg of [0, 30, 90, 135, 200, 300]) {
    const { wing, error } = strokeToWing(stroke(deg), kStickRadius_mm);
    assert.equal(error, undefined);
    const phi = wing.mounting_direction_deg;
    const diff = Math.abs(((phi - deg + 540) % 360) - 180);
    assert.ok(diff < kAngleTol_deg, `direction ${phi} for a stroke drawn at ${deg}`);
    assert.ok(
      wing.outline_mm.some(([x, y]) => x === 0 && y === 0),
      'closed through the stick centre',
    );
    assert.ok(wing.outline_mm.length <= kMaxOutlinePoints);
    assert.ok(signedArea(wing.outline_mm) > 0, 'counter-clockwise');
    assert.equal(findSelfCrossing(wing.outline_mm), null);
    // placed back with its direction, the outline lies on the drawn stroke
    const tip = localToTop([Math.max(...wing.outline_mm.map(([x]) => x)), 0], phi);
    assert.ok(Math.abs(Math.hypot(...tip) - 80) < kPointTol_mm);
  }
});

test('wing-local y is the leading side: it turns counter-clockwise in the top view', () => {
  // a point ahead of the radial axis (y > 0) sits counter-clockwise of it, where the spin goes
  const [u, v] = localToTop([50, 10], 0);
  assert.ok(v > 0 && u > 0);
  const [u2, v2] = localToTop([50, 0], 90);
  assert.ok(Math.abs(u2) < 1e-12 && Math.abs(v2 - 50) < 1e-12);
});

test('strokes that cannot make a wing are refused in plain words', () => {
  assert.match(strokeToWing([[1, 1]], kStickRadius_mm).error, /longer/);
  assert.match(
    strokeToWing(
      stroke(0).map(([x, y]) => [x + 50, y + 50]),
      kStickRadius_mm,
    ).error,
    /near the stick/,
  );
  assert.match(strokeToWing(stroke(0, { reach: 6, half: 2 }), kStickRadius_mm).error, /too small/);
  // a figure of eight crosses itself
  const eight = [];
  for (let i = 0; i <= 200; i++) {
    const a = (2 * Math.PI * i) / 200;
    eight.push([5 + 35 * (1 - Math.cos(a)), 20 * Math.sin(2 * a)]);
  }
  assert.match(strokeToWing(eight, kStickRadius_mm).error, /crosses itself/);
});
