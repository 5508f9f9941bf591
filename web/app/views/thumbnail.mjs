// A small picture of a design seen from above (the wings around the stick), as an SVG
// element: used by My designs and the class gallery.
import { svgEl } from './dom.mjs';
import { wingOutlineTop } from '../geometry/top-view.mjs';

/// An <svg> of `design`'s top view, `size_px` square.
export function designThumbnail(design, size_px = 64) {
  const wings = (design?.wings ?? []).map(wingOutlineTop);
  const reach_mm = Math.max(10, ...wings.flat().map(([u, v]) => Math.hypot(u, v)));
  const svg = svgEl('svg', {
    viewBox: `${-reach_mm} ${-reach_mm} ${2 * reach_mm} ${2 * reach_mm}`,
    width: size_px,
    height: size_px,
    class: 'design-thumbnail',
    'aria-hidden': 'true',
  });
  for (const outline of wings) {
    // top view v is up on screen, SVG y is down
    const points = outline.map(([u, v]) => `${u.toFixed(1)},${(-v).toFixed(1)}`).join(' ');
    svg.append(
      svgEl('polygon', { points, fill: '#d9b26f', stroke: '#7a5a22', 'stroke-width': reach_mm / 40 }),
    );
  }
  svg.append(svgEl('circle', { cx: 0, cy: 0, r: Math.max(2, reach_mm / 25), fill: '#5b7f3a' }));
  return svg;
}
