// The server's Content-Security-Policy (scripts/serve-policy.mjs) against the real app in
// Chromium: the main page with every panel used (examples, Calibrate, Optimize, each export
// and the printed build sheet) and the demo page run with zero policy violations, counted
// by a `securitypolicyviolation` listener in every page and popup and by the console.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { openExample, useHarness, waitReady } from './harness.mjs';

const kRun_ms = 60000; // the joint export loads manifold-3d; a fit or an optimisation runs

const harness = useHarness();

// a context whose every page (popups too) records policy violations from the first script on
async function watchedContext() {
  const context = await harness.browser.newContext({
    viewport: { width: 1366, height: 768 },
    acceptDownloads: true,
  });
  await context.addInitScript(() => {
    window.print = () => {}; // the build sheet's print dialog would wait for a person
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => {
      window.__cspViolations.push(
        `${e.violatedDirective} blocked ${e.blockedURI || 'inline'} (${e.sourceFile}:${e.lineNumber})`,
      );
    });
  });
  const logged = [];
  context.on('console', (m) => {
    if (/Content.Security.Policy|Refused to/i.test(m.text())) logged.push(m.text());
  });
  context.on('weberror', (e) => {
    if (/EvalError|Content.Security/i.test(String(e.error()))) logged.push(String(e.error()));
  });
  return { context, logged };
}

const violations = (page) => page.evaluate(() => window.__cspViolations);

describe('content security policy', () => {
  test('the app and every panel run with zero violations', async () => {
    const { context, logged } = await watchedContext();
    const page = await context.newPage();
    try {
      await page.goto(harness.url);
      await waitReady(page);
      await openExample(page, 'off-axis.bamboo.json');

      // Optimize: a run to the end
      await page.click('#optimize');
      // the result line beside the button, or a message saying why not
      await page.waitForFunction(
        () =>
          !window.__bambooApp.optimize.running() &&
          (!document.getElementById('optimize-result').hidden ||
            /did not work|cancelled/.test(window.__bambooApp.messages.text)),
        null,
        { timeout: kRun_ms },
      );

      // Calibrate: the example flights and a fit, cancelled once it has tried something
      await page.locator('#slot-calibrate').scrollIntoViewIfNeeded();
      await page.click('#calibrate-example');
      await page.waitForFunction(() => window.__bambooApp.calibrate.state.loaded !== null);
      await page.click('#calibrate-start');
      await page.waitForFunction(
        () => /tries/.test(document.getElementById('calibrate-stage').textContent),
        null,
        { timeout: kRun_ms },
      );
      await page.click('#calibrate-cancel');
      await page.waitForFunction(() => window.__bambooApp.calibrate.state.running === false, null, {
        timeout: kRun_ms,
      });

      // every export, and the build sheet printed in its own window
      for (const item of ['#export-wings', '#export-sheet', '#export-joint']) {
        await page.click('#export');
        await Promise.all([page.waitForEvent('download', { timeout: kRun_ms }), page.click(item)]);
      }
      await page.click('#export');
      const [popup] = await Promise.all([page.waitForEvent('popup'), page.click('#export-print')]);
      await popup.waitForFunction(() => document.querySelector('svg') !== null);
      assert.deepEqual(await violations(popup), [], 'build sheet window');
      await popup.close();

      assert.deepEqual(await violations(page), [], 'main page');
      assert.deepEqual(logged, [], 'console');
    } finally {
      await context.close();
    }
  });

  test('the demo page runs with zero violations', async () => {
    const { context, logged } = await watchedContext();
    const page = await context.newPage();
    try {
      await page.goto(new URL('viz-demo.html', harness.url).href);
      await page.waitForFunction(() => document.getElementById('design').options.length > 0, null, {
        timeout: kRun_ms,
      });
      await page.click('#both');
      await page.click('#animate');
      await page.waitForTimeout(300);
      assert.deepEqual(await violations(page), [], 'demo page');
      assert.deepEqual(logged, [], 'console');
    } finally {
      await context.close();
    }
  });
});
