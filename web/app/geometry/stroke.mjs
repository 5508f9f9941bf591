// Turns one freehand stroke A..B, drawn in the top view, into a wing (paper 3, Figure 5).
//
// The stroke is smoothed, simplified (Ramer-Douglas-Peucker to about 1 mm, at most 60 points)
// and closed through the stick's centre: the outline is centre, A, ..., B. The mounting point
// M is the midpoint of the outline's crossings with the stick's circle; the mounting direction
// Phi is M's angle about the stick, and the outline is rotated by -Phi into wing-local
// coordinates so that x runs radially through M (see top-view.mjs for the axes).
import {
  dropClosePoints,
  findSelfCrossing,
  segmentCircleCrossings,
  signedArea,
  simplifyToAtMost,
  smooth,
} from './polygon.mjs';
import { t } from '../i18n/i18n.mjs';
import '../i18n/messages/editor.mjs';
import { angleOfTop, topToLocal, wrapDeg } from './top-view.mjs';

export const kStrokeTolerance_mm = 1;
export const kMaxOutlinePoints = 60;
export const kNearStick_mm = 30; // a stroke must start and end this close to the stick
export const kMinWingArea_mm2 = 40;
export const kMinWingReach_mm = 8; // the wing must reach out at least this far

/// Smooths and simplifies a raw stroke (top-view mm), keeping its two ends.
export function cleanStroke(raw) {
  const spaced = dropClosePoints(raw, 0.3);
  const smoothed = smooth(spaced, 2);
  return simplifyToAtMost(smoothed, kStrokeTolerance_mm, kMaxOutlinePoints - 1);
}

function round2(value) {
  return Math.round(value * 100) / 100 + 0; // + 0 turns -0 into 0
}

/// The mounting point M of a top-view outline: the midpoint of its crossings with the stick.
export function mountingPoint(outline, stickRadius_mm) {
  const crossings = [];
  for (let i = 0; i < outline.length; i++) {
    crossings.push(...segmentCircleCrossings(outline[i], outline[(i + 1) % outline.length], stickRadius_mm));
  }
  if (crossings.length === 0) return null;
  const sum = crossings.reduce((acc, p) => [acc[0] + p[0], acc[1] + p[1]], [0, 0]);
  return [sum[0] / crossings.length, sum[1] / crossings.length];
}

function centroid(outline) {
  let cx = 0;
  let cy = 0;
  for (const [x, y] of outline) {
    cx += x;
    cy += y;
  }
  return [cx / outline.length, cy / outline.length];
}

/// Makes a wing from a raw stroke. Returns { wing } with outline_mm and
/// mounting_direction_deg, or { error } with a message in plain words.
export function strokeToWing(raw, stickRadius_mm) {
  if (raw.length < 2) return { error: t('editor.tooShort') };
  const stroke = cleanStroke(raw);
  const a = stroke[0];
  const b = stroke[stroke.length - 1];
  if (Math.hypot(...a) > kNearStick_mm || Math.hypot(...b) > kNearStick_mm) {
    return { error: t('editor.nearStick', { mm: kNearStick_mm }) };
  }
  const outline = [[0, 0], ...stroke];
  const tooSmall = { error: t('editor.tooSmall') };
  if (Math.max(...outline.map((p) => Math.hypot(...p))) < kMinWingReach_mm) return tooSmall;
  if (outline.length < 4) {
    return { error: t('editor.straight') };
  }
  if (findSelfCrossing(outline)) {
    return { error: t('editor.crossing') };
  }
  if (Math.abs(signedArea(outline)) < kMinWingArea_mm2) return tooSmall;

  // the mounting direction Phi points from the stick through M (or the shape's middle if M is at the centre)
  const m = mountingPoint(outline, stickRadius_mm);
  const towards = m && Math.hypot(...m) > 0.1 * stickRadius_mm ? m : centroid(outline);
  const phiDeg = wrapDeg(angleOfTop(towards));

  // wing-local outline, counter-clockwise like the format's examples
  let local = outline.map((p) => topToLocal(p, phiDeg).map(round2));
  if (signedArea(local) < 0) local = [local[0], ...local.slice(1).reverse()];
  return { wing: { outline_mm: local, mounting_direction_deg: round2(phiDeg) } };
}
