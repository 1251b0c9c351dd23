// anygeo in JavaScript: the library compiled to WebAssembly (native.cpp, its native half) in the
// shape a script wants. Options objects with defaults, typed arrays, BigInt counts, and errors
// that are classes: CompileError with the library's diagnostics, FaceLimitError with its figures.
//
//   import * as anygeo from 'anygeo';
//   import { catalog } from 'anygeo/catalog';
//   await anygeo.init();
//   const program = anygeo.compile(catalog['rules/q12_t9_p2_o10.rules'],
//                                  { name: 'rules/q12_t9_p2_o10.rules', files: catalog });
//   const mesh = program.run(6);              // positions, faceSizes, faceCorners, ...
//   const obj = program.write('obj', 6);      // the bytes anygeo-run -o writes
//
// Everything is synchronous once init() has resolved; a run blocks its thread, so a page runs
// large ones in a worker.
import createAnygeoNative from './dist/anygeo-native.mjs';

let native = null;
let loading = null;

async function wasmBytes() {
  const url = new URL('./dist/anygeo-native.wasm', import.meta.url);
  // Node's fetch takes no file: URL.
  if (url.protocol === 'file:' && globalThis.process?.versions?.node) {
    const { readFile } = await import('node:fs/promises');
    return readFile(url);
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`anygeo: ${url} answered ${response.status} ${response.statusText}`);
  return new Uint8Array(await response.arrayBuffer());
}

// Loads the WebAssembly once; later calls return the same promise. `wasmBinary` gives the bytes
// (a page that inlines them, a test), else they are read from beside this file.
export function init({ wasmBinary } = {}) {
  loading ??= (async () => {
    native = await createAnygeoNative({
      wasmBinary: wasmBinary ?? (await wasmBytes()),
      print: (line) => console.log(line),
      printErr: (line) => console.error(line),
    });
  })();
  return loading;
}

function loaded() {
  if (!native) throw new Error('anygeo: call `await anygeo.init()` before using the library');
  return native;
}

// A file that did not compile: `diagnostics` are the library's records (severity, line, column,
// message, notes, the chain of imports), `message` the text anygeo-run prints.
export class CompileError extends Error {
  constructor(document) {
    const tally = `${document.errors} error${document.errors === 1 ? '' : 's'} in ${document.file}`;
    super(`${document.text}${tally}`);
    this.name = 'CompileError';
    this.file = document.file;
    this.errors = document.errors;
    this.diagnostics = document.diagnostics;
  }
}

// A run refused before any work: its last generation would hold more faces than maxFaces.
export class FaceLimitError extends Error {
  constructor(error) {
    super(error.message);
    this.name = 'FaceLimitError';
    this.subject = error.subject;
    this.faces = /^\d+$/.test(error.faces) ? BigInt(error.faces) : error.faces;
    this.limit = error.limit;
    this.bound = error.bound;
    this.expected = error.expected;
  }
}

const errorClasses = { Error, RangeError, FaceLimitError };

// The native half's answer, or its error thrown as the class it names.
function answer(text) {
  const document = JSON.parse(text);
  if (document.error) {
    const { kind, message } = document.error;
    if (kind === 'FaceLimitError') throw new FaceLimitError(document.error);
    throw new (errorClasses[kind] ?? Error)(message);
  }
  return document;
}

// The command line's --max-faces: a run past it is refused before any work (FaceLimitError).
export const defaultMaxFaces = 10_000_000;

// Run options as the native half reads them: the seed as decimal text, since a 64-bit seed is
// past JavaScript's exact numbers.
function runOptions(generations, options = {}) {
  if (!Number.isInteger(generations)) throw new TypeError(`generations: expected an integer, got ${generations}`);
  const { seed = 0, maxFaces = defaultMaxFaces, unmatched, frame, direction, weld, colorBy, night, outlines } = options;
  if (typeof seed !== 'bigint' && !Number.isSafeInteger(seed))
    throw new RangeError(`seed ${seed}: expected a whole number`);
  if (seed < 0 || BigInt(seed) >= 1n << 64n) throw new RangeError(`seed ${seed}: expected 0 to 2^64 - 1`);
  return JSON.stringify({
    generations,
    seed: String(seed),
    maxFaces,
    unmatched,
    frame,
    direction,
    weld,
    colorBy,
    night,
    outlines,
  });
}

// The files a compile reads (imports, a facade's panels and meshes), put in the module's
// in-memory file system for as long as the compile takes.
function withFiles(files, work) {
  const { FS } = loaded();
  const written = [];
  try {
    for (const [path, contents] of Object.entries(files)) {
      const slash = path.lastIndexOf('/');
      if (slash > 0) FS.mkdirTree(`${FS.cwd()}/${path.slice(0, slash)}`);
      FS.writeFile(path, contents);
      written.push(path);
    }
    return work();
  } finally {
    for (const path of written) FS.unlink(path);
  }
}

let nextOutput = 0;

// The files one write makes (an OBJ and its .mtl), read back and removed.
function writtenFiles(write) {
  const { FS } = loaded();
  const folder = `/anygeo-output-${nextOutput++}`;
  FS.mkdir(folder);
  try {
    write(folder);
    const files = {};
    for (const name of FS.readdir(folder)) {
      if (name === '.' || name === '..') continue;
      files[name] = FS.readFile(`${folder}/${name}`);
      FS.unlink(`${folder}/${name}`);
    }
    return files;
  } finally {
    for (const name of FS.readdir(folder)) if (name !== '.' && name !== '..') FS.unlink(`${folder}/${name}`);
    FS.rmdir(folder);
  }
}

// A view of the module's memory copied out, into `into`'s memory where it is an array of the same
// type with room enough.
function copied(view, into) {
  if (!(into instanceof view.constructor) || into.buffer.byteLength < view.byteLength) return view.slice();
  const out = new view.constructor(into.buffer, 0, view.length);
  out.set(view);
  return out;
}

const lifetime = new FinalizationRegistry((compiled) => compiled.delete());

const outputFormats = ['obj', 'ply', 'glb', 'svg'];

// A compiled rule file or facade. Its native half is freed when the program is garbage
// collected, or at once by dispose().
export class Program {
  #compiled;
  #info;

  constructor(compiled, diagnostics) {
    this.#compiled = compiled;
    this.#info = answer(compiled.info());
    // The warnings compiling gave, as CompileError's diagnostics are.
    this.diagnostics = diagnostics;
    lifetime.register(this, compiled, this);
  }

  get #native() {
    if (!this.#compiled) throw new Error('anygeo: this program was disposed');
    return this.#compiled;
  }

  // The file's name, as compiled: what diagnostics, titles and comments name.
  get name() {
    return this.#info.name;
  }
  // 'rules' or 'facade'.
  get kind() {
    return this.#info.kind;
  }
  // By rule index, as a mesh's `rule` numbers them.
  get rules() {
    return this.#info.rules;
  }
  // By material index (0 is '', none); empty where no face names one.
  get materials() {
    return this.#info.materials;
  }
  // Each `param`: name, value as run, default, min, max, range_declared, line. A facade has none.
  get params() {
    return this.#info.params ?? [];
  }
  // A facade's panels: file, generation, faces and corners (BigInt), exact. A rule file has none.
  get panels() {
    return (this.#info.panels ?? []).map((p) => ({ ...p, faces: BigInt(p.faces), corners: BigInt(p.corners) }));
  }
  // A facade's generation: its deepest panel's. A rule file's is what a run asks for.
  get generation() {
    return this.#info.generation;
  }

  // The last generation's faces: welded positions (x, y, z per vertex), each face's size and
  // corners (indices into the positions), and per face its rule, root (start face or panel),
  // material and the generation it was made in. `start` is a mesh of start faces:
  // { positions, faceSizes, faceCorners } as a run returns them. `into` is a mesh an earlier run
  // returned, whose arrays' memory this run reuses where it is large enough: fresh memory is
  // slow to touch (generation 9's 250 MB of arrays took 0.7 s to copy into new arrays, 0.03 s
  // into used ones), so a view that runs again and again hands back its last mesh. That mesh
  // then holds parts of this run's: use the one returned.
  run(generations = this.generation ?? 0, options = {}) {
    const mesh = this.#native.mesh(runOptions(generations, options), options.start ?? null);
    try {
      if (mesh.error()) answer(mesh.error());
      const { into } = options;
      const faceSizes = copied(mesh.faceSizes(), into?.faceSizes);
      return {
        positions: copied(mesh.positions(), into?.positions),
        faceSizes,
        faceCorners: copied(mesh.faceCorners(), into?.faceCorners),
        rule: copied(mesh.rule(), into?.rule),
        root: copied(mesh.root(), into?.root),
        material: copied(mesh.material(), into?.material),
        generation: copied(mesh.generationMade(), into?.generation),
        faceCount: faceSizes.length,
      };
    } finally {
      mesh.delete();
    }
  }

  // Each generation's faces by size, predicted without running: { bySize: { 3: 4n, ... }, faces,
  // corners (BigInt), exact (else upper bounds), expected (the mean over seeds, where chance
  // alone decides) }.
  count(generations, options = {}) {
    return answer(this.#native.counts(runOptions(generations, options))).map((g) => ({
      ...g,
      bySize: Object.fromEntries(Object.entries(g.bySize).map(([size, n]) => [size, BigInt(n)])),
      faces: BigInt(g.faces),
      corners: BigInt(g.corners),
    }));
  }

  // `anygeo-run --stats --format json`'s document: every generation's faces by size, corners,
  // allNodes and the seed's extremes of area, perimeter and jaggedness.
  stats(generations, options = {}) {
    return answer(this.#native.stats(runOptions(generations, options)));
  }

  // `anygeo-run --check --format json`'s document, with `text` as --check prints it.
  check({ seed = 0, maxFaces = defaultMaxFaces } = {}) {
    return answer(this.#native.check(JSON.stringify({ seed: String(seed), maxFaces })));
  }

  // Each rule's bytecode, as --dump lists it.
  disassemble() {
    return answer(this.#native.disassembly()).text;
  }

  // The files anygeo-run writes for `-o NAME`: { NAME: bytes }, and an OBJ's .mtl beside it where
  // faces have materials. `name` defaults to the studio's export name ("x.g6.obj").
  files(format, generations = this.generation ?? 0, options = {}) {
    if (!outputFormats.includes(format))
      throw new RangeError(
        `format '${format}': expected ${outputFormats.join(', ')} (PNG and DXF need system libraries)`,
      );
    const stem = this.name
      .split('/')
      .pop()
      .replace(/\.[^.]*$/, '')
      .replace(/[^A-Za-z0-9_.-]/g, '_');
    const name = options.name ?? (this.kind === 'facade' ? `${stem}.${format}` : `${stem}.g${generations}.${format}`);
    if (name.includes('/') || !name.endsWith(`.${format}`))
      throw new RangeError(`name '${name}': expected a file name ending .${format}, without folders`);
    return writtenFiles((folder) =>
      answer(this.#native.write(runOptions(generations, options), `${folder}/${name}`, options.start ?? null)),
    );
  }

  // The bytes of the one file anygeo-run writes for `-o x.FORMAT`.
  write(format, generations = this.generation ?? 0, options = {}) {
    const name = options.name ?? `anygeo.${format}`;
    return this.files(format, generations, { ...options, name })[name];
  }

  // Frees the native half now; the program cannot be used after.
  dispose() {
    if (!this.#compiled) return;
    lifetime.unregister(this);
    this.#compiled.delete();
    this.#compiled = null;
  }
}

// The faces of an OBJ (n-gons) or a PLY (ascii or binary), by `name`'s extension, as a run's
// `start` takes them: { positions, faceSizes, faceCorners }, each face's corners in order.
// Throws an Error naming the line or element that is wrong.
export function readMesh(contents, { name = 'mesh.obj' } = {}) {
  const mesh = withFiles({ [name]: contents }, () => loaded().readMesh(name));
  try {
    if (mesh.error()) answer(mesh.error());
    return {
      positions: mesh.positions().slice(),
      faceSizes: mesh.faceSizes().slice(),
      faceCorners: mesh.faceCorners().slice(),
    };
  } finally {
    mesh.delete();
  }
}

// Compiles a rule file's text (or a facade's, where `name` ends .facade). `files` maps paths to
// the texts (or bytes, for meshes) of the files it imports, relative to `name`'s folder as on
// disk; `defines` sets parameters as -D does. Throws CompileError.
export function compile(text, { name = 'untitled.rules', files = {}, defines = {} } = {}) {
  const { Compiled } = loaded();
  const compiled = withFiles(files, () => new Compiled(name, text, JSON.stringify(defines)));
  const document = JSON.parse(compiled.diagnostics());
  if (document.error || document.errors) {
    compiled.delete();
    if (document.error) answer(JSON.stringify(document));
    throw new CompileError(document);
  }
  return new Program(compiled, document.diagnostics);
}
