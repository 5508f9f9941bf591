// The top-view editor (paper 3, Figure 5): draw a wing as one stroke, click a wing to choose
// it, drag it around the stick to set its mounting direction; wheel or pinch to zoom, right
// or middle drag (or two fingers) to move the view. Works with mouse, pen and touch through
// pointer events; the canvas has touch-action: none so the browser does not scroll instead.
// A press inside the dashed circle round the stick always starts a stroke (the on-screen
// hint says to start there), so only a wing's part outside the circle turns it; a tap inside
// the circle still chooses the wing under it.
import { createTopViewPainter } from './editor-draw.mjs';
import { createViewTransform } from './editor-view.mjs';
import { containsPoint, distanceToSegment } from '../geometry/polygon.mjs';
import { kNearStick_mm } from '../geometry/stroke.mjs';
import { angleOfTop, wingOutlineTop, wrapDeg } from '../geometry/top-view.mjs';

const kUsualWingReach_mm = 100;
const kTapSlop_px = 4; // a press that moves less than this is a click, not a stroke or a drag

const samePoint = (a, b) => a === b || (a && b && a[0] === b[0] && a[1] === b[1]);

/// `handlers`: onStroke(points), onSelect(index or -1), onDirectionPreview(index, phiDeg),
/// onDirectionCommit(index), onDirectionCancel(), onKey(event) -> true when handled.
export function createEditor(canvas, handlers) {
  const ctx = canvas.getContext('2d');
  const view = createViewTransform();
  const paint = createTopViewPainter();
  let state = { design: null, selected: -1, com: null };
  let stroke = [];
  let gesture = null; // { kind: 'stroke' | 'turn' | 'pan' | 'pinch', ... }
  const pointers = new Map(); // pointerId -> [x, y] canvas px
  let frame = 0;
  let fitted = false;

  const local = (event) => {
    const rect = canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  };

  function draw() {
    cancelAnimationFrame(frame);
    frame = 0;
    if (!state.design) return;
    paint(ctx, view, { ...state, stroke });
  }
  const scheduleDraw = () => {
    if (!frame) frame = requestAnimationFrame(draw);
  };

  function resize() {
    const rect = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(rect.width * dpr));
    canvas.height = Math.max(1, Math.round(rect.height * dpr));
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    view.resize(rect.width, rect.height);
    if (!fitted && state.design) fitDesign();
    draw();
  }
  new ResizeObserver(resize).observe(canvas);

  // the farthest a wing reaches from the stick; a bare stick leaves room for a wing of
  // the usual size (about 100 mm), so a first stroke does not run off the canvas
  function reachOf(d) {
    let reach = kUsualWingReach_mm;
    for (const wing of d.wings) {
      for (const [u, v] of wingOutlineTop(wing)) reach = Math.max(reach, Math.hypot(u, v));
    }
    return reach;
  }

  function fitDesign(d = state.design) {
    view.fit(reachOf(d) * 1.15);
    fitted = view.width > 1;
  }

  // true when every wing point lies on the canvas
  function allVisible(d) {
    return d.wings.every((wing) =>
      wingOutlineTop(wing).every((p) => {
        const [x, y] = view.toCanvas(p);
        return x >= 0 && y >= 0 && x <= view.width && y <= view.height;
      }),
    );
  }

  // the topmost wing under a canvas point, or -1
  function wingAt(at) {
    const p = view.toTop(at);
    const slop_mm = 6 / view.zoom;
    const wings = state.design?.wings ?? [];
    for (let j = wings.length - 1; j >= 0; j--) {
      const outline = wingOutlineTop(wings[j]);
      if (containsPoint(outline, p)) return j;
      for (let i = 0; i < outline.length; i++) {
        if (distanceToSegment(p, outline[i], outline[(i + 1) % outline.length]) < slop_mm) return j;
      }
    }
    return -1;
  }

  function cancelGesture() {
    if (gesture?.kind === 'turn' && gesture.moved) handlers.onDirectionCancel();
    gesture = null;
    stroke = [];
    scheduleDraw();
  }

  function startPinch() {
    const [a, b] = [...pointers.values()];
    const mid = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    gesture = {
      kind: 'pinch',
      distance: Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1])),
      zoom: view.zoom,
      anchor: view.toTop(mid),
    };
  }

  function startPointer(event) {
    if (!state.design) return;
    canvas.focus({ preventScroll: true });
    const at = local(event);
    pointers.set(event.pointerId, at);
    canvas.setPointerCapture(event.pointerId);
    if (pointers.size === 2) {
      cancelGesture();
      startPinch();
      return;
    }
    if (pointers.size > 2) return;
    event.preventDefault();
    if (event.button === 1 || event.button === 2) {
      gesture = { kind: 'pan', last: at };
      return;
    }
    const nearStick = Math.hypot(...view.toTop(at)) <= kNearStick_mm;
    const hit = nearStick ? -1 : wingAt(at);
    if (hit >= 0) {
      handlers.onSelect(hit);
      const wing = state.design.wings[hit];
      gesture = {
        kind: 'turn',
        index: hit,
        start: at,
        moved: false,
        startAngle: angleOfTop(view.toTop(at)),
        startPhi: wing.mounting_direction_deg,
      };
      canvas.style.cursor = 'grabbing';
      return;
    }
    gesture = { kind: 'stroke', start: at };
    stroke = [view.toTop(at)];
  }
  canvas.addEventListener('pointerdown', startPointer);

  function movePointer(event) {
    const at = local(event);
    if (!pointers.has(event.pointerId)) {
      if (!gesture && event.pointerType === 'mouse')
        canvas.style.cursor = wingAt(at) >= 0 ? 'grab' : 'crosshair';
      return;
    }
    const previous = pointers.get(event.pointerId);
    pointers.set(event.pointerId, at);
    if (!gesture) return;
    if (gesture.kind === 'pinch' && pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      const distance = Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1]));
      view.placeAt(
        gesture.anchor,
        [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2],
        gesture.zoom * (distance / gesture.distance),
      );
      scheduleDraw();
    } else if (gesture.kind === 'pan') {
      view.panBy(at[0] - previous[0], at[1] - previous[1]);
      scheduleDraw();
    } else if (gesture.kind === 'stroke') {
      // coalesced events carry the pen's full path between frames
      const events = event.getCoalescedEvents?.() ?? [];
      for (const e of events.length ? events : [event]) stroke.push(view.toTop(local(e)));
      scheduleDraw();
    } else if (gesture.kind === 'turn') {
      if (!gesture.moved && Math.hypot(at[0] - gesture.start[0], at[1] - gesture.start[1]) < kTapSlop_px)
        return;
      gesture.moved = true;
      const turn = angleOfTop(view.toTop(at)) - gesture.startAngle;
      handlers.onDirectionPreview(gesture.index, Math.round(wrapDeg(gesture.startPhi + turn) * 10) / 10);
    }
  }
  canvas.addEventListener('pointermove', movePointer);

  function endPointer(event, cancelled) {
    if (!pointers.has(event.pointerId)) return;
    pointers.delete(event.pointerId);
    const g = gesture;
    if (!g) return;
    if (g.kind === 'pinch') {
      if (pointers.size === 0) gesture = null;
      return;
    }
    gesture = null;
    canvas.style.cursor = '';
    if (cancelled) {
      if (g.kind === 'turn' && g.moved) handlers.onDirectionCancel();
      stroke = [];
      scheduleDraw();
      return;
    }
    if (g.kind === 'turn' && g.moved) handlers.onDirectionCommit(g.index);
    if (g.kind === 'stroke') {
      const points = stroke;
      stroke = [];
      const at = local(event);
      const tap = Math.hypot(at[0] - g.start[0], at[1] - g.start[1]) < kTapSlop_px && points.length < 4;
      if (tap) handlers.onSelect(wingAt(g.start));
      else handlers.onStroke(points);
      scheduleDraw();
    }
  }
  canvas.addEventListener('pointerup', (event) => endPointer(event, false));
  canvas.addEventListener('pointercancel', (event) => endPointer(event, true));
  canvas.addEventListener('lostpointercapture', (event) => endPointer(event, true));
  canvas.addEventListener('contextmenu', (event) => event.preventDefault());

  canvas.addEventListener(
    'wheel',
    (event) => {
      event.preventDefault();
      view.zoomAt(Math.exp(-event.deltaY * 0.0015), local(event));
      scheduleDraw();
    },
    { passive: false },
  );

  canvas.addEventListener('keydown', (event) => {
    if (event.key === 'Escape' && gesture) {
      cancelGesture();
      event.preventDefault();
    } else if (handlers.onKey(event)) {
      event.preventDefault();
    }
  });

  return {
    /// Shows a new state: { design, selected, com ([u, v] mm or null) }. Paints at once,
    /// unless it is the state already shown.
    show(next) {
      if (next.design === state.design && next.selected === state.selected && samePoint(next.com, state.com))
        return;
      const firstDesign = !state.design;
      const added = !firstDesign && next.design.wings.length > state.design.wings.length;
      state = next;
      // a new wing that runs off the canvas brings the whole copter back into view
      if (firstDesign || (added && !allVisible(next.design))) fitDesign();
      draw();
    },
    /// Zooms to show `design` (by default the one shown) whole.
    fit(design) {
      fitDesign(design);
      draw();
    },
    zoomBy(factor) {
      view.zoomAt(factor);
      draw();
    },
    /// Client (page) coordinates of a top-view point, for tests and the benchmark.
    topToClient(top) {
      const rect = canvas.getBoundingClientRect();
      const [x, y] = view.toCanvas(top);
      return { x: rect.left + x, y: rect.top + y };
    },
    get zoom() {
      return view.zoom;
    },
  };
}
