// The page and the files on disk: an error written by another editor appears at its line with the
// CLI's message and goes when it is fixed; imported files' errors are listed with their chain; Ctrl+S
// saves; a change on disk under unsaved edits leaves them and says so.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { SOURCE, SUB43, openStudio, studioSession, waitForFaces } from './harness.mjs';
import { execFileSync } from 'node:child_process';

const RUN = process.env.ANYGEO_RUN || path.join(SOURCE, 'build/anygeo-run');
const session = studioSession();
let dir, file, original, page;

// The CLI's diagnostics of a file, as `anygeo-run FILE --diagnostics json` gives them.
function cliDiagnostics(cwd, relative) {
  try {
    execFileSync(RUN, [relative, '--diagnostics', 'json'], { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (error) {
    return JSON.parse(error.stderr || error.stdout).diagnostics;
  }
  return [];
}

// The editor's error underlines: the 1-based line each is on and the message its tooltip shows.
async function inlineErrors() {
  const ranges = await page.$$('.cm-lintRange-error');
  const found = [];
  for (const range of ranges) {
    const line = await range.evaluate((e) => [...document.querySelectorAll('.cm-line')].indexOf(e.closest('.cm-line')) + 1);
    await range.hover();
    const tooltip = await page.waitForSelector('.cm-tooltip-lint .cm-diagnosticText');
    found.push({ line, message: await tooltip.textContent() });
    await page.mouse.move(5, 5);
  }
  return found;
}

before(async () => {
  ({ page, dir } = await session.ready);
  file = path.join(dir, SUB43);
  original = fs.readFileSync(file, 'utf8');
});

test('a syntax error written into the file on disk appears at its line with the CLI message, and fixing it clears it', async (t) => {
  const written = Date.now();
  fs.writeFileSync(file, original.replace('import T9 from "lib/t9.rules" (w1 = w1, w2 = w2)', 'import T9 from "lib/t9.rules" (w1 = w1, w2 = w2'));
  const [expected] = cliDiagnostics(dir, SUB43);
  assert.ok(expected, 'the CLI finds the error');
  await page.waitForSelector('.cm-lintRange-error', { timeout: 3000 });
  t.diagnostic(`the page showed the error ${Date.now() - written} ms after the file was written`);
  assert.ok(await page.$('.cm-gutter-lint .cm-lint-marker-error'), 'a gutter marker');
  assert.deepEqual(await inlineErrors(), [{ line: expected.line, message: expected.message }]);
  assert.equal(await page.getAttribute('#status', 'data-state'), 'error');
  // The message stands in the status line, where it reads without hovering.
  const status = await page.textContent('#status');
  assert.ok(status.includes(`.rules:${expected.line}:${expected.column}: ${expected.message}`), status);

  fs.writeFileSync(file, original);
  await page.waitForSelector('.cm-lintRange-error', { state: 'detached', timeout: 3000 });
  await page.waitForFunction(() => document.getElementById('status').dataset.state === 'ready');
});

test('an error in an imported file is listed with its import chain and a link that opens the file', async () => {
  const lib = path.join(dir, 'rules/lib/p2.rules');
  const p2 = fs.readFileSync(lib, 'utf8');
  fs.writeFileSync(lib, `${p2}\nrule oops\n`);
  await page.focus('#view canvas');
  await page.keyboard.press('2');
  const item = await page.waitForSelector('#problems .problem');
  const text = await item.textContent();
  assert.match(text, /p2\.rules:\d+:\d+/);
  assert.match(text, /imported from .*q12_t9_p2_o10\.rules:\d+/);
  // Its import line in this file is marked.
  assert.ok(await page.$('.cm-lintRange-error'));
  await page.click('#problems .problem button.link');
  await page.waitForFunction(() => document.getElementById('title').textContent.endsWith('p2.rules'));
  fs.writeFileSync(lib, p2);
});

test('Ctrl+S saves the buffer; a change on disk under unsaved edits keeps them with a notice, and saving then asks', async () => {
  await page.goto(session.url);
  await page.waitForFunction(() => document.getElementById('status').dataset.state === 'ready');
  await page.click('.cm-content');
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n# saved from the page\n');
  assert.equal(await page.isVisible('#dirty'), true);
  await page.keyboard.press('Control+s');
  await page.waitForFunction(() => document.getElementById('dirty').hidden);
  assert.match(fs.readFileSync(file, 'utf8'), /# saved from the page\n/);

  await page.keyboard.type('# not saved\n');
  fs.writeFileSync(file, original);
  await page.waitForSelector('#notice:not([hidden])', { timeout: 3000 });
  assert.match(await page.textContent('.cm-content'), /# not saved/);
  assert.match(await page.textContent('#notice'), /changed on disk/);
  // The save is refused (409) for the version it was read at; the page asks before it overwrites.
  const asked = new Promise((resolve) => page.once('dialog', (dialog) => { resolve(dialog.message()); dialog.accept(); }));
  await page.keyboard.press('Control+s');
  assert.match(await asked, /changed on disk/);
  await page.waitForFunction(() => document.getElementById('dirty').hidden);
  assert.match(fs.readFileSync(file, 'utf8'), /# not saved\n/);
  fs.writeFileSync(file, original);
  await page.waitForFunction(() => !/# not saved/.test(document.querySelector('.cm-content').textContent));
});

test('the generation keys still work after all this', async () => {
  await page.focus('#view canvas');
  await page.keyboard.press('4');
  await waitForFaces(page, '1,028');
});

test('a page with unsaved edits asks before it closes, and one without closes without asking', async () => {
  const { browser, url } = await session.ready;
  const closing = async (edit) => {
    const other = await browser.context.newPage();
    await openStudio(other, url);
    await other.click('.cm-content');
    await other.keyboard.press('End');
    if (edit) await other.keyboard.type(' # unsaved');
    else await other.keyboard.press('ArrowDown');  // the user's touch, without an edit
    let asked = null;
    other.on('dialog', (dialog) => { asked = dialog.type(); dialog.dismiss(); });
    await other.close({ runBeforeUnload: true });
    // A dismissed beforeunload leaves the page open: close it for good.
    await new Promise((resolve) => setTimeout(resolve, 300));
    if (!other.isClosed()) await other.close();
    return asked;
  };
  assert.equal(await closing(true), 'beforeunload');
  assert.equal(await closing(false), null);
});
