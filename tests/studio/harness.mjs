// What every browser test of anygeo-studio needs: a temporary copy of a few rule files, the studio
// serving it on a free port, and a headless chromium with a fresh profile.
import { spawn, execFileSync } from 'node:child_process';
import { before, after } from 'node:test';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export const SOURCE = path.resolve(import.meta.dirname, '../..');
export const SUB43 = 'rules/q12_t9_p2_o10.rules';
export const STUDIO = process.env.ANYGEO_STUDIO || path.join(SOURCE, 'build/studio/anygeo-studio');
const { chromium } = await import(path.join(SOURCE, 'studio/web/node_modules/playwright-core/index.mjs'));

// Subdivision 43 and its rules, and the other files a test names, under a new folder.
export function workspaceCopy(extra = []) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'anygeo-studio-test-'));
  for (const file of [SUB43, 'rules/lib/q12.rules', 'rules/lib/t9.rules', 'rules/lib/p2.rules',
    'rules/lib/o10.rules', ...extra]) {
    fs.mkdirSync(path.dirname(path.join(dir, file)), { recursive: true });
    fs.copyFileSync(path.join(SOURCE, file), path.join(dir, file));
  }
  return dir;
}

// The studio on `target` (a file or folder), once it has printed its URL.
export function startStudio(target, args = []) {
  const child = spawn(STUDIO, [target, '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const url = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`anygeo-studio printed no URL in 10 s:\n${output}`)), 10000);
    const read = (chunk) => {
      output += chunk;
      const m = /http:\/\/[^\s]+/.exec(output);
      if (m) { clearTimeout(timer); resolve(m[0].replace(/\/$/, '')); }
    };
    child.stdout.on('data', read);
    child.stderr.on('data', read);
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`anygeo-studio exited (${code}):\n${output}`)); });
  });
  return {
    url,
    output: () => output,
    stop() { child.kill('SIGTERM'); },
  };
}

export async function openBrowser(extraArgs = []) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'anygeo-studio-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.ANYGEO_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1400, height: 820 },
    acceptDownloads: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader', ...extraArgs],
  });
  const page = context.pages()[0] || await context.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  return {
    context,
    page,
    errors,
    async close() {
      await context.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

// The page loaded and its first run shown.
export async function openStudio(page, url) {
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('status')?.dataset.state === 'ready', null, { timeout: 20000 });
}

// Waits until the numbers panel shows `faces` faces (as the page writes them, "5,752").
export async function waitForFaces(page, faces) {
  await page.waitForFunction((text) => document.querySelector('#numbers .faces')?.textContent === text, faces, { timeout: 20000 });
}

// The view's canvas read back: how many distinct colours, and a checksum of its pixels.
export async function viewColours(page) {
  return page.evaluate(async () => {
    // The view draws on the next animation frame after a change: let two pass.
    for (let i = 0; i < 2; ++i) await new Promise(requestAnimationFrame);
    const canvas = document.querySelector('#view canvas');
    const copy = Object.assign(document.createElement('canvas'), { width: canvas.width, height: canvas.height });
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0);
    const pixels = context.getImageData(0, 0, copy.width, copy.height).data;
    const colours = new Set();
    let checksum = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      const rgb = (pixels[i] << 16) | (pixels[i + 1] << 8) | pixels[i + 2];
      colours.add(rgb);
      checksum = (checksum * 31 + rgb) % 2147483647;
    }
    return { distinct: colours.size, checksum };
  });
}

// The middle of the `index`-th character of `word` on the first line of the editor holding `text`.
export async function pointAt(page, text, word, index = 0) {
  const point = await page.evaluate(({ text, word, index }) => {
    const line = [...document.querySelectorAll('#editor .cm-line')].find((l) => l.textContent.includes(text));
    if (!line) return null;
    let offset = line.textContent.indexOf(text) + text.indexOf(word) + index;
    const walker = document.createTreeWalker(line, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      if (offset < node.length) {
        const range = document.createRange();
        range.setStart(node, offset);
        range.setEnd(node, offset + 1);
        const box = range.getBoundingClientRect();
        return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
      }
      offset -= node.length;
    }
    return null;
  }, { text, word, index });
  if (!point) throw new Error(`no "${word}" in a line of the editor with "${text}"`);
  return point;
}

// What the editor's hover card says over `word` (its second character) on the line holding `text`.
export async function hoverCard(page, text, word) {
  await page.mouse.move(5, 5);
  await page.waitForSelector('.cm-name-card', { state: 'detached' }).catch(() => {});
  const { x, y } = await pointAt(page, text, word, 1);
  await page.mouse.move(x, y);
  const card = await page.waitForSelector('.cm-name-card', { timeout: 5000 });
  return card.textContent();
}

export function python(script, ...args) {
  return execFileSync('/usr/bin/python3', ['-c', script, ...args], { encoding: 'utf8' });
}

// A test file's fixture, made before its first test and removed after its last: a workspace copy
// holding `files` as well, the studio serving `target` in it (Subdivision 43 unless said; with
// `studioArgs`), and a
// browser on the studio's page with the first run shown. `ready` resolves to its fields; a test
// file's own hook awaits it (node 20 starts a file's top-level hooks without awaiting each other).
export function studioSession({ files = [], target = SUB43, studioArgs = [], browserArgs = [], open = true } = {}) {
  const session = {};
  let made, failed;
  session.ready = new Promise((resolve, reject) => { made = resolve; failed = reject; });
  session.ready.catch(() => {});
  before(async () => {
    try {
      session.dir = workspaceCopy(files);
      session.studio = startStudio(path.join(session.dir, target), studioArgs);
      session.url = await session.studio.url;
      session.browser = await openBrowser(browserArgs);
      session.page = session.browser.page;
      if (open) await openStudio(session.page, session.url);
      made(session);
    } catch (error) {
      failed(error);
      throw error;
    }
  });
  after(async () => {
    await session.browser?.close();
    session.studio?.stop();
    if (session.dir) fs.rmSync(session.dir, { recursive: true, force: true });
  });
  return session;
}
