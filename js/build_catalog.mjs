// The rule files, facades and meshes of rules/ and examples/ by their path from the repository's
// root: the files compile() resolves the catalog's imports into (the npm package's
// dist/catalog.js, an ES module), and the playground's bundled library (a classic script that
// sets globalThis.NAME, which a page opened from file:// may load).
//   node js/build_catalog.mjs OUT.js [--global NAME]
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

export function catalogFiles() {
  const catalog = {};
  for (const top of ['rules', 'examples'])
    for (const path of filesUnder(join(root, top))) catalog[relative(root, path)] = readFileSync(path, 'utf8');
  return catalog;
}

if (process.argv[1] === new URL(import.meta.url).pathname) {
  const [out, flag, name] = process.argv.slice(2);
  const files = JSON.stringify(catalogFiles(), null, 1);
  writeFileSync(
    out,
    `// Made by js/build_catalog.mjs from rules/ and examples/.\n${
      flag === '--global' ? `globalThis.${name} = ${files};` : `export const catalog = Object.freeze(${files});`
    }\n`,
  );
}
