// A valid design at the format's limits: 16 wings of 1000 outline points each (docs/formats.md
// allows 16 wings and a file up to 1 MiB). It is what a traced photo or a finely drawn
// stroke gives. The browser benchmark drags one of its wings; coarse_error.mjs flies it.
import { newDesign } from '../../web/app/state/design-ops.mjs';

const kWings = 16;
const kPointsPerWing = 1000;
const kReach_mm = 85;
const kHalfChord_mm = 9;

// one blade: out along the leading edge and back along the trailing edge, a rounded tip;
// the closing edge at x = 0 crosses the stick, as a drawn stroke's does
function bladeOutline_mm() {
  const half = kPointsPerWing / 2;
  const points = [];
  for (let i = 0; i < half; i++) {
    const x = (kReach_mm * i) / (half - 1);
    const taper = Math.sqrt(Math.max(0, 1 - (x / kReach_mm) ** 8));
    points.push([x, -kHalfChord_mm * taper - 0.5 * Math.sin(x / 3)]);
  }
  for (let i = half - 1; i >= 0; i--) {
    const x = (kReach_mm * i) / (half - 1);
    const taper = Math.sqrt(Math.max(0, 1 - (x / kReach_mm) ** 8));
    points.push([x, kHalfChord_mm * taper + 0.5 * Math.cos(x / 4)]);
  }
  // the tip points meet at x = reach; keep them apart so no edge has zero length
  points[half - 1][1] = -0.5;
  points[half][1] = 0.5;
  return points.map(([x, y]) => [Math.round(x * 1000) / 1000, Math.round(y * 1000) / 1000]);
}

/// The 16 x 1000-point design object (the *.bamboo.json format) on the app's new stick.
export function bigDesign() {
  const outline_mm = bladeOutline_mm();
  return {
    ...newDesign(),
    name: '16 wings x 1000 points',
    wings: Array.from({ length: kWings }, (_, j) => ({
      outline_mm: structuredClone(outline_mm),
      mounting_direction_deg: (360 * j) / kWings,
      mounting_angle_deg: 8,
      scale: 1,
    })),
  };
}
