// The page's whole data path, text in and mesh out: the one module that speaks the studio's protocol
// (docs/studio.md). Everything else in the page calls these functions and never fetches, so that an
// in-browser (WebAssembly) runtime can later replace this module alone.

const MESH_MAGIC = 'AGEO';
const MESH_VERSION = 1;
const ARRAY_TYPES = { f32: Float32Array, u32: Uint32Array, u8: Uint8Array };

export class ConflictError extends Error {}

// A tab's own channel: the server cancels this tab's run in progress when a newer one comes.
const channel = crypto.randomUUID ? crypto.randomUUID() : String(Math.random()).slice(2);

async function failure(response) {
  let message = `${response.status} ${response.statusText}`;
  try {
    message = (await response.json()).error || message;
  } catch {
    /* not JSON: the status says it */
  }
  return new Error(message);
}

async function json(url, options) {
  const response = await fetch(url, options);
  if (!response.ok) throw await failure(response);
  return response.json();
}

const query = (path) => `path=${encodeURIComponent(path)}`;

export const workspace = () => json('/api/workspace');

export const readFile = (path) => json(`/api/file?${query(path)}`);

// Resolves to the new version; a ConflictError when the file changed on disk since `version`
// (a null version overwrites whatever is there).
export async function saveFile(path, text, version) {
  const response = await fetch(`/api/file?${query(path)}`, {
    method: 'PUT',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ text, version }),
  });
  if (response.status === 409) throw new ConflictError((await failure(response)).message);
  if (!response.ok) throw await failure(response);
  return (await response.json()).version;
}

// The file once its version differs from `version`, or null when the server's long poll ran out.
export async function watchFile(path, version, signal) {
  const response = await fetch(`/api/watch?${query(path)}&version=${encodeURIComponent(version)}`, { signal });
  if (response.status === 204) return null;
  if (!response.ok) throw await failure(response);
  return response.json();
}

export const sheetUrl = (path) => `/api/sheet?${query(path)}`;

// The mesh format: "AGEO", version, header bytes, 0, the JSON header, then the arrays at the
// offsets it gives. The arrays are views on the response's buffer, handed to WebGL as they are.
export function decodeMesh(buffer) {
  const words = new DataView(buffer);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (magic !== MESH_MAGIC) throw new Error('the server answered something that is not a mesh');
  if (words.getUint32(4, true) !== MESH_VERSION)
    throw new Error(`mesh format version ${words.getUint32(4, true)} is not 1`);
  const headerBytes = words.getUint32(8, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 16, headerBytes)));
  const arrays = {};
  for (const [name, { type, offset, length }] of Object.entries(header.arrays || {})) {
    arrays[name] = new ARRAY_TYPES[type](buffer, offset, length);
  }
  return { header, arrays };
}

let running = null;
// Numbers this tab's runs: their requests may reach the server out of order, and it keeps the newest.
let sequence = 0;

// Runs `request` ({path, text, generation, defines, max_faces}); resolves to the decoded mesh with the
// round trip's milliseconds, or to null when a newer run superseded it (here or on the server).
export async function run(request) {
  running?.abort();
  const controller = (running = new AbortController());
  const started = performance.now();
  try {
    const response = await fetch('/api/run', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ ...request, channel, sequence: ++sequence }),
      signal: controller.signal,
    });
    if (!response.ok) throw await failure(response);
    const mesh = decodeMesh(await response.arrayBuffer());
    if (mesh.header.cancelled || controller.signal.aborted) return null;
    mesh.milliseconds = performance.now() - started;
    return mesh;
  } catch (error) {
    if (controller.signal.aborted) return null;
    throw error;
  } finally {
    if (running === controller) running = null;
  }
}

// A file of the shown generation made by the CLI's writers: {blob, filename, command}. An OBJ with
// materials comes as a zip of it and its .mtl, one download. `shape`: {solid} for STL and 3MF, or
// {cut_sheet} for a laser's SVG or DXF.
export async function exportFile(request, format, colorBy, shape) {
  const response = await fetch('/api/export', {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ ...request, channel: `${channel}-export`, format, color_by: colorBy, ...shape }),
  });
  if (!response.ok) throw await failure(response);
  const disposition = response.headers.get('Content-Disposition') || '';
  const named = /filename="?([^";]+)"?/.exec(disposition);
  return {
    blob: await response.blob(),
    filename: named ? named[1] : `export.${format}`,
    command: response.headers.get('X-Anygeo-Command') || '',
  };
}
