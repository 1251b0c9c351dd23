// The playground's data path: the studio page's client.js (the one module that speaks the studio's
// protocol) answered by a worker in the page instead of a server. The worker (worker.js, with the
// module's script before it) runs the studio's own answers compiled to WebAssembly, so a run's
// bytes are the mesh format the server sends, decoded by the studio's decodeMesh.
//
// Everything the worker needs comes with the page, so that it also works opened from file://,
// where a page may fetch nothing and start no worker from a file: the worker's script stands in a
// <script type="text/plain" id="anygeo-worker"> and starts from a Blob, the .wasm's bytes are
// inlined as base64 (globalThis.anygeoWasm, from wasm.js), the catalog's files as JSON
// (globalThis.anygeoCatalog, from catalog.js). The user's own files live in localStorage.
import { decodeMesh } from '../studio/web/src/client.js';
import { designFragment, designOf } from './share.js';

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

let compiled = null;
function wasmModule() {
  compiled ??= (() => {
    const text = atob(globalThis.anygeoWasm);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return WebAssembly.compile(bytes);
  })();
  return compiled;
}

const workerUrl = () =>
  URL.createObjectURL(new Blob([document.getElementById('anygeo-worker').textContent], { type: 'text/javascript' }));

// One worker at a time, answering in order. A run that a newer one supersedes is stopped by
// ending its worker (a run in WebAssembly cannot be interrupted from outside); the requests it had
// not answered go to the next one.
let worker = null;
let ready = null;
let nextId = 0;
const pending = new Map(); // id -> { message, resolve, transfer }

function start() {
  worker = new Worker(workerUrl());
  worker.onmessage = ({ data }) => {
    const call = pending.get(data.id);
    if (!call) return;
    pending.delete(data.id);
    call.resolve(data.result);
  };
  const started = worker;
  ready = wasmModule().then(
    (module) =>
      new Promise((resolve) => {
        const id = nextId++;
        pending.set(id, { resolve, message: null });
        started.postMessage({
          id,
          call: 'init',
          module,
          catalog: { ...globalThis.anygeoCatalog, ...ownFiles(), ...shared },
        });
      }),
  );
  return ready;
}

async function ask(call, args = {}) {
  if (!worker) start();
  // A restart while this waited gives a newer worker to wait for.
  for (let waited = ready; ; waited = ready) {
    await waited;
    if (waited === ready) break;
  }
  return new Promise((resolve) => {
    const id = nextId++;
    const message = { id, call, ...args };
    pending.set(id, { resolve, message });
    worker.postMessage(message);
  });
}

// The server's refusals, as the studio's client throws them.
function answered(result) {
  if (result?.error) throw new Error(result.error);
  return result;
}

// The runs in progress answer that they were superseded; the worker's start, that it ended.
function restart() {
  worker.terminate();
  const unanswered = [];
  for (const [id, call] of pending) {
    if (!call.message) call.resolve({ restarted: true });
    else if (call.message.call === 'run') call.resolve({ superseded: true });
    else unanswered.push([id, call]);
  }
  pending.clear();
  start();
  ready.then(() => {
    for (const [id, call] of unanswered) {
      pending.set(id, call);
      worker.postMessage(call.message);
    }
  });
}

// The catalog and the user's files, with the list of them shown beside the file opened: a link's
// #open=PATH (the gallery's), or the design a shared link carries (#design=...), opened with its
// generation, seed and parameters.
export async function workspace() {
  let design = null;
  try {
    design = await designOf(location.hash);
  } catch (error) {
    shareStatus(`this link's design could not be opened: ${error.message}`);
  }
  if (design) shared = { ...design.files, [design.path]: design.text };
  const listing = answered(await ask('workspace'));
  const open = design?.path ?? new URLSearchParams(location.hash.slice(1)).get('open');
  return {
    ...listing,
    open: listing.files.some((f) => f.path === open) ? open : null,
    show_files: true,
    design: design && { generation: design.generation, seed: Number(design.seed), defines: design.defines },
  };
}

export const readFile = async (path) => answered(await ask('read', { path }));

// Saved into the worker's workspace and into localStorage, which a reload reads back.
export async function saveFile(path, text, version) {
  const result = await ask('save', { path, text, version });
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

let running = null;
let lastRequest = null;

// What Share says, beside its button.
function shareStatus(text) {
  const box = document.getElementById('share-status');
  if (box) box.textContent = text;
}

// A link to the design last run: its text, the user's own files beside it (imports the catalog
// does not have), generation, seed and parameters. It goes into the address bar, and to the
// clipboard where the page may write there.
async function share() {
  if (!lastRequest) return;
  const { path, text, generation, seed, defines } = lastRequest;
  const files = Object.fromEntries(Object.entries(ownFiles()).filter(([p]) => p !== path));
  try {
    const fragment = await designFragment({ path, text, generation, seed: String(seed), defines, files });
    history.replaceState(null, '', `#${fragment}`);
    shareStatus(`the link to this design is in the address bar (${Math.ceil(location.href.length / 1024)} kB)`);
    await navigator.clipboard?.writeText(location.href).then(
      () =>
        shareStatus(
          `the link to this design is in the address bar and copied (${Math.ceil(location.href.length / 1024)} kB)`,
        ),
      () => {},
    );
  } catch (error) {
    shareStatus(error.message);
  }
}
document.getElementById('share')?.addEventListener('click', share);

// As the studio's run: the decoded mesh with its milliseconds, or null where a newer run
// superseded it.
export async function run(request) {
  lastRequest = request;
  if (running) {
    running.superseded = true;
    restart();
  }
  const mine = (running = { superseded: false });
  const started = performance.now();
  try {
    const result = answered(await ask('run', { body: JSON.stringify(request) }));
    if (mine.superseded || result.superseded) return null;
    const mesh = decodeMesh(result.mesh);
    if (mesh.header.cancelled) return null;
    mesh.milliseconds = performance.now() - started;
    return mesh;
  } finally {
    if (running === mine) running = null;
  }
}

// As the studio's export: {blob, filename, command}; an OBJ with materials is a zip of it and its .mtl.
export async function exportFile(request, format, colorBy) {
  const result = answered(await ask('export', { body: JSON.stringify({ ...request, format, color_by: colorBy }) }));
  return {
    blob: new Blob([result.files[result.filename]], { type: result.content_type }),
    filename: result.filename,
    command: result.command,
  };
}
