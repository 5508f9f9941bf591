// The Measure panel's picture: the video frame on a canvas with the marks drawn over it,
// the scale (two marks of known height), the copter's centre on this frame and its
// neighbours, the blade tip and the spin guide (the two rays of the blade on the frames the
// spin is read from, with the angle between them). Marks are kept in video pixels.
import { fitBackingStore } from '../../views/canvas-size.mjs';
import { t } from '../../i18n/i18n.mjs';
import { centreAt } from './marks.mjs';

const kScaleColor = '#0a8f3c';
const kCopterColor = '#d7263d';
const kTipColor = '#f0a202';
const kGhost = 0.45; // opacity of the marks on the neighbouring frames
const kMark_px = 9; // ring radius, CSS px

/// canvas (the picture), video (its source). Returns { draw(view), toVideo(x, y), toClient(p) }.
export function createMarkingCanvas(canvas, video) {
  const ctx = canvas.getContext('2d');
  let fit = { scale: 1, x0: 0, y0: 0 };

  // the video fitted into the canvas's box, keeping its shape
  function layout() {
    const { w, h } = fitBackingStore(canvas, ctx);
    const vw = video.videoWidth || 1;
    const vh = video.videoHeight || 1;
    const scale = Math.min(w / vw, h / vh);
    fit = { scale, x0: (w - vw * scale) / 2, y0: (h - vh * scale) / 2, w, h };
  }
  const px = (p) => ({ x: fit.x0 + p.x * fit.scale, y: fit.y0 + p.y * fit.scale });

  function ring(p, color, alpha = 1) {
    const q = px(p);
    ctx.globalAlpha = alpha;
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(q.x, q.y, kMark_px, 0, 2 * Math.PI);
    ctx.moveTo(q.x - kMark_px - 4, q.y);
    ctx.lineTo(q.x + kMark_px + 4, q.y);
    ctx.moveTo(q.x, q.y - kMark_px - 4);
    ctx.lineTo(q.x, q.y + kMark_px + 4);
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  function label(text, q, color) {
    ctx.font = '600 13px system-ui, sans-serif';
    const w = ctx.measureText(text).width;
    ctx.fillStyle = 'rgba(255, 255, 255, 0.85)';
    ctx.fillRect(q.x + 12, q.y - 18, w + 8, 18);
    ctx.fillStyle = color;
    ctx.fillText(text, q.x + 16, q.y - 5);
  }

  function drawScale({ low, high }) {
    for (const m of [low, high].filter(Boolean)) {
      ring(m, kScaleColor);
      label(t('measure.canvas.markHeight', { height: m.height_m.toFixed(2) }), px(m), kScaleColor);
    }
    if (low && high) {
      const a = px(low);
      const b = px(high);
      ctx.strokeStyle = kScaleColor;
      ctx.setLineDash([6, 4]);
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(b.x, b.y);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }

  // both blade rays drawn from this frame's centre, so the angle between them shows
  function drawSpinGuide(view) {
    const [a, b] = view.read.spinPair;
    const centre = px(centreAt(view.copter, view.frame) ?? centreAt(view.copter, b));
    const rays = [a, b].map((f) => {
      const c = centreAt(view.copter, f);
      const tip = view.tip.get(f);
      return Math.atan2(tip.y - c.y, tip.x - c.x);
    });
    const reach = 60;
    ctx.lineWidth = 3;
    rays.forEach((angle, i) => {
      ctx.globalAlpha = i === 0 ? kGhost : 1;
      ctx.strokeStyle = kTipColor;
      ctx.beginPath();
      ctx.moveTo(centre.x, centre.y);
      ctx.lineTo(centre.x + reach * Math.cos(angle), centre.y + reach * Math.sin(angle));
      ctx.stroke();
    });
    ctx.globalAlpha = 1;
    // the arc the blade turned through (counter-clockwise on screen is the negative canvas direction)
    const turn = -view.read.omega_rad_s * ((b - a) / view.fps);
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(centre.x, centre.y, reach * 0.6, rays[0], rays[0] + turn, turn < 0);
    ctx.stroke();
    const degrees = (Math.abs(turn) * 180) / Math.PI;
    label(
      t('measure.canvas.turn', { degrees: degrees.toFixed(1), frames: b - a }),
      { x: centre.x + reach * 0.3, y: centre.y + reach + 12 },
      '#7a4f00',
    );
  }

  return {
    /// view: {frame, fps, scale, copter, tip (frame -> mark maps), read (marks.readFrame)}.
    draw(view) {
      layout();
      ctx.clearRect(0, 0, fit.w, fit.h);
      if (video.readyState >= 2) {
        ctx.drawImage(video, fit.x0, fit.y0, video.videoWidth * fit.scale, video.videoHeight * fit.scale);
      }
      drawScale(view.scale);
      for (const f of [view.frame - 1, view.frame + 1]) {
        if (view.copter.has(f)) ring(view.copter.get(f), kCopterColor, kGhost);
      }
      if (view.copter.has(view.frame)) ring(view.copter.get(view.frame), kCopterColor);
      if (view.tip.has(view.frame)) ring(view.tip.get(view.frame), kTipColor);
      if (view.read.spinPair) drawSpinGuide(view);
    },
    /// The video pixel under a client (page) point, or null outside the picture.
    toVideo(clientX, clientY) {
      const r = canvas.getBoundingClientRect();
      const x = (clientX - r.left - fit.x0) / fit.scale;
      const y = (clientY - r.top - fit.y0) / fit.scale;
      if (x < 0 || y < 0 || x > video.videoWidth || y > video.videoHeight) return null;
      return { x, y };
    },
    /// The client point of a video pixel (for the browser tests).
    toClient(p) {
      const r = canvas.getBoundingClientRect();
      const q = px(p);
      return { x: r.left + q.x, y: r.top + q.y };
    },
  };
}
