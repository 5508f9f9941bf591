// The coarse live flight: what the graph shows within a frame while a wing is dragged, until
// the full flight of the same design replaces it. Fewer elements per wing, a looser step
// tolerance, and outlines of more than kMaxPoints points simplified (for the simulation
// only: the design itself is never changed). Its error against the full flight is measured
// by tests/bench/coarse_error.mjs and written down in docs/app.md.
import { simplifyToAtMost } from '../geometry/polygon.mjs';

/// bamboo.simulate options of the coarse flight.
export const kCoarseOptions = Object.freeze({ elements_per_wing: 4, tolerance: 1e-4 });
const kMaxPoints = 48; // per wing; a drawn stroke has at most 60
const kSimplifyFrom_mm = 0.2; // first simplification tolerance

const simplified = new WeakMap(); // outline array -> its simplified copy (outlines are shared)

function coarseOutline(outline) {
  if (outline.length <= kMaxPoints) return outline;
  let out = simplified.get(outline);
  if (!out) {
    out = simplifyToAtMost(outline, kSimplifyFrom_mm, kMaxPoints);
    simplified.set(outline, out);
  }
  return out;
}

/// The design the coarse flight simulates: `design` itself unless an outline is too long.
export function coarseDesign(design) {
  if (design.wings.every((w) => w.outline_mm.length <= kMaxPoints)) return design;
  return { ...design, wings: design.wings.map((w) => ({ ...w, outline_mm: coarseOutline(w.outline_mm) })) };
}
