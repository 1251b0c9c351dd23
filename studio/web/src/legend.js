// The colour legend over the view, as the CLI's pictures draw theirs: a title, then a swatch per
// category or a ramp between its two ends.
import { element } from './dom.js';

export function showLegend(container, legend) {
  container.replaceChildren();
  container.hidden = !legend;
  if (!legend) return;
  container.append(element('div', { className: 'title', textContent: legend.title }));
  if (legend.ramp) {
    container.append(
      element('div', { className: 'ramp', style: `background: linear-gradient(to right, ${legend.ramp.join(', ')})` }),
      element('div', { className: 'ends', textContent: `${legend.entries[0][0]} … ${legend.entries[1][0]}` }),
    );
    return;
  }
  container.append(
    ...legend.entries.map(([label, color]) =>
      element(
        'div',
        { className: 'entry' },
        element('span', { className: 'swatch', style: `background: ${color}` }),
        element('span', { textContent: label }),
      ),
    ),
  );
}
