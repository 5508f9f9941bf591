#!/usr/bin/env node
// The joint for 3D printing: node scripts/export-joint.mjs DESIGN -o joint.stl [options]
//   --bore-clearance-mm 0.2  --slot-clearance-mm 0.2  --hub-wall-mm 1.2  --socket-wall-mm 0.8
//   --slot-depth-mm 6  --launch-pad-holes  --launch-pad-hole-diameter-mm 2
//   -o joint.3mf writes 3MF instead; --plan PLAN.json uses a plan from `bamboo joint-plan`.
// The plan comes from the wasm module, the same path as the app's Export button, so the
// command and the app cannot disagree; manifold-3d (web/lib/joint.mjs) makes the mesh.
// Exit 0 on success, 2 on bad input with one line on stderr.
import { readFile, writeFile } from 'node:fs/promises';

import { loadManifold, jointMesh, toBinaryStl, to3mf } from '../web/lib/joint.mjs';

const NUMBERS = [
  'bore-clearance-mm',
  'slot-clearance-mm',
  'hub-wall-mm',
  'socket-wall-mm',
  'slot-depth-mm',
  'launch-pad-hole-diameter-mm',
  'circular-segments',
];
const FLAGS = ['launch-pad-holes'];

function parse(argv) {
  const args = { inputs: [], options: {} };
  for (let i = 0; i < argv.length; i++) {
    const word = argv[i];
    const name = word.startsWith('--') ? word.slice(2) : null;
    if (word === '-o' || name === 'output') args.output = argv[++i];
    else if (name === 'plan') args.plan = argv[++i];
    else if (FLAGS.includes(name)) args.options[name.replaceAll('-', '_')] = true;
    else if (NUMBERS.includes(name)) {
      const value = Number(argv[++i]);
      if (!Number.isFinite(value)) throw new Error(`--${name}: not a finite number: '${argv[i]}'`);
      args.options[name.replaceAll('-', '_')] = value;
    } else if (name !== null) throw new Error(`--${name}: unknown option`);
    else args.inputs.push(word);
  }
  if (!args.output) throw new Error('-o: missing (joint.stl or joint.3mf)');
  if (!args.plan && args.inputs.length !== 1) throw new Error('expected one DESIGN argument');
  return args;
}

async function planFor(args) {
  if (args.plan) return readFile(args.plan, 'utf8');
  const { loadBamboo } = await import('../web/lib/bamboo-node.mjs');
  const bamboo = await loadBamboo();
  try {
    return bamboo.jointPlan(await readFile(args.inputs[0], 'utf8'), args.options);
  } finally {
    bamboo.dispose();
  }
}

try {
  const args = parse(process.argv.slice(2));
  const plan = JSON.parse(await planFor(args));
  const mesh = jointMesh(await loadManifold(), plan);
  const bytes = args.output.toLowerCase().endsWith('.3mf')
    ? to3mf(mesh, plan.design_name)
    : toBinaryStl(mesh, plan.design_name);
  await writeFile(args.output, bytes);
  const d = plan.dimensions;
  console.log(
    JSON.stringify({
      output: args.output,
      triangles: mesh.triangles.length / 3,
      volume_mm3: mesh.volume_mm3,
      bore_diameter_mm: d.bore_diameter_mm,
      height_mm: d.total_height_mm,
      slot_thickness_mm: d.slot_thickness_mm,
      print: plan.print,
    }),
  );
} catch (e) {
  console.error(`export-joint: ${e.message}`);
  process.exit(e.code === 'ENOENT' || !(e instanceof TypeError) ? 2 : 1);
}
