// The class cutting job for the 25-design test class (tests/classroom/support.mjs childDesign,
// the class of tests/core/fabricate_nest_test.cpp): sheet count and material use per sheet
// size, and the time of the nesting (wasm) and of the whole zip (with build sheets and joint
// STLs). Warm-up first, then the median of a few runs.
//   node tests/bench/class_cutting.mjs
import { createCuttingJob } from '../../scripts/classroom/cutting-job.mjs';
import { loadBamboo } from '../../web/lib/bamboo-node.mjs';
import { childDesign } from '../classroom/support.mjs';

const kRuns = 3;
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const bamboo = await loadBamboo();
const entries = Array.from({ length: 25 }, (_, i) => ({
  id: i + 1,
  name: `Child ${i + 1}`,
  design: childDesign(i),
}));
const job = createCuttingJob(bamboo);
await job(entries, { sheet: 'a4' }); // warm-up (loads manifold-3d)

console.log('| sheet | wings | sheets | material use | nesting ms (median) | whole zip ms (median) |');
console.log('| --- | --- | --- | --- | --- | --- |');
for (const sheet of ['a4', 'a3', 'letter']) {
  const nest = [];
  const zip = [];
  let report = null;
  for (let i = 0; i < kRuns; i++) {
    let t = performance.now();
    report = await job(entries, { sheet, format: 'json' });
    nest.push(performance.now() - t);
    t = performance.now();
    await job(entries, { sheet });
    zip.push(performance.now() - t);
  }
  console.log(
    `| ${sheet} | ${report.pieces} | ${report.sheet_count} | ${(100 * report.material_use).toFixed(1)} % | ` +
      `${median(nest).toFixed(0)} | ${median(zip).toFixed(0)} |`,
  );
}
