// Every visible string in English and Japanese comes from the message catalogue: the page
// is walked (text nodes and shown attributes) with the panels open, in both languages, after
// a live switch and after a reload; no key is missing in either language. The language
// follows the browser's, and the toolbar switch is remembered.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { stringsOutsideCatalogue } from './i18n-check.mjs';
import { openApp, saveArtifact, useHarness, waitReady } from './harness.mjs';

const harness = useHarness();

// opens everything that holds words: an example with a chosen wing, the materials, the
// Export menu, the example flights in Calibrate, a problem message with its details line
async function showEverything(page, file) {
  await page.selectOption('#examples', file);
  await page.waitForFunction(
    () =>
      window.__bambooApp.live.last?.design === window.__bambooApp.design &&
      window.__bambooApp.design.wings.length > 0,
  );
  await page.click('#wing-list button');
  await page.click('.materials summary');
  await page.click('#calibrate-example');
  await page.waitForFunction(() => window.__bambooApp.calibrate.state.loaded !== null);
  await page.click('#export');
  await page.waitForSelector('#export-menu:not([hidden])');
}

async function assertAllFromCatalogue(page, lang) {
  const { lang: shown, foreign, missing } = await stringsOutsideCatalogue(page);
  assert.equal(shown, lang);
  assert.deepEqual(foreign, [], `${lang}: strings not in the catalogue`);
  assert.deepEqual(missing, [], `${lang}: keys missing from the catalogue`);
}

describe('languages', () => {
  test('English, a live switch to Japanese, and a reload: every string from the catalogue', async () => {
    const page = await openApp(harness);
    await showEverything(page, 'classic-two-blade.bamboo.json');
    await assertAllFromCatalogue(page, 'en');
    await page.screenshot({ path: saveArtifact('i18n-en-laptop.png') });

    await page.keyboard.press('Escape');
    await page.selectOption('#language', 'ja');
    await page.waitForFunction(() => document.documentElement.lang === 'ja');
    assert.equal(await page.textContent('#new-design'), 'あたらしく');
    await page.waitForFunction(() => window.__bambooApp.live.updates > 0);
    await assertAllFromCatalogue(page, 'ja');

    // a problem: plain words first, the core's own words on the Details line
    await page.setInputFiles('#file-input', {
      name: 'broken.bamboo.json',
      mimeType: 'application/json',
      buffer: Buffer.from('{"wings": ['),
    });
    await page.waitForFunction(() => window.__bambooApp.messages.kind === 'problem');
    const message = await page.evaluate(() => ({
      text: window.__bambooApp.messages.text,
      details: window.__bambooApp.messages.details,
    }));
    assert.match(message.text, /broken\.bamboo\.json」を ひらけませんでした/);
    assert.ok(message.details.length > 0, 'the precise reason is kept');
    assert.doesNotMatch(message.text, /parse|expected|line \d|column/i, 'no parser words up front');
    await assertAllFromCatalogue(page, 'ja');

    await page.reload();
    await waitReady(page);
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'ja', 'the choice is remembered');
    assert.equal(await page.inputValue('#language'), 'ja');
    await showEverything(page, 'three-blade.bamboo.json');
    await assertAllFromCatalogue(page, 'ja');
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test('a Japanese browser starts in Japanese, with Japanese numbers and a usable file name', async () => {
    const context = await harness.browser.newContext({
      viewport: { width: 1366, height: 768 },
      locale: 'ja-JP',
      acceptDownloads: true,
    });
    const page = await openApp(harness, { context });
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'ja');
    assert.equal(await page.title(), '竹とんぼデザイナー');
    await showEverything(page, 'four-blade.bamboo.json');
    await assertAllFromCatalogue(page, 'ja');
    await page.screenshot({ path: saveArtifact('i18n-ja-laptop.png') });

    // a name only in Japanese keeps its letters in the file name
    await page.keyboard.press('Escape');
    await page.fill('#design-name', '竹とんぼ');
    await page.press('#design-name', 'Enter');
    await page.waitForFunction(() => window.__bambooApp.design.name === '竹とんぼ');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-file')]);
    assert.equal(download.suggestedFilename(), '竹とんぼ.bamboo.json');

    // the check itself sees a string that did not come from the catalogue
    await page.evaluate(() =>
      document.body.append(Object.assign(document.createElement('p'), { textContent: 'Not translated' })),
    );
    assert.deepEqual((await stringsOutsideCatalogue(page)).foreign, ['Not translated']);
    assert.deepEqual(page.errors, []);
    await context.close();
  });
});
