// The numbers of the shown generation, as `anygeo-run --stats` gives them: faces by size, corners,
// allNodes, the seed's min/max of area, perimeter and jaggedness; the predicted faces of the next
// generations; the time taken.
import { sizeName } from './colors.js';
import { element } from './dom.js';

const count = (n) => (typeof n === 'string' ? BigInt(n) : n).toLocaleString('en-US');
const measure = (v) => (typeof v === 'number' ? Number(v.toPrecision(5)).toString() : String(v));
const ms = (s) => `${(s * 1000).toFixed(1)} ms`;

const table = (rows) =>
  element(
    'table',
    {},
    ...rows.map(([label, value, className]) =>
      element(
        'tr',
        {},
        element('td', { textContent: label }),
        element('td', { textContent: value, className: className || '' }),
      ),
    ),
  );

const heading = (text) => element('h3', { textContent: text });

export function showNumbers(container, header, roundTripMs) {
  const generations = header.stats?.generations || [];
  const g = generations.find((s) => s.g === header.generation) || generations[generations.length - 1];
  container.replaceChildren();
  if (!g) {
    // A facade: --stats is for rule files, so the counts are the mesh's own.
    container.append(
      heading(`${header.panels?.length || 0} panels`),
      table([
        ['faces', count(header.faces), 'faces'],
        ['corners', count(header.corners)],
        ['triangles drawn', count(header.triangles)],
      ]),
    );
    timing(container, header, roundTripMs);
    return;
  }
  const rows = [['faces', count(g.faces), 'faces']];
  for (const [size, n] of Object.entries(g.faces_by_size)) rows.push([sizeName(Number(size)), count(n)]);
  rows.push(['corners', count(g.corners)], ['allNodes', count(g.all_nodes)]);
  for (const name of ['area', 'perimeter', 'jaggedness']) {
    rows.push([`${name} min … max`, `${measure(g[name].min)} … ${measure(g[name].max)}`]);
  }
  if (g.non_finite) rows.push(['faces of area 0', count(g.non_finite)]);
  container.append(heading(`generation ${header.generation}`), table(rows));
  if (header.predicted?.length) {
    container.append(
      heading('next generations (predicted)'),
      table(header.predicted.map((p) => [`generation ${p.generation}`, `${count(p.faces)} faces`])),
    );
  }
  timing(container, header, roundTripMs);
}

function timing(container, header, roundTripMs) {
  const s = header.seconds || {};
  container.append(
    heading('time'),
    table([
      ['compile', ms(s.compile || 0)],
      ['run', ms(s.run || 0)],
      ['encode', ms(s.encode || 0)],
      ['round trip', `${roundTripMs.toFixed(1)} ms`],
    ]),
  );
}

// A generation above the face budget: what it would hold, in place of the numbers.
export function showOverBudget(container, header, budget) {
  const faces = header.predicted_faces;
  container.replaceChildren(
    heading(`generation ${header.generation}`),
    table([
      ['faces (predicted)', /^\d+$/.test(faces) ? count(faces) : faces, 'faces'],
      ['face budget', count(budget)],
    ]),
  );
  return faces;
}
