// The page's view of Subdivision 43: drawn, the seed's generation keys, a parameter's slider, and
// the README's screenshot.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { SOURCE, SUB43, studioSession, waitForFaces, viewColours } from './harness.mjs';

const session = studioSession();
let page, browser, dir;
before(async () => ({ page, browser, dir } = await session.ready));

test('the page loads and the 3D view shows the subdivision in several colours', async () => {
  const { distinct } = await viewColours(page);
  assert.ok(distinct >= 8, `the canvas holds ${distinct} distinct colours`);
  assert.deepEqual(browser.errors, []);
});

test('pressing 5 with the view focused shows generation 5: 5,752 faces', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('5');
  await waitForFaces(page, '5,752');
  assert.equal(await page.inputValue('#generation'), '5');
  const numbers = await page.textContent('#numbers');
  assert.match(numbers, /triangles\s*3,528/);
  assert.match(numbers, /allNodes\s*13,649/);
});

test("generation 7's 190,696 faces are drawn and picked", async (t) => {
  await page.focus('#view canvas');
  const started = Date.now();
  await page.keyboard.press('7');
  await waitForFaces(page, '190,696');
  const { distinct } = await viewColours(page);
  t.diagnostic(`generation 7 shown ${Date.now() - started} ms after the key (${await page.textContent('#status')})`);
  assert.ok(distinct >= 8);
  // One hover: the software GL of a headless test draws this many faces in about a second a frame.
  const box = await page.$eval('#view canvas', (c) => { const r = c.getBoundingClientRect(); return { x: r.x + r.width / 2, y: r.y + r.height / 2 }; });
  await page.mouse.move(box.x + 7, box.y + 3);
  await page.waitForFunction(() => /generation7/.test(document.getElementById('inspector').textContent));
  assert.match(await page.textContent('#inspector'), /generation7/);
});

test('a newer generation cancels the run in progress: the page drops the stale answer and shows the newer', async () => {
  const dropped = [];
  const listen = (request) => { if (request.url().endsWith('/api/run')) dropped.push(request.failure()?.errorText); };
  page.on('requestfailed', listen);
  await page.focus('#view canvas');
  await page.keyboard.press('8');  // 1,101,704 faces: still running when the next key comes
  await page.keyboard.press('3');
  await waitForFaces(page, '172');
  page.off('requestfailed', listen);
  assert.deepEqual(dropped, ['net::ERR_ABORTED']);
  assert.equal(await page.inputValue('#generation'), '3');
});

test('a parameter slider runs the generation with its value as a define and changes the geometry', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('3');
  await waitForFaces(page, '172');
  await page.waitForFunction(() => document.getElementById('status').dataset.state === 'ready');
  const shown = await viewColours(page);
  await page.$eval('input[data-param="w1"]', (slider) => {
    slider.value = '0.8';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  });
  // The run's own command says the define reached it.
  await page.waitForFunction(() => /-D w1=0\.8/.test(document.getElementById('command').textContent));
  assert.notEqual((await viewColours(page)).checksum, shown.checksum);
  // Writing the value back puts it in the text; the file on disk stays as it was until a save.
  await page.click('#write-back');
  await page.waitForFunction(() => /param w1 = 0\.8\b/.test(document.querySelector('.cm-content').textContent));
  assert.match(fs.readFileSync(path.join(dir, SUB43), 'utf8'), /param w1 = 0\.66/);
  await page.focus('.cm-content');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => /param w1 = 0\.66\b/.test(document.querySelector('.cm-content').textContent));
});

test('an edit with an error keeps the last good geometry on screen, and undoing it runs again', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('4');
  await waitForFaces(page, '1,028');
  const good = await viewColours(page);
  await page.click('.cm-content');
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\nrule Q12 <A B C D> {');
  // The error is at the end of the text, where CodeMirror marks a point rather than a range.
  await page.waitForSelector('.cm-lintPoint-error, .cm-lintRange-error', { state: 'attached' });
  assert.equal(await page.getAttribute('#status', 'data-state'), 'error');
  assert.match(await page.textContent('#status'), /the last good geometry stays/);
  assert.equal((await viewColours(page)).checksum, good.checksum);
  assert.equal(await page.textContent('#numbers .faces'), '1,028');
  for (let i = 0; i < 10 && /rule Q12 <A B C D>/.test(await page.textContent('.cm-content')); ++i) {
    await page.keyboard.press('Control+z');
  }
  await page.waitForSelector('.cm-lintPoint-error, .cm-lintRange-error', { state: 'detached' });
  await page.waitForFunction(() => document.getElementById('status').dataset.state === 'ready');
});

test('colour modes, night, outlines and the inspector act on the shown geometry', async () => {
  const colours = [];
  for (const mode of ['size', 'generation', 'area', 'jaggedness', 'rule']) {
    await page.selectOption('#color-by', mode);
    await page.waitForTimeout(50);
    colours.push((await viewColours(page)).checksum);
  }
  assert.equal(new Set(colours).size, colours.length, 'each mode colours the faces its own way');
  const day = await viewColours(page);
  await page.focus('#view canvas');
  await page.keyboard.press('n');
  await page.waitForTimeout(50);
  assert.notEqual((await viewColours(page)).checksum, day.checksum);
  await page.keyboard.press('n');
  await page.keyboard.press('o');
  await page.waitForTimeout(50);
  assert.notEqual((await viewColours(page)).checksum, day.checksum);
  await page.keyboard.press('o');
  const box = await page.$eval('#view canvas', (c) => { const r = c.getBoundingClientRect(); return { x: r.x + r.width / 2, y: r.y + r.height / 2 }; });
  await page.mouse.move(box.x, box.y);
  await page.waitForFunction(() => /rule/.test(document.getElementById('inspector').textContent));
  assert.match(await page.textContent('#inspector'), /rule(Q12|T9|P2|O10)generation4root start face0area/);
});

test("the seed's mouse: left drag orbits, right drag zooms, middle drag pans; e is the front elevation again", async () => {
  const box = await page.$eval('#view canvas', (c) => { const r = c.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; });
  const away = async () => {
    // Onto the background (no face highlighted), by a move that fires wherever the pointer was.
    await page.mouse.move(box.x + 6, box.y + 6);
    await page.mouse.move(box.x + 3, box.y + 3);
    await page.waitForTimeout(100);
    return (await viewColours(page)).checksum;
  };
  await page.focus('#view canvas');
  await page.keyboard.press('e');
  const front = await away();
  for (const button of ['left', 'right', 'middle']) {
    await page.mouse.move(box.x + box.w / 2, box.y + box.h / 2);
    await page.mouse.down({ button });
    await page.mouse.move(box.x + box.w / 2 + 60, box.y + box.h / 2 + 40, { steps: 5 });
    await page.mouse.up({ button });
    const moved = await away();
    assert.notEqual(moved, front, `a ${button} drag changes the view`);
    await page.keyboard.press('e');
    assert.equal(await away(), front, `after a ${button} drag, e shows the front elevation as it was`);
  }
});

test('the screenshot for the README: generation 6, the editor beside the view', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('6');
  await waitForFaces(page, '33,560');
  await page.mouse.move(900, 450);
  await page.waitForTimeout(300);
  const file = process.env.ANYGEO_STUDIO_SCREENSHOT || path.join(SOURCE, 'docs/images/studio.png');
  await page.screenshot({ path: file });
  assert.ok(fs.statSync(file).size > 10000);
});
