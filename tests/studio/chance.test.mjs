// A rule file of chance in the page: its counts are a bound, so the page shows what the run made;
// `r` draws the next seed, which reaches the run and its command; its faces colour by material,
// and an OBJ of it downloads as one zip with the .mtl of its materials.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { studioSession, viewColours, python } from './harness.mjs';

const WEATHERED = 'examples/choices/weathered.rules';
const session = studioSession({ files: [WEATHERED], target: WEATHERED });
let page, dir;
before(async () => ({ page, dir } = await session.ready));

const shownFaces = async () => Number((await page.textContent('#numbers .faces')).replace(/,/g, ''));

test('a rule of chance is drawn with the faces its run made, fewer than the bound', async () => {
  assert.match(await page.textContent('#status'), /^generation 4: [\d,]+ faces/);
  const faces = await shownFaces();
  assert.ok(faces > 0);
  assert.ok(faces < 256 * 4, `${faces} faces: a cell that opens makes its frame and no centre`);
  assert.deepEqual(session.browser.errors, []);
});

test('r draws the next seed: the run and its command take it, and the view changes', async () => {
  const before = await viewColours(page);
  await page.focus('#view canvas');
  await page.keyboard.press('r');
  await page.waitForFunction(() => /--seed 1$/.test(document.getElementById('command').textContent));
  await page.waitForFunction(() => document.getElementById('status').dataset.state === 'ready');
  assert.equal(await page.inputValue('#seed'), '1');
  assert.notEqual((await viewColours(page)).checksum, before.checksum);
});

test('colour by material gives each material its colour and names them in the legend', async () => {
  // (By rule it would look the same: the rule Opening makes the frames, Cell the stone.)
  await page.selectOption('#color-by', 'size');
  const bySize = await viewColours(page);
  await page.selectOption('#color-by', 'material');
  await page.waitForFunction(() => /material/.test(document.getElementById('legend').textContent));
  const legend = await page.textContent('#legend');
  for (const name of ['frame', 'stone']) assert.match(legend, new RegExp(name));
  assert.notEqual((await viewColours(page)).checksum, bySize.checksum);
  await page.selectOption('#color-by', 'rule');
});

test('an OBJ of a file with materials downloads as one zip of it and its .mtl', async () => {
  const downloads = [];
  page.on('download', (d) => downloads.push(d));
  await page.click('#exports button[data-format="obj"]');
  await page.waitForFunction(() => /-o \S+\.obj|failed/.test(document.getElementById('command').textContent));
  assert.match(await page.textContent('#command'), /--seed 1 -o weathered\.g4\.obj/);
  for (let waited = 0; downloads.length < 1 && waited < 10000; waited += 50) await new Promise((resolve) => setTimeout(resolve, 50));
  // A moment more, for a second download that should not come.
  await new Promise((resolve) => setTimeout(resolve, 500));
  assert.deepEqual(downloads.map((d) => d.suggestedFilename()), ['weathered.g4.zip']);
  const saved = path.join(dir, 'weathered.g4.zip');
  await downloads[0].saveAs(saved);
  const members = JSON.parse(python(`
import json, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
print(json.dumps({n: z.read(n).decode() for n in z.namelist()}))`, saved));
  assert.deepEqual(Object.keys(members), ['weathered.g4.obj', 'weathered.g4.mtl']);
  assert.match(members['weathered.g4.obj'], /\nmtllib weathered\.g4\.mtl\n[\s\S]*\nusemtl frame\n/);
  assert.match(members['weathered.g4.mtl'], /newmtl frame\nKd /);
});
