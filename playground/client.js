// The playground's data path: the studio page's client.js (the one module that speaks the studio's
// protocol) answered by a worker in the page instead of a server (worker_client.js). The worker runs
// the studio's own answers compiled to WebAssembly, so a run's bytes are the mesh format the server
// sends, decoded by the studio's decodeMesh.
//
// Everything comes with the page, so that it also works opened from file://: the .wasm's bytes
// inlined as base64 (globalThis.anygeoWasm, from wasm.js), the catalog's files as JSON
// (globalThis.anygeoCatalog, from catalog.js). The user's own files live in localStorage.
import { WorkerClient, answered, decodeBase64, decodeMesh } from './worker_client.js';
import { designFragment, designOf } from './share.js';
import { offerConfigurator } from './configurator_button.js';

export { decodeMesh };

export class ConflictError extends Error {}

const STORAGE_KEY = 'anygeo-playground:files';

// The user's files: what they saved, by path, over the catalog's (an edit to a catalog file is theirs).
function ownFiles() {
  try {
    return JSON.parse(localStorage.getItem(STORAGE_KEY) || '{}');
  } catch {
    return {};
  }
}

function keep(path, text) {
  const files = ownFiles();
  files[path] = text;
  localStorage.setItem(STORAGE_KEY, JSON.stringify(files));
}

// A shared design's files: in the workspace for this visit, not kept unless saved.
let shared = {};

const worker = new WorkerClient({
  wasmBytes: async () => decodeBase64(globalThis.anygeoWasm),
  files: () => ({ ...globalThis.anygeoCatalog, ...ownFiles(), ...shared }),
});
// The module compiles on the browser's threads while the page sets itself up: the worker, which
// needs a link's files first, starts on the first request.
worker.compiled();

// What Share and Configurator say, beside their buttons.
function shareStatus(text) {
  const box = document.getElementById('share-status');
  if (box) box.textContent = text;
}

// The catalog and the user's files, with the list of them shown beside the file opened: a link's
// #open=PATH (the gallery's), or the design a shared link carries (#design=...), opened with its
// generation, seed, parameters and view.
//
// `shown()` gives the design on screen at any moment (the request it runs, with the view's angles),
// which Share and Configurator carry.
export async function workspace(shown) {
  currentRequest = shown;
  let design = null;
  try {
    design = await designOf(location.hash);
  } catch (error) {
    shareStatus(`this link's design could not be opened: ${error.message}`);
  }
  if (design) shared = { ...design.files, [design.path]: design.text };
  const listing = answered(await worker.ask('workspace'));
  const open = design?.path ?? new URLSearchParams(location.hash.slice(1)).get('open');
  return {
    ...listing,
    open: listing.files.some((f) => f.path === open) ? open : null,
    show_files: true,
    design: design && {
      generation: design.generation,
      seed: Number(design.seed),
      defines: design.defines,
      view: design.view,
    },
  };
}

export const readFile = async (path) => answered(await worker.ask('read', { path }));

// Saved into the worker's workspace and into localStorage, which a reload reads back.
export async function saveFile(path, text, version) {
  const result = await worker.ask('save', { path, text, version });
  if (result.status === 409) throw new ConflictError(result.error);
  answered(result);
  keep(path, text);
  return result.version;
}

// Nothing but this page changes the files: the watch lasts until it is given up.
export function watchFile(path, version, signal) {
  return new Promise((resolve, reject) => {
    signal?.addEventListener('abort', () => reject(new DOMException('the watch was given up', 'AbortError')));
  });
}

// The contact sheets of the files' list, made by anygeo when the site was built.
export const sheetUrl = (path) => globalThis.anygeoSheets?.[path] ?? '';

let currentRequest = () => null;

// The design on screen: its text, the user's own files beside it (imports the catalog does not
// have), generation, seed, parameters and the view's angles; null before a file is open.
function currentDesign() {
  const request = currentRequest();
  if (!request?.path) return null;
  const { path, text, generation, seed, defines, view } = request;
  const files = Object.fromEntries(Object.entries(ownFiles()).filter(([p]) => p !== path));
  return { path, text, generation, seed: String(seed), defines, files, ...(view ? { view } : {}) };
}

// A link to the design last run. It goes into the address bar, and to the clipboard where the
// page may write there.
async function share() {
  const design = currentDesign();
  if (!design) return;
  try {
    const fragment = await designFragment(design);
    history.replaceState(null, '', `#${fragment}`);
    const size = () => `${Math.ceil(location.href.length / 1024)} kB`;
    shareStatus(`the link to this design is in the address bar (${size()})`);
    await navigator.clipboard?.writeText(location.href).then(
      () => shareStatus(`the link to this design is in the address bar and copied (${size()})`),
      () => {},
    );
  } catch (error) {
    shareStatus(error.message);
  }
}
document.getElementById('share')?.addEventListener('click', share);
document.getElementById('configurator')?.addEventListener('click', () => {
  const design = currentDesign();
  if (design) offerConfigurator(design, shareStatus);
});

export const run = (request) => worker.run(request);

export const exportFile = (request, format, colorBy, shape) => worker.exportFile(request, format, colorBy, shape);
