// The Calibrate panel in a real browser (docs/fit.md): the example flights load
// with one click, a small fit runs in the worker with progress, the result compares filmed
// and simulated flights, switching to the learned air model changes the flight graph and
// switching back restores it; Cancel keeps the best model so far. Screenshots of the panel
// at laptop and tablet sizes go to tests/e2e/artifacts/.
import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { appState, openApp, saveArtifact, startHarness, waitReady } from './harness.mjs';

const kRun_ms = 60000; // generous: a one-centre fit of the example takes a few seconds

let harness;
before(async () => {
  harness = await startHarness();
});
after(async () => {
  await harness?.close();
});

async function loadExample(page) {
  await page.locator('#slot-calibrate').scrollIntoViewIfNeeded();
  await page.click('#calibrate-example');
  await page.waitForFunction(() => window.__bambooApp.calibrate.state.loaded !== null);
  assert.match(await page.textContent('#calibrate-loaded'), /36 flights, 28 to learn from and 8 kept back/);
  assert.equal(await page.isEnabled('#calibrate-start'), true);
}

// records every progress text and value the page shows
async function watchProgress(page) {
  await page.evaluate(() => {
    const seen = (window.__calibrateSeen = { stages: [], values: [] });
    const label = document.getElementById('calibrate-stage');
    const bar = document.getElementById('calibrate-progress');
    new MutationObserver(() => {
      if (label.textContent) seen.stages.push(label.textContent);
      seen.values.push(bar.value);
    }).observe(label, { childList: true, characterData: true, subtree: true });
  });
}

const flightDigest = async (page) => (await appState(page)).flight;
const redrawn = (page, updates) =>
  page.waitForFunction(
    (n) =>
      window.__bambooApp.live.updates > n &&
      window.__bambooApp.live.last?.design === window.__bambooApp.design,
    updates,
  );

describe('calibrate', () => {
  test('learn from the example flights, compare, switch the flight graph to it and back', async () => {
    const page = await openApp(harness);
    await page.selectOption('#examples', 'classic-two-blade.bamboo.json');
    await page.waitForFunction(() => window.__bambooApp.messages.text.startsWith('Opened'));
    await page.waitForFunction(() => window.__bambooApp.live.last?.design === window.__bambooApp.design);
    const standard = await flightDigest(page);

    await loadExample(page);
    await page.fill('#calibrate-centers', '1');
    await watchProgress(page);
    await page.click('#calibrate-start');
    await page.waitForSelector('#calibrate-status:not([hidden])', { timeout: 2000 });
    await page.waitForFunction(() => window.__bambooApp.calibrate.state.result !== null, null, {
      timeout: kRun_ms,
    });

    const seen = await page.evaluate(() => window.__calibrateSeen);
    assert.ok(
      seen.stages.some((s) => /part 1 of 1, \d+ tries, error/.test(s)),
      seen.stages.join(' | '),
    );
    assert.ok(
      seen.values.some((v) => v > 0),
      'the bar moved',
    );
    assert.equal(await page.isHidden('#calibrate-status'), true, 'the bar goes away at the end');
    const rows = await page.$$eval('#calibrate-summary tbody tr', (trs) =>
      trs.map((tr) => [...tr.cells].map((c) => [...c.childNodes].map((n) => n.textContent).join('|'))),
    );
    assert.deepEqual(
      rows.map((r) => r[0]),
      ['28 flights learned from', '8 flights kept back to check'],
    );
    for (const r of rows) for (const cell of r.slice(1)) assert.match(cell, /^\d+ cm\|\d+ rad\/s$/);
    assert.equal(await page.locator('#calibrate-flight option').count(), 36);
    const result = await page.evaluate(() => {
      const r = window.__bambooApp.calibrate.state.result;
      return { cancelled: r.cancelled, centers: r.centers, totals: r.totals };
    });
    assert.equal(result.cancelled, false);
    assert.equal(result.centers, 1);
    assert.ok(result.totals.training_fitted < result.totals.training_default, JSON.stringify(result.totals));
    // the chart has drawn something
    const inked = await page.evaluate(() => {
      const c = document.getElementById('calibrate-chart');
      const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < data.length; i += 4) if (data[i] > 0) n++;
      return n;
    });
    assert.ok(inked > 2000, `${inked} pixels drawn`);
    await page.locator('#calibrate-result').scrollIntoViewIfNeeded();
    await page.screenshot({ path: saveArtifact('calibrate-laptop.png') });

    // the learned model drives the flight graph; the standard one comes back unchanged
    let updates = (await appState(page)).updates;
    await page.check('input[name=calibrate-model][value=learned]');
    await redrawn(page, updates);
    const learned = await flightDigest(page);
    assert.notEqual(learned.heightSum, standard.heightSum, 'the flight changed');
    assert.equal(await page.evaluate(() => window.__bambooApp.bamboo.aeroInfo().kind), 'rbf');
    await page.screenshot({ path: saveArtifact('calibrate-learned-laptop.png') });

    updates = (await appState(page)).updates;
    await page.check('input[name=calibrate-model][value=standard]');
    await redrawn(page, updates);
    assert.deepEqual(await flightDigest(page), standard);

    // the coefficients file downloads
    const [file] = await Promise.all([page.waitForEvent('download'), page.click('#calibrate-download')]);
    assert.equal(file.suggestedFilename(), 'learned-air.aero.json');

    // a reload keeps flying with the learned model until the user goes back to the standard
    await page.check('input[name=calibrate-model][value=learned]');
    await page.reload();
    await waitReady(page);
    await page.waitForFunction(() => window.__bambooApp.live.last?.design === window.__bambooApp.design);
    assert.equal(await page.evaluate(() => window.__bambooApp.calibrate.state.using), 'learned');
    assert.equal(await page.evaluate(() => window.__bambooApp.bamboo.aeroInfo().kind), 'rbf');
    assert.equal(await page.isVisible('#calibrate-kept'), true);
    assert.deepEqual(await flightDigest(page), learned);
    updates = (await appState(page)).updates;
    await page.click('#calibrate-forget');
    await redrawn(page, updates);
    assert.deepEqual(await flightDigest(page), standard);
    assert.equal(await page.isHidden('#calibrate-kept'), true);
    assert.equal(await page.evaluate(() => localStorage.getItem('bamboo-copter.learned-aero.v1')), null);
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test('Cancel keeps the best model so far; the panel works at tablet width', async () => {
    const page = await openApp(harness, { width: 820, height: 1180 });
    await loadExample(page);
    await page.fill('#calibrate-centers', '4');
    await page.click('#calibrate-start');
    await page.waitForFunction(() => /tries/.test(document.getElementById('calibrate-stage').textContent));
    await page.click('#calibrate-cancel');
    await page.waitForFunction(() => window.__bambooApp.calibrate.state.result !== null, null, {
      timeout: kRun_ms,
    });
    const result = await page.evaluate(() => {
      const r = window.__bambooApp.calibrate.state.result;
      return { cancelled: r.cancelled, centers: r.centers, aero: r.aero };
    });
    assert.equal(result.cancelled, true);
    assert.ok(result.centers >= 1 && result.centers < 4, `${result.centers} centres`);
    assert.match(
      await page.evaluate(() => window.__bambooApp.messages.text),
      /Stopped early: kept the best air model so far/,
    );
    // the best-so-far model is a coefficients file the simulator takes
    await page.check('input[name=calibrate-model][value=learned]');
    await page.waitForFunction(() => window.__bambooApp.bamboo.aeroInfo().kind === 'rbf');
    assert.equal(await page.isEnabled('#calibrate-start'), true, 'it can run again');

    // nothing in the panel is wider than the screen
    const overflow = await page.evaluate(() => {
      const slot = document.getElementById('slot-calibrate');
      return [...slot.querySelectorAll('*')]
        .filter((e) => e.getBoundingClientRect().right > window.innerWidth + 1)
        .map((e) => e.id || e.tagName);
    });
    assert.deepEqual(overflow, []);
    await page.selectOption('#calibrate-flight', { index: 30 });
    await page.locator('#slot-calibrate').screenshot({ path: saveArtifact('calibrate-tablet.png') });
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });
});
