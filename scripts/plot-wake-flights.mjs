// Draws docs/wake-flights.svg: the height of the shipped examples against time, flown by
// `bamboo simulate` with the rotor's wake (solid) and in the paper's still air (dashed).
// Usage: node scripts/plot-wake-flights.mjs [path to the bamboo command]
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const bamboo = process.argv[2] ?? path.join(root, 'build/native/bamboo');
const designs = [
  ['classic-two-blade', '#1f6feb'],
  ['three-blade', '#d9480f'],
  ['traditional-bamboo', '#2b8a3e'],
];
const [W, H, left, bottom, top, right] = [640, 360, 56, 40, 16, 150];
const tMax = 4,
  hMax = 3.5;
const x = (t) => left + (t / tMax) * (W - left - right);
const y = (h) => H - bottom - (h / hMax) * (H - bottom - top);

function flight(stem, extra) {
  const file = path.join(root, 'data/designs', `${stem}.bamboo.json`);
  return JSON.parse(execFileSync(bamboo, ['simulate', file, '--sample-interval', '0.02', ...extra]));
}

const parts = [];
for (let t = 0; t <= tMax; t += 1) {
  parts.push(
    `<line x1="${x(t)}" y1="${y(0)}" x2="${x(t)}" y2="${y(hMax)}" stroke="#e5e7eb"/>`,
    `<text x="${x(t)}" y="${H - bottom + 16}" text-anchor="middle">${t}</text>`,
  );
}
for (let h = 0; h <= hMax; h += 0.5) {
  parts.push(
    `<line x1="${x(0)}" y1="${y(h)}" x2="${x(tMax)}" y2="${y(h)}" stroke="#e5e7eb"/>`,
    `<text x="${left - 6}" y="${y(h) + 4}" text-anchor="end">${h}</text>`,
  );
}
parts.push(
  `<text x="${(left + W - right) / 2}" y="${H - 6}" text-anchor="middle">time (s)</text>`,
  `<text transform="translate(14 ${(top + H - bottom) / 2}) rotate(-90)" text-anchor="middle">height of the centre of mass (m)</text>`,
);
designs.forEach(([stem, colour], i) => {
  for (const [extra, dash] of [
    [[], ''],
    [['--no-inflow'], ' stroke-dasharray="5 4"'],
  ]) {
    const f = flight(stem, extra);
    const pts = f.trajectory
      .filter((s) => s.t <= tMax)
      .map((s) => `${x(s.t).toFixed(1)},${y(s.height_m).toFixed(1)}`);
    parts.push(
      `<polyline fill="none" stroke="${colour}" stroke-width="2"${dash} points="${pts.join(' ')}"/>`,
    );
  }
  parts.push(
    `<line x1="${W - right + 10}" y1="${top + 14 + 34 * i}" x2="${W - right + 34}" y2="${top + 14 + 34 * i}" stroke="${colour}" stroke-width="2"/>`,
    `<text x="${W - right + 40}" y="${top + 18 + 34 * i}">${stem}</text>`,
  );
});
parts.push(
  `<text x="${W - right + 10}" y="${top + 120}">solid: with the wake</text>`,
  `<text x="${W - right + 10}" y="${top + 136}">dashed: still air (paper)</text>`,
);
const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="11">\n${parts.join('\n')}\n</svg>\n`;
fs.writeFileSync(path.join(root, 'docs/wake-flights.svg'), svg);
