// The printed joint from each example design, built as the app builds it (wasm joint plan ->
// web/lib/joint.mjs -> binary STL), checked on the STL read back: watertight, consistently
// oriented 2-manifold, one part, positive volume, and the bore and every slot measured from
// the triangles against the design (not the plan). Mirrors tests/core/fabricate_test.cpp.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';

import { loadBamboo } from '../../web/lib/bamboo-node.mjs';
import { loadManifold, jointMesh, toBinaryStl, to3mf } from '../../web/lib/joint.mjs';

const DESIGNS = new URL('../../data/designs/', import.meta.url);
const CLASH = new URL('../../data/fabrication/clashing-slots.bamboo.json', import.meta.url);
const kBoreTol_mm = 0.2;
const kSlotTol_mm = 0.2;
const kAngleTol_deg = 0.5;
const kBoreClearance_mm = 0.2; // the default
const kSlotClearance_mm = 0.2; // the default

const designs = readdirSync(DESIGNS).filter((f) => f.endsWith('.bamboo.json'));
const bamboo = await loadBamboo();
const manifold = await loadManifold();

// binary STL -> shared vertices (merged by exact float position) and triangles
function readStl(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const n = view.getUint32(80, true);
  assert.equal(bytes.byteLength, 84 + 50 * n, 'STL size matches its triangle count');
  const index = new Map(),
    verts = [],
    tris = [];
  for (let i = 0; i < n; i++) {
    const tri = [];
    for (let k = 0; k < 3; k++) {
      const o = 84 + 50 * i + 12 + 12 * k;
      const p = [0, 1, 2].map((c) => view.getFloat32(o + 4 * c, true));
      const key = p.join(',');
      if (!index.has(key)) {
        index.set(key, verts.length);
        verts.push(p);
      }
      tri.push(index.get(key));
    }
    tris.push(tri);
  }
  return { verts, tris };
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => Math.hypot(...a);
const deg = (r) => (r * 180) / Math.PI;

function checkTopology({ verts, tris }) {
  // every directed edge once, and its reverse once: closed, 2-manifold, consistently oriented
  const directed = new Map();
  for (const [a, b, c] of tris) {
    for (const [u, v] of [
      [a, b],
      [b, c],
      [c, a],
    ]) {
      const key = `${u},${v}`;
      assert.ok(!directed.has(key), `edge ${key} used twice in the same direction`);
      directed.set(key, true);
    }
  }
  for (const key of directed.keys()) {
    const [u, v] = key.split(',');
    assert.ok(directed.has(`${v},${u}`), `edge ${key} has no opposite half: not watertight`);
  }
  // one connected part
  const parent = verts.map((_, i) => i);
  const find = (i) => (parent[i] === i ? i : (parent[i] = find(parent[i])));
  for (const [a, b, c] of tris) {
    parent[find(a)] = find(b);
    parent[find(b)] = find(c);
  }
  const roots = new Set(tris.map(([a]) => find(a)));
  assert.equal(roots.size, 1, 'the joint is one piece');
  // divergence theorem
  let volume = 0;
  for (const [a, b, c] of tris) volume += dot(verts[a], cross(verts[b], verts[c])) / 6;
  assert.ok(volume > 0, `volume ${volume} mm3 is positive`);
  return volume;
}

// design frame -> print frame of the plan's documented convention: (x, y, z) -> (x, -z, y)
function wingAxes(wing) {
  const phi = (wing.mounting_direction_deg * Math.PI) / 180;
  const theta = (wing.mounting_angle_deg * Math.PI) / 180;
  const r = [Math.cos(phi), Math.sin(phi), 0];
  const t = [-Math.sin(phi), Math.cos(phi), 0]; // leading (design (-sin, 0, -cos))
  const c = [Math.cos(theta) * t[0], Math.cos(theta) * t[1], Math.sin(theta)];
  const n = [-Math.sin(theta) * t[0], -Math.sin(theta) * t[1], Math.cos(theta)];
  return { r, c, n };
}

for (const file of designs) {
  test(`joint of ${file}: watertight 2-manifold whose bore and slots match the design`, () => {
    const design = JSON.parse(readFileSync(new URL(file, DESIGNS), 'utf8'));
    const plan = JSON.parse(bamboo.jointPlan(design));
    const stl = toBinaryStl(jointMesh(manifold, plan));
    const mesh = readStl(stl);
    checkTopology(mesh);
    const { verts, tris } = mesh;

    // bore: vertices of the inner wall, those nearest the axis
    const radial = verts.map((p) => Math.hypot(p[0], p[1]));
    const bore = radial.filter((r) => r < Math.min(...radial) + 0.05);
    const boreDiameter = (2 * bore.reduce((s, r) => s + r, 0)) / bore.length;
    const wanted = design.stick.diameter_mm + kBoreClearance_mm;
    assert.ok(Math.abs(boreDiameter - wanted) < kBoreTol_mm, `bore ${boreDiameter} mm, want ${wanted}`);
    const zs = verts.map((p) => p[2]);
    const top = Math.max(...zs),
      bottom = Math.min(...zs);
    assert.ok(Math.abs(bottom) < 1e-4, 'the joint stands on z = 0');

    // the wing height on the stick, where every slot's mid-plane crosses the axis
    const axisZ = design.wing_height_mm - plan.dimensions.wing_height_above_bottom_mm;
    const half = (design.board?.thickness_mm ?? 1) / 2; // the slot's faces sit about this far off the wing plane
    design.wings.forEach((wing, j) => {
      const { r, n } = wingAxes(wing);
      const origin = [0, 0, design.wing_height_mm - axisZ];
      // triangles facing +n or -n within 2 degrees, whose centroid lies near this wing's
      // slot (radially outside the floor, inside the socket, within a few mm of the plane)
      const seat = [],
        ceiling = [],
        floor = [];
      for (const [a, b, c] of tris) {
        const e = cross(sub(verts[b], verts[a]), sub(verts[c], verts[a]));
        const area = norm(e) / 2;
        if (area < 1e-9) continue;
        const nn = e.map((x) => x / (2 * area));
        const g = [0, 1, 2].map((k) => (verts[a][k] + verts[b][k] + verts[c][k]) / 3);
        const x = dot(sub(g, origin), r),
          z = dot(sub(g, origin), n);
        if (x < plan.dimensions.hub_radius_mm - 0.3 || Math.abs(z) > half + 0.5) continue;
        if (dot(nn, n) > Math.cos((2 * Math.PI) / 180)) seat.push({ nn, z, area });
        else if (dot(nn, n) < -Math.cos((2 * Math.PI) / 180)) ceiling.push({ nn, z, area });
        else if (dot(nn, r) > Math.cos((2 * Math.PI) / 180) && Math.abs(z) < half + 0.2)
          floor.push({ nn, x, area });
      }
      assert.ok(seat.length && ceiling.length && floor.length, `wing ${j + 1}: slot faces found`);
      const mean = (list, f) =>
        list.reduce((s, q) => s + q.area * f(q), 0) / list.reduce((s, q) => s + q.area, 0);
      const normal = [0, 1, 2].map((k) => mean(seat, (q) => q.nn[k]) - mean(ceiling, (q) => q.nn[k]));
      const nHat = normal.map((v) => v / norm(normal));
      const angle = deg(Math.acos(nHat[2]));
      assert.ok(
        Math.abs(angle - Math.abs(wing.mounting_angle_deg)) < kAngleTol_deg,
        `wing ${j + 1}: slot angle ${angle} deg, design ${wing.mounting_angle_deg}`,
      );
      // radial direction from the slot floor's normal
      const fr = [0, 1].map((k) => mean(floor, (q) => q.nn[k]));
      const direction = deg(Math.atan2(fr[1], fr[0]));
      const dd = ((((direction - wing.mounting_direction_deg) % 360) + 540) % 360) - 180;
      assert.ok(
        Math.abs(dd) < kAngleTol_deg,
        `wing ${j + 1}: slot direction ${direction}, design ${wing.mounting_direction_deg}`,
      );
      // the slot is as thick as the board plus clearance, centred on the wing's plane
      const thickness = mean(ceiling, (q) => q.z) - mean(seat, (q) => q.z);
      assert.ok(
        Math.abs(thickness - (design.board.thickness_mm + kSlotClearance_mm)) < kSlotTol_mm,
        `wing ${j + 1}: slot ${thickness} mm thick`,
      );
      const middle = (mean(ceiling, (q) => q.z) + mean(seat, (q) => q.z)) / 2;
      assert.ok(
        Math.abs(middle) < kSlotTol_mm,
        `wing ${j + 1}: slot centred ${middle} mm off the wing height`,
      );
    });
    assert.ok(top > bottom);
  });
}

test('3MF of the classic joint is a zip holding the model', () => {
  const design = readFileSync(new URL('classic-two-blade.bamboo.json', DESIGNS), 'utf8');
  const bytes = to3mf(jointMesh(manifold, bamboo.jointPlan(design)));
  assert.equal(new DataView(bytes.buffer).getUint32(0, true), 0x04034b50, 'zip signature');
  assert.ok(new TextDecoder().decode(bytes).includes('3D/3dmodel.model'));
});

test('launch-pad holes keep the joint a closed 2-manifold', () => {
  const design = readFileSync(new URL('classic-two-blade.bamboo.json', DESIGNS), 'utf8');
  const plain = checkTopology(readStl(toBinaryStl(jointMesh(manifold, bamboo.jointPlan(design)))));
  const holed = checkTopology(
    readStl(toBinaryStl(jointMesh(manifold, bamboo.jointPlan(design, { launch_pad_holes: true })))),
  );
  assert.ok(holed > plain, 'the flange adds material');
});

test('wings whose slots would intersect get a clear error, not a mesh', () => {
  const design = readFileSync(CLASH, 'utf8');
  assert.throws(
    () => bamboo.jointPlan(design),
    /wings\[0\] and wings\[1\]: their slots in the joint would intersect/,
  );
});
