// The playground's worker: the studio's server, in the page. It runs after the module's script
// (anygeo-playground.js, which defines createAnygeoPlayground) in one Blob, and answers the page's
// client (client.js) one request at a time: the workspace, files, live runs, exports.
/* global createAnygeoPlayground */
'use strict';

const ROOT = '/workspace';
let studio = null;
let files = null;

// The bundled catalog and the user's own files, in the module's in-memory file system.
function put(path, text) {
  const slash = path.lastIndexOf('/');
  if (slash > 0) files.mkdirTree(`${ROOT}/${path.slice(0, slash)}`);
  files.writeFile(`${ROOT}/${path}`, text);
}

// Every answer from the native half is JSON, or a mesh's bytes; a JSON {error, status} is the
// server's refusal, which the page reads as it reads an HTTP error.
const answer = (text) => JSON.parse(text);

const calls = {
  async init({ module, catalog }) {
    const native = await createAnygeoPlayground({
      instantiateWasm(imports, done) {
        WebAssembly.instantiate(module, imports).then((instance) => done(instance, module));
        return {};
      },
      print: (line) => console.log(line),
      printErr: (line) => console.error(line),
    });
    files = native.FS;
    files.mkdir(ROOT);
    for (const [path, text] of Object.entries(catalog)) put(path, text);
    studio = new native.Studio(ROOT);
    return { ok: true };
  },
  workspace: () => answer(studio.workspace()),
  read: ({ path }) => answer(studio.read(path)),
  save: ({ path, text, version }) => answer(studio.save(path, text, version ?? '')),
  run({ body }) {
    const bytes = studio.run(body);
    if (typeof bytes === 'string') return answer(bytes);
    const mesh = bytes.slice().buffer;
    return { mesh, transfer: [mesh] };
  },
  export({ body }) {
    const folder = `/exports`;
    const made = answer(studio.writeExport(body, folder));
    if (made.error) return made;
    made.files = {};
    for (const name of files.readdir(folder)) {
      if (name === '.' || name === '..') continue;
      made.files[name] = files.readFile(`${folder}/${name}`);
      files.unlink(`${folder}/${name}`);
    }
    return made;
  },
};

self.onmessage = async ({ data }) => {
  const { id, call, ...args } = data;
  try {
    const { transfer = [], ...result } = await calls[call](args);
    self.postMessage({ id, result }, transfer);
  } catch (error) {
    self.postMessage({ id, result: { error: String(error?.message ?? error), status: 500 } });
  }
};
