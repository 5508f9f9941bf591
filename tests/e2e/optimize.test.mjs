// The Optimize button in a real browser: progress with the stage and the best flight so far
// while the worker runs, the page responsive, a changed design as one undoable edit with a
// line beside the button saying what changed and what it gained, the changed sliders lit up,
// the flight from before on the graph; Cancel keeping the best so far (the test server is
// cross-origin isolated); the paper's goal in Advanced. Assertions read the app's exposed
// state (window.__bambooApp) and the DOM; screenshots go to tests/e2e/artifacts/.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { appState, openApp, openExample, saveArtifact, useHarness } from './harness.mjs';

const kCenterTol_m = 0.0005; // COM within 0.5 mm of the stick
const kRun_ms = 30000; // generous: the run takes about a second on this machine

const harness = useHarness();

// records every stage text and progress value the page shows, and every slider lit up
async function watchProgress(page) {
  await page.evaluate(() => {
    const seen = (window.__optimizeSeen = { stages: [], values: [], lit: [] });
    new MutationObserver((records) => {
      for (const r of records) {
        if (r.target.classList.contains('changed-by-optimize')) seen.lit.push(r.target.dataset.field);
      }
    }).observe(document.body, { attributes: true, attributeFilter: ['class'], subtree: true });
    const label = document.getElementById('optimize-stage');
    const bar = document.getElementById('optimize-progress');
    new MutationObserver(() => {
      if (label.textContent) seen.stages.push(label.textContent);
      seen.values.push(bar.value);
    }).observe(label, { childList: true, characterData: true, subtree: true });
  });
}

const resultShown = (page) => page.waitForSelector('#optimize-result:not([hidden])', { timeout: kRun_ms });
const flightShown = (page) =>
  page.waitForFunction(() => window.__bambooApp.live.last?.design === window.__bambooApp.design);

describe('optimize', () => {
  test('Optimize shows progress, says what changed, shows before and after, and undoes in one step', async () => {
    const page = await openApp(harness);
    await openExample(page, 'off-axis.bamboo.json');
    const start = await appState(page);
    assert.equal(start.flight.failed, true, 'the example tips over');
    await watchProgress(page);

    await page.click('#optimize');
    await page.waitForSelector('#optimize-status:not([hidden])', { timeout: 2000 });
    // the page keeps answering while the worker works
    const answered = await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(true))));
    assert.ok(answered);
    await resultShown(page);
    await flightShown(page);

    const seen = await page.evaluate(() => window.__optimizeSeen);
    assert.ok(
      seen.stages.some((s) => /Centring/.test(s)),
      `stages shown: ${seen.stages.join(' | ')}`,
    );
    assert.ok(
      seen.stages.some((s) => /best so far: up \d+\.\d\d s, to \d+\.\d\d m/.test(s)),
      `best flight shown: ${seen.stages.join(' | ')}`,
    );
    assert.ok(
      seen.values.some((v) => v > 0),
      'the bar moved',
    );
    assert.equal(await page.isHidden('#optimize-status'), true, 'the bar goes away at the end');

    const done = await appState(page);
    assert.notDeepEqual(
      done.design.wings.map((w) => w.scale),
      start.design.wings.map((w) => w.scale),
    );
    const com = await page.evaluate(() => window.__bambooApp.massProps.com_to_stick_axis_m);
    assert.ok(com < kCenterTol_m, `centre of mass ${com} m from the stick`);
    assert.equal(done.flight.failed, false, 'the optimized design stays upright');

    // plain words: what changed and what it gained; the before flight on the graph
    const text = await page.textContent('#optimize-result-text');
    assert.match(text, /size \d+ → \d+ %/, text);
    assert.match(text, /tipped over after \d+\.\d\d s; now it stays up \d+\.\d s, up to \d+\.\d\d m/, text);
    assert.equal(await page.evaluate(() => window.__bambooApp.optimize.comparing()), true);
    assert.ok(seen.lit.includes('scale'), `the size sliders lit up: ${seen.lit.join()}`);
    // the result line covers no part of the graph (nor its legend)
    const graph = await page.locator('#graph').boundingBox();
    const line = await page.locator('#optimize-result').boundingBox();
    assert.ok(
      line.y + line.height <= graph.y,
      `result ends at ${line.y + line.height}, graph starts at ${graph.y}`,
    );
    await page.screenshot({ path: saveArtifact('optimize-result-1366.png') });

    // one undo brings the user's design back, and the comparison goes
    await page.click('#undo');
    await flightShown(page);
    assert.deepEqual((await appState(page)).design, start.design);
    assert.equal(await page.isHidden('#optimize-result'), true);
    assert.equal(await page.evaluate(() => window.__bambooApp.optimize.comparing()), false);
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test('Cancel keeps the best design so far, and Optimize works again afterwards', async () => {
    const page = await openApp(harness);
    assert.equal(await page.evaluate(() => globalThis.crossOriginIsolated), true, 'the test server isolates');
    await openExample(page, 'intermediate-axis.bamboo.json');
    const start = await appState(page);
    await watchProgress(page);
    await page.click('#optimize');
    await page.waitForFunction(() => window.__optimizeSeen.stages.some((s) => /best so far/.test(s)), null, {
      timeout: kRun_ms,
    });
    await page.click('#optimize-cancel');
    await resultShown(page);
    await flightShown(page);
    assert.match(
      await page.textContent('#optimize-result-text'),
      /^Stopped early: kept the best design so far/,
    );
    const kept = await appState(page);
    assert.notDeepEqual(kept.design, start.design, 'the aligned design was kept');
    assert.equal(kept.flight.failed, false);
    assert.equal(await page.isEnabled('#optimize'), true);

    await page.click('#undo');
    await flightShown(page);
    assert.deepEqual((await appState(page)).design, start.design);
    await page.click('#optimize');
    await resultShown(page);
    const done = await appState(page);
    assert.notEqual(done.design.stick.length_mm, start.design.stick.length_mm, 'the stick was changed');
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test('the slider and the paper goal in Advanced reach the worker', async () => {
    const page = await openApp(harness, { width: 390, height: 844 });
    await openExample(page, 'classic-two-blade.bamboo.json');
    await page.click('#optimize-advanced summary');
    await page.selectOption('#optimize-goal', 'paper');
    assert.equal(await page.isDisabled('#optimize-prefer'), true, 'the slider is for the flight goal');
    await page.screenshot({ path: saveArtifact('optimize-advanced-390.png') });
    await watchProgress(page);
    await page.click('#optimize');
    await resultShown(page);
    const seen = await page.evaluate(() => window.__optimizeSeen);
    assert.ok(
      seen.stages.some((s) => /Improving spin and lift… cost/.test(s)),
      seen.stages.join(' | '),
    );
    await page.screenshot({ path: saveArtifact('optimize-result-390.png') });
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });
});
