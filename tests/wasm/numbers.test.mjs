// Every number the module reads from a file is the double JavaScript reads from the same
// text. The module converts decimals with its own strtod (wasm-bindings/fast_strtod.cpp:
// Clinger's exact fast path, musl's strtod for the rest); JavaScript's Number() is correctly
// rounded (ECMAScript's StringToNumber), as glibc's strtod is for the native build, so the
// test holds the module to the same doubles as the native build without running it. The
// numbers travel as RBF weights of a coefficient file: read with setAero and written back by
// the core with the shortest text that reads back to the same double (nlohmann's dump).
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { bamboo } from './support.mjs';

const kCentersPerFile = 256; // the format's most (data/aero/README.md)
const kRandomNumbers = 3 * 2 * kCentersPerFile;

// a fixed sequence, the same on every run (mulberry32)
function generator(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// decimals of 1 to 24 significant digits (the fast path takes up to 2^53, about 16; longer
// ones go to musl), the point anywhere, with and without an exponent, within the weights'
// -1000..1000
function randomDecimal(random) {
  const digits = 1 + Math.floor(random() * 24);
  let text = String(1 + Math.floor(random() * 9));
  for (let k = 1; k < digits; ++k) text += String(Math.floor(random() * 10));
  const point = Math.floor(random() * Math.min(digits, 3)) + 1; // at most 999.x
  let out = point < digits ? `${text.slice(0, point)}.${text.slice(point)}` : text;
  if (random() < 0.4) {
    const e = -Math.floor(random() * 30);
    out += `${random() < 0.5 ? 'e' : 'E'}${e}`;
  } else if (random() < 0.3) {
    out = `0.${'0'.repeat(Math.floor(random() * 6))}${text}`;
  }
  return random() < 0.5 ? `-${out}` : out;
}

// each is a case the fast path must decline, or its edge
// ("-0" is not among them: JSON reads it as the integer 0, natively too)
const kEdgeCases = [
  '0',
  '0.0',
  '-0.0',
  '1',
  '0.1',
  '0.2',
  '0.3',
  '4.35',
  '2.5e-3',
  '1E2',
  '1e+2',
  '999.9999999999999',
  '999.99999999999999999',
  '1e-22',
  '1e-23',
  '123e-22',
  '123e-25',
  '900.7199254740992', // 2^53 e-13: the largest significand the fast path takes
  '900.7199254740993', // one more: musl's
  '9007199254740993e-13',
  '1.00000000000000000000', // trailing zeros: too many digits, musl's
  '0.000000000000000000000000001',
  '12345678901234567890e-20',
  '-1000',
  '1000e0',
  '1e3',
];

// reads `numbers` as weights in files of kCentersPerFile centres, gives back the doubles
function readBack(b, numbers) {
  const out = [];
  for (let start = 0; start < numbers.length; start += kCentersPerFile * 2) {
    const chunk = numbers.slice(start, start + kCentersPerFile * 2);
    const centers = [];
    for (let k = 0; k < chunk.length; k += 2) {
      const cl = chunk[k + 1] ?? '0';
      centers.push(`{"alpha_deg": 10, "reynolds": 5000, "cd_weight": ${chunk[k]}, "cl_weight": ${cl}}`);
    }
    const text = `{"format": "bamboo-copter-aero", "version": 1, "name": "numbers", "model": "rbf",
      "reynolds_range": [1000, 30000], "distance_weights": {"alpha_per_rad": 2, "reynolds": 0.0001},
      "centers": [${centers.join(',')}]}`;
    b.setAero(text);
    const written = JSON.parse(b.aeroInfo().json).centers;
    for (let k = 0; k < chunk.length; ++k) out.push(written[k >> 1][k % 2 ? 'cl_weight' : 'cd_weight']);
  }
  return out;
}

test('every decimal the module reads is the correctly rounded double, as natively', async () => {
  const b = await bamboo();
  const random = generator(20261222);
  const numbers = [...kEdgeCases, ...Array.from({ length: kRandomNumbers }, () => randomDecimal(random))];
  try {
    const read = readBack(b, numbers);
    const wrong = numbers.filter((text, k) => !Object.is(read[k], Number(text)));
    assert.deepEqual(
      wrong.map((text) => `${text}: ${read[numbers.indexOf(text)]}, not ${Number(text)}`),
      [],
    );
  } finally {
    b.setAero(null);
  }
});
