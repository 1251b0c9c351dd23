// The page's entry: the editor beside the 3D view, and the loop that keeps them in step. Each edit
// (debounced) runs the shown generation; a newer one cancels the run in progress; the last good
// geometry stays on screen while the text has errors.
import './style.css';
import * as client from './client.js';
import { Editor } from './editor.js';
import { FileSession } from './file_session.js';
import { ViewControls } from './view_controls.js';
import { Params } from './params.js';
import { showNumbers, showOverBudget } from './numbers.js';
import { showFace } from './inspector.js';
import { exportButtons, exportAndDownload } from './exports.js';
import { element } from './dom.js';
import { showFiles, markCurrent, showPanels } from './files.js';
import { showProblems } from './problems.js';

const EDIT_DELAY_MS = 150;
const $ = (id) => document.getElementById(id);

const state = {
  files: [],
  generation: 4,
  seed: 0, // --seed: what `random` draws from
  budget: 2000000, // the faces a run may make to be drawn: the page's field
  serverBudget: 2000000, // the studio's --face-budget, which caps live runs
  exportLimit: 10000000, // the studio's --export-limit, which caps the files it makes
  shown: null, // the last good mesh, on screen
  fitNext: true, // the next mesh is of a file just opened: fit the view to it
  anglesNext: null, // and look at it from these angles (a design's)
  hovered: -1,
  pinned: -1,
  // The analysis's names of the file (its last run's, kept while a file being typed has none) and
  // the language's words: the editor's hover and completion.
  symbols: [],
  words: [],
};

const editor = new Editor($('editor'), {
  onChange: edited,
  names: () => ({ symbols: state.symbols, words: state.words, path: file.path || '' }),
});
const controls = new ViewControls($('view'));
const { view } = controls;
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

const updateDirty = () => {
  $('dirty').hidden = !file.dirty;
};
const file = new FileSession(editor, {
  onDiskText: () => runNow(),
  onSavedChange: updateDirty,
  notice,
  status: setStatus,
});

// What the server runs: the editor's text (saved or not) as the file at `path`.
function request() {
  return {
    path: file.path,
    text: editor.text,
    generation: state.generation,
    seed: state.seed,
    defines: { ...params.defines },
  };
}

const exporting = { request, colorBy: () => controls.colorBy, commandBox: $('command') };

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
  if (!file.path) return;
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
  const own = [],
    imported = [],
    onImportLines = [];
  for (const d of all) {
    if (!d.imported_from?.length) {
      // A note (where a name was first declared, say) is marked where it points, as the CLI prints it.
      own.push(d, ...(d.notes || []).filter((note) => note.file === d.file && note.line > 0));
      continue;
    }
    imported.push(d);
    const here = d.imported_from[d.imported_from.length - 1];
    onImportLines.push({
      line: here.line,
      column: here.column,
      end_column: here.end_column || here.column,
      severity: d.severity === 'warning' ? 'warning' : 'error',
      message: `in ${d.file}:${d.line}:${d.column}: ${d.message}`,
    });
  }
  editor.showDiagnostics(own, onImportLines);
  showProblems($('problems'), imported, (file, line) => openFile(file, { line }));
  return all.filter((d) => d.severity === 'error').length;
}

// The first error in words, where it is and what it says, so that it reads without hovering over
// its underline; the others are counted.
function errorStatus(diagnostics, errors) {
  const first = diagnostics.find((d) => d.severity === 'error');
  const others = errors > 1 ? `, and ${errors - 1} more error${errors === 2 ? '' : 's'}` : '';
  const kept = state.shown ? '; the last good geometry stays' : '';
  if (!first) return `${errors} error${errors === 1 ? '' : 's'}${kept}`;
  return `${first.file}:${first.line}:${first.column}: ${first.message}${others}${kept}`;
}

function show(mesh) {
  const { header } = mesh;
  const errors = showDiagnostics(header.diagnostics);
  if (header.symbols?.length) state.symbols = header.symbols;
  if (!header.ok && !header.over_budget) {
    if (header.error && !errors) {
      setStatus(header.error, 'error');
      return;
    }
    setStatus(errorStatus(header.diagnostics.diagnostics, errors), 'error');
    return;
  }
  params.update(header.params || []);
  showPanels($('panels'), header.panels, openPanel);
  $('command').textContent = header.command || '';
  if (header.over_budget) {
    const faces = showOverBudget($('numbers'), header, state.budget);
    state.shown = null;
    controls.clear();
    overBudget(header, faces);
    setStatus(`generation ${header.generation} is above the face budget`, 'over-budget');
    return;
  }
  $('overlay').hidden = true;
  state.shown = mesh;
  state.hovered = state.pinned = -1;
  controls.show(mesh, { fit: state.fitNext });
  if (state.anglesNext) view.setAngles(state.anglesNext);
  state.fitNext = false;
  state.anglesNext = null;
  showNumbers($('numbers'), header, mesh.milliseconds);
  inspect(-1);
  setStatus(
    `generation ${header.generation}: ${header.faces.toLocaleString('en-US')} faces in ${mesh.milliseconds.toFixed(0)} ms`,
    'ready',
  );
}

// Above the face budget nothing is drawn: the count, the exports (as far as the studio's export
// limit lets it make files), and the command that makes the file without the page.
function overBudget(header, faces) {
  const known = /^\d+$/.test(faces);
  const count = known ? BigInt(faces).toLocaleString('en-US') : faces;
  const exportable = known && BigInt(faces) <= BigInt(state.exportLimit);
  const command = `${header.command} -o ${file.path.replace(/^.*\//, '').replace(/\.[^.]*$/, '')}.dxf`;
  $('overlay').hidden = false;
  $('overlay').replaceChildren(
    element('p', {
      textContent: `Generation ${header.generation} would make ${count} faces, more than the face budget of ${state.budget.toLocaleString('en-US')}.`,
    }),
    ...(exportable
      ? [
          element('p', { textContent: 'Export it instead:' }),
          exportButtons(exporting),
          element('p', { textContent: 'or make it with' }),
        ]
      : [
          element('p', {
            textContent: `The studio makes files of up to ${state.exportLimit.toLocaleString('en-US')} faces (--export-limit); make this one with`,
          }),
        ]),
    element('code', { textContent: command }),
  );
}

function setSeed(seed) {
  state.seed = seed;
  $('seed').value = seed;
  runNow();
}

function setGeneration(g) {
  if (file.kind === 'facade') return;
  state.generation = g;
  $('generation').value = g;
  $('generation-value').textContent = g;
  runNow();
}

// --- files ---------------------------------------------------------------------------------------

// `seed`, `defines` and `view` (angles) set the run's (a link that carries a design opens with its own).
async function openFile(path, { generation, line, seed, defines, view: angles } = {}) {
  if (!(await file.open(path))) return;
  state.fitNext = true;
  state.anglesNext = angles ?? null;
  // A facade names its panels' generations itself.
  $('generation').disabled = file.kind === 'facade';
  params.defines = { ...defines };
  if (seed !== undefined) {
    state.seed = seed;
    $('seed').value = seed;
  }
  $('title').textContent = file.path;
  document.title = `${file.path} · anygeo studio`;
  markCurrent($('files'), file.path);
  if (line) editor.reveal(line);
  if (generation !== undefined) setGeneration(generation);
  else runNow();
}

const openPanel = (panel) => openFile(panel.file, { generation: panel.generation });

function listFiles() {
  showFiles($('files'), state.files, { thumbnails: $('thumbnails').checked, onOpen: (path) => openFile(path) });
  markCurrent($('files'), file.path);
}

// --- the view's controls -------------------------------------------------------------------------

function inspect(f) {
  state.hovered = f;
  const shown = state.pinned >= 0 ? state.pinned : f;
  view.setHighlight(shown);
  showFace($('inspector'), state.shown, shown, state.pinned >= 0, openPanel);
}

// The seed's keys, with the view focused: 0-9 the generation, s a DXF; and the page's own.
view.canvas.addEventListener('keydown', (event) => {
  if (event.ctrlKey || event.metaKey || event.altKey) return;
  if (/^[0-9]$/.test(event.key)) setGeneration(Number(event.key));
  else if (event.key === 's') exportAndDownload(exporting, 'dxf');
  else if (event.key === 'r') setSeed(state.seed + 1);
  else if (!controls.key(event.key)) return;
  event.preventDefault();
});

// Hover picks once a frame at most; a click (a press without a drag) keeps the face.
let pickFrame = 0,
  pointer = null,
  pressed = null;
view.canvas.addEventListener('pointermove', (event) => {
  pointer = [event.offsetX, event.offsetY];
  if (event.buttons || pickFrame || !state.shown) return;
  pickFrame = requestAnimationFrame(() => {
    pickFrame = 0;
    const f = view.pick(...pointer);
    if (f !== state.hovered) inspect(f);
  });
});
view.canvas.addEventListener('pointerdown', (event) => {
  pressed = [event.offsetX, event.offsetY];
  view.canvas.focus();
});
view.canvas.addEventListener('pointerup', (event) => {
  if (!pressed || event.button !== 0 || Math.hypot(event.offsetX - pressed[0], event.offsetY - pressed[1]) > 4) return;
  state.pinned = view.pick(event.offsetX, event.offsetY);
  inspect(state.pinned);
});

$('generation').addEventListener('input', () => setGeneration(Number($('generation').value)));
$('seed').addEventListener('change', () => {
  const seed = Number($('seed').value);
  setSeed(Number.isSafeInteger(seed) && seed >= 0 ? seed : 0);
});
$('budget').addEventListener('change', () => {
  const budget = Math.min(Number($('budget').value), Number($('budget').max));
  if (budget > 0) {
    state.budget = $('budget').value = budget;
    runNow();
  }
});
$('save').addEventListener('click', () => file.save());
$('thumbnails').addEventListener('change', listFiles);
$('write-back').addEventListener('click', () => editor.change(params.writeBack(editor)));
$('reset-params').addEventListener('click', () => params.reset());
window.addEventListener('keydown', (event) => {
  if ((event.ctrlKey || event.metaKey) && event.key === 's') {
    event.preventDefault();
    file.save();
  }
});
window.addEventListener('beforeunload', (event) => {
  if (file.dirty) event.preventDefault();
});
$('exports').replaceChildren(exportButtons(exporting));

async function start() {
  let workspace;
  try {
    // The design on screen, for the front ends that pass it on (the playground's links).
    workspace = await client.workspace(() => ({ ...request(), view: view.angles() }));
  } catch (error) {
    setStatus(`the studio does not answer: ${error.message}`, 'failed');
    return;
  }
  state.files = workspace.files || [];
  state.budget = state.serverBudget = workspace.face_budget || state.budget;
  state.exportLimit = workspace.export_limit || state.exportLimit;
  state.words = workspace.words || [];
  // The server's budget caps what a page asks for; the page may only ask for less.
  $('budget').value = $('budget').max = state.budget;
  // A file opened alone hides the list, unless the workspace asks for it (the playground's does).
  $('files-pane').hidden = !!workspace.open && !workspace.show_files;
  // A folder opens at its shallowest file: a subdivision of the catalog rather than a rule of lib/.
  const depth = (file) => file.path.split('/').length;
  const first = workspace.open || [...state.files].sort((a, b) => depth(a) - depth(b))[0]?.path;
  listFiles();
  // A design the workspace brings (the playground's link) opens as it was shared.
  if (first) await openFile(first, workspace.design || {});
  else setStatus(`no rule files in ${workspace.root}`, 'failed');
  view.canvas.focus();
}

start();
