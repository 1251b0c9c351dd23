// The page's view of Subdivision 43: drawn, the seed's generation keys, a parameter's slider, and
// the README's screenshot.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { SOURCE, workspaceCopy, startStudio, openBrowser, openStudio, waitForFaces, viewColours } from './harness.mjs';

let dir, studio, browser, page;

before(async () => {
  dir = workspaceCopy();
  studio = startStudio(path.join(dir, 'rules/q12_t9_p2_o10.rules'));
  browser = await openBrowser();
  page = browser.page;
  await openStudio(page, await studio.url);
});

after(async () => {
  await browser?.close();
  studio?.stop();
  fs.rmSync(dir, { recursive: true, force: true });
});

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

test('a parameter slider runs the generation with its value as a define and changes the geometry', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('3');
  await waitForFaces(page, '172');
  const before = await viewColours(page);
  const area = await page.textContent('#numbers');
  await page.$eval('input[data-param="w1"]', (slider) => {
    slider.value = '0.8';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForFunction((text) => document.getElementById('numbers').textContent !== text, area);
  await page.waitForFunction(() => document.getElementById('status').dataset.state === 'ready');
  assert.match(await page.textContent('#command'), /-D w1=0\.8/);
  assert.notEqual((await viewColours(page)).checksum, before.checksum);
  // Writing the value back puts it in the text; the file on disk stays as it was until a save.
  await page.click('#write-back');
  await page.waitForFunction(() => /param w1 = 0\.8\b/.test(document.querySelector('.cm-content').textContent));
  assert.match(fs.readFileSync(path.join(dir, 'rules/q12_t9_p2_o10.rules'), 'utf8'), /param w1 = 0\.66/);
  await page.focus('.cm-content');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => /param w1 = 0\.66\b/.test(document.querySelector('.cm-content').textContent));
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
