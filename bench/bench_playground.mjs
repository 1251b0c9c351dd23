// The playground (build-site/, in headless Chromium) against the native studio's server for the
// same work: Subdivision 43's text run to generation G (default 7) and its mesh decoded on the page.
// The studio runs on all cores; the playground's worker on one.
// The page's time is its round trip (the worker's run, the copy out of WebAssembly, the transfer
// and the decoding: the numbers panel's "round trip"); the server's is /api/run's answer, whole,
// over a local connection. Medians of N (default 5), alternating; and the page's load to its
// first picture from a local static server.
//   node bench/bench_playground.mjs [repetitions] [generation]   (after scripts/build)
/* global document -- in the functions handed to the page */
import { readFileSync } from 'node:fs';
import path from 'node:path';

import { SOURCE, SUB43, openBrowser, startStudio } from '../tests/studio/harness.mjs';
import { serve } from '../tests/playground/static_server.mjs';

const repetitions = Number(process.argv[2] ?? 5);
const generation = Number(process.argv[3] ?? 7);
const site = path.join(SOURCE, 'build-site');
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];

const server = await serve(site);
const studio = startStudio(SOURCE);
const studioUrl = await studio.url;

const browser = await openBrowser();
const { page } = browser;
const loads = [];
for (let r = 0; r < repetitions; ++r) {
  await page.goto('about:blank');
  const started = Date.now();
  await page.goto(`http://127.0.0.1:${server.address().port}/index.html#open=${encodeURIComponent(SUB43)}`);
  await page.waitForFunction(() => document.getElementById('status')?.dataset.state === 'ready', null, {
    timeout: 30000,
  });
  loads.push(Date.now() - started);
}
const text = readFileSync(path.join(SOURCE, SUB43), 'utf8');
const body = JSON.stringify({ path: SUB43, text, generation, max_faces: 2000000 });
const pageTimes = [];
const serverTimes = [];
for (let r = 0; r < repetitions; ++r) {
  const started = performance.now();
  const response = await fetch(`${studioUrl}/api/run`, {
    method: 'POST',
    body,
    headers: { 'Content-Type': 'application/json' },
  });
  await response.arrayBuffer();
  serverTimes.push(performance.now() - started);
  await page.focus('#view canvas');
  await page.keyboard.press(String(generation - 1));
  await page.waitForFunction(
    (g) => document.getElementById('status').textContent.startsWith(`generation ${g}:`),
    generation - 1,
  );
  await page.keyboard.press(String(generation));
  await page.waitForFunction(
    (g) => document.getElementById('status').textContent.startsWith(`generation ${g}:`),
    generation,
  );
  pageTimes.push(Number(/in (\d+) ms/.exec(await page.textContent('#status'))[1]));
}
console.log(
  `page load to first picture, local static server: ${loads[0]} ms the first time (a fresh profile), ` +
    `${median(loads)} ms the median of ${repetitions} (the browser's cache warm)`,
);
console.log(
  `Subdivision 43 generation ${generation}: page ${median(pageTimes).toFixed(0)} ms, native studio ${median(serverTimes).toFixed(0)} ms ` +
    `(${(median(pageTimes) / median(serverTimes)).toFixed(2)}x)`,
);
await browser.close();
studio.stop();
server.close();
