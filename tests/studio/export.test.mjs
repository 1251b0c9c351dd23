// Exports from the page: `s` in the view downloads a DXF of the shown generation that ezdxf reads
// back, and each export shows the anygeo-run command that makes the same file.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { studioSession, waitForFaces, python } from './harness.mjs';

const session = studioSession();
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
