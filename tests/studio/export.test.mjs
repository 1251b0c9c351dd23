// Exports from the page: `s` in the view downloads a DXF of the shown generation that ezdxf reads
// back, and each export shows the anygeo-run command that makes the same file.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { studioSession, waitForFaces, python } from './harness.mjs';

// Live runs up to 200,000 faces, exports up to 2,000,000: generation 8 (1,101,704) is exported, not
// drawn; generation 9 (6,298,648) is neither.
const session = studioSession({ studioArgs: ['--face-budget', '200000', '--export-limit', '2000000'] });
let page, dir;
before(async () => ({ page, dir } = await session.ready));

test('s in the view downloads a DXF of the shown generation that ezdxf reads back', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('3');
  await waitForFaces(page, '172');
  const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('s')]);
  const saved = path.join(dir, 'export.dxf');
  await download.saveAs(saved);
  assert.match(download.suggestedFilename(), /\.dxf$/);
  // Generation 3: 120 triangles, 36 quads and 16 octagons make 288 fan triangles; 632 edges.
  const counts = JSON.parse(python(`
import collections, json, sys, ezdxf
doc = ezdxf.readfile(sys.argv[1])
print(json.dumps(collections.Counter(e.dxftype() for e in doc.modelspace())))`, saved));
  assert.deepEqual(counts, { '3DFACE': 288, LINE: 632 });
  assert.match(await page.textContent('#command'), /^anygeo-run .*q12_t9_p2_o10\.rules -g 3 .*\.dxf/);
});

test('every format downloads from its button, with the command that makes it', async () => {
  for (const format of ['obj', 'ply', 'glb', 'svg', 'png']) {
    const [download] = await Promise.all([page.waitForEvent('download'), page.click(`#exports button[data-format="${format}"]`)]);
    const saved = path.join(dir, `export.${format}`);
    await download.saveAs(saved);
    assert.ok(fs.statSync(saved).size > 100, `${format} has content`);
    assert.match(await page.textContent('#command'), new RegExp(`^anygeo-run .*\\.${format}`));
  }
});

test('STL and 3MF download as solids of the thickness, frame and scale in their fields, with the command', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('3');
  await waitForFaces(page, '172');
  await page.fill('#exports input[name="scale"]', '93.5');
  await page.fill('#exports input[name="thickness"]', '1.5');
  await page.fill('#exports input[name="frame"]', '0.5');
  for (const format of ['stl', '3mf']) {
    const [download] = await Promise.all([page.waitForEvent('download'), page.click(`#exports button[data-format="${format}"]`)]);
    const saved = path.join(dir, `export.${format}`);
    await download.saveAs(saved);
    assert.match(download.suggestedFilename(), new RegExp(`\\.g3\\.${format}$`));
    const command = await page.textContent('#command');
    assert.match(command, new RegExp(`-o \\S+\\.${format} .*--solid 1\\.5 --frame-width 0\\.5 --scale 93\\.5$`));
    const bytes = fs.readFileSync(saved);
    if (format === 'stl') assert.equal(bytes.length, 84 + 50 * bytes.readUInt32LE(80));
    else assert.equal(bytes.readUInt32LE(0), 0x04034b50);  // a zip, as 3MF packages are
  }
  await page.fill('#exports input[name="thickness"]', '0');
  await page.click('#exports button[data-format="stl"]');
  await page.waitForFunction(() => /thickness must be a number more than 0/.test(document.getElementById('command').textContent));
});

test('a cut sheet downloads as the laser SVG of the frame, scale and sheet in the fields, with the command', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('3');
  await waitForFaces(page, '172');
  await page.fill('#exports input[name="scale"]', '93.5');
  await page.fill('#exports input[name="frame"]', '0.5');
  await page.fill('#exports input[name="sheet"]', '300x200');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#exports button[data-format="cut-svg"]')]);
  assert.match(download.suggestedFilename(), /\.g3\.cut\.svg$/);
  const command = await page.textContent('#command');
  assert.match(command, /--cut-sheet \S+\.g3\.cut\.svg --frame-width 0\.5 --scale 93\.5 --sheet-size 300x200$/);
  const saved = path.join(dir, 'export.cut.svg');
  await download.saveAs(saved);
  const svg = fs.readFileSync(saved, 'utf8');
  assert.match(svg, /<g id="cut"/);
  assert.match(svg, /width="300\.000mm" height="200\.000mm"/);
});

test('above the face budget nothing is drawn: the page says how many faces, and offers the exports and the command', async () => {
  await page.fill('#budget', '10000');
  await page.press('#budget', 'Enter');
  await page.focus('#view canvas');
  await page.keyboard.press('6');
  await page.waitForSelector('#overlay:not([hidden])');
  assert.match(await page.textContent('#overlay'), /Generation 6 would make 33,560 faces, more than the face budget of 10,000/);
  assert.match(await page.textContent('#numbers'), /faces \(predicted\)\s*33,560/);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#overlay button[data-format="dxf"]')]);
  assert.match(download.suggestedFilename(), /\.dxf$/);
  // Past the studio's face budget but within its export limit: exported, not drawn.
  await page.fill('#budget', '200000');
  await page.press('#budget', 'Enter');
  await page.focus('#view canvas');
  await page.keyboard.press('8');
  await page.waitForFunction(() => /1,101,704 faces/.test(document.getElementById('overlay').textContent));
  assert.notEqual(await page.$('#overlay button[data-format="ply"]'), null);
  // Past the export limit, the command alone.
  await page.keyboard.press('9');
  await page.waitForFunction(() => /6,298,648 faces/.test(document.getElementById('overlay').textContent));
  assert.equal(await page.$('#overlay button'), null);
  assert.match(await page.textContent('#overlay'), /files of up to 2,000,000 faces \(--export-limit\)/);
  assert.match(await page.textContent('#overlay code'), /^anygeo-run .*q12_t9_p2_o10\.rules -g 9 -o q12_t9_p2_o10\.dxf$/);
  await page.focus('#view canvas');
  await page.keyboard.press('5');
  await page.waitForSelector('#overlay', { state: 'hidden' });
});
