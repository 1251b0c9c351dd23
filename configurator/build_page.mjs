// Builds the configurator's page (configurator/index.html with main.js bundled, its style, the
// worker's script, and the .wasm and catalog gzipped in base64, all inline) with its design null:
// what anygeo-run --html and the playground's Configurator button fill with one design
// (design_page.js). The site's build (playground/build_site.mjs) calls it.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

const here = dirname(new URL(import.meta.url).pathname);

// An element's text, refused where it holds what would end the element early.
function inline(tag, text, attributes = '') {
  if (new RegExp(`</${tag}`, 'i').test(text)) throw new Error(`an inlined <${tag}> holds </${tag}`);
  return `<${tag}${attributes}>${text}</${tag}>`;
}

const gzipped = (bytes) => gzipSync(bytes, { level: 9 }).toString('base64');

// `studioClientTo(path)`: the esbuild plugin that gives the studio's modules another client.js.
export async function buildConfiguratorPage({ esbuild, studioClientTo, worker, wasm, catalog }) {
  const built = await esbuild.build({
    entryPoints: [join(here, 'main.js')],
    bundle: true,
    minify: true,
    format: 'iife',
    target: 'es2020',
    logLevel: 'warning',
    write: false,
    outdir: join(here, 'out'),
    plugins: [studioClientTo(join(here, 'client.js'))],
  });
  const output = (extension) => built.outputFiles.find((f) => f.path.endsWith(extension)).text;
  const parts = {
    '<!--anygeo:style-->': inline('style', output('.css')),
    '<!--anygeo:data-->': [
      inline('script', worker, ' type="text/plain" id="anygeo-worker"'),
      inline('script', gzipped(wasm), ' type="text/plain" id="anygeo-wasm"'),
      inline('script', gzipped(Buffer.from(JSON.stringify(catalog))), ' type="text/plain" id="anygeo-catalog"'),
    ].join('\n'),
    '<!--anygeo:script-->': inline('script', output('.js')),
  };
  let page = readFileSync(join(here, 'index.html'), 'utf8');
  for (const [slot, text] of Object.entries(parts)) {
    if (page.split(slot).length !== 2) throw new Error(`configurator/index.html has no one ${slot}`);
    page = page.replace(slot, () => text);
  }
  return page;
}

// Where the studio's modules import their client.js, this plugin gives them `client` instead; the
// modules outside studio/web/src (the playground's, the configurator's) keep the studio's, for its
// mesh decoder.
export function studioClientPlugin(studioWeb) {
  const studioSource = join(studioWeb, 'src');
  const studioClient = join(studioSource, 'client.js');
  return (client) => ({
    name: 'studio-client',
    setup(build) {
      build.onResolve({ filter: /client\.js$/ }, ({ path, resolveDir, importer }) => {
        const target = resolve(resolveDir, path);
        return { path: target === studioClient && dirname(importer) === studioSource ? client : target };
      });
    },
  });
}
