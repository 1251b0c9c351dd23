// The studio's refusals as a hostile page meets them: another site's page cannot write a file or
// run rules through the user's browser, and a page reached through a name that rebinds to
// 127.0.0.1 gets nothing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { SUB43, studioSession } from './harness.mjs';

const session = studioSession({ open: false, browserArgs: ['--host-resolver-rules=MAP rebound.test 127.0.0.1'] });
let file, url, foreign, page;

before(async () => {
  let dir;
  ({ page, url, dir } = await session.ready);
  file = path.join(dir, SUB43);
  // Another site: a page on another port of the same machine.
  foreign = http.createServer((request, response) => {
    response.setHeader('Content-Type', 'text/html');
    response.end('<!doctype html><title>elsewhere</title>');
  });
  await new Promise((resolve) => foreign.listen(0, '127.0.0.1', resolve));
  await page.goto(`http://127.0.0.1:${foreign.address().port}/`);
});

after(() => foreign?.close());

test("another site's page cannot overwrite a rule file", async () => {
  const text = fs.readFileSync(file, 'utf8');
  const outcome = await page.evaluate(async (target) => {
    try {
      const response = await fetch(`${target}/api/file?path=rules/q12_t9_p2_o10.rules`, {
        method: 'PUT', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ text: 'hacked', version: null }),
      });
      return `answered ${response.status}`;
    } catch {
      return 'refused';
    }
  }, url);
  assert.equal(outcome, 'refused');
  // A form-like request needs no preflight: the studio itself must refuse it for its Origin.
  const [response] = await Promise.all([
    page.waitForResponse((r) => r.url().includes('/api/file')),
    page.evaluate((target) => fetch(`${target}/api/file?path=rules/q12_t9_p2_o10.rules`, {
      method: 'POST', mode: 'no-cors', headers: { 'Content-Type': 'text/plain' }, body: '{"text": "hacked", "version": null}',
    }).catch(() => null), url),
  ]);
  assert.ok(response.status() >= 400, `the studio answered ${response.status()}`);
  assert.equal(fs.readFileSync(file, 'utf8'), text);
});

test("another site's page cannot run rules on the studio", async () => {
  const [response] = await Promise.all([
    page.waitForResponse((r) => r.url().includes('/api/run')),
    page.evaluate((target) => fetch(`${target}/api/run`, {
      method: 'POST', mode: 'no-cors', headers: { 'Content-Type': 'text/plain' },
      body: JSON.stringify({ path: 'rules/q12_t9_p2_o10.rules', text: 'rule T <A B C> { face A B C }', generation: 1 }),
    }).catch(() => null), url),
  ]);
  assert.equal(response.status(), 403);
});

test('a page reached through a name that rebinds to 127.0.0.1 is refused', async () => {
  const rebound = url.replace('127.0.0.1', 'rebound.test');
  const response = await page.goto(`${rebound}/api/workspace`);
  assert.equal(response.status(), 403);
  const ownPage = await page.goto(`${url}/api/workspace`);
  assert.equal(ownPage.status(), 200);
});
