// Speed of wasm under Node against the native build, in the same run: median ms per 4-second
// flight of data/designs/four-blade.bamboo.json, and the wasm sizes. Every side runs pinned to
// one core (taskset -c 0: the machine's cores differ in speed) and they alternate round by round.
//   native:       build/native/tests/bench/flight_bench 4s (its 4-second table: with the wake
//                 and in the paper's still air)
//   flight_bench: the same program built to wasm (build/wasm/tests/bench/flight_bench.mjs,
//                 scripts/build-wasm.sh --bench): the same flights timed by the same code,
//                 the flight alone
//   app's call:   bamboo.simulate() from web/lib/bamboo.mjs, the call the app makes on every
//                 edit: it also parses the design, builds the flight model and returns every
//                 sample as typed arrays (docs/model.md, "What a flight costs"); each round
//                 warms up, then takes the median of its repeats
// Usage: node tests/bench/wasm_vs_native.mjs [--rounds 3] [--wasm DIR]... Prints a table;
// never fails on a timing. Needs scripts/build-native.sh and scripts/build-wasm.sh --bench to
// have run (without the wasm flight_bench its side is left out). Each --wasm DIR (a folder
// holding bamboo_wasm.mjs and .wasm, e.g. another build's wasm-bindings/) adds an app's-call
// side to the same alternating rounds, to compare builds.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
export const DESIGN = 'four-blade';
const NATIVE_BENCH = process.env.BAMBOO_FLIGHT_BENCH ?? `${ROOT}build/native/tests/bench/flight_bench`;
export const WASM_BENCH_DIR = `${ROOT}build/wasm/tests/bench`;
export const haveWasmBench = () => existsSync(`${WASM_BENCH_DIR}/flight_bench.wasm`);
const WASM_DIR = `${ROOT}web/wasm`;
// V8 compiles a hot wasm function with its optimising tier in the background; until then it
// runs the baseline code (the 31 flights after 5 warm-ups measured 20-40 % slower than later
// ones), so the warm-up runs long enough for every hot function to be replaced
const WARMUP = 60;
const REPEATS = 31;
// the same flight as flight_bench's four_seconds(): a full 4 s whatever happens, with the
// core's default step control
export const FLIGHT = { duration_s: 4, stop_at_ground: false };

export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

// one wasm round, run in a child pinned to core 0: prints {ms, elements, steps}
async function wasmSide(dir) {
  const { createBamboo } = await import('../../web/lib/bamboo.mjs');
  const { default: factory } = await import(new URL(`file://${dir}/bamboo_wasm.mjs`).href);
  const bamboo = await createBamboo(factory, { wasmBinary: readFileSync(`${dir}/bamboo_wasm.wasm`) });
  const design = readFileSync(`${ROOT}data/designs/${DESIGN}.bamboo.json`, 'utf8');
  const ms = [];
  let flight;
  for (let k = 0; k < WARMUP + REPEATS; ++k) {
    const start = performance.now();
    flight = bamboo.simulate(design, FLIGHT);
    const stop = performance.now();
    if (k >= WARMUP) ms.push(stop - start);
  }
  const elements = bamboo.wingElements(design, bamboo.simulateDefaults.elements_per_wing).length;
  const steps = `${flight.steps} (${flight.rejected_steps})`;
  process.stdout.write(JSON.stringify({ ms: median(ms), elements, steps }) + '\n');
}

function pinned(command, args) {
  const haveTaskset = spawnSync('taskset', ['-c', '0', 'true']).status === 0;
  return haveTaskset ? ['taskset', ['-c', '0', command, ...args]] : [command, args];
}

// the four-blade rows of flight_bench's 4-second table, with the wake on (as the app flies it)
// and off (the paper's still air), each {elements, steps, ms}:
// | design | wake | elements | steps (rejected) | wall ms | cpu ms |
export function fourSecondRows(text) {
  const table = text.split('## 4 seconds')[1] ?? '';
  const row = (wake) => {
    const m = table.match(
      new RegExp(
        `^\\| ${DESIGN} \\| ${wake} \\| (\\d+) \\| (\\d+ \\(\\d+\\)) \\| ([\\d.]+) \\| [\\d.]+ \\|$`,
        'm',
      ),
    );
    if (!m) throw new Error(`no ${DESIGN} row with the wake ${wake} in:\n${text}`);
    return { elements: Number(m[1]), steps: m[2], ms: Number(m[3]) };
  };
  return { on: row('on'), off: row('off') };
}

function runPinned(command, args) {
  const [cmd, pinnedArgs] = pinned(command, args);
  const out = spawnSync(cmd, pinnedArgs, { encoding: 'utf8' });
  if (out.status !== 0) throw new Error(`${command} ${args.join(' ')} failed: ${out.stderr}`);
  return out.stdout;
}

// one app's-call round, in a pinned child (its last line is {ms, elements, steps}): the wake on
function runWasmRound(dir) {
  const out = runPinned(process.execPath, [fileURLToPath(import.meta.url), '--wasm-side', dir]);
  return { on: JSON.parse(out.trim().split('\n').pop()) };
}

export function runNativeRound() {
  return fourSecondRows(runPinned(NATIVE_BENCH, ['4s']));
}

// flight_bench's wasm build under Node, in a pinned child
function runWasmBenchRound() {
  return fourSecondRows(runPinned(process.execPath, [fileURLToPath(import.meta.url), '--wasm-bench-side']));
}

async function wasmBenchSide() {
  const { default: createFlightBench } = await import(`file://${WASM_BENCH_DIR}/flight_bench.mjs`);
  await createFlightBench({
    arguments: ['4s'],
    wasmBinary: readFileSync(`${WASM_BENCH_DIR}/flight_bench.wasm`),
    print: (line) => process.stdout.write(`${line}\n`),
    printErr: (line) => process.stderr.write(`${line}\n`),
  });
}

function gzippedKiB(file) {
  const bytes = readFileSync(file);
  return `${(bytes.length / 1024).toFixed(0)} (${(gzipSync(bytes, { level: 9 }).length / 1024).toFixed(0)})`;
}

async function main() {
  const at = process.argv.indexOf('--rounds');
  const rounds = at > 0 ? Number(process.argv[at + 1]) : 3;
  const dirs = process.argv.flatMap((a, i) => (a === '--wasm' ? [path.resolve(process.argv[i + 1])] : []));
  if (!dirs.length) dirs.push(WASM_DIR);
  if (!existsSync(NATIVE_BENCH)) throw new Error(`${NATIVE_BENCH} is missing: run scripts/build-native.sh`);
  for (const dir of dirs) {
    if (!existsSync(`${dir}/bamboo_wasm.wasm`))
      throw new Error(`${dir}/bamboo_wasm.wasm is missing: run scripts/build-wasm.sh`);
  }
  if (!haveWasmBench())
    process.stderr.write('no wasm flight_bench (scripts/build-wasm.sh --bench): left out\n');
  // each side: its name in the table, one round, and its wasm file
  const sides = [
    { name: 'native flight_bench', round: runNativeRound },
    ...(haveWasmBench()
      ? [{ name: 'wasm flight_bench', round: runWasmBenchRound, file: `${WASM_BENCH_DIR}/flight_bench.wasm` }]
      : []),
    ...dirs.map((dir) => ({
      name: dirs.length > 1 ? `app's call, ${path.relative(ROOT, dir) || dir}` : "app's call",
      round: () => runWasmRound(dir),
      file: `${dir}/bamboo_wasm.wasm`,
    })),
  ].map((side) => ({ ...side, rows: [] }));
  for (let r = 0; r < rounds; ++r) {
    // alternate the order, so drift in the core's speed hits every side alike
    const order = r % 2 ? [...sides].reverse() : sides;
    for (const side of order) side.rows.push(side.round());
    process.stderr.write(
      `round ${r + 1}/${rounds}: ${sides.map((x) => `${x.name} ${x.rows.at(-1).on.ms.toFixed(2)}`).join(', ')} ms\n`,
    );
  }
  const [native] = sides;

  console.log(`## wasm (Node ${process.versions.node}) vs native, ${DESIGN}, 4 seconds of simulated flight`);
  console.log(
    `median of ${rounds} alternating rounds; flight_bench: its own medians (${REPEATS} flights after its warm-up); ` +
      `app's call: the median of ${REPEATS} calls after ${WARMUP} warm-ups; ${
        spawnSync('taskset', ['-c', '0', 'true']).status === 0
          ? 'pinned to core 0'
          : 'not pinned (no taskset)'
      }\n`,
  );
  console.log(
    '| side | wake | elements | steps (rejected) | ms per flight | / native | wasm KiB (gzipped) |',
  );
  console.log('|---|---|---|---|---|---|---|');
  for (const side of sides) {
    for (const wake of Object.keys(side.rows[0])) {
      const ms = median(side.rows.map((x) => x[wake].ms));
      const nativeMs = median(native.rows.map((x) => x[wake].ms));
      const { elements, steps } = side.rows[0][wake];
      const ratio =
        steps === native.rows[0][wake].steps ? `${(ms / nativeMs).toFixed(2)}x` : 'n/a (another flight)';
      console.log(
        `| ${side.name} | ${wake} | ${elements} | ${steps} | ${ms.toFixed(3)} | ${ratio} | ${side.file ? gzippedKiB(side.file) : ''} |`,
      );
    }
  }
}

// tests/bench/browser_drag.mjs imports the native side and the row parser
if (process.argv[1] !== fileURLToPath(import.meta.url)) {
  // imported: nothing to run
} else if (process.argv.includes('--wasm-side')) {
  await wasmSide(process.argv[process.argv.indexOf('--wasm-side') + 1]);
} else if (process.argv.includes('--wasm-bench-side')) {
  await wasmBenchSide();
} else {
  await main();
}
