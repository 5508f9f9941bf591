// Small 2D polygon helpers for the editor. Points are [x, y] arrays in millimetres.
// Only drawing, hit-testing and the coarse live flight's outlines use them; the core
// validates every design itself.

/// Signed area (positive when counter-clockwise), shoelace formula.
export function signedArea(points) {
  let twice = 0;
  for (let i = 0; i < points.length; i++) {
    const [ax, ay] = points[i];
    const [bx, by] = points[(i + 1) % points.length];
    twice += ax * by - bx * ay;
  }
  return twice / 2;
}

/// Distance from p to the segment a-b.
export function distanceToSegment(p, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2));
  return Math.hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
}

/// Ramer-Douglas-Peucker: keeps the points that deviate more than `tolerance` from the chord.
export function simplify(points, tolerance) {
  if (points.length < 3) return points.slice();
  const keep = new Uint8Array(points.length);
  keep[0] = keep[points.length - 1] = 1;
  const stack = [[0, points.length - 1]];
  while (stack.length) {
    const [first, last] = stack.pop();
    let worst = -1;
    let worstDistance = tolerance;
    for (let i = first + 1; i < last; i++) {
      const d = distanceToSegment(points[i], points[first], points[last]);
      if (d > worstDistance) {
        worst = i;
        worstDistance = d;
      }
    }
    if (worst >= 0) {
      keep[worst] = 1;
      stack.push([first, worst], [worst, last]);
    }
  }
  return points.filter((_, i) => keep[i]);
}

/// True when two outlines have the same points (the same array, or equal point by point).
export function sameOutline(a, b) {
  if (a === b) return true;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i][0] !== b[i][0] || a[i][1] !== b[i][1]) return false;
  return true;
}

/// Ramer-Douglas-Peucker from `tolerance` up (by 25 % a round) until at most `maxPoints` stay.
export function simplifyToAtMost(points, tolerance, maxPoints) {
  let simple = simplify(points, tolerance);
  for (let tol = tolerance * 1.25; simple.length > maxPoints; tol *= 1.25) simple = simplify(points, tol);
  return simple;
}

/// Moving average over `radius` neighbours on each side; the end points stay where they are.
export function smooth(points, radius) {
  if (points.length < 3 || radius < 1) return points.slice();
  return points.map((p, i) => {
    if (i === 0 || i === points.length - 1) return p;
    const r = Math.min(radius, i, points.length - 1 - i);
    let sx = 0;
    let sy = 0;
    for (let k = i - r; k <= i + r; k++) {
      sx += points[k][0];
      sy += points[k][1];
    }
    return [sx / (2 * r + 1), sy / (2 * r + 1)];
  });
}

/// Drops points closer than `spacing` to the last kept point (the last point is always kept).
export function dropClosePoints(points, spacing) {
  if (points.length === 0) return [];
  const out = [points[0]];
  for (let i = 1; i < points.length; i++) {
    const q = out[out.length - 1];
    if (Math.hypot(points[i][0] - q[0], points[i][1] - q[1]) >= spacing) out.push(points[i]);
  }
  // the stroke must end exactly where the pen lifted
  const last = points[points.length - 1];
  if (out[out.length - 1] !== last) {
    if (out.length > 1) out[out.length - 1] = last;
    else out.push(last);
  }
  return out;
}

function cross(o, a, b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/// True when the closed segments p1-p2 and q1-q2 share a point.
export function segmentsIntersect(p1, p2, q1, q2) {
  const d1 = cross(q1, q2, p1);
  const d2 = cross(q1, q2, p2);
  const d3 = cross(p1, p2, q1);
  const d4 = cross(p1, p2, q2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const onSegment = (a, b, p) =>
    Math.min(a[0], b[0]) <= p[0] &&
    p[0] <= Math.max(a[0], b[0]) &&
    Math.min(a[1], b[1]) <= p[1] &&
    p[1] <= Math.max(a[1], b[1]);
  return (
    (d1 === 0 && onSegment(q1, q2, p1)) ||
    (d2 === 0 && onSegment(q1, q2, p2)) ||
    (d3 === 0 && onSegment(p1, p2, q1)) ||
    (d4 === 0 && onSegment(p1, p2, q2))
  );
}

/// The first pair of non-neighbouring edges of a closed polygon that cross, or null.
export function findSelfCrossing(points) {
  const n = points.length;
  for (let i = 0; i < n; i++) {
    for (let j = i + 2; j < n; j++) {
      if (i === 0 && j === n - 1) continue; // these two edges share point 0
      if (segmentsIntersect(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n])) return [i, j];
    }
  }
  return null;
}

/// Even-odd point-in-polygon test.
export function containsPoint(points, p) {
  let inside = false;
  for (let i = 0, j = points.length - 1; i < points.length; j = i++) {
    const [xi, yi] = points[i];
    const [xj, yj] = points[j];
    if (yi > p[1] !== yj > p[1] && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/// The points where the segment a-b crosses the circle of `radius` about the origin.
export function segmentCircleCrossings(a, b, radius) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const qa = dx * dx + dy * dy;
  const qb = 2 * (a[0] * dx + a[1] * dy);
  const qc = a[0] * a[0] + a[1] * a[1] - radius * radius;
  const disc = qb * qb - 4 * qa * qc;
  if (qa === 0 || disc < 0) return [];
  const root = Math.sqrt(disc);
  const out = [];
  for (const t of [(-qb - root) / (2 * qa), (-qb + root) / (2 * qa)]) {
    if (t >= 0 && t <= 1) out.push([a[0] + t * dx, a[1] + t * dy]);
  }
  return out;
}
