// The configurator's data path: the worker that runs the studio's answers in WebAssembly
// (playground/worker.js), over a workspace of the catalog and the design's own files. Everything
// is in the page: the worker's script, the .wasm and the catalog gzipped in base64, the design as
// JSON. The studio's modules that export (exports.js) import this in place of the studio's client.
import { WorkerClient, decodeBase64 } from '../playground/worker_client.js';
import { checkedDesign } from '../playground/share.js';

const element = (id) => document.getElementById(id);

async function gunzipped(base64) {
  const stream = new Blob([decodeBase64(base64)]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

// The design this file was made for (as a link carries one), checked as a link's is: a LinkError
// says what is wrong with it.
export const pageDesign = () => checkedDesign(JSON.parse(element('anygeo-design').textContent));

const catalog = gunzipped(element('anygeo-catalog').textContent).then((bytes) =>
  JSON.parse(new TextDecoder().decode(bytes)),
);
let files = null;

const worker = new WorkerClient({
  wasmBytes: () => gunzipped(element('anygeo-wasm').textContent),
  files: () => files,
});

// The worker started over the catalog and `design`'s files; the studio's workspace answer.
export async function open(design) {
  files = { ...(await catalog), ...design.files, [design.path]: design.text };
  return worker.ask('workspace');
}

export const run = (request) => worker.run(request);
export const exportFile = (request, format, colorBy, shape) => worker.exportFile(request, format, colorBy, shape);
