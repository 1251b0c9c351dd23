// Builds the static playground into OUT: the studio's page with its client replaced by the
// playground's (client.js: a worker in the page runs the studio's answers in WebAssembly), the
// catalog bundled, a contact sheet of every rule file and a picture of every facade made by
// anygeo-run, and a gallery page. Every file is a classic script, an image or a page, so that the
// folder works from any static host and opened from file:// alike.
//   node playground/build_site.mjs OUT ANYGEO_RUN PLAYGROUND_JS PLAYGROUND_WASM
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, relative, resolve } from 'node:path';

import { buildConfiguratorPage, studioClientPlugin } from '../configurator/build_page.mjs';
import { catalogFiles } from '../js/build_catalog.mjs';

const [out, anygeoRun, moduleScript, moduleWasm] = process.argv.slice(2).map((p) => resolve(p));
const root = resolve(dirname(new URL(import.meta.url).pathname), '..');
const studioWeb = join(root, 'studio/web');
const esbuild = createRequire(join(studioWeb, 'package.json'))('esbuild');

rmSync(out, { recursive: true, force: true });
mkdirSync(join(out, 'pictures'), { recursive: true });

// The page: the studio's modules, with every import of its client.js taking the playground's.
const studioClientTo = studioClientPlugin(studioWeb);
await esbuild.build({
  entryPoints: [join(studioWeb, 'src/main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  logLevel: 'warning',
  outfile: join(out, 'app.js'),
  plugins: [studioClientTo(join(root, 'playground/client.js'))],
});

// The files the worker's workspace holds, and a picture of each.
const catalog = catalogFiles();
const pictures = {};
for (const path of Object.keys(catalog)) {
  const picture = `pictures/${path.replace(/\//g, '_').replace(/\.[^.]+$/, '.png')}`;
  if (path.endsWith('.rules'))
    execFileSync(anygeoRun, [path, '--sheet', '0-4', '--size', '560x140', '--no-sync', '-o', join(out, picture)], {
      cwd: root,
      stdio: 'pipe',
    });
  else if (path.endsWith('.facade'))
    execFileSync(anygeoRun, [path, '--size', '480x320', '--no-sync', '-o', join(out, picture)], {
      cwd: root,
      stdio: 'pipe',
    });
  else continue;
  pictures[path] = picture;
}
writeFileSync(join(out, 'catalog.js'), `globalThis.anygeoCatalog = ${JSON.stringify(catalog)};\n`);
writeFileSync(join(out, 'sheets.js'), `globalThis.anygeoSheets = ${JSON.stringify(pictures)};\n`);
writeFileSync(join(out, 'wasm.js'), `globalThis.anygeoWasm = "${readFileSync(moduleWasm).toString('base64')}";\n`);

const worker = `${readFileSync(moduleScript, 'utf8')}\n${readFileSync(join(root, 'playground/worker.js'), 'utf8')}`;
if (/<\/script/i.test(worker)) throw new Error('the worker script holds </script, which would end its element');

// The configurator's page, design null: as a page (what anygeo-run --html fills) and as a script
// the playground loads when its Configurator button is pressed.
const configurator = await buildConfiguratorPage({
  esbuild,
  studioClientTo,
  worker,
  wasm: readFileSync(moduleWasm),
  catalog,
});
writeFileSync(join(out, 'configurator.html'), configurator);
writeFileSync(join(out, 'configurator.js'), `globalThis.anygeoConfigurator = ${JSON.stringify(configurator)};\n`);
const page = readFileSync(join(studioWeb, 'index.html'), 'utf8')
  .replace('<title>anygeo studio</title>', '<title>anygeo playground</title>')
  .replace('<strong>anygeo studio</strong>', '<strong>anygeo playground</strong> <a href="gallery.html">gallery</a>')
  .replace(
    '<button id="save" title="Ctrl+S">save</button>',
    '<button id="save" title="Ctrl+S">save</button> <button id="share" title="a link that carries this design">share</button> ' +
      '<button id="configurator" title="this design in one HTML file that opens offline, for a client to choose a variant">configurator</button> ' +
      '<span id="share-status"></span>',
  )
  .replace('href="/app.css"', 'href="app.css"')
  .replace(
    '<script type="module" src="/app.js"></script>',
    [
      '<script src="catalog.js"></script>',
      '<script src="sheets.js"></script>',
      '<script src="wasm.js"></script>',
      `<script type="text/plain" id="anygeo-worker">${worker}</script>`,
      '<script src="app.js"></script>',
    ].join('\n'),
  );
if (!page.includes('id="anygeo-worker"') || !page.includes('id="configurator"') || page.includes('src="/'))
  throw new Error('index.html changed: update build_site.mjs');
writeFileSync(join(out, 'index.html'), page);

// The gallery: the catalog's subdivisions and the examples, each a link that opens it.
const escape = (text) => text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;');
const firstLine = (text) => (/^#\s*(.*)$/m.exec(text)?.[1] ?? '').trim();
const shown = Object.keys(pictures).filter((path) => !path.startsWith('rules/lib/'));
const cards = shown.map(
  (path) =>
    `<a class="card" href="index.html#open=${encodeURIComponent(path)}"><img src="${pictures[path]}" alt="" loading="lazy">` +
    `<b>${escape(path)}</b><span>${escape(firstLine(catalog[path]))}</span></a>`,
);
writeFileSync(
  join(out, 'gallery.html'),
  `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>anygeo gallery</title>
<link rel="icon" href="data:,">
<style>
body { font: 14px system-ui, sans-serif; margin: 1.5em; background: #fafafa; }
main { display: grid; grid-template-columns: repeat(auto-fill, minmax(300px, 1fr)); gap: 1em; }
.card { display: flex; flex-direction: column; gap: .3em; padding: .6em; background: #fff; border: 1px solid #ddd;
  border-radius: 6px; color: inherit; text-decoration: none; }
.card:hover { border-color: #888; }
.card img { width: 100%; background: #fff; }
.card span { color: #555; font-size: 12px; }
</style>
</head>
<body>
<h1>anygeo gallery</h1>
<p>The thesis' subdivisions and the examples, drawn by anygeo-run when this site was built (generations 0 to 4; a facade
whole). A click opens one in the <a href="index.html">playground</a>.</p>
<main>
${cards.join('\n')}
</main>
</body>
</html>
`,
);

const size = (file) => readFileSync(join(out, file)).length;
console.log(
  `${relative(process.cwd(), out)}: ${shown.length} designs in the gallery, ${Object.keys(catalog).length} files; ` +
    `app.js ${size('app.js')} bytes, wasm.js ${size('wasm.js')}, index.html ${size('index.html')}, ` +
    `configurator.html ${size('configurator.html')}`,
);
