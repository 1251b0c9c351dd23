// Writes dist/catalog.js: the rule files, facades and meshes of rules/ and examples/ by their path
// from the repository's root, the files compile() resolves the catalog's imports into.
//   node js/build_catalog.mjs OUT.js
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';

const root = new URL('..', import.meta.url).pathname;
const kept = /\.(rules|facade|obj)$/;

function* filesUnder(folder) {
  for (const entry of readdirSync(folder, { withFileTypes: true }).sort((a, b) => (a.name < b.name ? -1 : 1))) {
    const path = join(folder, entry.name);
    if (entry.isDirectory()) yield* filesUnder(path);
    else if (kept.test(entry.name)) yield path;
  }
}

const catalog = {};
for (const top of ['rules', 'examples'])
  for (const path of filesUnder(join(root, top))) catalog[relative(root, path)] = readFileSync(path, 'utf8');
writeFileSync(
  process.argv[2],
  `// Made by js/build_catalog.mjs from rules/ and examples/.\nexport const catalog = Object.freeze(${JSON.stringify(catalog, null, 1)});\n`,
);
