// The playground's core checks in Debian's Firefox ESR, driven through WebDriver BiDi by
// puppeteer-core, served by a static server and from file://: the page loads, a run shows the
// right face count, an error shows its message, an export's bytes are anygeo-run's, and a share
// link opened in a fresh context reproduces the design. Headless Firefox here has no WebGL (it
// exhausts its GL drivers), so the page shows that it cannot draw, and everything else is checked.
//   ANYGEO_SITE=build-site ANYGEO_RUN=build/anygeo-run node --test tests/playground/firefox.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { SOURCE, SUB43 } from '../studio/harness.mjs';
import { serve } from './static_server.mjs';
import { SUB43_G6, sub43G6Ply, writeConfigurator } from '../configurator/write_configurator.mjs';

const SITE = path.resolve(process.env.ANYGEO_SITE || path.join(SOURCE, 'build-site'));
const RUN = path.resolve(process.env.ANYGEO_RUN || path.join(SOURCE, 'build/anygeo-run'));
const FIREFOX = process.env.ANYGEO_FIREFOX || '/usr/bin/firefox-esr';
const { default: puppeteer } = await import(
  path.join(SOURCE, 'studio/web/node_modules/puppeteer-core/lib/esm/puppeteer/puppeteer-core.js')
);

let server, browser, page, scratch;
const errors = [];
before(async () => {
  assert.ok(fs.existsSync(path.join(SITE, 'index.html')), `no playground in ${SITE}: run scripts/site`);
  server = await serve(SITE);
  browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    headless: true,
    protocol: 'webDriverBiDi',
  });
  page = await browser.newPage();
  page.on('pageerror', (error) => errors.push(error.message));
  // Leaving a page with unsaved edits asks first (the studio's beforeunload): the tests leave.
  page.on('dialog', (dialog) => dialog.accept());
  scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'anygeo-playground-firefox-'));
});
after(async () => {
  await browser?.close();
  server?.close();
  if (scratch) fs.rmSync(scratch, { recursive: true, force: true });
});

const ready = (p = page) =>
  p.waitForFunction(() => document.getElementById('status')?.dataset.state === 'ready', { timeout: 30000 });
const facesShown = (p, faces) =>
  p.waitForFunction(
    (text) => document.querySelector('#numbers .faces')?.textContent === text,
    { timeout: 30000 },
    faces,
  );
const text = (p, selector) => p.$eval(selector, (e) => e.textContent);

// The bytes of the download an export's button starts: the Blob the page hands its link, read
// back in the page (downloads are the browser's, not the page's, to observe).
async function exported(p, format) {
  await p.evaluate(() => {
    window.downloaded = null;
    HTMLAnchorElement.prototype.click = function () {
      fetch(this.href)
        .then((r) => r.arrayBuffer())
        .then((b) => (window.downloaded = { name: this.download, bytes: Array.from(new Uint8Array(b)) }));
    };
  });
  await p.click(`#exports button[data-format="${format}"]`);
  await p.waitForFunction(() => window.downloaded, { timeout: 30000 });
  const { name, bytes } = await p.evaluate(() => window.downloaded);
  return { name, bytes: Buffer.from(bytes) };
}

for (const [where, base] of [
  ['from a static server', () => `http://127.0.0.1:${server.address().port}/`],
  ['from file://', () => pathToFileURL(SITE).href + '/'],
]) {
  test(`${where}: the page loads, says it cannot draw, and runs Subdivision 43 to the right face count`, async () => {
    await page.goto('about:blank');
    await page.goto(`${base()}index.html#open=${encodeURIComponent(SUB43)}`);
    await ready();
    assert.equal(await text(page, '#title'), SUB43);
    assert.match(await text(page, '#view'), /no WebGL, so the view cannot draw/);
    await page.focus('#view .no-view');
    await page.keyboard.press('6');
    await facesShown(page, '33,560');
    assert.match(await text(page, '#status'), /^generation 6: 33,560 faces/);
    assert.deepEqual(errors, []);
  });

  test(`${where}: an error shows its message in the status line`, async () => {
    await page.click('.cm-content');
    await page.keyboard.down('Control');
    await page.keyboard.press('End');
    await page.keyboard.up('Control');
    await page.keyboard.type('\nnode x = nowhere');
    await page.waitForFunction(() => document.getElementById('status').dataset.state === 'error', { timeout: 30000 });
    assert.match(await text(page, '#status'), /q12_t9_p2_o10\.rules:\d+:\d+: .+; the last good geometry stays/);
  });

  test(`${where}: an export's bytes are anygeo-run's`, async () => {
    await page.goto('about:blank');
    await page.goto(`${base()}index.html#open=${encodeURIComponent(SUB43)}`);
    await ready();
    await page.focus('#view .no-view');
    await page.keyboard.press('5');
    await facesShown(page, '5,752');
    const { name, bytes } = await exported(page, 'ply');
    assert.equal(name, 'q12_t9_p2_o10.g5.ply');
    const cli = path.join(scratch, name);
    execFileSync(RUN, [SUB43, '-g', '5', '-o', cli, '--no-sync'], { cwd: SOURCE, stdio: 'pipe' });
    assert.ok(bytes.equals(fs.readFileSync(cli)), "the page's PLY is anygeo-run's");
  });

  test(`${where}: a share link opened in a fresh context reproduces the design`, async () => {
    await page.click('.cm-content');
    await page.keyboard.type('# shared from Firefox\n');
    await page.focus('#view .no-view');
    await page.keyboard.press('4');
    await facesShown(page, '1,028');
    await ready();
    const original = await exported(page, 'obj');
    await page.click('#share');
    await page.waitForFunction(() => location.hash.startsWith('#design='), { timeout: 10000 });
    const link = page.url();
    const context = await browser.createBrowserContext();
    try {
      const fresh = await context.newPage();
      await fresh.goto(link);
      await ready(fresh);
      assert.equal(await text(fresh, '#generation-value'), '4');
      assert.ok((await exported(fresh, 'obj')).bytes.equals(original.bytes), "the link's design exports the same OBJ");
    } finally {
      await context.close();
    }
  });
}

test("a configurator written by anygeo-run --html opens from disk and exports anygeo-run's bytes", async () => {
  const file = writeConfigurator({
    run: RUN,
    site: SITE,
    args: SUB43_G6.args,
    out: path.join(scratch, 'sub43.html'),
  });
  await page.goto('about:blank');
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(
    (shown) => new RegExp(shown).test(document.getElementById('status')?.textContent),
    { timeout: 30000 },
    SUB43_G6.shown.source,
  );
  const { name, bytes } = await exported(page, 'ply');
  assert.equal(name, 'q12_t9_p2_o10.g6.ply');
  assert.ok(bytes.equals(sub43G6Ply(RUN, scratch)), "the configurator's PLY is anygeo-run's");
  assert.deepEqual(errors, []);
});
