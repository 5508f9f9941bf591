// The Calibrate panel's chart: one recorded flight, its height above and its spin below
// against time. Dots are what was measured (filmed); the dashed grey line ("standard") is the
// flight the simulator predicts from the first snapshot with the standard air model, the
// solid line ("learned") the one with the learned model. The backing store follows the element's size (ResizeObserver).
import { t } from '../i18n/i18n.mjs';
import '../i18n/messages/flight.mjs';
import '../i18n/messages/calibrate.mjs';
import { decimalsOf } from '../views/tick-labels.mjs';

const kFont = '12px system-ui, sans-serif';
const kInk = '#1f2933';
const kSoft = '#52606d';
const kGrid = '#e3e8ee';
const kStandard = '#8a96a3';
const kHeightColor = '#1c64d8'; // as the flight graph
const kSpinColor = '#e07b00';
const kPad = { left: 44, right: 18, top: 40, bottom: 34, gap: 24 }; // CSS px
const kDot_px = 4;
const kMaxIntervals = 4; // grid lines per plot, at most

// axis steps that suit these flights: metres, rad/s and seconds
const kHeightSteps_m = [0.05, 0.1, 0.2, 0.5, 1];
const kSpinSteps_rad_s = [5, 10, 20, 50, 100];
const kTimeSteps_s = [0.1, 0.25, 0.5, 1, 2];

// the smallest step of `steps` that covers [lo, hi] in at most kMaxIntervals intervals
function axisFor(lo, hi, steps) {
  let axis;
  for (const step of steps) {
    const v0 = Math.floor(lo / step + 1e-9) * step;
    axis = { v0, v1: Math.max(v0 + step, Math.ceil(hi / step - 1e-9) * step), step };
    if ((axis.v1 - v0) / step <= kMaxIntervals + 1e-9) break;
  }
  return axis;
}

/// A chart drawn into `canvas`: { draw(flight) } with a flight of Bamboo.fitFlights (null clears).
export function createCalibrateChart(canvas) {
  const ctx = canvas.getContext('2d');
  let width = 0;
  let height = 0;
  let shown = null;

  function render() {
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(width * dpr));
    canvas.height = Math.max(1, Math.round(height * dpr));
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, width, height);
    if (shown && width > 120 && height > 120) drawFlight(ctx, width, height, shown);
  }
  new ResizeObserver((entries) => {
    const box = entries[entries.length - 1].contentBoxSize[0];
    width = box.inlineSize;
    height = box.blockSize;
    render();
  }).observe(canvas);

  return {
    draw(flight) {
      shown = flight;
      width = canvas.clientWidth;
      height = canvas.clientHeight;
      render();
    },
  };
}

function drawFlight(ctx, w, h, flight) {
  const t0 = flight.t_s[0];
  const time = axisFor(0, flight.t_s[flight.t_s.length - 1] - t0, kTimeSteps_s);
  const plotH = (h - kPad.top - kPad.bottom - kPad.gap) / 2;
  const x = { x0: kPad.left, x1: w - kPad.right };
  const X = (t) => x.x0 + ((t - time.v0) / (time.v1 - time.v0)) * (x.x1 - x.x0);
  const dotsT = Array.from(flight.t_s, (t) => t - t0);
  const panels = [
    {
      key: 'height_m',
      title: t('flight.heightAxis'),
      color: kHeightColor,
      steps: kHeightSteps_m,
      y0: kPad.top,
    },
    {
      key: 'spin_rad_s',
      title: t('flight.spinAxis'),
      color: kSpinColor,
      steps: kSpinSteps_rad_s,
      y0: kPad.top + plotH + kPad.gap,
    },
  ];
  for (const p of panels) {
    const box = { ...x, y0: p.y0, y1: p.y0 + plotH };
    const values = [
      ...flight.measured[p.key],
      ...flight.curve_default[p.key],
      ...flight.curve_fitted[p.key],
    ].filter(Number.isFinite);
    const value = axisFor(Math.min(...values), Math.max(...values), p.steps);
    const Y = (v) => box.y1 - ((v - value.v0) / (value.v1 - value.v0)) * (box.y1 - box.y0);
    drawGrid(ctx, box, value, X, Y, { time: p === panels[1] ? time : null, title: p.title, color: p.color });
    ctx.save();
    ctx.beginPath();
    ctx.rect(box.x0, box.y0 - 2, box.x1 - box.x0, box.y1 - box.y0 + 4);
    ctx.clip();
    strokeCurve(ctx, flight.curve_default.t, flight.curve_default[p.key], X, Y, kStandard, [6, 4]);
    strokeCurve(ctx, flight.curve_fitted.t, flight.curve_fitted[p.key], X, Y, p.color, []);
    ctx.restore();
    drawDots(ctx, dotsT, flight.measured[p.key], X, Y);
  }
  ctx.fillStyle = kSoft;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  ctx.fillText(t('flight.timeAxis'), (x.x0 + x.x1) / 2, h - 2);
  drawLegend(ctx, 4, 4);
}

// grid lines every step with their values; time labels only under the lower plot
function drawGrid(ctx, box, value, X, Y, { time, title, color }) {
  ctx.font = kFont;
  ctx.lineWidth = 1;
  ctx.strokeStyle = kGrid;
  ctx.fillStyle = kSoft;
  ctx.beginPath();
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  const vd = decimalsOf(value.step);
  for (let v = value.v0; v <= value.v1 + 1e-9; v += value.step) {
    const y = Math.round(Y(v)) + 0.5;
    ctx.moveTo(box.x0, y);
    ctx.lineTo(box.x1, y);
    ctx.fillText(v.toFixed(vd), box.x0 - 5, y);
  }
  if (time) {
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    const td = decimalsOf(time.step);
    for (let t = time.v0; t <= time.v1 + 1e-9; t += time.step) {
      const xPos = Math.round(X(t)) + 0.5;
      ctx.fillText(t.toFixed(td), xPos, box.y1 + 3);
    }
  }
  ctx.stroke();
  ctx.strokeStyle = '#9aa5b1';
  ctx.strokeRect(box.x0 + 0.5, box.y0 + 0.5, box.x1 - box.x0, box.y1 - box.y0);
  ctx.fillStyle = color;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  ctx.font = `bold ${kFont}`;
  ctx.fillText(title, box.x0, box.y0 - 3);
}

function strokeCurve(ctx, t, v, X, Y, color, dash) {
  ctx.strokeStyle = color;
  ctx.lineWidth = 2;
  ctx.setLineDash(dash);
  ctx.beginPath();
  for (let i = 0; i < t.length; i++) {
    if (i === 0) ctx.moveTo(X(t[i]), Y(v[i]));
    else ctx.lineTo(X(t[i]), Y(v[i]));
  }
  ctx.stroke();
  ctx.setLineDash([]);
}

// measured values; NaN = not measured, not drawn
function drawDots(ctx, t, v, X, Y) {
  ctx.fillStyle = kInk;
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = 1.5;
  for (let i = 0; i < t.length; i++) {
    if (!Number.isFinite(v[i])) continue;
    ctx.beginPath();
    ctx.arc(X(t[i]), Y(v[i]), kDot_px, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}

// one row: a dot "filmed", a dashed line "standard", a solid line "learned"
function drawLegend(ctx, x0, y) {
  ctx.font = kFont;
  ctx.textBaseline = 'top';
  ctx.textAlign = 'left';
  const mid = () => y + 7;
  let x = x0;
  for (const [kind, label] of [
    ['dot', t('calibrate.filmed')],
    ['dash', t('calibrate.standard')],
    ['line', t('calibrate.learnedLine')],
  ]) {
    if (kind === 'dot') drawDots(ctx, [0], [0], () => x + 4, mid);
    else if (kind === 'dash') strokeCurve(ctx, [x, x + 14], [0, 0], (v) => v, mid, kStandard, [4, 2]);
    else {
      // the learned line is blue for height and orange for spin
      strokeCurve(ctx, [x, x + 7], [0, 0], (v) => v, mid, kHeightColor, []);
      strokeCurve(ctx, [x + 7, x + 14], [0, 0], (v) => v, mid, kSpinColor, []);
    }
    ctx.fillStyle = kInk;
    const textX = x + (kind === 'dot' ? 11 : 18);
    ctx.fillText(label, textX, y);
    x = textX + ctx.measureText(label).width + 9;
  }
}
