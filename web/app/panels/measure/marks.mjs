// Reading a flight off the marks made on video frames (paper 5.2, docs/measure.md). Pure
// functions of the marks, so the Measure panel and the tests share them.
//
// Image points are video pixels {x, y}, y down. The scale is two marks of known height
// (`low`, `high`, each {x, y, height_m}); a point's height is its projection on the line
// between them, so a slightly rolled camera still reads true heights:
//   h(p) = h_low + ((p - low) . (high - low)) / |high - low|^2 * (h_high - h_low)
// Velocity and spin use the paper's two-frame method: the marks on the nearest marked frames
// before (a) and after (b) frame n, or frame n itself when one side has none:
//   v_y(n) = (h(b) - h(a)) / ((b - a) / fps),   omega_y(n) = turn(tip(a) -> tip(b)) / ((b - a) / fps)
// fps is the rate the video was filmed at (240 for slow motion). turn is the blade tip's
// angle about the copter's centre (interpolated between its marks when that frame has none),
// counter-clockwise on the screen positive: a top camera looking down sees the designed
// spin, +Y, counter-clockwise. The spin's two frames are at most kMaxSpinGap_frames apart and
// the user marks frames close enough that the blade turns less than half a revolution
// between them; the panel's guide draws the angle it read.

// a blade read over more frames than this may have turned past half a revolution
const kMaxSpinGap_frames = 4;

/// Null when the scale can be used, else the message key saying what is wrong.
export function scaleProblem(scale) {
  const { low, high } = scale ?? {};
  if (!low || !high) return 'measure.scale.missing';
  if (!(high.height_m > low.height_m)) return 'measure.scale.order';
  if (Math.hypot(high.x - low.x, high.y - low.y) < 2) return 'measure.scale.close';
  return null;
}

/// The height (m) of image point p under a usable scale.
export function heightOf(scale, p) {
  const { low, high } = scale;
  const ax = high.x - low.x;
  const ay = high.y - low.y;
  const along = ((p.x - low.x) * ax + (p.y - low.y) * ay) / (ax * ax + ay * ay);
  return low.height_m + along * (high.height_m - low.height_m);
}

/// The two marked frames around n that the two-frame method uses, or null: the nearest
/// marked frames before and after n, else n itself with its nearest marked neighbour, at
/// most maxGap frames apart. `marks`: frame -> mark.
export function framePair(marks, n, maxGap = Infinity) {
  let before = null;
  let after = null;
  for (const f of marks.keys()) {
    if (f < n && (before === null || f > before)) before = f;
    if (f > n && (after === null || f < after)) after = f;
  }
  const candidates = [[before, after]];
  if (marks.has(n)) candidates.push([n, after], [before, n]);
  return candidates.find(([a, b]) => a !== null && b !== null && b - a <= maxGap) ?? null;
}

/// The copter's centre on frame f: its mark, or the line between the marks around it.
export function centreAt(copter, f) {
  if (copter.has(f)) return copter.get(f);
  const pair = framePair(copter, f);
  if (!pair || pair[0] > f || pair[1] < f) return null;
  const [a, b] = pair;
  const s = (f - a) / (b - a);
  const p = copter.get(a);
  const q = copter.get(b);
  return { x: p.x + s * (q.x - p.x), y: p.y + s * (q.y - p.y) };
}

// the angle of p about centre c, counter-clockwise on the screen (y down), in radians
function screenAngle_rad(c, p) {
  return Math.atan2(c.y - p.y, p.x - c.x);
}

/// The blade tip's turn (rad, in (-pi, pi]) from frame a to frame b, each about its centre.
export function turn_rad(centreA, tipA, centreB, tipB) {
  let d = screenAngle_rad(centreB, tipB) - screenAngle_rad(centreA, tipA);
  while (d <= -Math.PI) d += 2 * Math.PI;
  while (d > Math.PI) d -= 2 * Math.PI;
  return d;
}

/// What the marks say at frame n: {height_m, velocity_m_s, omega_rad_s, spinPair}, each
/// null when its marks are missing. frames: {copter, tip} maps of frame -> {x, y}.
export function readFrame(n, { copter, tip }, scale, fps) {
  const scaled = scaleProblem(scale) === null;
  const out = { height_m: null, velocity_m_s: null, omega_rad_s: null, spinPair: null };
  if (scaled && copter.has(n)) out.height_m = heightOf(scale, copter.get(n));
  const moved = scaled ? framePair(copter, n) : null;
  if (moved) {
    const [a, b] = moved;
    out.velocity_m_s = (heightOf(scale, copter.get(b)) - heightOf(scale, copter.get(a))) / ((b - a) / fps);
  }
  // a tip turns about the centre on its own frame
  const tipped = new Map([...tip].filter(([frame]) => centreAt(copter, frame) !== null));
  const spun = framePair(tipped, n, kMaxSpinGap_frames);
  if (spun) {
    const [a, b] = spun;
    out.omega_rad_s =
      turn_rad(centreAt(copter, a), tip.get(a), centreAt(copter, b), tip.get(b)) / ((b - a) / fps);
    out.spinPair = spun;
  }
  return out;
}

/// The snapshots of one video in the flights format (data/flights/README.md), in frame
/// order: computed values unless the user typed one (row.edits); t_s from the first row.
/// rows: [{frame, edits: {t_s?, height_m?, velocity_m_s?, omega_rad_s?}}].
export function snapshotValues(rows, frames, scale, fps) {
  const sorted = [...rows].sort((a, b) => a.frame - b.frame);
  const first = sorted[0]?.frame ?? 0;
  return sorted.map((row) => {
    const read = readFrame(row.frame, frames, scale, fps);
    const value = (key, computed) => (Number.isFinite(row.edits?.[key]) ? row.edits[key] : computed);
    return {
      frame: row.frame,
      t_s: value('t_s', (row.frame - first) / fps),
      height_m: value('height_m', read.height_m),
      velocity_m_s: value('velocity_m_s', read.velocity_m_s),
      omega_rad_s: value('omega_rad_s', read.omega_rad_s),
    };
  });
}

/// One snapshot as the flights file writes it: the side camera sees the height and the
/// vertical speed, the blade the spin about the stick; the rest is not measured (null).
export function snapshotJson(s) {
  return {
    t_s: s.t_s,
    height_m: s.height_m,
    velocity_m_s: [null, s.velocity_m_s ?? null, null],
    omega_rad_s: [null, s.omega_rad_s ?? null, null],
  };
}
