// The flight graph (paper 3): height of the centre of mass against time, the spin rate on a
// right-hand axis, and a red X where the stick passes 30 degrees of tilt. Past the time where
// the model stops being trustworthy (model_valid_until_s) the lines are dashed and faded,
// with a mark that says so; a flight still being refined (pending) is drawn lighter with a
// small "refining" mark. Redrawn while a wing is dragged, so draw() only strokes paths and
// text, and not at all when nothing it shows has changed: the canvas backing store is
// resized by the ResizeObserver, never inside draw(), and the axes (grid, ticks, titles and
// the launch line), which a drag seldom moves, are kept in a layer of their own.
import { roughFrom_s, sampleAtOrAfter } from '../sim/flight-validity.mjs';
import { language, t } from '../i18n/i18n.mjs';
import '../i18n/messages/flight.mjs';
import '../i18n/messages/live.mjs';
import { createCachedLayer } from './cached-layer.mjs';
import { decimalsOf } from './tick-labels.mjs';

const kFont = '12px system-ui, sans-serif';
const kFontBold = 'bold 13px system-ui, sans-serif';
const kFontSmallBold = 'bold 11px system-ui, sans-serif';
const kFontMessage = '16px system-ui, sans-serif';
const kInk = '#222';
const kInkSoft = '#666';
const kGrid = '#e6e6e6';
const kHeightColor = '#1c64d8';
const kSpinColor = '#e07b00';
const kFailColor = '#d3202a';
const kFaintAlpha = 0.45;
const kPendingAlpha = 0.5; // a coarse flight waiting for the full one
const kRoughDash = [3, 4];
const kTwoPi = 2 * Math.PI;
const kClimb_m = 0.02; // a peak less than this above the launch is "not climbing"

// room around the plot for tick labels, axis titles and the legend (CSS px)
const kPad = { left: 54, right: 58, top: 30, bottom: 40 };
const kLegendRow_px = 17;
// where the words may go around their point, in order of preference: right/left, above/below
const kStorySides = [
  [1, -1],
  [1, 1],
  [-1, -1],
  [-1, 1],
];
const kHidesLabel = 10; // as bad as hiding this many samples of the curve
const kHidesPoint = 1e6; // never cover the X itself

/// A graph drawn into `canvas`: { draw(flights, options), renderCount(), axesRenderCount() };
/// renderCount() says how often it really drew (a draw of what is already shown draws
/// nothing), axesRenderCount() how often it drew its axes again.
/// flights: [{ label, color?, dashed?, pending?, result }] with result as returned by
/// bamboo.simulate. options.emptyMessage replaces the hint shown when there is no flight;
/// options.refining, when set, is written in a corner while a pending flight is shown.
export function createFlightGraph(canvas) {
  const ctx = canvas.getContext('2d');
  let width_px = 0;
  let height_px = 0;
  let dpr = 1;
  let last = { flights: [], options: {} };
  let renders = 0;
  const axes = createCachedLayer();
  const graph = { renderCount: () => renders, axesRenderCount: axes.renders };

  // size the backing store to the element in device pixels, then redraw what was shown
  const resize = (cssWidth, cssHeight) => {
    width_px = cssWidth;
    height_px = cssHeight;
    dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(cssWidth * dpr));
    canvas.height = Math.max(1, Math.round(cssHeight * dpr));
    render(last.flights, last.options);
  };
  const observer = new ResizeObserver((entries) => {
    const box = entries[entries.length - 1].contentBoxSize[0];
    resize(box.inlineSize, box.blockSize);
  });
  observer.observe(canvas);

  function render(flights, options) {
    renders++;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (width_px < 60 || height_px < 60) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    if (flights.length === 0) {
      drawEmpty(ctx, width_px, height_px, options.emptyMessage ?? t('flight.drawAWing'));
      return;
    }
    drawFlights(ctx, width_px, height_px, flights, axes);
    if (options.refining) drawRefining(ctx, width_px, height_px, options.refining);
  }

  graph.draw = (flights, given = {}) => {
    // a language switch is a redraw too
    const options = { ...given, language: language() };
    const unchanged = sameFlights(flights, last.flights) && sameOptions(options, last.options);
    last = { flights, options };
    // measure only before the observer has reported or when the window moved to a
    // screen of another pixel density
    if (width_px === 0 || dpr !== (window.devicePixelRatio || 1)) {
      resize(canvas.clientWidth, canvas.clientHeight);
      return;
    }
    if (!unchanged) render(flights, options);
  };
  return graph;
}

// the same flights drawn the same way (results are never changed in place)
function sameFlights(a, b) {
  return (
    a.length === b.length &&
    a.every(
      (f, i) =>
        f.result === b[i].result &&
        f.label === b[i].label &&
        f.color === b[i].color &&
        Boolean(f.dashed) === Boolean(b[i].dashed) &&
        Boolean(f.pending) === Boolean(b[i].pending),
    )
  );
}

function sameOptions(a, b) {
  return (
    a.emptyMessage === b.emptyMessage &&
    (a.refining ?? '') === (b.refining ?? '') &&
    a.language === b.language
  );
}

// --- layout -------------------------------------------------------------------------------

// the flight whose story is told in words: the last solid one ("after"), else the last
function primaryIndex(flights) {
  for (let i = flights.length - 1; i >= 0; i--) if (!flights[i].dashed) return i;
  return flights.length - 1;
}

// a "nice" step (1, 2 or 5 times a power of ten) giving about `count` intervals over span
function niceStep(span, count) {
  const raw = span / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const f = raw / power;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * power;
}

function drawFlights(ctx, w, h, flights, axes) {
  const legendRows = flights.length > 1 ? flights.length : 0;
  const top = kPad.top + legendRows * kLegendRow_px;
  const plot = { x0: kPad.left, x1: w - kPad.right, y0: top, y1: h - kPad.bottom };
  if (plot.x1 - plot.x0 < 40 || plot.y1 - plot.y0 < 40) return;

  const { tMax, hMax, hMin, sMax, sMin } = dataRanges(flights);
  const rows = Math.max(2, Math.min(6, Math.floor((plot.y1 - plot.y0) / 36)));
  const cols = Math.max(2, Math.min(10, Math.floor((plot.x1 - plot.x0) / 70)));
  const tStep = niceStep(tMax, cols);
  const hStep = niceStep(hMax - hMin, rows);
  const sStep = niceStep(sMax - sMin, rows);
  const ax = {
    t1: Math.ceil(tMax / tStep - 1e-9) * tStep,
    h0: Math.floor(hMin / hStep + 1e-9) * hStep,
    h1: Math.ceil((hMax * 1.04) / hStep - 1e-9) * hStep,
    s0: Math.floor(sMin / sStep + 1e-9) * sStep,
    s1: Math.ceil((sMax * 1.04) / sStep - 1e-9) * sStep,
  };
  const X = (t) => plot.x0 + (t / ax.t1) * (plot.x1 - plot.x0);
  const YH = (y) => plot.y1 - ((y - ax.h0) / (ax.h1 - ax.h0)) * (plot.y1 - plot.y0);
  const YS = (s) => plot.y1 - ((s - ax.s0) / (ax.s1 - ax.s0)) * (plot.y1 - plot.y0);

  const primary = primaryIndex(flights);
  const main = flights[primary].result;
  const launch_m = main.height_m[0];
  // the axes and the launch line, drawn again only when the plot, a tick, the launch height
  // or the language changed
  const axesKey = { w, h, top, ...ax, tStep, hStep, sStep, launch_m, language: language() };
  const launchLabel = axes.paint(ctx, axesKey, (layer) => {
    drawAxes(layer, plot, ax, { tStep, hStep, sStep }, X, YH, YS);
    return drawLaunchLine(layer, plot, YH, launch_m);
  });

  ctx.save();
  ctx.beginPath();
  ctx.rect(plot.x0, plot.y0 - 4, plot.x1 - plot.x0, plot.y1 - plot.y0 + 8);
  ctx.clip();
  drawSeries(ctx, flights, primary, X, YH, YS);
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
  const roughMain = roughFrom_s(flights[primary].result);
  const roughLabel = roughMain === null ? null : drawRoughMark(ctx, plot, X(roughMain));
  for (let i = 0; i < flights.length; i++) {
    const r = flights[i].result;
    if (!r.failed || r.failure_time_s == null) continue;
    ctx.globalAlpha = i === primary ? 1 : kFaintAlpha;
    drawCross(ctx, X(r.failure_time_s), YH(heightAt(r, r.failure_time_s)), i === primary ? 8 : 6);
  }
  ctx.globalAlpha = 1;
  ctx.restore();

  const labels = roughLabel ? [launchLabel, roughLabel] : [launchLabel];
  const story = drawStory(ctx, plot, main, X, YH, labels);
  // the launch height's name gives way to the story and to the rough mark's name
  if (![story, roughLabel].some((box) => box && boxesOverlap(box, launchLabel))) {
    drawLaunchLabel(ctx, launchLabel);
  }
  drawLegend(ctx, plot, flights, primary);
}

// --- pieces -------------------------------------------------------------------------------

// data ranges over every flight; the ground (0 m) and zero spin are always shown
function dataRanges(flights) {
  let tMax = 0.5;
  let hMax = 0.5;
  let hMin = 0;
  let sMax = 10;
  let sMin = 0;
  for (const { result } of flights) {
    const n = result.t.length;
    if (n === 0) continue;
    tMax = Math.max(tMax, result.t[n - 1]);
    for (let i = 0; i < n; i++) {
      const y = result.height_m[i];
      const s = result.spin_rad_s[i];
      if (y > hMax) hMax = y;
      if (y < hMin) hMin = y;
      if (s > sMax) sMax = s;
      if (s < sMin) sMin = s;
    }
  }
  return { tMax, hMax, hMin, sMax, sMin };
}

// every flight's spin and height; faint flights first so the bold one sits on top
function drawSeries(ctx, flights, primary, X, YH, YS) {
  for (let pass = 0; pass < 2; pass++) {
    for (let i = 0; i < flights.length; i++) {
      const f = flights[i];
      const faint = f.dashed || i !== primary;
      if ((pass === 0) !== faint) continue;
      const alpha = faint ? kFaintAlpha : f.pending ? kPendingAlpha : 1;
      const { t: ts, spin_rad_s: spin, height_m: height } = f.result;
      // solid while the model holds, then dashed and fainter to the ground
      const rough = roughFrom_s(f.result);
      const split = rough === null ? ts.length : Math.max(1, sampleAtOrAfter(ts, rough));
      for (const [from, to, dash, a] of [
        [0, split, f.dashed ? [6, 4] : [], alpha],
        [split - 1, ts.length, kRoughDash, alpha * kFaintAlpha],
      ]) {
        if (to - from < 2) continue;
        ctx.globalAlpha = a;
        ctx.setLineDash(dash);
        strokeSeries(ctx, ts, spin, X, YS, kSpinColor, faint ? 1.5 : 2, from, to);
        strokeSeries(ctx, ts, height, X, YH, f.color ?? kHeightColor, faint ? 2 : 3, from, to);
      }
    }
  }
}

function drawAxes(ctx, plot, ax, steps, X, YH, YS) {
  ctx.lineWidth = 1;
  ctx.font = kFont;
  ctx.fillStyle = kInk;

  // time ticks and vertical grid
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  const td = decimalsOf(steps.tStep);
  ctx.strokeStyle = kGrid;
  ctx.beginPath();
  for (let k = 0; k * steps.tStep <= ax.t1 + 1e-9; k++) {
    const x = Math.round(X(k * steps.tStep)) + 0.5;
    ctx.moveTo(x, plot.y0);
    ctx.lineTo(x, plot.y1);
    ctx.fillText((k * steps.tStep).toFixed(td), x, plot.y1 + 5);
  }
  // height ticks and horizontal grid
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  const hd = decimalsOf(steps.hStep);
  for (let v = ax.h0; v <= ax.h1 + 1e-9; v += steps.hStep) {
    const y = Math.round(YH(v)) + 0.5;
    ctx.moveTo(plot.x0, y);
    ctx.lineTo(plot.x1, y);
    ctx.fillText(v.toFixed(hd), plot.x0 - 6, y);
  }
  ctx.stroke();

  // spin ticks on the right, in the spin colour
  ctx.textAlign = 'left';
  ctx.fillStyle = kSpinColor;
  const sd = decimalsOf(steps.sStep);
  for (let v = ax.s0; v <= ax.s1 + 1e-9; v += steps.sStep) {
    ctx.fillText(v.toFixed(sd), plot.x1 + 6, Math.round(YS(v)) + 0.5);
  }

  // frame and the ground (0 m) drawn firmer than the grid
  ctx.strokeStyle = '#999';
  ctx.strokeRect(plot.x0 + 0.5, plot.y0 + 0.5, plot.x1 - plot.x0, plot.y1 - plot.y0);
  if (ax.h0 < 0) {
    ctx.strokeStyle = '#7a5a2a';
    ctx.beginPath();
    const y = Math.round(YH(0)) + 0.5;
    ctx.moveTo(plot.x0, y);
    ctx.lineTo(plot.x1, y);
    ctx.stroke();
  }

  // axis titles with units
  ctx.fillStyle = kInk;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  ctx.fillText(t('flight.timeAxis'), (plot.x0 + plot.x1) / 2, plot.y1 + 38);
  verticalText(ctx, t('flight.heightAxis'), 14, (plot.y0 + plot.y1) / 2, kHeightColor);
  verticalText(ctx, t('flight.spinAxis'), plot.x1 + kPad.right - 12, (plot.y0 + plot.y1) / 2, kSpinColor);
}

function verticalText(ctx, text, x, y, color) {
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(-Math.PI / 2);
  ctx.fillStyle = color;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 0, 0);
  ctx.restore();
}

// the launch height as a faint dashed line; its label is written later, where there is room
function drawLaunchLine(ctx, plot, YH, launch_m) {
  const y = Math.round(YH(launch_m)) + 0.5;
  ctx.save();
  ctx.strokeStyle = '#9a9a9a';
  ctx.setLineDash([3, 4]);
  ctx.beginPath();
  ctx.moveTo(plot.x0, y);
  ctx.lineTo(plot.x1, y);
  ctx.stroke();
  ctx.restore();
  ctx.font = kFont;
  const text = t('flight.thrownFrom', { height_m: launch_m, digits: 1 });
  const w = ctx.measureText(text).width;
  return { text, x: plot.x1 - 4 - w, y: y - 16, w, h: 14 };
}

function drawLaunchLabel(ctx, label) {
  ctx.fillStyle = kInkSoft;
  ctx.font = kFont;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  ctx.fillText(label.text, label.x, label.y + label.h);
}

// samples from..to-1 of one series as a polyline; samples closer than a pixel are merged
function strokeSeries(ctx, t, v, X, Y, color, lineWidth, from = 0, to = t.length) {
  const n = to;
  if (n - from < 1) return;
  ctx.strokeStyle = color;
  ctx.lineWidth = lineWidth;
  ctx.lineJoin = 'round';
  ctx.beginPath();
  let px = X(t[from]);
  ctx.moveTo(px, Y(v[from]));
  for (let i = from + 1; i < n; i++) {
    const x = X(t[i]);
    if (x - px < 1 && i < n - 1) continue;
    ctx.lineTo(x, Y(v[i]));
    px = x;
  }
  ctx.stroke();
}

// a thin dotted line where the model stops holding, named at the foot of the plot (the
// curves and the story keep to the upper part before that time); returns the name's box
function drawRoughMark(ctx, plot, x) {
  ctx.save();
  ctx.strokeStyle = kInkSoft;
  ctx.lineWidth = 1;
  ctx.setLineDash([2, 3]);
  ctx.beginPath();
  ctx.moveTo(Math.round(x) + 0.5, plot.y0);
  ctx.lineTo(Math.round(x) + 0.5, plot.y1);
  ctx.stroke();
  ctx.font = kFont;
  ctx.fillStyle = kInkSoft;
  ctx.textBaseline = 'top';
  const text = t('live.roughMark');
  const w = ctx.measureText(text).width;
  const h = 14;
  // left of the line when it fits, else right of it, and never past the plot's edges
  const left = x - 4 - w >= plot.x0 + 2 ? x - 4 - w : Math.min(x + 4, plot.x1 - 2 - w);
  const top = plot.y1 - 4 - h;
  ctx.textAlign = 'left';
  ctx.fillText(text, left, top);
  ctx.restore();
  return { x: left, y: top, w, h };
}

// the "refining" mark in the bottom right corner, below the spin ticks, when it clears the
// time axis title (on a graph too small for both the lighter line says it alone)
function drawRefining(ctx, w, h, text) {
  ctx.font = kFont;
  const titleRight = (kPad.left + w - kPad.right) / 2 + ctx.measureText(t('flight.timeAxis')).width / 2;
  ctx.font = `italic ${kFont}`;
  if (w - 4 - ctx.measureText(text).width < titleRight + 8) return;
  ctx.fillStyle = kInkSoft;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'bottom';
  ctx.fillText(text, w - 4, h - 2);
}

function drawCross(ctx, x, y, r) {
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = 6;
  ctx.lineCap = 'round';
  ctx.beginPath();
  ctx.moveTo(x - r, y - r);
  ctx.lineTo(x + r, y + r);
  ctx.moveTo(x + r, y - r);
  ctx.lineTo(x - r, y + r);
  ctx.stroke();
  ctx.strokeStyle = kFailColor;
  ctx.lineWidth = 3;
  ctx.stroke();
  ctx.lineCap = 'butt';
}

// height at time t, linear between samples (binary search: t is increasing)
function heightAt(result, t) {
  const ts = result.t;
  let lo = 0;
  let hi = ts.length - 1;
  if (t <= ts[0]) return result.height_m[0];
  if (t >= ts[hi]) return result.height_m[hi];
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (ts[mid] <= t) lo = mid;
    else hi = mid;
  }
  const u = (t - ts[lo]) / (ts[hi] - ts[lo]);
  return result.height_m[lo] + u * (result.height_m[hi] - result.height_m[lo]);
}

// a time in words: hundredths below a second, where tenths would read "0.0 s"
function seconds(t_s) {
  return t('flight.seconds', { t_s, digits: t_s < 1 ? 2 : 1 });
}

// the flight in plain words
function summary(result) {
  const up = t('flight.upTo', { height_m: result.max_height_m, digits: 1 });
  const time = seconds(result.flight_time_s);
  const climbs = result.max_height_m - result.height_m[0] > kClimb_m;
  if (result.end_reason === 'time limit') return t('flight.stillFlying', { time, up });
  if (!climbs && result.landed) return t('flight.drops', { time });
  return t('flight.flies', { time, up });
}

// the words beside the red X, or beside the highest point when it does not tip over, where
// they hide the least of the curve and of the labels in `avoid` (boxes {x, y, w, h})
function drawStory(ctx, plot, result, X, YH, avoid) {
  let x;
  let y;
  let lines;
  const failed = result.failed && result.failure_time_s != null;
  if (failed) {
    x = X(result.failure_time_s);
    y = YH(heightAt(result, result.failure_time_s));
    lines = [t('flight.tipsOverHere', { time: seconds(result.failure_time_s) }), summary(result)];
  } else {
    let peak = 0;
    for (let i = 1; i < result.height_m.length; i++) {
      if (result.height_m[i] > result.height_m[peak]) peak = i;
    }
    x = X(result.t[peak]);
    y = YH(result.height_m[peak]);
    lines = [summary(result)];
  }
  // the bold font if the words fit the plot, else a smaller one, else also one clause a line
  let font = kFontBold;
  let lineH = 17;
  let textWidth = widest(ctx, lines, font);
  if (textWidth + 8 > plot.x1 - plot.x0) {
    font = kFontSmallBold;
    lineH = 14;
    textWidth = widest(ctx, lines, font);
    if (textWidth + 8 > plot.x1 - plot.x0) {
      lines = lines.flatMap((line) => line.split(/(?<=,) /));
      textWidth = widest(ctx, lines, font);
    }
  }
  const boxW = textWidth + 8;
  const boxH = lines.length * lineH + 6;

  // beside the point, on the side where the box hides the least of the height curve
  let best = null;
  for (const [dx, dy] of kStorySides) {
    const bx = clamp(dx > 0 ? x + 12 : x - 12 - boxW, plot.x0 + 2, plot.x1 - boxW - 2);
    const by = clamp(dy > 0 ? y + 10 : y - 10 - boxH, plot.y0 + 2, plot.y1 - boxH - 2);
    const box = { x: bx, y: by, w: boxW, h: boxH };
    const hidden =
      samplesInside(result, X, YH, bx, by, boxW, boxH) +
      avoid.filter((a) => boxesOverlap(box, a)).length * kHidesLabel +
      (boxesOverlap(box, { x: x - 6, y: y - 6, w: 12, h: 12 }) ? kHidesPoint : 0);
    if (!best || hidden < best.hidden) best = { bx, by, hidden };
  }
  ctx.font = font;
  ctx.fillStyle = 'rgba(255,255,255,0.85)';
  ctx.fillRect(best.bx, best.by, boxW, boxH);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  for (let i = 0; i < lines.length; i++) {
    ctx.fillStyle = i === 0 && failed ? kFailColor : kInk;
    ctx.fillText(lines[i], best.bx + 4, best.by + 4 + i * lineH);
  }
  return { x: best.bx, y: best.by, w: boxW, h: boxH };
}

function widest(ctx, lines, font) {
  ctx.font = font;
  let w = 0;
  for (const line of lines) w = Math.max(w, ctx.measureText(line).width);
  return w;
}

// boxes {x, y, w, h} in CSS px
function boxesOverlap(a, b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

function clamp(v, lo, hi) {
  return Math.max(lo, Math.min(hi, v));
}

// how many height samples (about 200 checked) fall in a box, in CSS px
function samplesInside(result, X, YH, bx, by, w, h) {
  const n = result.t.length;
  const step = Math.max(1, Math.floor(n / 200));
  let count = 0;
  for (let i = 0; i < n; i += step) {
    const px = X(result.t[i]);
    const py = YH(result.height_m[i]);
    if (px >= bx && px <= bx + w && py >= by && py <= by + h) count++;
  }
  return count;
}

// series key on the top line; with several flights, one row per flight with its story
function drawLegend(ctx, plot, flights, primary) {
  ctx.font = kFont;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  const spin0 = flights[primary].result.spin_rad_s[0] ?? 0;
  let x = plot.x0;
  const y = 14;
  x = legendItem(ctx, x, y, kHeightColor, false, t('flight.heightAxis')) + 18;
  const spinText = t('flight.spinStarts', { turns: spin0 / kTwoPi });
  const fits = x + 28 + ctx.measureText(spinText).width <= plot.x1 + kPad.right - 4;
  legendItem(ctx, x, y, kSpinColor, false, fits ? spinText : t('flight.spinAxis'));
  for (let i = 0; i < flights.length && flights.length > 1; i++) {
    const f = flights[i];
    ctx.globalAlpha = f.dashed ? 0.7 : 1;
    const text = t(f.result.failed ? 'flight.legendTips' : 'flight.legend', {
      label: f.label,
      story: summary(f.result),
    });
    legendItem(ctx, plot.x0, y + (i + 1) * kLegendRow_px, f.color ?? kHeightColor, f.dashed, text);
  }
  ctx.globalAlpha = 1;
}

function legendItem(ctx, x, y, color, dashed, text) {
  ctx.strokeStyle = color;
  ctx.lineWidth = 3;
  ctx.setLineDash(dashed ? [5, 3] : []);
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + 22, y);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = kInk;
  ctx.fillText(text, x + 28, y);
  return x + 28 + ctx.measureText(text).width;
}

function drawEmpty(ctx, w, h, message) {
  ctx.strokeStyle = kGrid;
  ctx.lineWidth = 1;
  ctx.strokeRect(kPad.left + 0.5, kPad.top + 0.5, w - kPad.left - kPad.right, h - kPad.top - kPad.bottom);
  ctx.fillStyle = kInkSoft;
  ctx.font = kFontMessage;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(message, w / 2, h / 2);
  ctx.font = kFont;
  ctx.fillText(t('flight.emptyAxes'), w / 2, h / 2 + 24);
}
