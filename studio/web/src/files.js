// The workspace's files, each with its contact sheet (generations 0 to 4) as a thumbnail, and a
// facade's panels; a click opens the file.
import { sheetUrl } from './client.js';
import { element } from './dom.js';

export function showFiles(container, files, current, { thumbnails, onOpen }) {
  container.replaceChildren(...files.map((file) => {
    const button = element('button', { className: `file${file.path === current ? ' current' : ''}`, title: file.path },
      ...(thumbnails && file.kind !== 'facade' ? [element('img', { src: sheetUrl(file.path), loading: 'lazy', alt: '' })] : []),
      element('span', { textContent: file.path }));
    button.dataset.path = file.path;
    button.addEventListener('click', () => onOpen(file.path));
    return button;
  }));
}

// A facade's panels ({index, file, generation, bounds}), one line per subdivision and generation
// they use: a click opens the subdivision at that generation.
export function showPanels(container, panels, onOpen) {
  container.replaceChildren();
  container.hidden = !panels?.length;
  if (!panels?.length) return;
  const uses = new Map();
  for (const panel of panels) {
    const key = `${panel.file}\n${panel.generation}`;
    if (!uses.has(key)) uses.set(key, { panel, count: 0 });
    uses.get(key).count += 1;
  }
  container.append(element('h3', { textContent: 'panels' }), ...[...uses.values()].map(({ panel, count }) => {
    const button = element('button', { className: 'link',
      textContent: `${panel.file}, generation ${panel.generation} (${count} panel${count === 1 ? '' : 's'})` });
    button.addEventListener('click', () => onOpen(panel));
    return button;
  }));
}
