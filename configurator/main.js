// The one-file configurator: one design (a rule file or a facade, as a link carries it) in the
// studio's 3D view, with the controls a client chooses a variant by (the generation, a slider per
// parameter, the variant of a chance file) and the exports, but no editor. It runs the same
// answers as the playground, in a worker in the page, so its files are anygeo-run's bytes.
import '../studio/web/src/style.css';
import './style.css';
import * as client from './client.js';
import { ViewControls } from '../studio/web/src/view_controls.js';
import { Params } from '../studio/web/src/params.js';
import { exportButtons } from '../studio/web/src/exports.js';
import { element } from '../studio/web/src/dom.js';

const $ = (id) => document.getElementById(id);
// Formats the WebAssembly build writes (DXF and PNG need system libraries it has not): meshes,
// solids to print and a laser's cut sheet, as the playground's.
const FORMATS = ['obj', 'ply', 'glb', 'svg', 'stl', '3mf', 'cut-svg'];
const SLIDER_DELAY_MS = 60;

function setStatus(text, kind) {
  $('status').textContent = text;
  $('status').dataset.state = kind;
}

const state = { design: null, generation: 0, seed: 0, budget: 0, first: true };

const controls = new ViewControls($('view'));
const { view } = controls;

let timer = 0;
const params = new Params($('params'), {
  onChange: () => {
    clearTimeout(timer);
    timer = setTimeout(runNow, SLIDER_DELAY_MS);
  },
});

function request() {
  return {
    path: state.design.path,
    text: state.design.text,
    generation: state.generation,
    seed: state.seed,
    defines: { ...params.defines },
  };
}
const exporting = { request, colorBy: () => controls.colorBy, commandBox: $('command') };

async function runNow() {
  clearTimeout(timer);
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

// Above the budget the last picture stays, and the page says why the generation is not drawn.
function overBudget(header) {
  const faces = /^\d+$/.test(header.predicted_faces)
    ? BigInt(header.predicted_faces).toLocaleString('en-US')
    : header.predicted_faces;
  $('overlay').hidden = false;
  $('overlay').replaceChildren(
    element('p', {
      textContent: `Generation ${header.generation} would make ${faces} faces, more than the ${state.budget.toLocaleString('en-US')} this page draws.`,
    }),
    element('p', { textContent: 'Export it instead:' }),
    exportButtons(exporting, FORMATS),
  );
  setStatus(`generation ${header.generation} is above what this page draws`, 'over-budget');
}

function show(mesh) {
  const { header } = mesh;
  if (!header.ok && !header.over_budget) {
    // The design compiled where it was made: an error here is of the file itself, shown whole.
    setStatus(header.error || header.text || 'the design does not run', 'error');
    return;
  }
  params.update(header.params || []);
  $('seed-control').hidden = !header.chance;
  $('command').textContent = header.command || '';
  if (header.over_budget) return overBudget(header);
  $('overlay').hidden = true;
  controls.show(mesh, { fit: state.first });
  if (state.first && state.design.view) view.setAngles(state.design.view);
  state.first = false;
  setStatus(
    `generation ${header.generation}: ${header.faces.toLocaleString('en-US')} faces in ${mesh.milliseconds.toFixed(0)} ms`,
    'ready',
  );
}

function setGeneration(g) {
  if (state.design.path.endsWith('.facade')) return;
  state.generation = g;
  $('generation').value = g;
  $('generation-value').textContent = g;
  runNow();
}

function setSeed(seed) {
  state.seed = seed;
  $('seed').value = seed;
  runNow();
}

view.canvas.addEventListener('keydown', (event) => {
  if (event.ctrlKey || event.metaKey || event.altKey) return;
  if (/^[0-9]$/.test(event.key)) setGeneration(Number(event.key));
  else if (event.key === 'r' && !$('seed-control').hidden) setSeed(state.seed + 1);
  else if (!controls.key(event.key)) return;
  event.preventDefault();
});
view.canvas.addEventListener('pointerdown', () => view.canvas.focus());

$('generation').addEventListener('input', () => setGeneration(Number($('generation').value)));
$('seed').addEventListener('change', () => {
  const seed = Number($('seed').value);
  setSeed(Number.isSafeInteger(seed) && seed >= 0 ? seed : 0);
});
$('reset-params').addEventListener('click', () => params.reset());
$('exports').replaceChildren(exportButtons(exporting, FORMATS));

async function start() {
  try {
    state.design = client.pageDesign();
  } catch (error) {
    setStatus(`this file carries no design that can be opened: ${error.message}`, 'failed');
    return;
  }
  const { design } = state;
  const name = design.path.replace(/^.*\//, '');
  $('title').textContent = name;
  document.title = `${name} · anygeo configurator`;
  state.generation = design.generation;
  state.seed = Number(design.seed);
  $('seed').value = state.seed;
  params.defines = { ...design.defines };
  $('generation').value = design.generation;
  $('generation').max = Math.max(10, design.generation);
  $('generation-value').textContent = design.generation;
  $('generation-control').hidden = design.path.endsWith('.facade');
  try {
    state.budget = (await client.open(design)).face_budget;
  } catch (error) {
    setStatus(`the configurator cannot start: ${error.message}`, 'failed');
    return;
  }
  await runNow();
  view.canvas.focus();
}

start();
