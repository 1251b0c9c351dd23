// A cut sheet's SVG as headless Chromium draws it: its layers' paths, labels and sheets counted,
// each cut path closed, of some length, and drawn within the sheet it is on. Prints JSON.
// Arguments: the SVG file.
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const SOURCE = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const { chromium } = await import(path.join(SOURCE, 'studio/web/node_modules/playwright-core/index.mjs'));

const browser = await chromium.launch({ executablePath: '/usr/bin/chromium' });
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('file://' + path.resolve(process.argv[2]));
  const found = await page.evaluate(() => {
    const svg = document.documentElement;
    const sheets = [...document.querySelectorAll('#sheets rect')].map((r) => r.getBBox());
    const within = (box) =>
      sheets.some(
        (s) =>
          box.x >= s.x - 1e-3 &&
          box.y >= s.y - 1e-3 &&
          box.x + box.width <= s.x + s.width + 1e-3 &&
          box.y + box.height <= s.y + s.height + 1e-3,
      );
    const cuts = [...document.querySelectorAll('#cut path')];
    return {
      root: svg.localName,
      width: svg.getAttribute('width'),
      sheets: sheets.length,
      cuts: cuts.length,
      closed: cuts.filter((p) => p.getAttribute('d').trim().endsWith('Z')).length,
      drawn: cuts.filter((p) => p.getTotalLength() > 0).length,
      within: cuts.filter((p) => within(p.getBBox())).length,
      labels: document.querySelectorAll('#engrave text').length,
      labels_within: [...document.querySelectorAll('#engrave text')].filter((t) => within(t.getBBox())).length,
    };
  });
  console.log(JSON.stringify({ ...found, errors }));
} finally {
  await browser.close();
}
