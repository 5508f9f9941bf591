// Speed of the wasm module under Node against the native build, in the same run:
// median ms per 4-second flight of data/designs/four-blade.bamboo.json, and the wasm size.
// Both sides run pinned to one core (taskset -c 0: the machine's cores differ in speed) and
// alternate round by round; each round warms up, then takes the median of its repeats.
//   native: build/native/tests/bench/flight_bench (its 4-second table; the rest is skipped)
//   wasm:   bamboo.simulate() from web/lib/bamboo.mjs, the call the app makes on every edit.
//           It does more than the native side: it also parses the design and builds the
//           flight model (0.22 ms in wasm, 0.06 natively) and returns the samples as typed
//           arrays; the flight alone ran at 1.23x native in December 2026 (docs/model.md,
//           "What a flight costs")
// Usage: node tests/bench/wasm_vs_native.mjs [--rounds 3] [--wasm DIR]... Prints a table;
// never fails on a timing. Needs scripts/build-native.sh and scripts/build-wasm.sh to have
// run. Each --wasm DIR (a folder holding bamboo_wasm.mjs and .wasm, e.g. another build's
// wasm-bindings/) adds a wasm side to the same alternating rounds, to compare builds.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
export const DESIGN = 'four-blade';
const NATIVE_BENCH = process.env.BAMBOO_FLIGHT_BENCH ?? `${ROOT}build/native/tests/bench/flight_bench`;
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

export function pinned(command, args) {
  const haveTaskset = spawnSync('taskset', ['-c', '0', 'true']).status === 0;
  return haveTaskset ? ['taskset', ['-c', '0', command, ...args]] : [command, args];
}

function runWasmRound(dir) {
  const [cmd, args] = pinned(process.execPath, [fileURLToPath(import.meta.url), '--wasm-side', dir]);
  const out = spawnSync(cmd, args, { encoding: 'utf8' });
  if (out.status !== 0) throw new Error(`wasm side failed: ${out.stderr}`);
  return JSON.parse(out.stdout.trim().split('\n').pop());
}

// flight_bench prints its 4-second table early; stop it once the design's row is out
export function runNativeRound() {
  const [cmd, args] = pinned(NATIVE_BENCH, []);
  return new Promise((resolve, reject) => {
    const child = spawn(cmd, args, { stdio: ['ignore', 'pipe', 'inherit'] });
    let text = '';
    let row = null;
    child.stdout.setEncoding('utf8');
    child.stdout.on('data', (chunk) => {
      text += chunk;
      // | design | wake | elements | steps (rejected) | wall ms | cpu ms |, after the 4-second
      // heading: the row with the wake on, as the wasm side flies it
      const table = text.split('## 4 seconds')[1] ?? '';
      const m = table.match(
        new RegExp(
          `^\\| ${DESIGN} \\| on \\| (\\d+) \\| (\\d+ \\(\\d+\\)) \\| ([\\d.]+) \\| [\\d.]+ \\|$`,
          'm',
        ),
      );
      if (m && !row) {
        row = { elements: Number(m[1]), steps: m[2], ms: Number(m[3]) };
        child.kill();
      }
    });
    child.on('error', reject);
    child.on('close', () => (row ? resolve(row) : reject(new Error(`no ${DESIGN} row in:\n${text}`))));
  });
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
  const native = [];
  const wasm = dirs.map(() => []);
  for (let r = 0; r < rounds; ++r) {
    // alternate which side goes first, so drift in the core's speed hits all alike
    const sides = [
      async () => native.push(await runNativeRound()),
      ...dirs.map((dir, k) => async () => wasm[k].push(runWasmRound(dir))),
    ];
    if (r % 2) sides.reverse();
    for (const side of sides) await side();
    process.stderr.write(
      `round ${r + 1}/${rounds}: native ${native.at(-1).ms.toFixed(2)} ms, wasm ${wasm
        .map((w) => w.at(-1).ms.toFixed(2))
        .join(' / ')} ms\n`,
    );
  }
  const nativeMs = median(native.map((x) => x.ms));
  const { elements, steps } = native[0];

  console.log(`## wasm (Node ${process.versions.node}) vs native, ${DESIGN}, 4 seconds of simulated flight`);
  console.log(
    `median of ${rounds} alternating rounds, wasm rounds each the median of ${REPEATS} flights after ${WARMUP} warm-ups (native: flight_bench's own); ${
      spawnSync('taskset', ['-c', '0', 'true']).status === 0 ? 'pinned to core 0' : 'not pinned (no taskset)'
    }\n`,
  );
  console.log(
    '| side | design | elements | steps (rejected) | ms per flight | / native | wasm KiB (gzipped) |',
  );
  console.log('|---|---|---|---|---|---|---|');
  console.log(`| native | ${DESIGN} | ${elements} | ${steps} | ${nativeMs.toFixed(3)} | 1.00x | |`);
  dirs.forEach((dir, k) => {
    const ms = median(wasm[k].map((x) => x.ms));
    const bytes = readFileSync(`${dir}/bamboo_wasm.wasm`);
    const name = dirs.length > 1 ? `wasm ${path.relative(ROOT, dir) || dir}` : 'wasm';
    console.log(
      `| ${name} | ${DESIGN} | ${wasm[k][0].elements} | ${wasm[k][0].steps} | ${ms.toFixed(3)} | ${(
        ms / nativeMs
      ).toFixed(
        2,
      )}x | ${(bytes.length / 1024).toFixed(0)} (${(gzipSync(bytes, { level: 9 }).length / 1024).toFixed(0)}) |`,
    );
  });
}

// tests/bench/browser_drag.mjs imports the native side
if (process.argv[1] !== fileURLToPath(import.meta.url)) {
  // imported: nothing to run
} else if (process.argv.includes('--wasm-side')) {
  await wasmSide(process.argv[process.argv.indexOf('--wasm-side') + 1]);
} else {
  await main();
}
