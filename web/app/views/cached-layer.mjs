// A drawing kept in an offscreen canvas of its own and copied onto the visible one while what
// it depends on stays the same: the parts of a view that a drag leaves alone (the top view's
// grid and other wings, the flight graph's axes) cost a copy a frame instead of their strokes
// and words.
import { el } from './dom.mjs';

// flat keys of numbers and strings
const sameFields = (a, b) => Object.keys(b).every((name) => a[name] === b[name]);

/// { paint(ctx, key, draw) -> what draw returned, renders() }. paint copies the layer onto
/// `ctx`'s whole canvas, after draw(layerCtx) has painted it again if `key` differs from the
/// last one (by `same(last, key)`) or the canvas changed size; layerCtx starts cleared, in its
/// default state, with ctx's scale (a uniform factor, the pixel ratio). renders() says how
/// often the layer was painted.
export function createCachedLayer(same = sameFields) {
  const layer = el('canvas');
  const layerCtx = layer.getContext('2d');
  let key = null;
  let value;
  let renders = 0;
  return {
    paint(ctx, next, draw) {
      const { width, height } = ctx.canvas;
      if (key === null || !same(key, next) || layer.width !== width || layer.height !== height) {
        // setting the size clears the layer and resets its context's state
        layer.width = width;
        layer.height = height;
        const scale = ctx.getTransform().a;
        layerCtx.setTransform(scale, 0, 0, scale, 0, 0);
        value = draw(layerCtx);
        key = next;
        renders++;
      }
      // the layer covers the whole canvas: its pixels replace what was there, a plain copy
      // rather than a blend of every pixel
      ctx.save();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.globalCompositeOperation = 'copy';
      ctx.drawImage(layer, 0, 0);
      ctx.restore();
      return value;
    },
    renders: () => renders,
  };
}
