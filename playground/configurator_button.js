// The playground's Configurator button: the design on screen as one self-contained HTML file (the
// configurator, configurator/), downloaded. The configurator's page comes with the site as
// configurator.js (globalThis.anygeoConfigurator: the page whole but for its design), which the
// playground loads only when asked: it is as large as the rest of the page.
import { designPage } from '../configurator/design_page.js';
import { download } from '../studio/web/src/exports.js';

let loaded = null;
function configuratorPage() {
  loaded ??= new Promise((resolve, reject) => {
    const script = document.createElement('script');
    script.src = 'configurator.js';
    script.onload = () => resolve(globalThis.anygeoConfigurator);
    script.onerror = () => {
      loaded = null;
      reject(new Error('the configurator page (configurator.js) did not load'));
    };
    document.head.append(script);
  });
  return loaded;
}

// Downloads the configurator of `design` ({path, text, generation, seed, defines, files, view}),
// saying what became of it through `status`.
export async function offerConfigurator(design, status) {
  status('making the configurator…');
  try {
    const page = designPage(await configuratorPage(), design);
    const name = `${design.path.replace(/^.*\//, '').replace(/\.[^.]*$/, '')}.html`;
    download(new Blob([page], { type: 'text/html' }), name);
    status(
      `${name}: this design in one file (${Math.ceil(page.length / 1024)} kB) that opens offline with a double-click`,
    );
  } catch (error) {
    status(error.message);
  }
}
