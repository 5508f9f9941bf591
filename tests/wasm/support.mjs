// Shared by the wasm tests: the loaded module, the shipped designs and the native CLI.
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { loadBamboo } from '../../web/lib/bamboo-node.mjs';

export const ROOT = fileURLToPath(new URL('../../', import.meta.url));
export const DATA = `${ROOT}data/`;

/** The native `bamboo` command (scripts/build-native.sh), or $BAMBOO_CLI. */
export const CLI = process.env.BAMBOO_CLI ?? `${ROOT}build/native/bamboo`;
export const haveCli = existsSync(CLI);
export const noCliReason = `native CLI not built at ${CLI} (run scripts/build-native.sh)`;

let shared;
/** One Bamboo session per test file (each file runs in its own process). */
export function bamboo() {
  shared ??= loadBamboo();
  return shared;
}

/** The example designs of data/designs/, as [{name, path, text}]. */
export function exampleDesigns() {
  const dir = `${DATA}designs/`;
  return readdirSync(dir)
    .filter((f) => f.endsWith('.bamboo.json'))
    .sort()
    .map((f) => ({
      name: f.replace('.bamboo.json', ''),
      path: dir + f,
      text: readFileSync(dir + f, 'utf8'),
    }));
}

/** The malformed designs of data/designs/invalid/ with the field each must name (its README). */
export function invalidDesigns() {
  const dir = `${DATA}designs/invalid/`;
  const table = readFileSync(`${dir}README.md`, 'utf8');
  const rows = [...table.matchAll(/^\| `([^`]+\.json)` \| `([^`]+)` \|/gm)];
  return rows.map(([, file, field]) => ({ file, field, text: readFileSync(dir + file, 'utf8') }));
}

/** Runs the native CLI and parses its JSON output. */
export function cli(...args) {
  return JSON.parse(execFileSync(CLI, args, { encoding: 'utf8', maxBuffer: 256 << 20 }));
}

/** Largest |a - b| over two equally long numeric sequences. */
export function maxAbsDiff(a, b) {
  let worst = 0;
  for (let i = 0; i < a.length; ++i) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}
