// The build sheet in a real browser (docs/fabricate.md "The build sheet"): the Export menu's
// paper choice starts from the browser's locale and stays after a reload; Print opens every
// page at the chosen paper size, in the app's language; a design too big for one page prints
// on several, each numbered, and downloads as a zip of one SVG per page. Screenshots of the
// printed pages at laptop and phone sizes, in English and Japanese, go to tests/e2e/artifacts/.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { describe, test } from 'node:test';
import { unzipSync } from 'fflate';
import { openApp, openExample, reveal, root, saveArtifact, useHarness } from './harness.mjs';

const kPaper_mm = { a4: ['210mm', '297mm'], letter: ['215.9mm', '279.4mm'] };

const harness = useHarness();

async function appIn(locale, { width = 1366, height = 768 } = {}) {
  const context = await harness.browser.newContext({
    viewport: { width, height },
    acceptDownloads: true,
    locale,
  });
  // the print dialog is replaced so that a test never waits on it
  await context.addInitScript(() => {
    window.print = () => {
      window.__printed = true;
    };
  });
  return await openApp(harness, { context });
}

async function openMenu(page) {
  await reveal(page, '#export');
  await page.click('#export');
  await page.waitForSelector('#export-menu:not([hidden])');
}

async function checkedPaper(page) {
  return await page.evaluate(() => document.querySelector('.export-paper[aria-checked="true"]')?.id);
}

// Print from the menu; returns the popup and its pages' sizes and numbers
async function print(page) {
  await openMenu(page);
  const [popup] = await Promise.all([page.waitForEvent('popup'), page.click('#export-print')]);
  await popup.waitForFunction(() => window.__printed === true);
  const pages = await popup.evaluate(() =>
    [...document.querySelectorAll('body > svg')].map((svg) => ({
      width: svg.getAttribute('width'),
      height: svg.getAttribute('height'),
      number: svg.querySelector('.page-number')?.textContent,
      font: svg.getAttribute('font-family'),
      text: svg.textContent,
    })),
  );
  return { popup, pages };
}

// every page drawn one under the other, as the print shows them, into one screenshot
async function shootPages(popup, name) {
  await popup.screenshot({ path: saveArtifact(name), fullPage: true });
}

describe('build sheet', () => {
  test('Letter for en-US, A4 chosen in the menu stays after a reload; the four-blade sheet opens in both', async () => {
    const page = await appIn('en-US');
    await openExample(page, 'four-blade.bamboo.json', { flight: false });
    await openMenu(page);
    assert.equal(await checkedPaper(page), 'export-paper-letter', 'en-US prints on Letter');
    await page.screenshot({
      path: saveArtifact('build-sheet-menu-laptop.png'),
      clip: { x: 866, y: 0, width: 500, height: 400 },
    });
    await page.keyboard.press('Escape');

    const letter = await print(page);
    assert.ok(letter.pages.length >= 1);
    for (const p of letter.pages) assert.deepEqual([p.width, p.height], kPaper_mm.letter);
    await shootPages(letter.popup, 'build-sheet-four-blade-letter-laptop.png');
    await letter.popup.close();

    await openMenu(page);
    await page.click('#export-paper-a4');
    assert.equal(await checkedPaper(page), 'export-paper-a4');
    assert.equal(await page.isHidden('#export-menu'), false, 'choosing the paper keeps the menu open');
    await page.keyboard.press('Escape');
    const a4 = await print(page);
    for (const p of a4.pages) assert.deepEqual([p.width, p.height], kPaper_mm.a4);
    assert.equal(a4.pages.at(-1).number, `page ${a4.pages.length} of ${a4.pages.length}`);
    assert.match(a4.pages[0].text, /tilt/, 'plain words: tilt');
    assert.doesNotMatch(a4.pages[0].text, /angle of attack|mounting/);
    await shootPages(a4.popup, 'build-sheet-four-blade-a4-laptop.png');
    await a4.popup.close();

    await page.reload();
    await page.waitForFunction(() => window.__bambooApp?.ready === true);
    await openMenu(page);
    assert.equal(await checkedPaper(page), 'export-paper-a4', 'the choice stays');
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test('A4 for en-GB; a big design prints on several numbered pages and downloads them zipped', async () => {
    const page = await appIn('en-GB');
    await page.setInputFiles('#file-input', path.join(root, 'data/fabrication/big-two-blade.bamboo.json'));
    await page.waitForFunction(() => window.__bambooApp.messages.text.startsWith('Opened'));
    await openMenu(page);
    assert.equal(await checkedPaper(page), 'export-paper-a4', 'en-GB prints on A4');
    await page.keyboard.press('Escape');

    const { popup, pages } = await print(page);
    assert.ok(pages.length > 1, `${pages.length} pages`);
    pages.forEach((p, i) => {
      assert.deepEqual([p.width, p.height], kPaper_mm.a4);
      assert.equal(p.number, `page ${i + 1} of ${pages.length}`);
    });
    assert.equal(
      await popup.evaluate(() => document.querySelectorAll('.align-cross').length > 0),
      true,
      'alignment crosses',
    );
    assert.match(
      await page.evaluate(() => window.__bambooApp.messages.text),
      new RegExp(`${pages.length} pages`),
    );
    await shootPages(popup, 'build-sheet-big-a4-laptop.png');
    // printed: one A4 sheet of paper per page (the PDF the print dialog would make)
    const pdf = (await popup.pdf({ preferCSSPageSize: true })).toString('latin1');
    assert.equal(pdf.match(/\/Type\s*\/Page\b/g).length, pages.length, 'one printed sheet per page');
    const box = pdf
      .match(/\/MediaBox\s*\[\s*0 0 ([\d.]+) ([\d.]+)\s*\]/)
      .slice(1)
      .map(Number);
    assert.deepEqual(
      box.map((pt) => Math.round((pt / 72) * 25.4)),
      [210, 297],
      'A4 in millimetres',
    );
    await popup.close();

    await openMenu(page);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-sheet')]);
    assert.equal(download.suggestedFilename(), 'big-two-blade-build-sheet.zip');
    const files = Object.keys(unzipSync(fs.readFileSync(await download.path())));
    assert.deepEqual(
      files,
      pages.map((_, i) => `big-two-blade-build-sheet-${i + 1}-of-${pages.length}.svg`),
    );
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test('on a tablet by touch the paper choice is a 44 px target', async () => {
    const context = await harness.browser.newContext({
      viewport: { width: 1024, height: 768 },
      hasTouch: true,
      locale: 'en-US',
    });
    const page = await openApp(harness, { context });
    await page.tap('#export');
    await page.waitForSelector('#export-menu:not([hidden])');
    const menu = await page.locator('#export-menu').boundingBox();
    assert.ok(
      menu.x >= 0 && menu.x + menu.width <= 1024,
      `the menu is on the screen (${menu.x}..${menu.x + menu.width})`,
    );
    await page.tap('#export-paper-a4');
    assert.equal(await checkedPaper(page), 'export-paper-a4');
    for (const id of ['#export-paper-a4', '#export-paper-letter']) {
      const box = await page.locator(id).boundingBox();
      assert.ok(box.width >= 44 && box.height >= 44, `${id}: ${box.width}x${box.height}`);
    }
    await page.screenshot({ path: saveArtifact('build-sheet-menu-tablet.png') });
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });

  test('in Japanese on a phone: the sheet is in Japanese, with a Japanese font', async () => {
    // a Japanese browser: the app speaks Japanese and prints on A4
    const page = await appIn('ja-JP', { width: 390, height: 844 });
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'ja');
    await reveal(page, '#examples');
    await page.selectOption('#examples', 'four-blade.bamboo.json');
    await page.waitForFunction(() => window.__bambooApp.design.name === 'Four blades');
    await openMenu(page);
    assert.equal(await checkedPaper(page), 'export-paper-a4');
    await page.screenshot({ path: saveArtifact('build-sheet-menu-phone-ja.png') });
    await page.keyboard.press('Escape');
    const { popup, pages } = await print(page);
    assert.match(pages[0].font, /IPAGothic/);
    assert.match(pages[0].text, /つくろう/);
    assert.equal(pages.at(-1).number, `${pages.length} / ${pages.length} ページ`);
    await shootPages(popup, 'build-sheet-four-blade-ja-phone.png');
    await popup.close();

    await page.setInputFiles('#file-input', path.join(root, 'data/fabrication/big-two-blade.bamboo.json'));
    await page.waitForFunction(() => window.__bambooApp.design.name === 'Big two-blade');
    const big = await print(page);
    assert.ok(big.pages.length > 1);
    await shootPages(big.popup, 'build-sheet-big-ja-phone.png');
    await big.popup.close();
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });
});
