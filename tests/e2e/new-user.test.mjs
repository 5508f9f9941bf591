// What a new user found (a child, a finger, a Japanese name, a bad file), each fixed and
// checked in Chromium: a stroke started at the stick always draws; Size changes all copies;
// Direction reads 0, not 360; a new wing off the canvas re-fits the view; Help opens with a
// tap; notices never cover the graph's title or legend; bad files get plain words first
// with the precise detail kept; the guided first copter goes draw -> copies -> Fly.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { appState, drawStroke, openApp, openExample, toClient, useHarness, wingStroke } from './harness.mjs';

const harness = useHarness();

const overlaps = (a, b) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

describe('a new user', () => {
  test('a stroke that starts on a wing inside the dashed circle draws a new wing, it does not turn that wing', async () => {
    const page = await openApp(harness);
    await openExample(page, 'classic-two-blade.bamboo.json');
    const before = (await appState(page)).design;
    // start on wing 1's root (direction 0, inside the circle), draw a wing towards 60 degrees
    const stroke = [[8, 0], ...wingStroke(60, 80)];
    await drawStroke(page, stroke);
    const after = (await appState(page)).design;
    assert.equal(after.wings.length, before.wings.length + 1, 'a new wing');
    assert.equal(
      after.wings[0].mounting_direction_deg,
      before.wings[0].mounting_direction_deg,
      'wing 1 not turned',
    );
    // a tap inside the circle on a wing still chooses it
    const root = await toClient(page, [25, 0]);
    await page.mouse.click(root.x, root.y);
    assert.equal((await appState(page)).selected, 0);
    await page.context().close();
  });

  test('Size changes all copies; Direction reads 0, not 360; a big wing re-fits the view', async () => {
    const page = await openApp(harness);
    await drawStroke(page, wingStroke(0, 80));
    await page.fill('#repeat-count', '3');
    await page.click('#repeat-wing');
    await page.click('#wing-list button');
    const size = page.getByRole('spinbutton', { name: 'Size in %' });
    await size.fill('120');
    await size.press('Enter');
    const { design } = await appState(page);
    assert.deepEqual(
      design.wings.map((w) => w.scale),
      [1.2, 1.2, 1.2],
      'every copy resized',
    );
    assert.match(await page.textContent('#size-copies'), /all 3 copies/);

    // a wing at 359.7 degrees reads 0
    await page.evaluate(() => {
      const app = window.__bambooApp;
      const d = structuredClone(app.design);
      d.wings[0].mounting_direction_deg = 359.7;
      app.history.commit(d);
    });
    await page.waitForFunction(() => window.__bambooApp.live.last?.design === window.__bambooApp.design);
    assert.equal(
      await page.getByRole('spinbutton', { name: 'Direction around the stick in degrees' }).inputValue(),
      '0',
    );

    // a new wing reaching 170 mm, beyond the view, brings the view back round the copter
    await page.click('#new-design');
    await page.waitForFunction(() => window.__bambooApp.design.wings.length === 0);
    const zoom0 = await page.evaluate(() => window.__bambooApp.editor.zoom);
    await drawStroke(page, wingStroke(0, 170, 20));
    assert.equal((await appState(page)).design.wings.length, 1);
    // the views follow the design on the next animation frame
    await page.waitForFunction((z) => window.__bambooApp.editor.zoom < z, zoom0);
    const tip = await toClient(page, [170, 0]);
    const box = await page.locator('#editor').boundingBox();
    assert.ok(tip.x < box.x + box.width, 'the wing tip is on the canvas');
    assert.ok((await page.evaluate(() => window.__bambooApp.editor.zoom)) < zoom0, 'zoomed out');
    await page.context().close();
  });

  test('Help opens with a tap on a touch screen and says what Make, Optimize and Export do', async () => {
    const context = await harness.browser.newContext({
      viewport: { width: 1024, height: 768 },
      hasTouch: true,
    });
    const page = await openApp(harness, { context });
    await page.tap('#help');
    const dialog = page.locator('#help-dialog');
    await dialog.waitFor({ state: 'visible' });
    const text = await dialog.textContent();
    assert.match(text, /replaces all the wings/);
    assert.match(text, /Optimize/);
    assert.match(text, /laser cutter/);
    await page.tap('#help-close');
    await dialog.waitFor({ state: 'hidden' });
    await context.close();
  });

  test('a notice never covers the graph title or its legend', async () => {
    for (const [width, height] of [
      [1366, 768],
      [1024, 768],
      [390, 844],
    ]) {
      const page = await openApp(harness, { width, height });
      await page.evaluate(() =>
        window.__bambooApp.messages.note(
          'Opened "a design with a rather long name to make the notice wide".',
        ),
      );
      const message = await page.locator('#message').boundingBox();
      const title = await page.locator('#graph-title').boundingBox();
      const graph = await page.locator('#graph').boundingBox();
      const legend = { x: graph.x, y: graph.y, width: graph.width, height: 30 }; // the legend's row
      assert.ok(!overlaps(message, title), `${width}x${height}: not over the title`);
      assert.ok(!overlaps(message, legend), `${width}x${height}: not over the legend`);
      await page.context().close();
    }
  });

  test('a broken file: plain words first, the parser words on the Details line', async () => {
    const page = await openApp(harness);
    const broken = '{\n  "format": "bamboo-copter-design",\n  "wings": [\n}\n';
    await page.setInputFiles('#file-input', {
      name: 'mine.bamboo.json',
      mimeType: 'application/json',
      buffer: Buffer.from(broken),
    });
    await page.waitForFunction(() => window.__bambooApp.messages.kind === 'problem');
    const { message, details } = await appState(page);
    assert.match(
      message,
      /^"mine\.bamboo\.json" could not be opened: it is not a copter design this app can read/,
    );
    assert.doesNotMatch(message, /parse|line \d|column|expected/);
    assert.match(details, /line|parse|expected/i, details);
    assert.equal(await page.isVisible('.message-details code'), false, 'the details are folded');
    await page.click('.message-details summary');
    assert.equal(await page.isVisible('.message-details code'), true);
    await page.context().close();
  });

  test('the verdict beside the graph: stars, a plain line, and why it fails with what to try', async () => {
    const page = await openApp(harness);
    const verdict = async () => ({
      stars: Number(await page.getAttribute('#verdict', 'data-stars')),
      headline: await page.textContent('.verdict-headline'),
      why: await page.textContent('.verdict-why'),
    });
    assert.equal(await page.isHidden('#verdict'), true, 'nothing to judge on a bare stick');
    await openExample(page, 'classic-two-blade.bamboo.json');
    const good = await verdict();
    assert.ok(good.stars >= 3, `${good.stars} stars`);
    assert.match(good.headline, /^Flies \d+\.\d s, climbs \d+ cm$/);
    await openExample(page, 'zero-angle.bamboo.json');
    const flat = await verdict();
    assert.equal(flat.stars, 2);
    assert.match(flat.why, /does not climb.*Tilt them more/);
    await openExample(page, 'off-axis.bamboo.json');
    const off = await verdict();
    assert.equal(off.stars, 1);
    assert.match(off.headline, /^Tips over after/);
    assert.match(off.why, /weight is not on the stick\. Try Optimize/);
    await page.context().close();
  });

  test('How you launch it: turns a second, presets, saved in the design as launch, undoable', async () => {
    const page = await openApp(harness);
    await openExample(page, 'classic-two-blade.bamboo.json');
    assert.equal((await appState(page)).design.launch, undefined, 'the paper launch');
    await page.click('#launch summary');
    await page.click('#launch-gentle');
    let { design } = await appState(page);
    assert.ok(Math.abs(design.launch.spin_rad_s - 15 * 2 * Math.PI) < 1e-9);
    assert.deepEqual([design.launch.height_m, design.launch.tilt_deg], [1.5, 5]);
    assert.match(await page.textContent('#launch-rates'), /That is 94 rad\/s, or 900 turns a minute/);
    assert.match(await page.textContent('#launch summary'), /15 turns a second/);
    const height = page.getByRole('spinbutton', { name: 'Release height in m', exact: true });
    await height.fill('2');
    await height.press('Enter');
    ({ design } = await appState(page));
    assert.equal(design.launch.height_m, 2);
    await page.click('#undo');
    await page.click('#undo');
    assert.equal((await appState(page)).design.launch, undefined, 'undo takes both edits back');
    // the words follow the launch (they are kept while other edits leave it alone)
    assert.match(await page.textContent('#launch summary'), /from 1\.5 m, 25 turns a second/);
    await page.selectOption('#language', 'ja');
    assert.doesNotMatch(await page.textContent('#launch summary'), /turns a second/);
    await page.context().close();
  });

  test('the guided first copter: draw a wing, make copies, press Fly; skipped for good, reopened from Help', async () => {
    const page = await openApp(harness);
    const step = () => page.evaluate(() => window.__bambooApp.guide.step);
    assert.equal(await step(), 1);
    assert.match(await page.textContent('#guide'), /Step 1 of 3/);
    await drawStroke(page, wingStroke(0));
    assert.equal(await step(), 2);
    await page.click('#repeat-wing');
    assert.equal(await step(), 3);
    await page.click('#animate');
    assert.equal(await step(), 4);
    assert.match(await page.textContent('#guide'), /Well done/);
    await page.click('#guide-skip');
    assert.equal(await page.isHidden('#guide'), true);
    await page.reload();
    await page.waitForFunction(() => window.__bambooApp?.ready === true);
    assert.equal(await step(), 0, 'not shown again');
    await page.click('#help');
    await page.click('#help-guide');
    assert.equal(await step(), 3, 'reopened, at the step the copter has reached');
    await page.context().close();
  });
});
