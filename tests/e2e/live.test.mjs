// The live path (web/app/sim/live.mjs, live-lane.mjs, web/worker/live-worker.mjs) in Chromium: the
// flight runs in workers, a coarse flight answers first and the full one replaces it; the
// graph, the top view and the 3D view redraw only what changed; the rough stretch of a
// flight past model_valid_until_s is drawn faded. Screenshots are saved as artifacts.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { openApp, openExample, saveArtifact, swingWing, useHarness, waitSettled } from './harness.mjs';

const harness = useHarness();

// [seq, rank] pairs in lexicographic order, rank coarse 0 < full 1
const rank = (entry) => [entry.seq, entry.quality === 'full' ? 1 : 0];
const before = (a, b) => a[0] < b[0] || (a[0] === b[0] && a[1] < b[1]);

// a fresh page with `file` open and its full flight on the graph
async function openSettled(file) {
  const page = await openApp(harness);
  await openExample(page, file);
  await waitSettled(page);
  return page;
}

// no errors on the page, which is then closed
async function closeClean(page) {
  assert.deepEqual(page.errors, []);
  await page.context().close();
}

describe('live flight', () => {
  test('after a drag the graph shows the full flight of the final design; answers never come out of order', async () => {
    const page = await openApp(harness);
    await openExample(page, 'four-blade.bamboo.json');
    await swingWing(page, { step_deg: 1.25, moves: 40, waitFrames: false });
    await swingWing(page, { step_deg: -1.5, moves: 15 });
    await waitSettled(page);
    await page.screenshot({ path: saveArtifact('live-settled-1366x768.png') });

    const check = await page.evaluate(() => {
      const { live, bamboo, design } = window.__bambooApp;
      const full = bamboo.simulate(design);
      const shown = live.shown.result;
      const same = ['t', 'height_m', 'spin_rad_s', 'tilt_deg', 'position_m'].every(
        (key) => shown[key].length === full[key].length && shown[key].every((x, i) => x === full[key][i]),
      );
      return {
        same,
        quality: live.shown.quality,
        isCurrent: live.shown.design === design,
        trace: live.trace,
      };
    });
    assert.equal(check.quality, 'full');
    assert.ok(check.isCurrent, 'the graph shows the design on screen');
    assert.ok(check.same, 'the graph is the full flight of the final design, sample for sample');

    const { trace } = check;
    const edits = trace.filter((e) => e.kind === 'edit');
    const shows = trace.filter((e) => e.kind === 'show');
    assert.ok(edits.length >= 40, `every frame of the drag was an edit (${edits.length})`);
    // shown answers only ever move forward
    for (let i = 1; i < shows.length; i++) {
      assert.ok(
        before(rank(shows[i - 1]), rank(shows[i])),
        `show ${i}: ${JSON.stringify(shows[i])} came after ${JSON.stringify(shows[i - 1])}`,
      );
    }
    // every request sent was answered (shown, or too late to show); every dropped one had a newer edit
    const key = (e) => `${e.seq}:${e.quality}`;
    const answered = new Set(trace.filter((e) => e.kind === 'show' || e.kind === 'late').map(key));
    for (const sent of trace.filter((e) => e.kind === 'send')) {
      assert.ok(answered.has(key(sent)), `request ${key(sent)} was answered`);
    }
    const lastEdit = edits[edits.length - 1].seq;
    for (const dropped of trace.filter((e) => e.kind === 'drop')) {
      assert.ok(dropped.seq < lastEdit, `request ${key(dropped)} was dropped only for a newer edit`);
    }
    assert.deepEqual(shows[shows.length - 1], { kind: 'show', seq: lastEdit, quality: 'full' });
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test('the graph, the top view and the 3D view redraw only what changed', async () => {
    const page = await openApp(harness);
    await openExample(page, 'classic-two-blade.bamboo.json');
    await page.waitForFunction(() => window.__bambooApp.view3dReady === true);
    await waitSettled(page);
    const count = () =>
      page.evaluate(() => ({
        graph: window.__bambooApp.live.graphRenders(),
        wings3d: window.__bambooApp.view3d.stats.wingGeometries,
      }));
    const start = await count();
    // the same design again, and a new selection: the graph has nothing new to draw
    await page.evaluate(() => {
      window.__bambooApp.live.updateNow();
      window.__bambooApp.live.updateNow();
    });
    await page.getByRole('button', { name: 'Wing 2', exact: true }).click();
    await page.waitForFunction(() => window.__bambooApp.selected === 1);
    await page.evaluate(() => new Promise(requestAnimationFrame));
    const idle = await count();
    assert.equal(idle.graph, start.graph, 'no redraw of an unchanged graph');

    // turning a wing moves its mesh; it builds no new geometry
    await swingWing(page, { step_deg: 3, moves: 10 });
    await waitSettled(page);
    const turned = await count();
    assert.ok(turned.graph > idle.graph, 'the graph follows the drag');
    assert.equal(turned.wings3d, start.wings3d, 'no wing geometry rebuilt for a turn');

    // a new scale is a new shape: exactly that wing is rebuilt
    await page.evaluate(() => {
      const { history } = window.__bambooApp;
      const d = history.committed;
      history.commit({ ...d, wings: d.wings.map((w, j) => (j === 1 ? { ...w, scale: 0.9 } : w)) });
    });
    await waitSettled(page);
    assert.equal((await count()).wings3d, start.wings3d + 1, 'one wing rebuilt for a new scale');
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test("the graph's axes are drawn again only when the plot, the ticks or the language change", async () => {
    const page = await openSettled('four-blade.bamboo.json');
    const count = () =>
      page.evaluate(() => ({
        graph: window.__bambooApp.live.graphRenders(),
        axes: window.__bambooApp.live.graphAxesRenders(),
      }));
    const start = await count();
    // a small turn flies a new flight every move on the same axes; the "before" line that
    // comes and goes with the gesture moves the plot down for its row in the legend
    await swingWing(page, { step_deg: 0.2, moves: 30 });
    await waitSettled(page);
    const dragged = await count();
    const drawn = dragged.graph - start.graph;
    const axesDrawn = dragged.axes - start.axes;
    assert.ok(drawn >= 8, `the graph followed the drag (${drawn} draws)`);
    // twice for the "before" row, once more if a tick moved
    assert.ok(axesDrawn <= 3, `the axes were drawn ${axesDrawn} times in ${drawn} draws`);

    // other words and another size need new axes
    await page.selectOption('#language', 'ja');
    await waitSettled(page);
    const switched = await count();
    assert.ok(switched.axes > dragged.axes, 'the axes are drawn again in Japanese');
    await page.setViewportSize({ width: 1100, height: 760 });
    await page.waitForFunction((axes) => window.__bambooApp.live.graphAxesRenders() > axes, switched.axes);
    await closeClean(page);
  });

  test('a drag rewrites no words on the page that stay the same', async () => {
    const page = await openSettled('four-blade.bamboo.json');
    // every text written while the wing turns, with the text it replaced
    await page.evaluate(() => {
      window.__rewrites = [];
      window.__observer = new MutationObserver((records) => {
        for (const r of records) {
          const before = [...r.removedNodes].map((n) => n.textContent).join('');
          const after = [...r.addedNodes].map((n) => n.textContent).join('');
          if (r.removedNodes.length && before === after) window.__rewrites.push(`${r.target.id}: ${after}`);
        }
      });
      window.__observer.observe(document.body, { childList: true, subtree: true });
    });
    await swingWing(page, { step_deg: 1, moves: 10 });
    await waitSettled(page);
    const rewrites = await page.evaluate(() => {
      window.__observer.disconnect();
      return window.__rewrites;
    });
    assert.deepEqual(rewrites, [], 'the same words written again (each costs the page a new layout)');
    await closeClean(page);
  });

  test('past model_valid_until_s the flight is drawn faded and dashed, and said so in words', async () => {
    const page = await openApp(harness);
    await openExample(page, 'classic-two-blade.bamboo.json');
    await waitSettled(page);
    // the same flight drawn on a fresh canvas, once valid to the end and once rough after the peak
    const pixels = await page.evaluate(async () => {
      const { createFlightGraph } = await import('./app/views/flight-graph.mjs');
      const result = window.__bambooApp.lastResult;
      const canvas = document.createElement('canvas');
      canvas.style.cssText = 'position:fixed;left:0;top:0;width:600px;height:360px';
      document.body.append(canvas);
      const graph = createFlightGraph(canvas);
      await new Promise(requestAnimationFrame);
      // opaque strong blue (the height line) right of the plot's middle, where the rough
      // stretch is; the canvas is transparent, so a faded line shows in the alpha channel
      const blueRight = () => {
        const ctx = canvas.getContext('2d');
        const { data } = ctx.getImageData(canvas.width / 2, 0, canvas.width / 2, canvas.height);
        let n = 0;
        for (let i = 0; i < data.length; i += 4) {
          if (data[i] < 60 && data[i + 1] < 120 && data[i + 2] > 190 && data[i + 3] > 200) n++;
        }
        return n;
      };
      const valid = { ...result, model_valid_until_s: result.flight_time_s, model_limit: 'none' };
      graph.draw([{ label: 'This design', result: valid }]);
      const whole = blueRight();
      const rough = {
        ...result,
        model_valid_until_s: result.flight_time_s * 0.4,
        model_limit: 'spin decayed',
      };
      graph.draw([{ label: 'This design', result: rough }]);
      const faded = blueRight();
      graph.draw([{ label: 'This design', result: { ...valid, model_valid_until_s: undefined } }]);
      const absent = blueRight();
      canvas.remove();
      return { whole, faded, absent };
    });
    assert.ok(pixels.whole > 200, `the height line is drawn (${pixels.whole} strong blue pixels)`);
    assert.ok(
      pixels.faded < pixels.whole / 3,
      `the rough stretch is faded (${pixels.faded} of ${pixels.whole})`,
    );
    assert.equal(pixels.absent, pixels.whole, 'no model_valid_until_s means valid to the end');

    // the words under the graph, for the app's own flight when its model stops holding early
    const words = await page.evaluate(() => {
      const r = window.__bambooApp.lastResult;
      return {
        text: document.getElementById('flight-summary').textContent,
        rough: Number.isFinite(r.model_valid_until_s) && r.model_valid_until_s < r.flight_time_s,
      };
    });
    if (words.rough) assert.match(words.text, /the model is rough here/);
    else assert.doesNotMatch(words.text, /the model is rough here/);
    await page.screenshot({ path: saveArtifact('live-rough-stretch-1366x768.png') });
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test("the paper's still air flies every flight again without the wake, and is remembered", async () => {
    const page = await openApp(harness);
    await openExample(page, 'classic-two-blade.bamboo.json');
    await waitSettled(page);
    const withWake = await page.evaluate(() => window.__bambooApp.live.shown.result.max_height_m);
    await page.click('.materials summary');
    await page.check('#paper-air');
    await page.waitForFunction(
      (h) => window.__bambooApp.live.settled() && window.__bambooApp.live.shown.result.max_height_m !== h,
      withWake,
    );
    const check = await page.evaluate(() => {
      const { live, bamboo, design } = window.__bambooApp;
      return {
        shown: live.shown.result.max_height_m,
        stillAir: bamboo.simulate(design, { inflow: false }).max_height_m,
      };
    });
    assert.equal(check.shown, check.stillAir, 'the graph shows the flight in still air');
    assert.ok(
      check.shown > withWake,
      `without the downwash it climbs higher (${check.shown} > ${withWake} m)`,
    );
    await page.reload();
    await page.waitForFunction(() => window.__bambooApp?.readyAt_ms);
    assert.equal(await page.isChecked('#paper-air'), true, 'the choice is remembered');
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });
});
