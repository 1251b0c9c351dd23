// The playground's core checks in WebKit: Debian's WebKitGTK MiniBrowser driven by its
// WebKitWebDriver through selenium-webdriver, in a virtual display (run under xvfb-run: WebKitGTK
// draws to a display even for automation), served by a static server and from file://: the page
// loads, a run shows the right face count, an error shows its message, an export's bytes are
// anygeo-run's, and a share link opened in a new session (which stores nothing) reproduces it.
//   xvfb-run -a node --test tests/playground/webkit.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { SOURCE, SUB43 } from '../studio/harness.mjs';
import { serve } from './static_server.mjs';
import { SUB43_G6, sub43G6Ply, writeConfigurator } from '../configurator/write_configurator.mjs';

const SITE = path.resolve(process.env.ANYGEO_SITE || path.join(SOURCE, 'build-site'));
const RUN = path.resolve(process.env.ANYGEO_RUN || path.join(SOURCE, 'build/anygeo-run'));
const DRIVER = process.env.ANYGEO_WEBKIT_DRIVER || '/usr/bin/WebKitWebDriver';
const MINIBROWSER = process.env.ANYGEO_MINIBROWSER || '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
const { Builder, By, Key } = await import(path.join(SOURCE, 'studio/web/node_modules/selenium-webdriver/index.js'));

const freePort = () =>
  new Promise((resolve) => {
    const probe = net.createServer().listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolve(port));
    });
  });

let server, driverProcess, driverUrl, session, scratch;
// WebKitWebDriver holds one session at a time; each stores nothing past its end.
async function newSession() {
  const s = await new Builder()
    .usingServer(driverUrl)
    .withCapabilities({
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
    })
    .build();
  await s.manage().window().setRect({ width: 1400, height: 900 });
  return s;
}

before(async () => {
  assert.ok(fs.existsSync(path.join(SITE, 'index.html')), `no playground in ${SITE}: run scripts/site`);
  server = await serve(SITE);
  const port = await freePort();
  driverProcess = spawn(DRIVER, [`--port=${port}`], { stdio: 'ignore' });
  driverUrl = `http://127.0.0.1:${port}`;
  for (let i = 0; i < 50; ++i) {
    const up = await fetch(`${driverUrl}/status`).then(
      (r) => r.ok,
      () => false,
    );
    if (up) break;
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  session = await newSession();
  scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'anygeo-playground-webkit-'));
});
after(async () => {
  await session?.quit();
  driverProcess?.kill();
  server?.close();
  if (scratch) fs.rmSync(scratch, { recursive: true, force: true });
});

// Polls `condition` (a function's source, run in the page) until it is true.
async function until(s, condition, what, timeout = 30000) {
  const end = Date.now() + timeout;
  while (!(await s.executeScript(`return (${condition})()`))) {
    if (Date.now() > end) throw new Error(`${what}: not within ${timeout} ms`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}
const ready = (s = session) => until(s, "() => document.getElementById('status')?.dataset.state === 'ready'", 'ready');
const facesShown = (s, faces) =>
  until(s, `() => document.querySelector('#numbers .faces')?.textContent === ${JSON.stringify(faces)}`, faces);
const text = (s, selector) => s.executeScript(`return document.querySelector(${JSON.stringify(selector)}).textContent`);
const press = async (s, key) => (await s.findElement(By.css('#view [tabindex]'))).sendKeys(key);

// The bytes of the download an export's button starts, read back in the page from its Blob.
async function exported(s, format) {
  await s.executeScript(`
    window.downloaded = null;
    HTMLAnchorElement.prototype.click = function () {
      fetch(this.href).then((r) => r.arrayBuffer()).then((b) => {
        let binary = '';
        const bytes = new Uint8Array(b);
        for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
        window.downloaded = { name: this.download, base64: btoa(binary) };
      });
    };`);
  await (await s.findElement(By.css(`#exports button[data-format="${format}"]`))).click();
  await until(s, '() => window.downloaded', `the ${format} download`);
  const { name, base64 } = await s.executeScript('return window.downloaded');
  return { name, bytes: Buffer.from(base64, 'base64') };
}

for (const [where, base] of [
  ['from a static server', () => `http://127.0.0.1:${server.address().port}/`],
  ['from file://', () => pathToFileURL(SITE).href + '/'],
]) {
  test(`${where}: the page loads and runs Subdivision 43 to the right face count`, async () => {
    await session.get(`${base()}index.html#open=${encodeURIComponent(SUB43)}`);
    await session.navigate().refresh();
    await ready();
    assert.equal(await text(session, '#title'), SUB43);
    await press(session, '6');
    await facesShown(session, '33,560');
    assert.match(await text(session, '#status'), /^generation 6: 33,560 faces/);
  });

  test(`${where}: an error shows its message in the status line`, async () => {
    await (await session.findElement(By.css('.cm-content'))).click();
    // Keys to the focused editor (WebKit's driver types nothing into a contenteditable's element).
    await session
      .actions()
      .keyDown(Key.CONTROL)
      .sendKeys(Key.END)
      .keyUp(Key.CONTROL)
      .sendKeys('\nnode x = nowhere')
      .perform();
    await until(session, "() => document.getElementById('status').dataset.state === 'error'", 'the error');
    assert.match(await text(session, '#status'), /q12_t9_p2_o10\.rules:\d+:\d+: .+; the last good geometry stays/);
  });

  test(`${where}: an export's bytes are anygeo-run's, and a share link in a new session gives them again`, async () => {
    await session.get('about:blank');
    await session.get(`${base()}index.html#open=${encodeURIComponent(SUB43)}`);
    await session.navigate().refresh();
    await ready();
    await press(session, '5');
    await facesShown(session, '5,752');
    const { name, bytes } = await exported(session, 'ply');
    assert.equal(name, 'q12_t9_p2_o10.g5.ply');
    const cli = path.join(scratch, name);
    execFileSync(RUN, [SUB43, '-g', '5', '-o', cli, '--no-sync'], { cwd: SOURCE, stdio: 'pipe' });
    assert.ok(bytes.equals(fs.readFileSync(cli)), "the page's PLY is anygeo-run's");

    await (await session.findElement(By.id('share'))).click();
    await until(session, "() => location.hash.startsWith('#design=')", 'the link');
    const link = await session.getCurrentUrl();
    await session.quit();
    session = await newSession();
    await session.get(link);
    await ready();
    assert.equal(await text(session, '#generation-value'), '5');
    assert.ok((await exported(session, 'ply')).bytes.equals(bytes), "the link's design exports the same PLY");
  });
}

test("a configurator written by anygeo-run --html opens from disk and exports anygeo-run's bytes", async () => {
  const file = writeConfigurator({
    run: RUN,
    site: SITE,
    args: SUB43_G6.args,
    out: path.join(scratch, 'sub43.html'),
  });
  await session.get(pathToFileURL(file).href);
  await until(session, `() => ${SUB43_G6.shown}.test(document.getElementById('status')?.textContent)`, 'generation 6');
  const { name, bytes } = await exported(session, 'ply');
  assert.equal(name, 'q12_t9_p2_o10.g6.ply');
  assert.ok(bytes.equals(sub43G6Ply(RUN, scratch)), "the configurator's PLY is anygeo-run's");
});
