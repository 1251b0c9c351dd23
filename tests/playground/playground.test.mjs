// The static playground (scripts/site) in Debian's Chromium, twice: served by a plain static
// server on 127.0.0.1, and opened from file://. Each time: the page loads to its first picture,
// a link opens a file of the catalog, keys run generations (a newer run stops the one in
// progress), an error shows its message in the status line, an export's and a cut sheet's bytes
// are anygeo-run's, and a saved file survives a reload.
//   ANYGEO_SITE=build-site ANYGEO_RUN=build/anygeo-run node --test tests/playground/playground.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import zlib from 'node:zlib';

import { SOURCE, SUB43, hoverCard, openBrowser, waitForFaces } from '../studio/harness.mjs';
import { serve } from './static_server.mjs';

const SITE = path.resolve(process.env.ANYGEO_SITE || path.join(SOURCE, 'build-site'));
const RUN = process.env.ANYGEO_RUN || path.join(SOURCE, 'build/anygeo-run');
let server, browser, scratch;
before(async () => {
  assert.ok(fs.existsSync(path.join(SITE, 'index.html')), `no playground in ${SITE}: run scripts/site`);
  server = await serve(SITE);
  browser = await openBrowser();
  scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'anygeo-playground-test-'));
});
after(async () => {
  await browser?.close();
  server?.close();
  if (scratch) fs.rmSync(scratch, { recursive: true, force: true });
});

const status = () => browser.page.textContent('#status');
// The design a link carries, decoded as the page decodes it.
const linkDesign = (link) => {
  const encoded = new URLSearchParams(new URL(link).hash.slice(1)).get('design');
  return JSON.parse(zlib.inflateRawSync(Buffer.from(encoded, 'base64url')).toString('utf8'));
};
const ready = () =>
  browser.page.waitForFunction(() => document.getElementById('status')?.dataset.state === 'ready', null, {
    timeout: 30000,
  });

for (const [where, base] of [
  ['from a static server', () => `http://127.0.0.1:${server.address().port}/`],
  ['from file://', () => pathToFileURL(SITE).href + '/'],
]) {
  test(`${where}: the page loads to its first picture`, async (t) => {
    const started = Date.now();
    await browser.page.goto(`${base()}index.html`);
    await ready();
    t.diagnostic(`first picture ${Date.now() - started} ms after the page was asked for (${await status()})`);
    assert.match(await status(), /^generation \d+: [\d,]+ faces/);
    assert.deepEqual(browser.errors, []);
  });

  test(`${where}: a link opens Subdivision 43, and keys run its generations, a newer run stopping the older`, async (t) => {
    const { page } = browser;
    await page.goto('about:blank');
    await page.goto(`${base()}index.html#open=${encodeURIComponent(SUB43)}`);
    await ready();
    assert.equal(await page.textContent('#title'), SUB43);
    await page.focus('#view canvas');
    await page.keyboard.press('6');
    await waitForFaces(page, '33,560');
    // Generation 8 takes a second or more in WebAssembly. Pressed again and followed at once by 3,
    // its run is stopped (its worker ended): 3 shows long before 8 would have.
    let started = Date.now();
    await page.keyboard.press('8');
    await waitForFaces(page, '1,101,704');
    const eight = Date.now() - started;
    await page.keyboard.press('7');
    await waitForFaces(page, '190,696');
    started = Date.now();
    await page.keyboard.press('8');
    await page.keyboard.press('3');
    await waitForFaces(page, '172');
    const three = Date.now() - started;
    t.diagnostic(`generation 8 shown ${eight} ms after its key; 3 after 8 and 3, ${three} ms`);
    assert.ok(three < 0.75 * eight, `3 took ${three} ms, generation 8 alone ${eight} ms: 8 was not stopped`);
    await ready();
    assert.match(await status(), /^generation 3: 172 faces/);
  });

  test(`${where}: hover over a name shows its declaration, from the worker's analysis`, async () => {
    assert.equal(await hoverCard(browser.page, 'param w1 = 0.66', 'w1'), 'param w1 = 0.66parameter w1, line 9; used 2 times');
  });

  test(`${where}: an error shows its message in the status line, and undoing it runs again`, async () => {
    const { page } = browser;
    await page.click('.cm-content');
    await page.keyboard.press('Control+End');
    await page.keyboard.type('\nnode x = nowhere');
    await page.waitForFunction(() => document.getElementById('status').dataset.state === 'error', null, {
      timeout: 20000,
    });
    assert.match(await status(), /q12_t9_p2_o10\.rules:\d+:\d+: .+; the last good geometry stays/);
    for (let i = 0; i < 20 && (await page.textContent('.cm-content')).includes('nowhere'); ++i)
      await page.keyboard.press('Control+z');
    await ready();
  });

  test(`${where}: an export's bytes are anygeo-run's`, async () => {
    const { page } = browser;
    await page.focus('#view canvas');
    await page.keyboard.press('5');
    await waitForFaces(page, '5,752');
    // STL and 3MF with the fields' defaults (--solid 1 --scale 100): the shells' doubles round to
    // the same float32 bits in WebAssembly.
    for (const format of ['obj', 'ply', 'glb', 'svg', 'stl', '3mf']) {
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        page.click(`#exports button[data-format="${format}"]`),
      ]);
      assert.equal(download.suggestedFilename(), `q12_t9_p2_o10.g5.${format}`);
      const saved = path.join(scratch, `page.${format}`);
      await download.saveAs(saved);
      // The command the page shows, run as it says, makes the same file.
      const [program, ...args] = (await page.textContent('#command')).split(' ');
      assert.equal(program, 'anygeo-run');
      assert.deepEqual(args.slice(0, 5), [SUB43, '-g', '5', '-o', `q12_t9_p2_o10.g5.${format}`]);
      const cli = path.join(scratch, args[4]);
      args[4] = cli;
      execFileSync(RUN, [...args, '--no-sync'], { cwd: SOURCE, stdio: 'pipe' });
      assert.ok(fs.readFileSync(saved).equals(fs.readFileSync(cli)), `${format}: the page's file is anygeo-run's`);
    }
  });

  test(`${where}: a cut sheet's bytes are anygeo-run's`, async () => {
    const { page } = browser;
    await page.fill('#exports input[name="frame"]', '0.5');
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.click('#exports button[data-format="cut-svg"]'),
    ]);
    assert.equal(download.suggestedFilename(), 'q12_t9_p2_o10.g5.cut.svg');
    const saved = path.join(scratch, 'page.cut.svg');
    await download.saveAs(saved);
    const [program, ...args] = (await page.textContent('#command')).split(' ');
    assert.equal(program, 'anygeo-run');
    const at = args.indexOf('--cut-sheet') + 1;
    assert.equal(args[at], 'q12_t9_p2_o10.g5.cut.svg');
    const cli = path.join(scratch, args[at]);
    args[at] = cli;
    execFileSync(RUN, [...args, '--no-sync'], { cwd: SOURCE, stdio: 'pipe' });
    assert.ok(fs.readFileSync(saved).equals(fs.readFileSync(cli)), "the page's cut sheet is anygeo-run's");
    await page.fill('#exports input[name="frame"]', '');
  });

  test(`${where}: a saved file survives a reload`, async () => {
    const { page } = browser;
    const mark = `# saved ${where} at ${Date.now()}`;
    await page.click('.cm-content');
    await page.keyboard.press('Control+End');
    await page.keyboard.type(`\n${mark}`);
    await page.keyboard.press('Control+s');
    await page.waitForFunction(() => document.getElementById('dirty').hidden, null, { timeout: 10000 });
    await page.reload();
    await ready();
    assert.ok((await page.textContent('.cm-content')).includes(mark), 'the saved text is back after a reload');
  });
}

// A link made on one browser, opened on another with nothing stored: the design as it was shared.
test('a share link opened in a fresh browser runs the same design, to the same export bytes', async () => {
  const { page } = browser;
  await page.goto('about:blank');
  await page.goto(`http://127.0.0.1:${server.address().port}/index.html#open=${encodeURIComponent(SUB43)}`);
  await ready();
  await page.click('.cm-content');
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n# shared, not saved');
  await page.focus('#view canvas');
  await page.keyboard.press('5');
  await waitForFaces(page, '5,752');
  // A parameter moved on its slider: the link carries the value, which the file does not say.
  await page.evaluate(() => {
    const slider = document.querySelector('input[data-param="w1"]');
    slider.value = '0.5';
    slider.dispatchEvent(new Event('input'));
  });
  await page.waitForFunction(() => document.querySelector('#params .changed'));
  await ready();
  const exported = async (p) => {
    const [download] = await Promise.all([p.waitForEvent('download'), p.click('#exports button[data-format="obj"]')]);
    const saved = path.join(scratch, `shared-${Date.now()}.obj`);
    await download.saveAs(saved);
    return fs.readFileSync(saved);
  };
  const original = await exported(page);
  // The view turned by a drag: the link carries its angles.
  const box = await page.locator('#view canvas').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 40, { steps: 5 });
  await page.mouse.up();
  await page.click('#share');
  await page.waitForFunction(() => location.hash.startsWith('#design='));
  const link = page.url();
  assert.ok(link.length < 32768, `${link.length} characters`);
  const { view } = linkDesign(link);
  assert.ok(Number.isFinite(view?.azimuth) && Number.isFinite(view?.elevation), JSON.stringify(view));
  assert.notDeepEqual(view, { azimuth: 0, elevation: 0 });

  const fresh = await openBrowser();
  try {
    await fresh.page.goto(link);
    await fresh.page.waitForFunction(() => document.getElementById('status')?.dataset.state === 'ready', null, {
      timeout: 30000,
    });
    assert.equal(await fresh.page.textContent('#title'), SUB43);
    assert.ok((await fresh.page.textContent('.cm-content')).includes('# shared, not saved'));
    assert.equal(await fresh.page.textContent('#generation-value'), '5');
    assert.ok((await exported(fresh.page)).equals(original), "the link's design exports the same OBJ");
    // Shared again from where it opened: the same angles (the view opened at them).
    await fresh.page.evaluate(() => history.replaceState(null, '', '#'));
    await fresh.page.click('#share');
    await fresh.page.waitForFunction(() => location.hash.startsWith('#design='));
    assert.deepEqual(linkDesign(fresh.page.url()).view, view);
    assert.deepEqual(fresh.errors, []);
  } finally {
    await fresh.close();
  }
});

test('a design too large for a link is refused with a message that offers the file instead', async () => {
  const { page } = browser;
  // Text that does not compress: a link of it would pass 32 kB.
  let noise = '';
  // xorshift32, in 32-bit integers (a multiplying generator passes 2^53 and repeats itself).
  for (let i = 0, x = 2463534242; i < 1500; ++i) {
    let word = '';
    for (let k = 0; k < 40; ++k) {
      x ^= x << 13;
      x ^= x >>> 17;
      x ^= x << 5;
      word += String.fromCharCode(97 + ((x >>> 0) % 26));
    }
    noise += `\n# ${word}`;
  }
  // Share links the design last run: the run of the edit is waited for.
  await page.evaluate(() => {
    window.runsSeen = 0;
    new MutationObserver(() => {
      if (document.getElementById('status').dataset.state === 'running') window.runsSeen += 1;
    }).observe(document.getElementById('status'), { attributes: true });
  });
  await page.click('.cm-content');
  await page.keyboard.press('Control+End');
  await page.keyboard.insertText(noise);
  await page.waitForFunction(() => window.runsSeen > 0, null, { timeout: 30000 });
  await ready();
  const before = page.url();
  await page.click('#share');
  await page.waitForFunction(() => /save the file/.test(document.getElementById('share-status').textContent));
  assert.match(
    await page.textContent('#share-status'),
    /needs a link of \d+ kB, more than the 32 kB .*save the file \(Ctrl\+S\) and send it instead/,
  );
  assert.equal(page.url(), before, 'the address bar keeps the last link that fits');
});

test('a damaged link says so and opens the playground as it is', async () => {
  const { page } = browser;
  await page.goto('about:blank');
  await page.goto(`http://127.0.0.1:${server.address().port}/index.html#design=AAAA-not-deflate`);
  await ready();
  assert.match(await page.textContent('#share-status'), /this link's design could not be opened: the link is damaged/);
});
