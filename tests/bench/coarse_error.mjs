// The coarse live flight against the full one (not a test): for every example design and the
// 16 x 1000-point design, the error of the flight the graph shows first while a wing is
// dragged (web/app/sim/coarse-flight.mjs), and the time each takes in wasm under Node.
// Run: node tests/bench/coarse_error.mjs
import fs from 'node:fs';
import path from 'node:path';
import { loadBamboo } from '../../web/lib/bamboo-node.mjs';
import { coarseDesign, kCoarseOptions } from '../../web/app/sim/coarse-flight.mjs';
import { root } from '../e2e/harness.mjs';
import { bigDesign } from './big-design.mjs';
import { median } from './wasm_vs_native.mjs';

const kRepeats = 7;

// the height of `r` at time t, linear between samples
function heightAt(r, time_s) {
  const { t, height_m: h } = r;
  if (time_s <= t[0]) return h[0];
  let i = 1;
  while (i < t.length - 1 && t[i] < time_s) i++;
  const u = Math.min(1, (time_s - t[i - 1]) / (t[i] - t[i - 1]));
  return h[i - 1] + u * (h[i] - h[i - 1]);
}

function timed(fn) {
  const ms = [];
  let result;
  for (let k = 0; k < kRepeats; k++) {
    const t0 = performance.now();
    result = fn();
    ms.push(performance.now() - t0);
  }
  return { result, ms: median(ms) };
}

const bamboo = await loadBamboo();
const list = JSON.parse(fs.readFileSync(path.join(root, 'data/designs/index.json'), 'utf8')).designs;
const designs = list.map(({ file }) =>
  JSON.parse(fs.readFileSync(path.join(root, 'data/designs', file), 'utf8')),
);
designs.push(bigDesign());

const rows = [];
for (const design of designs) {
  const text = JSON.stringify(design);
  const coarseText = JSON.stringify(coarseDesign(design));
  const repeats = design.wings.length > 8 ? 1 : kRepeats; // the big design takes seconds
  const full =
    repeats === 1 ? { result: bamboo.simulate(text), ms: NaN } : timed(() => bamboo.simulate(text));
  if (repeats === 1) {
    const t0 = performance.now();
    bamboo.simulate(text);
    full.ms = performance.now() - t0;
  }
  const coarse = timed(() => bamboo.simulate(coarseText, kCoarseOptions));
  const f = full.result;
  const c = coarse.result;
  let worst_m = 0;
  for (let i = 0; i < f.t.length; i++)
    worst_m = Math.max(worst_m, Math.abs(heightAt(c, f.t[i]) - f.height_m[i]));
  rows.push([
    design.name,
    `${design.wings.length}`,
    `${(1000 * Math.abs(c.max_height_m - f.max_height_m)).toFixed(1)}`,
    `${(1000 * Math.abs(c.flight_time_s - f.flight_time_s)).toFixed(0)}`,
    `${(1000 * worst_m).toFixed(1)}`,
    c.end_reason === f.end_reason && c.failed === f.failed ? 'same' : `${c.end_reason} vs ${f.end_reason}`,
    full.ms.toFixed(2),
    coarse.ms.toFixed(2),
  ]);
}
const head = [
  'design',
  'wings',
  'peak err (mm)',
  'time err (ms)',
  'worst height err (mm)',
  'ending',
  'full ms',
  'coarse ms',
];
const widths = head.map((h, c) => Math.max(h.length, ...rows.map((r) => r[c].length)));
const line = (r) => `| ${r.map((cell, c) => cell.padEnd(widths[c])).join(' | ')} |`;
console.log(`coarse flight: ${JSON.stringify(kCoarseOptions)}, outlines over 48 points simplified`);
console.log(line(head));
console.log(`|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`);
for (const r of rows) console.log(line(r));
