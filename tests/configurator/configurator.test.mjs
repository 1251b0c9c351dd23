// The one-file configurator in Debian's Chromium, as a client gets it: a page written by
// `anygeo-run --html` (and by the playground's Configurator button), opened from disk with the
// network cut off (every request but the file's own is refused and counted). It shows the design,
// its sliders and keys run it, the variant of a chance file is its seed's, and its exports are
// anygeo-run's bytes.
//   ANYGEO_SITE=build-site ANYGEO_RUN=build/anygeo-run node --test tests/configurator/configurator.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { SOURCE, SUB43, openBrowser } from '../studio/harness.mjs';
import { serve } from '../playground/static_server.mjs';
import { SUB43_G6, writeConfigurator } from './write_configurator.mjs';

const SITE = path.resolve(process.env.ANYGEO_SITE || path.join(SOURCE, 'build-site'));
const RUN = path.resolve(process.env.ANYGEO_RUN || path.join(SOURCE, 'build/anygeo-run'));
// The issue's aim for Subdivision 43's page.
const MAX_PAGE_BYTES = 2 * 1000 * 1000;
let browser, scratch;
before(async () => {
  assert.ok(fs.existsSync(path.join(SITE, 'configurator.html')), `no configurator page in ${SITE}: run scripts/site`);
  browser = await openBrowser();
  scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'anygeo-configurator-test-'));
});
after(async () => {
  await browser?.close();
  if (scratch && !process.env.ANYGEO_KEEP) fs.rmSync(scratch, { recursive: true, force: true });
});

const configurator = (args, name) => writeConfigurator({ run: RUN, site: SITE, args, out: path.join(scratch, name) });

// The page opened from disk, offline: the URLs it asked for beside its own (none, if it works).
async function openOffline(file) {
  const { context, page } = browser;
  const own = pathToFileURL(file).href;
  const asked = [];
  await context.unrouteAll();
  await context.setOffline(true);
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url === own) return route.continue();
    asked.push(url);
    return route.abort();
  });
  page.on('request', (request) => {
    const url = request.url();
    if (url !== own && !url.startsWith('blob:') && !url.startsWith('data:')) asked.push(url);
  });
  await page.goto('about:blank');
  await page.goto(own);
  return asked;
}

const status = () => browser.page.textContent('#status');
const readyWith = (pattern) =>
  browser.page.waitForFunction(
    (source) => new RegExp(source).test(document.getElementById('status').textContent),
    pattern.source,
    {
      timeout: 30000,
    },
  );

// The file the page exports, and anygeo-run's by the command the page shows, run in `folder` (the
// folder the design's paths are relative to: the one that holds all its files).
async function exportedAndCommandLine(format, folder) {
  const { page } = browser;
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.click(`#exports button[data-format="${format}"]`),
  ]);
  const saved = path.join(scratch, `page-${Date.now()}.${format}`);
  await download.saveAs(saved);
  const [program, ...args] = (await page.textContent('#command')).split(' ');
  assert.equal(program, 'anygeo-run');
  const at = args.indexOf(format.startsWith('cut-') ? '--cut-sheet' : '-o');
  const cli = path.join(scratch, args[at + 1]);
  args[at + 1] = cli;
  execFileSync(RUN, [...args, '--no-sync'], { cwd: folder, stdio: 'pipe' });
  if (process.env.ANYGEO_KEEP) console.log('kept', saved, cli);
  return { page: fs.readFileSync(saved), cli: fs.readFileSync(cli), name: download.suggestedFilename() };
}

test('Subdivision 43 opens from disk offline at its generation, its slider and keys run it, and its exports are anygeo-run bytes', async (t) => {
  const file = configurator(SUB43_G6.args, 'sub43.html');
  const bytes = fs.statSync(file).size;
  t.diagnostic(`Subdivision 43's configurator: ${bytes} bytes`);
  assert.ok(bytes <= MAX_PAGE_BYTES, `${bytes} bytes, more than ${MAX_PAGE_BYTES}`);
  const started = Date.now();
  const asked = await openOffline(file);
  await readyWith(SUB43_G6.shown);
  t.diagnostic(`first picture ${Date.now() - started} ms after the file was opened`);
  assert.equal(await browser.page.textContent('#title'), 'q12_t9_p2_o10.rules');
  assert.ok(await browser.page.isHidden('#seed-control'), 'Subdivision 43 draws no random: no variant to choose');

  await browser.page.focus('#view canvas');
  await browser.page.keyboard.press('4');
  await readyWith(/^generation 4: 1,028 faces/);
  await browser.page.evaluate(() => {
    const slider = document.querySelector('input[data-param="w1"]');
    slider.value = '0.5';
    slider.dispatchEvent(new Event('input'));
  });
  await browser.page.waitForFunction(() => document.querySelector('#params .changed'));
  // The slider's run done: it shows its command (an export's would come after it, and a run that
  // finished after an export would put its own, without -o, in the box the export reads).
  await browser.page.waitForFunction(() => /-g 4 -D w1=0\.5/.test(document.getElementById('command').textContent));
  await readyWith(/^generation 4: /);
  // STL and 3MF with the fields' defaults (--solid 1 --scale 100), a cut sheet with a frame.
  for (const format of ['obj', 'ply', 'glb', 'svg', 'stl', '3mf']) {
    const made = await exportedAndCommandLine(format, path.join(SOURCE, 'rules'));
    assert.equal(made.name, `q12_t9_p2_o10.g4.${format}`);
    assert.match(await browser.page.textContent('#command'), /-g 4 -D w1=0\.5 -o /);
    assert.ok(made.page.equals(made.cli), `${format}: the configurator's file is anygeo-run's`);
  }
  await browser.page.fill('#exports input[name="frame"]', '0.5');
  const sheet = await exportedAndCommandLine('cut-svg', path.join(SOURCE, 'rules'));
  assert.equal(sheet.name, 'q12_t9_p2_o10.g4.cut.svg');
  assert.match(await browser.page.textContent('#command'), /-g 4 -D w1=0\.5 --cut-sheet \S+ --frame-width 0\.5 /);
  assert.ok(sheet.page.equals(sheet.cli), "the configurator's cut sheet is anygeo-run's");
  assert.deepEqual(await browser.page.$$eval('#exports button', (b) => b.map((x) => x.dataset.format)), [
    'obj',
    'ply',
    'glb',
    'svg',
    'stl',
    '3mf',
    'cut-svg',
  ]);
  assert.deepEqual(asked, [], 'the page asked for nothing beyond itself');
  assert.deepEqual(browser.errors, []);
});

test("a chance file's configurator opens at its seed's variant, and the next variant is the command line's", async () => {
  const file = configurator(['examples/choices/weathered.rules', '-g', '3', '--seed', '11'], 'weathered.html');
  const asked = await openOffline(file);
  await readyWith(/^generation 3: /);
  assert.ok(await browser.page.isVisible('#seed-control'), 'a file that draws random offers its variants');
  assert.equal(await browser.page.inputValue('#seed'), '11');
  const folder = path.join(SOURCE, 'examples/choices');
  // PLY: an OBJ of faces with materials comes zipped with its .mtl.
  let made = await exportedAndCommandLine('ply', folder);
  assert.match(await browser.page.textContent('#command'), /--seed 11/);
  assert.ok(made.page.equals(made.cli), "seed 11: the configurator exports the command line's PLY");
  await browser.page.focus('#view canvas');
  await browser.page.keyboard.press('r');
  await browser.page.waitForFunction(() => document.getElementById('seed').value === '12');
  await readyWith(/^generation 3: /);
  made = await exportedAndCommandLine('ply', folder);
  assert.match(await browser.page.textContent('#command'), /--seed 12/);
  assert.ok(made.page.equals(made.cli), "seed 12: the configurator exports the command line's PLY");
  assert.deepEqual(asked, []);
});

test("a facade's configurator carries its mesh and subdivisions and shows the whole facade", async () => {
  const file = configurator(['examples/crown-hall/building.facade'], 'building.html');
  const asked = await openOffline(file);
  await readyWith(/^generation \d+: [\d,]+ faces/);
  assert.ok(await browser.page.isHidden('#generation-control'), "a facade sets its panels' generations itself");
  const made = await exportedAndCommandLine('ply', SOURCE);
  assert.ok(made.page.equals(made.cli), "the facade's PLY is anygeo-run's");
  assert.deepEqual(asked, []);
});

test('a page that carries no design says so', async () => {
  await openOffline(path.join(SITE, 'configurator.html'));
  await browser.page.waitForFunction(() => document.getElementById('status').dataset.state === 'failed');
  assert.match(await status(), /this file carries no design that can be opened/);
});

test("the playground's Configurator button downloads the design on screen, which opens offline as it was", async () => {
  const server = await serve(SITE);
  const { context, page } = browser;
  try {
    await context.unrouteAll();
    await context.setOffline(false);
    await page.goto('about:blank');
    await page.goto(`http://127.0.0.1:${server.address().port}/index.html#open=${encodeURIComponent(SUB43)}`);
    await page.waitForFunction(() => document.getElementById('status')?.dataset.state === 'ready', null, {
      timeout: 30000,
    });
    await page.click('.cm-content');
    await page.keyboard.press('Control+End');
    await page.keyboard.type('\n# sent to a client');
    await page.focus('#view canvas');
    await page.keyboard.press('5');
    await readyWith(/^generation 5: 5,752 faces/);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#configurator')]);
    assert.equal(download.suggestedFilename(), 'q12_t9_p2_o10.html');
    const saved = path.join(scratch, 'from-the-playground.html');
    await download.saveAs(saved);
    assert.match(await page.textContent('#share-status'), /q12_t9_p2_o10\.html: this design in one file/);
    const asked = await openOffline(saved);
    await readyWith(/^generation 5: 5,752 faces/);
    const made = await exportedAndCommandLine('obj', SOURCE);
    assert.ok(made.page.equals(made.cli));
    const design = JSON.parse(await page.textContent('#anygeo-design'));
    assert.ok(design.text.includes('# sent to a client'), 'the edit on screen, unsaved, is the design');
    assert.deepEqual(asked, []);
  } finally {
    server.close();
  }
});
