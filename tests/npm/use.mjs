// A user's script over the installed package: it writes the files the test compares with the
// command line's, byte for byte, and checks what needs no command line (errors, counts, arrays).
//   node use.mjs OUT_DIR
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

import * as anygeo from 'anygeo';
import { catalog } from 'anygeo/catalog';
import { toBufferGeometry } from 'anygeo/three';

const out = process.argv[2];
mkdirSync(out, { recursive: true });
let checks = 0;
function check(name, test) {
  test();
  checks += 1;
  console.log(`ok ${name}`);
}

await anygeo.init();
await anygeo.init(); // a second call is the first one's promise

const compileCatalog = (path, options = {}) =>
  anygeo.compile(catalog[path], { name: path, files: catalog, ...options });
// Each case the file anygeo-run writes for `-o NAME`, every file of it (an OBJ's .mtl too).
function save(folder, files) {
  mkdirSync(join(out, folder), { recursive: true });
  for (const [name, bytes] of Object.entries(files)) writeFileSync(join(out, folder, name), bytes);
}

const sub43 = compileCatalog('rules/q12_t9_p2_o10.rules');
for (const format of ['obj', 'ply', 'glb', 'svg'])
  save(`sub43-g6-${format}`, sub43.files(format, 6, { name: `sub43-g6-${format}.${format}` }));
save('chance', compileCatalog('examples/choices/weathered.rules').files('obj', 5, { seed: 7, name: 'chance.obj' }));
save('guarded', compileCatalog('examples/choices/adaptive.rules').files('ply', 5, { name: 'guarded.ply' }));
save('any-polygon', compileCatalog('examples/choices/any_polygon.rules').files('obj', 4, { name: 'any-polygon.obj' }));
const facade = compileCatalog('examples/crown-hall/prototype-1.facade');
save('facade', facade.files('glb', undefined, { name: 'facade.glb' }));
const building = anygeo.readMesh(readFileSync(process.argv[3]), { name: 'building.obj' });
save('mesh-start', sub43.files('obj', 2, { start: building, name: 'mesh-start.obj' }));
save('welded', sub43.files('obj', 5, { weld: 'global', name: 'welded.obj' }));
save(
  'seed-past-2-53',
  compileCatalog('examples/choices/weathered.rules').files('obj', 3, {
    seed: 2n ** 64n - 1n,
    name: 'seed-past-2-53.obj',
  }),
);
writeFileSync(join(out, 'sub43-g7-stats.json'), JSON.stringify(sub43.stats(7)));

check('the program tells its tables', () => {
  assert.equal(sub43.name, 'rules/q12_t9_p2_o10.rules');
  assert.equal(sub43.kind, 'rules');
  assert.deepEqual(sub43.rules, ['Q12', 'T9', 'P2', 'O10']);
  assert.deepEqual(
    sub43.params.map((p) => [p.name, p.value]),
    [
      ['w1', 0.66],
      ['w2', 0.33],
      ['half', 0.5],
    ].map(([n, v]) => [n, Math.fround(v)]),
  );
  assert.equal(facade.kind, 'facade');
  assert.ok(facade.panels.length > 0 && typeof facade.panels[0].faces === 'bigint');
});

check('a run gives the generation as typed arrays, counted as the counts say', () => {
  const mesh = sub43.run(6);
  const [, , , , , , g6] = sub43.count(6);
  assert.ok(mesh.positions instanceof Float32Array && mesh.faceSizes instanceof Uint8Array);
  assert.equal(BigInt(mesh.faceCount), g6.faces);
  assert.equal(mesh.faceCount, 33560);
  assert.equal(mesh.faceCorners.length, Number(g6.corners));
  assert.equal(mesh.positions.length % 3, 0);
  assert.ok(mesh.faceCorners.every((v) => v < mesh.positions.length / 3));
  assert.ok(mesh.rule.every((r) => r < 4) && mesh.generation.every((g) => g <= 6));
  const unwelded = sub43.run(6, { weld: 'none' });
  assert.equal(unwelded.positions.length, 3 * unwelded.faceCorners.length);
});

check('a run into an earlier mesh reuses its memory and gives what a fresh run gives', () => {
  const earlier = sub43.run(5);
  const fresh = sub43.run(4);
  const reused = sub43.run(4, { into: earlier });
  assert.equal(reused.positions.buffer, earlier.positions.buffer);
  assert.equal(reused.faceCorners.buffer, earlier.faceCorners.buffer);
  for (const column of ['positions', 'faceSizes', 'faceCorners', 'rule', 'root', 'material', 'generation'])
    assert.deepEqual(reused[column], fresh[column], column);
  const larger = sub43.run(6, { into: fresh }); // no room: arrays of its own
  assert.notEqual(larger.positions.buffer, fresh.positions.buffer);
  assert.equal(larger.faceCount, 33560);
});

check('a start of no faces runs to a mesh of none', () => {
  const empty = sub43.run(2, { start: { positions: [], faceSizes: [], faceCorners: [] } });
  assert.equal(empty.faceCount, 0);
  assert.equal(empty.positions.length, 0);
});

check('counts past 2^53 are exact BigInts', () => {
  const counts = sub43.count(24);
  assert.equal(counts.length, 25);
  assert.ok(counts[24].faces > 2n ** 53n && counts.every((g) => g.exact));
});

check('a file with errors throws CompileError with the diagnostics, line and column', () => {
  const text = 'rule Tile <A B C D> {\n  face A B nowhere\n}\n';
  assert.throws(
    () => anygeo.compile(text, { name: 'broken.rules' }),
    (e) => {
      assert.ok(e instanceof anygeo.CompileError);
      assert.equal(e.file, 'broken.rules');
      assert.ok(e.errors >= 1 && e.diagnostics.length >= 1);
      const [first] = e.diagnostics;
      assert.equal(first.severity, 'error');
      assert.equal(first.line, 2);
      assert.ok(first.column > 1);
      assert.match(e.message, /^broken\.rules:2:\d+: error: /);
      assert.match(e.message, /\d+ errors? in broken\.rules$/);
      return true;
    },
  );
});

check('an import that is not among the files is a diagnostic at the import', () => {
  assert.throws(
    () => anygeo.compile(catalog['rules/q12_t9_p2_o10.rules'], { name: 'rules/q12_t9_p2_o10.rules' }),
    (e) => e instanceof anygeo.CompileError && e.diagnostics[0].message.includes('lib/q12.rules'),
  );
});

check('a run past maxFaces throws FaceLimitError before any work', () => {
  assert.throws(
    () => sub43.run(12, { maxFaces: 1000 }),
    (e) => e instanceof anygeo.FaceLimitError && e.limit === 1000 && e.faces > 1000n && !e.bound,
  );
  assert.throws(() => sub43.run(12), anygeo.FaceLimitError); // the command line's 10,000,000
});

check('defines set parameters as -D does', () => {
  const thin = compileCatalog('rules/q12_t9_p2_o10.rules', { defines: { w1: 0.5 } });
  assert.equal(thin.params[0].value, 0.5);
  assert.notDeepEqual(thin.run(3).positions, sub43.run(3).positions);
});

check('wrong options are errors that say what is wrong', () => {
  assert.throws(() => sub43.run(3, { weld: 'glue' }), /weld 'glue': expected 'unit', 'global' or 'none'/);
  assert.throws(() => sub43.write('png', 3), RangeError);
  assert.throws(() => sub43.run(3, { seed: -1 }), RangeError);
  assert.throws(
    () => sub43.run(1, { start: { positions: [0, 0, 0, 1, 0, 0], faceSizes: [3], faceCorners: [0, 1, 2] } }),
    /start: face 0 refers to vertex 2, but there are 2/,
  );
  assert.throws(() => anygeo.readMesh('v 0 0 0\nf 1 2 3\n', { name: 'bad.obj' }), /bad\.obj:2/);
});

check('check() verifies the expect blocks', () => {
  const report = sub43.check();
  assert.ok(report.passed > 0 && report.failed === 0);
  assert.ok(report.results.length > 0 && report.results.every((r) => r.passed));
});

check('a disposed program says so', () => {
  const p = compileCatalog('rules/q12_t9_p2_o10.rules');
  p.dispose();
  p.dispose();
  assert.throws(() => p.run(1), /disposed/);
});

check('the three.js helper fans the faces into an indexed geometry', () => {
  const mesh = sub43.run(4);
  const geometry = toBufferGeometry(mesh);
  const triangles = mesh.faceSizes.reduce((n, size) => n + size - 2, 0);
  assert.equal(geometry.index.count, 3 * triangles);
  assert.equal(geometry.getAttribute('position').count, mesh.positions.length / 3);
  assert.equal(geometry.userData.triangleFace.length, triangles);
});

console.log(`${checks} checks passed`);
