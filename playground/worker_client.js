// The page's side of the worker (worker.js) that runs the studio's answers in WebAssembly: one
// worker at a time, answering in order, restarted to stop a run that a newer one supersedes (a run
// in WebAssembly cannot be interrupted from outside). The playground's page and the one-file
// configurator both speak to it through this.
//
// A page opened from file:// may fetch nothing and start no worker from a file: the worker's script
// stands in a <script type="text/plain" id="anygeo-worker"> and starts from a Blob, and the .wasm's
// bytes come from `wasmBytes`, which the page gives.
import { decodeMesh } from '../studio/web/src/client.js';

export { decodeMesh };

export class WorkerClient {
  // `wasmBytes()`: a promise of the module's bytes; `files()`: the workspace's files by path, read
  // at each (re)start.
  constructor({ wasmBytes, files }) {
    this.files = files;
    this.module = null;
    this.wasmBytes = wasmBytes;
    this.worker = null;
    this.ready = null;
    this.nextId = 0;
    this.pending = new Map(); // id -> { message, resolve }
    this.running = null;
  }

  compiled() {
    this.module ??= this.wasmBytes().then((bytes) => WebAssembly.compile(bytes));
    return this.module;
  }

  start() {
    const script = document.getElementById('anygeo-worker').textContent;
    const url = URL.createObjectURL(new Blob([script], { type: 'text/javascript' }));
    const worker = (this.worker = new Worker(url));
    worker.onmessage = ({ data }) => {
      const call = this.pending.get(data.id);
      if (!call) return;
      this.pending.delete(data.id);
      call.resolve(data.result);
    };
    this.ready = this.compiled().then(
      (module) =>
        new Promise((resolve) => {
          const id = this.nextId++;
          this.pending.set(id, { resolve, message: null });
          worker.postMessage({ id, call: 'init', module, catalog: this.files() });
        }),
    );
    // The worker has read its script once it answers.
    this.ready.then(() => URL.revokeObjectURL(url));
    return this.ready;
  }

  async ask(call, args = {}) {
    if (!this.worker) this.start();
    // A restart while this waited gives a newer worker to wait for.
    for (let waited = this.ready; ; waited = this.ready) {
      await waited;
      if (waited === this.ready) break;
    }
    return new Promise((resolve) => {
      const id = this.nextId++;
      const message = { id, call, ...args };
      this.pending.set(id, { resolve, message });
      this.worker.postMessage(message);
    });
  }

  // The runs in progress answer that they were superseded; the worker's start, that it ended; the
  // other requests go to the next worker.
  restart() {
    this.worker.terminate();
    const unanswered = [];
    for (const [id, call] of this.pending) {
      if (!call.message) call.resolve({ restarted: true });
      else if (call.message.call === 'run') call.resolve({ superseded: true });
      else unanswered.push([id, call]);
    }
    this.pending.clear();
    this.start();
    this.ready.then(() => {
      for (const [id, call] of unanswered) {
        this.pending.set(id, call);
        this.worker.postMessage(call.message);
      }
    });
  }

  // As the studio's run: the decoded mesh with its milliseconds, or null where a newer run
  // superseded it.
  async run(request) {
    if (this.running) {
      this.running.superseded = true;
      this.restart();
    }
    const mine = (this.running = { superseded: false });
    const started = performance.now();
    try {
      const result = answered(await this.ask('run', { body: JSON.stringify(request) }));
      if (mine.superseded || result.superseded) return null;
      const mesh = decodeMesh(result.mesh);
      if (mesh.header.cancelled) return null;
      mesh.milliseconds = performance.now() - started;
      return mesh;
    } finally {
      if (this.running === mine) this.running = null;
    }
  }

  // As the studio's export: {blob, filename, command}; an OBJ with materials is a zip of it and its .mtl.
  async exportFile(request, format, colorBy, shape) {
    const body = JSON.stringify({ ...request, format, color_by: colorBy, ...shape });
    const result = answered(await this.ask('export', { body }));
    return {
      blob: new Blob([result.files[result.filename]], { type: result.content_type }),
      filename: result.filename,
      command: result.command,
    };
  }
}

// The server's refusals, as the studio's client throws them.
export function answered(result) {
  if (result?.error) throw new Error(result.error);
  return result;
}

// Base64 text as bytes.
export function decodeBase64(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes;
}
