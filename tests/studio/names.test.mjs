// The editor's hover and completion, from the library's analysis that each run answers with: a
// parameter's declaration, an imported rule's corners and expectation, a built-in's meaning; the
// rules after `->`, a rule's own names above the cursor, kept while the file is half typed.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { SOURCE, hoverCard, pointAt, studioSession } from './harness.mjs';

const session = studioSession();
let page;
before(async () => ({ page } = await session.ready));

// The editor around a tooltip (`selector`), for docs/editors.md (into the build under ctest).
async function picture(name, selector) {
  const folder = process.env.ANYGEO_STUDIO_PICTURES || path.join(SOURCE, 'docs/images');
  const box = await page.evaluate((selector) => {
    const editor = document.getElementById('editor').getBoundingClientRect();
    const tip = document.querySelector(selector).getBoundingClientRect();
    const y = Math.max(editor.y, tip.y - 140);
    return { x: editor.x, y, width: Math.min(editor.width, 640), height: Math.min(300, editor.bottom - y) };
  }, selector);
  const file = path.join(folder, name);
  await page.screenshot({ path: file, clip: box });
  assert.ok(fs.statSync(file).size > 5000);
}

async function completions() {
  await page.waitForSelector('.cm-tooltip-autocomplete', { timeout: 5000 });
  return page.$$eval('.cm-tooltip-autocomplete li .cm-completionLabel', (labels) => labels.map((l) => l.textContent));
}

test("hover shows a parameter's declaration, an imported rule's corners and expectation, and a built-in's meaning", async () => {
  assert.equal(await hoverCard(page, 'param w1 = 0.66', 'w1'), 'param w1 = 0.66parameter w1, line 9; used 2 times');
  const rule = await hoverCard(page, 'import Q12 from', 'Q12');
  assert.match(rule, /^rule Q12 <A B C D>; expect rule Q12 \{ 4 triangles, 1 octagon, 12 nodes, tiles \}rule Q12, from q12\.rules, line 17; used 2 times$/);
  assert.match(await hoverCard(page, 'expect generation 1 {', 'generation'), /the generation of the face being subdivided/);
  await hoverCard(page, 'import Q12 from', 'Q12');
  await picture('studio-hover.png', '.cm-name-card');
});

test('completion offers the rules after -> and, in a rule, its own names above the cursor and the built-ins', async () => {
  await page.click('#editor .cm-content');
  await page.keyboard.press('Control+End');
  await page.keyboard.insertText('\nrule R <A B C D E F G> {\n  node m = mid(A, B)\n  node q = mid(B, C)\n  face A m C D E F G\n}\n');
  // The run of the new text has answered when its warning (q is never used) is shown.
  await page.waitForSelector('.cm-lintRange-warning', { timeout: 20000 });
  // A new statement in R, typed after its node.
  const { x, y } = await pointAt(page, 'face A m C D E F G', 'G');
  await page.mouse.click(x + 20, y);
  await page.keyboard.press('End');
  await page.keyboard.type(' -> Q');
  assert.ok((await completions()).includes('Q12'));
  await page.keyboard.press('Escape');
  await page.keyboard.press('Enter');
  await page.keyboard.type('m');
  const offered = await completions();
  for (const name of ['m', 'mid', 'material']) assert.ok(offered.includes(name), `${name} in ${offered}`);
  await picture('studio-completion.png', '.cm-tooltip-autocomplete');
  await page.keyboard.press('Escape');
  await page.keyboard.type('id(A, ');
  await page.keyboard.type('B');
  const corners = await completions();
  assert.ok(corners.includes('B'), `the corner B in ${corners}`);
});
