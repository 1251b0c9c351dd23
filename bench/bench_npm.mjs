// The npm package's library (js/, WebAssembly in node) against the native library on one thread,
// Subdivision 43's generation G (default 9), alternating, medians:
//   - statistics: the run time its --stats document reports, program.stats(G) against
//     `anygeo-run -g G -j 1 --stats --format json`;
//   - the mesh as arrays: program.run(G), copied out into JavaScript's typed arrays, against the
//     Python module's run(G, threads=1), the native library's arrays, each timed in its process
//     after one run to warm it (node compiles the module's functions as they are first called);
//     and program.run(G, { into }), into the arrays of the run before, as a view that runs again does.
//   node bench/bench_npm.mjs [repetitions] [generation]   (after scripts/build and scripts/build-wasm)
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

import * as anygeo from '../js/index.js';

const repetitions = Number(process.argv[2] ?? 7);
const generation = Number(process.argv[3] ?? 9);
const path = 'rules/q12_t9_p2_o10.rules';
const root = new URL('..', import.meta.url).pathname;
const median = (values) => {
  const v = [...values].sort((a, b) => a - b);
  return v.length % 2 ? v[(v.length - 1) / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
};
await anygeo.init();
const lib = ['q12', 't9', 'p2', 'o10'].map((rule) => `rules/lib/${rule}.rules`);
const program = anygeo.compile(readFileSync(`${root}/${path}`, 'utf8'), {
  name: path,
  files: Object.fromEntries(lib.map((file) => [file, readFileSync(`${root}/${file}`, 'utf8')])),
});
const python = `
import time
import anygeo
program = anygeo.compile_file("${path}")
program.run(${generation}, threads=1)
start = time.perf_counter()
program.run(${generation}, threads=1)
print(time.perf_counter() - start)
`;
program.run(generation);
program.stats(generation);
const samples = { nativeStats: [], wasmStats: [], nativeArrays: [], wasmArrays: [], wasmArraysReused: [] };
for (let r = 0; r < repetitions; ++r) {
  const cli = execFileSync(
    `${root}/build/anygeo-run`,
    [path, '-g', String(generation), '-j', '1', '--stats', '--format', 'json'],
    {
      cwd: root,
      maxBuffer: 1 << 26,
    },
  );
  samples.nativeStats.push(JSON.parse(cli).summary.seconds);
  samples.wasmStats.push(program.stats(generation).summary.seconds);
  const py = execFileSync('/usr/bin/python3', ['-c', python], {
    cwd: root,
    env: { ...process.env, PYTHONPATH: `${root}/build/python` },
  });
  samples.nativeArrays.push(Number(py));
  let start = performance.now();
  const mesh = program.run(generation);
  samples.wasmArrays.push((performance.now() - start) / 1000);
  start = performance.now();
  program.run(generation, { into: mesh });
  samples.wasmArraysReused.push((performance.now() - start) / 1000);
}
const row = (label, native, wasm) =>
  console.log(
    `${label.padEnd(12)} native ${median(native).toFixed(3)} s   wasm ${median(wasm).toFixed(3)} s   (${(median(wasm) / median(native)).toFixed(2)}x)`,
  );
console.log(`Subdivision 43, generation ${generation}, one thread, medians of ${repetitions}:`);
row('statistics', samples.nativeStats, samples.wasmStats);
row('arrays', samples.nativeArrays, samples.wasmArrays);
row('reused', samples.nativeArrays, samples.wasmArraysReused);
