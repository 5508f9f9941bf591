// Zoom and pan of the editor canvas: top-view millimetres [u, v] <-> canvas pixels.
// The stick sits at the canvas centre plus the pan; v grows upwards on screen.
const kMinZoom = 0.4; // px per mm
const kMaxZoom = 40;

export function createViewTransform() {
  let width = 1;
  let height = 1;
  let zoom = 2; // px per mm
  let panX = 0; // px, stick offset from the canvas centre
  let panY = 0;

  const clampZoom = (z) => Math.min(kMaxZoom, Math.max(kMinZoom, z));

  const view = {
    get zoom() {
      return zoom;
    },
    get width() {
      return width;
    },
    get height() {
      return height;
    },
    resize(w, h) {
      width = w;
      height = h;
    },
    toCanvas([u, v]) {
      return [width / 2 + panX + u * zoom, height / 2 + panY - v * zoom];
    },
    toTop([x, y]) {
      return [(x - width / 2 - panX) / zoom, -(y - height / 2 - panY) / zoom];
    },
    panBy(dx, dy) {
      panX += dx;
      panY += dy;
    },
    /// Zooms by `factor` keeping the top-view point under canvas point `at` in place.
    zoomAt(factor, at = [width / 2, height / 2]) {
      const anchor = view.toTop(at);
      zoom = clampZoom(zoom * factor);
      view.placeAt(anchor, at, zoom);
    },
    /// Sets the zoom and moves the view so that top-view point `top` shows at canvas point `at`.
    placeAt(top, at, newZoom = zoom) {
      zoom = clampZoom(newZoom);
      panX = at[0] - width / 2 - top[0] * zoom;
      panY = at[1] - height / 2 + top[1] * zoom;
    },
    /// Shows a circle of `radius_mm` about the stick, with a margin.
    fit(radius_mm) {
      zoom = clampZoom((0.45 * Math.min(width, height)) / Math.max(radius_mm, 10));
      panX = panY = 0;
    },
  };
  return view;
}
