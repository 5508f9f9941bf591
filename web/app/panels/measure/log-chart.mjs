// The flight log's chart: predicted against measured time aloft, one point per logged flight
// (hollow grey: the standard air model; filled blue: the learned one, after a fit). Points on
// the diagonal are flights the simulator got right. The backing store follows the element's
// size (ResizeObserver).
import { fitBackingStore } from '../../views/canvas-size.mjs';
import { t } from '../../i18n/i18n.mjs';
import { decimalsOf } from '../../views/tick-labels.mjs';

const kFont = '12px system-ui, sans-serif';
const kInk = '#1f2933';
const kGrid = '#e3e8ee';
const kStandard = '#8a96a3';
const kLearned = '#1c64d8';
const kPad = { left: 40, right: 12, top: 28, bottom: 34 }; // CSS px
const kDot_px = 4;
const kSteps_s = [0.25, 0.5, 1, 2, 5];

/// A chart drawn into `canvas`: { draw(points) } with points [{measured_s, standard_s, learned_s|null}].
export function createLogChart(canvas) {
  const ctx = canvas.getContext('2d');
  let shown = [];

  function render() {
    const { w, h } = fitBackingStore(canvas, ctx);
    ctx.clearRect(0, 0, w, h);
    if (w < 100 || h < 100) return;
    const values = shown.flatMap((p) => [p.measured_s, p.standard_s, p.learned_s]).filter(Number.isFinite);
    const top = Math.max(1, ...values);
    const step = kSteps_s.find((s) => top / s <= 5) ?? kSteps_s[kSteps_s.length - 1];
    const end = Math.ceil(top / step) * step;
    const plot = { x0: kPad.left, y0: h - kPad.bottom, x1: w - kPad.right, y1: kPad.top };
    const X = (v) => plot.x0 + (v / end) * (plot.x1 - plot.x0);
    const Y = (v) => plot.y0 - (v / end) * (plot.y0 - plot.y1);

    // grid, ticks and the diagonal
    ctx.font = kFont;
    ctx.lineWidth = 1;
    const digits = decimalsOf(step);
    for (let v = 0; v <= end + 1e-9; v += step) {
      ctx.strokeStyle = kGrid;
      ctx.beginPath();
      ctx.moveTo(X(v), plot.y0);
      ctx.lineTo(X(v), plot.y1);
      ctx.moveTo(plot.x0, Y(v));
      ctx.lineTo(plot.x1, Y(v));
      ctx.stroke();
      ctx.fillStyle = kInk;
      ctx.textAlign = 'center';
      ctx.fillText(v.toFixed(digits), X(v), plot.y0 + 14);
      ctx.textAlign = 'right';
      ctx.fillText(v.toFixed(digits), plot.x0 - 4, Y(v) + 4);
    }
    ctx.strokeStyle = kStandard;
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    ctx.moveTo(X(0), Y(0));
    ctx.lineTo(X(end), Y(end));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = kInk;
    ctx.textAlign = 'center';
    ctx.fillText(t('measure.chart.measured'), (plot.x0 + plot.x1) / 2, h - 6);
    ctx.textAlign = 'left';
    ctx.fillText(t('measure.chart.predicted'), 4, 14);

    // the points
    for (const p of shown) {
      if (Number.isFinite(p.standard_s)) {
        ctx.strokeStyle = kStandard;
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.arc(X(p.measured_s), Y(p.standard_s), kDot_px, 0, 2 * Math.PI);
        ctx.stroke();
      }
      if (Number.isFinite(p.learned_s)) {
        ctx.fillStyle = kLearned;
        ctx.beginPath();
        ctx.arc(X(p.measured_s), Y(p.learned_s), kDot_px, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
  }
  new ResizeObserver(render).observe(canvas);

  return {
    draw(points) {
      shown = points;
      render();
    },
  };
}
