// The studio serving a folder: its files listed with their contact sheets, a click opening one, and
// a facade's panels opening the subdivision each uses.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { studioSession } from './harness.mjs';

const session = studioSession({
  target: '.',
  files: ['examples/crown-hall/prototype-1.facade', 'rules/t2.rules', 'rules/q5_t4.rules', 'rules/lib/t2.rules',
    'rules/lib/q5.rules', 'rules/lib/t4.rules'],
});
let page;
before(async () => ({ page } = await session.ready));

test('a folder lists its files with their contact sheets and opens at a subdivision, not a rule of lib/', async () => {
  assert.equal(await page.isVisible('#files-pane'), true);
  const listed = await page.$$eval('#files button.file', (buttons) => buttons.map((b) => b.dataset.path));
  assert.ok(listed.includes('rules/q12_t9_p2_o10.rules') && listed.includes('examples/crown-hall/prototype-1.facade'), listed.join(' '));
  assert.doesNotMatch(await page.textContent('#title'), /\/lib\//);
  const sheet = 'button.file[data-path="rules/q5_t4.rules"] img';
  await page.waitForFunction((selector) => document.querySelector(selector)?.naturalWidth > 0, sheet, { timeout: 20000 });
});

test("a facade shows its panels, and a click on one opens its subdivision at the panel's generation", async () => {
  await page.click('button.file[data-path="examples/crown-hall/prototype-1.facade"]');
  await page.waitForSelector('#panels button.link', { timeout: 20000 });
  const uses = await page.$$eval('#panels button.link', (buttons) => buttons.map((b) => b.textContent));
  assert.deepEqual(uses.map((u) => u.replace(/ \(.*/, '')), ['rules/t2.rules, generation 4', 'rules/q5_t4.rules, generation 5']);
  await page.click('#panels button.link >> nth=1');
  await page.waitForFunction(() => document.getElementById('title').textContent === 'rules/q5_t4.rules');
  await page.waitForFunction(() => document.getElementById('status').dataset.state === 'ready');
  assert.equal(await page.inputValue('#generation'), '5');
});
