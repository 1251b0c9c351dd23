// Eight authors on one studio for a minute (bench/studio_load.mjs: editing, saving, running
// generations 5 to 8, exporting, and meeting another editor's edits on disk): every answer is
// anygeo-run's, a busy studio refuses with a message rather than answer wrong, a save over an edit
// made on disk is a 409, and the studio's resident memory stays within its bound. Latency is the
// benchmark's to print, not this test's to assert.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadStudio, printFigures } from '../../bench/studio_load.mjs';

// The bound: two runs in progress, an answer in flight for each author and the two meshes the
// studio keeps, each of generation 8 of Subdivision 43 (1.1 million faces, about 125 MB in the
// mesh format). Under the sanitizers, AddressSanitizer's shadow and quarantine come on top.
const SANITIZED = process.env.ANYGEO_SANITIZED === '1';
const BOUND_MB = SANITIZED ? 4096 : 1536;
const SECONDS = 60;

test('eight authors for a minute get every answer right, a busy studio refuses rather than answer wrong, and memory stays bounded', async () => {
  const figures = await loadStudio({ seconds: SECONDS, clients: 8 });
  printFigures(figures);
  assert.deepEqual(figures.wrong, []);
  // What was checked: every author got answers, and saves met edits on disk (each author's second
  // edit does, however slow the build).
  assert.ok(figures.answered >= 8, `only ${figures.answered} answers in ${SECONDS} s`);
  assert.ok(figures.conflicts >= 1, `no save met an edit on disk in ${SECONDS} s`);
  assert.ok(figures.rssMaxMb < BOUND_MB, `resident memory reached ${figures.rssMaxMb.toFixed(0)} MB, over ${BOUND_MB}`);
});
