// What is known of one face: the rule that made it, its generation, the start face it descends
// from, its size, area and jaggedness, and for a facade the panel it belongs to.
import { sizeName } from './colors.js';
import { element } from './dom.js';

const START_FACE = 4294967295;

// A float32 in the fewest digits that read back as the same float, as the CLI writes numbers.
function float32(v) {
  if (!Number.isFinite(v)) return String(v);
  for (let digits = 1; digits < 9; ++digits) {
    const text = Number(v.toPrecision(digits));
    if (Math.fround(text) === v) return String(text);
  }
  return String(Number(v.toPrecision(9)));
}

export function describeFace(mesh, f) {
  const { arrays, header } = mesh;
  const rule = arrays.face_rule[f];
  const facts = [
    [
      'face',
      `${f.toLocaleString('en-US')} (${arrays.face_sizes[f]} corners, ${sizeName(arrays.face_sizes[f]).replace(/s$/, '')})`,
    ],
    ['rule', rule === START_FACE ? 'start shape' : header.rule_names[rule]],
    ['generation', String(arrays.face_generation[f])],
    ['root start face', String(arrays.face_root[f])],
    ['area', float32(arrays.face_area[f])],
    ['jaggedness', float32(arrays.face_jaggedness[f])],
  ];
  const panel = arrays.face_panel ? header.panels?.[arrays.face_panel[f]] : null;
  if (panel) facts.push(['panel', `${panel.index}: ${panel.file}, generation ${panel.generation}`]);
  return { facts, panel };
}

export function showFace(container, mesh, f, pinned, openPanel) {
  container.replaceChildren();
  if (f < 0 || !mesh) {
    container.textContent = 'hover over a face; click to keep it here';
    return;
  }
  const { facts, panel } = describeFace(mesh, f);
  container.append(
    element(
      'dl',
      {},
      ...facts.flatMap(([term, value]) => [
        element('dt', { textContent: term }),
        element('dd', { textContent: value }),
      ]),
    ),
  );
  if (pinned) container.append(element('p', { className: 'hint', textContent: 'kept (click empty space to let go)' }));
  if (panel) {
    const button = element('button', { textContent: `open ${panel.file}` });
    button.addEventListener('click', () => openPanel(panel));
    container.append(button);
  }
}
