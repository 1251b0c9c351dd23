// The page's entry: the editor beside the 3D view, and the loop that keeps them in step. Each edit
// (debounced) runs the shown generation; a newer one cancels the run in progress; the last good
// geometry stays on screen while the text has errors.
import './style.css';
import * as client from './client.js';
import { Editor } from './editor.js';
import { View3D } from './view3d.js';
import { COLOR_MODES, cornerColors } from './colors.js';
import { Params } from './params.js';
import { showNumbers, showOverBudget } from './numbers.js';
import { showFace } from './inspector.js';
import { exportButtons, exportAndDownload } from './exports.js';
import { element } from './dom.js';
import { showFiles, showPanels } from './files.js';
import { showProblems } from './problems.js';
import { showLegend } from './legend.js';

const EDIT_DELAY_MS = 150;
const $ = (id) => document.getElementById(id);

const state = {
  files: [],
  path: null,
  kind: 'rules',
  savedText: '',
  version: null,      // the version the buffer was read or saved at: a save against it detects conflicts
  diskVersion: null,  // the newest version seen on disk: what the watch waits to change
  generation: 4,
  budget: 2000000,
  shown: null,        // the last good mesh, on screen
  colors: null,       // its corners' colours
  fitNext: true,      // the next mesh is of a file just opened: fit the view to it
  hovered: -1,
  pinned: -1,
};

const editor = new Editor($('editor'), { onChange: edited });
const view = new View3D($('view'));
const params = new Params($('params'), { onChange: () => schedule(EDIT_DELAY_MS) });

function setStatus(text, kind) {
  $('status').textContent = text;
  $('status').dataset.state = kind;
}

function notice(text, action, onAction) {
  $('notice').hidden = !text;
  $('notice-text').textContent = text || '';
  $('notice-action').hidden = !action;
  $('notice-action').textContent = action || '';
  $('notice-action').onclick = onAction || null;
}

const dirty = () => editor.text !== state.savedText;
const updateDirty = () => { $('dirty').hidden = !dirty(); };

// What the server runs: the editor's text (saved or not) as the file at `path`.
function request() {
  return { path: state.path, text: editor.text, generation: state.generation, defines: { ...params.defines } };
}

const exporting = { request, colorBy: () => $('color-by').value, commandBox: $('command') };

// --- running -------------------------------------------------------------------------------------

let timer = 0;
function schedule(delay) {
  clearTimeout(timer);
  timer = setTimeout(runNow, delay);
}

function edited() {
  updateDirty();
  schedule(EDIT_DELAY_MS);
}

async function runNow() {
  clearTimeout(timer);
  if (!state.path) return;
  setStatus('running…', 'running');
  let mesh;
  try {
    mesh = await client.run({ ...request(), max_faces: state.budget });
  } catch (error) {
    setStatus(`the run failed: ${error.message}`, 'failed');
    return;
  }
  if (mesh) show(mesh);
}

// Diagnostics in this file go inline; those of imported files to the panel, and onto the line of
// this file that imports them.
function showDiagnostics(report) {
  const all = report?.diagnostics || [];
  const own = [], imported = [], onImportLines = [];
  for (const d of all) {
    if (!d.imported_from?.length) { own.push(d); continue; }
    imported.push(d);
    const here = d.imported_from[d.imported_from.length - 1];
    onImportLines.push({ line: here.line, column: here.column, end_column: here.end_column || here.column,
      severity: d.severity === 'warning' ? 'warning' : 'error',
      message: `in ${d.file}:${d.line}:${d.column}: ${d.message}` });
  }
  editor.showDiagnostics(own, onImportLines);
  showProblems($('problems'), imported, (file, line) => openFile(file, { line }));
  return all.filter((d) => d.severity === 'error').length;
}

function show(mesh) {
  const { header } = mesh;
  const errors = showDiagnostics(header.diagnostics);
  if (!header.ok && !header.over_budget) {
    if (header.error && !errors) {
      setStatus(header.error, 'error');
      return;
    }
    setStatus(`${errors} error${errors === 1 ? '' : 's'}${state.shown ? ': the last good geometry stays' : ''}`, 'error');
    return;
  }
  params.update(header.params || []);
  showPanels($('panels'), header.panels, openPanel);
  $('command').textContent = header.command || '';
  if (header.over_budget) {
    const faces = showOverBudget($('numbers'), header, state.budget);
    state.shown = null;
    view.clear();
    showLegend($('legend'), null);
    overBudget(header, faces);
    setStatus(`generation ${header.generation} is above the face budget`, 'over-budget');
    return;
  }
  $('overlay').hidden = true;
  state.shown = mesh;
  state.hovered = state.pinned = -1;
  const { bytes, legend } = cornerColors($('color-by').value, mesh);
  state.colors = bytes;
  view.setMesh(mesh, bytes, { fit: state.fitNext });
  state.fitNext = false;
  showLegend($('legend'), legend);
  showNumbers($('numbers'), header, mesh.milliseconds);
  inspect(-1);
  setStatus(`generation ${header.generation}: ${header.faces.toLocaleString('en-US')} faces in ${mesh.milliseconds.toFixed(0)} ms`, 'ready');
}

// Above the face budget nothing is drawn: the count, the exports, and the command that makes the
// file without the page.
function overBudget(header, faces) {
  const overlay = $('overlay');
  const count = /^\d+$/.test(faces) ? BigInt(faces).toLocaleString('en-US') : faces;
  overlay.hidden = false;
  overlay.replaceChildren(
    element('p', { textContent: `Generation ${header.generation} would make ${count} faces, more than the face budget of ${state.budget.toLocaleString('en-US')}. Export it instead:` }),
    exportButtons(exporting),
    element('p', { textContent: 'or make it with' }),
    element('code', { textContent: `${header.command} -o ${state.path.replace(/^.*\//, '').replace(/\.[^.]*$/, '')}.dxf` }));
}

function setGeneration(g) {
  if (state.kind === 'facade') return;
  state.generation = g;
  $('generation').value = g;
  $('generation-value').textContent = g;
  runNow();
}

// --- files ---------------------------------------------------------------------------------------

let watching = null;

async function openFile(path, { generation, line } = {}) {
  if (path !== state.path && dirty() && !confirm(`${state.path} has unsaved changes. Leave them?`)) return;
  let file;
  try {
    file = await client.readFile(path);
  } catch (error) {
    setStatus(`cannot open ${path}: ${error.message}`, 'failed');
    return;
  }
  state.path = file.path;
  state.kind = file.path.endsWith('.facade') ? 'facade' : 'rules';
  state.fitNext = true;
  // A facade names its panels' generations itself.
  $('generation').disabled = state.kind === 'facade';
  state.savedText = file.text;
  state.version = state.diskVersion = file.version;
  params.defines = {};
  editor.open(file.text, state.kind);
  $('title').textContent = file.path;
  document.title = `${file.path} · anygeo studio`;
  notice('');
  updateDirty();
  listFiles();
  watch();
  if (line) editor.reveal(line);
  if (generation !== undefined) setGeneration(generation);
  else runNow();
}

const openPanel = (panel) => openFile(panel.file, { generation: panel.generation });

// Ctrl+S: the buffer saved against the version it was read at; when the file changed on disk since,
// the author chooses (the server answers 409).
async function save() {
  if (!state.path) return;
  const text = editor.text;
  let version;
  try {
    version = await client.saveFile(state.path, text, state.version).catch((error) => {
      if (!(error instanceof client.ConflictError)) throw error;
      if (!confirm(`${state.path} changed on disk since it was opened here. Overwrite it with this text?`)) return null;
      return client.saveFile(state.path, text, null);
    });
  } catch (error) {
    setStatus(`saving failed: ${error.message}`, 'failed');
    return;
  }
  if (version === null) {
    notice(`${state.path} changed on disk: not saved`, 'reload from disk', reloadFromDisk);
    return;
  }
  state.version = state.diskVersion = version;
  state.savedText = text;
  notice('');
  updateDirty();
  watch();
}

async function reloadFromDisk() {
  const file = await client.readFile(state.path);
  state.savedText = file.text;
  state.version = state.diskVersion = file.version;
  editor.replace(file.text);
  notice('');
  updateDirty();
  runNow();
}

// Another editor's save reaches the page within the server's 100 ms poll: the buffer follows it
// when it has no edits of its own; otherwise a notice says so and the edits stay.
function watch() {
  watching?.abort();
  const controller = watching = new AbortController();
  const path = state.path;
  (async () => {
    while (!controller.signal.aborted) {
      try {
        const file = await client.watchFile(path, state.diskVersion, controller.signal);
        if (!file || controller.signal.aborted) continue;
        state.diskVersion = file.version;
        if (file.version === state.version) continue;
        if (!dirty()) {
          state.savedText = file.text;
          state.version = file.version;
          editor.replace(file.text);
          updateDirty();
          runNow();
        } else {
          notice(`${path} changed on disk; your unsaved edits are kept (saving will ask)`, 'reload from disk', reloadFromDisk);
        }
      } catch (error) {
        if (controller.signal.aborted) return;
        await new Promise((resolve) => setTimeout(resolve, 1000));
      }
    }
  })();
}

function listFiles() {
  showFiles($('files'), state.files, state.path, { thumbnails: $('thumbnails').checked, onOpen: (path) => openFile(path) });
}

// --- the view's controls -------------------------------------------------------------------------

function inspect(f) {
  state.hovered = f;
  const shown = state.pinned >= 0 ? state.pinned : f;
  view.setHighlight(shown);
  showFace($('inspector'), state.shown, shown, state.pinned >= 0, openPanel);
}

function recolor() {
  if (!state.shown) return;
  const { bytes, legend } = cornerColors($('color-by').value, state.shown, state.colors);
  view.setColors(bytes);
  showLegend($('legend'), legend);
}

function setNight(night) {
  $('night').checked = night;
  view.setStyle({ night });
  document.body.classList.toggle('night', night);
}

function setOutlines(outlines) {
  $('outlines').checked = outlines;
  view.setStyle({ outlines });
}

// The seed's keys, with the view focused: 0-9 the generation, s a DXF; and the page's own.
view.canvas.addEventListener('keydown', (event) => {
  if (event.ctrlKey || event.metaKey || event.altKey) return;
  if (/^[0-9]$/.test(event.key)) setGeneration(Number(event.key));
  else if (event.key === 's') exportAndDownload(exporting, 'dxf');
  else if (event.key === 'f') view.fit();
  else if (event.key === 'e') view.front();
  else if (event.key === 'n') setNight(!$('night').checked);
  else if (event.key === 'o') setOutlines(!$('outlines').checked);
  else return;
  event.preventDefault();
});

// Hover picks once a frame at most; a click (a press without a drag) keeps the face.
let pickFrame = 0, pointer = null, pressed = null;
view.canvas.addEventListener('pointermove', (event) => {
  pointer = [event.offsetX, event.offsetY];
  if (event.buttons || pickFrame || !state.shown) return;
  pickFrame = requestAnimationFrame(() => {
    pickFrame = 0;
    const f = view.pick(...pointer);
    if (f !== state.hovered) inspect(f);
  });
});
view.canvas.addEventListener('pointerdown', (event) => { pressed = [event.offsetX, event.offsetY]; view.canvas.focus(); });
view.canvas.addEventListener('pointerup', (event) => {
  if (!pressed || event.button !== 0 || Math.hypot(event.offsetX - pressed[0], event.offsetY - pressed[1]) > 4) return;
  state.pinned = view.pick(event.offsetX, event.offsetY);
  inspect(state.pinned);
});

for (const mode of COLOR_MODES) $('color-by').append(new Option(mode, mode));
$('color-by').value = 'rule';
$('color-by').addEventListener('change', recolor);
$('generation').addEventListener('input', () => setGeneration(Number($('generation').value)));
$('fit').addEventListener('click', () => view.fit());
$('front').addEventListener('click', () => view.front());
$('night').addEventListener('change', () => setNight($('night').checked));
$('outlines').addEventListener('change', () => setOutlines($('outlines').checked));
$('budget').addEventListener('change', () => {
  const budget = Math.min(Number($('budget').value), Number($('budget').max));
  if (budget > 0) {
    state.budget = $('budget').value = budget;
    runNow();
  }
});
$('save').addEventListener('click', save);
$('thumbnails').addEventListener('change', listFiles);
$('write-back').addEventListener('click', () => editor.change(params.writeBack(editor)));
$('reset-params').addEventListener('click', () => params.reset());
window.addEventListener('keydown', (event) => {
  if ((event.ctrlKey || event.metaKey) && event.key === 's') {
    event.preventDefault();
    save();
  }
});
window.addEventListener('beforeunload', (event) => { if (dirty()) event.preventDefault(); });
$('exports').replaceChildren(exportButtons(exporting));

async function start() {
  let workspace;
  try {
    workspace = await client.workspace();
  } catch (error) {
    setStatus(`the studio does not answer: ${error.message}`, 'failed');
    return;
  }
  state.files = workspace.files || [];
  state.budget = workspace.face_budget || state.budget;
  // The server's budget caps what a page asks for; the page may only ask for less.
  $('budget').value = $('budget').max = state.budget;
  $('files-pane').hidden = !!workspace.open;
  // A folder opens at its shallowest file: a subdivision of the catalog rather than a rule of lib/.
  const depth = (file) => file.path.split('/').length;
  const first = workspace.open || [...state.files].sort((a, b) => depth(a) - depth(b))[0]?.path;
  listFiles();
  if (first) await openFile(first);
  else setStatus(`no rule files in ${workspace.root}`, 'failed');
  view.canvas.focus();
}

start();
