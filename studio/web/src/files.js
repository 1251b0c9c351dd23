// The workspace's files, each with its contact sheet (generations 0 to 4) as a thumbnail, and a
// facade's panels; a click opens the file.
import { sheetUrl } from './client.js';

const element = (tag, props) => Object.assign(document.createElement(tag), props);

export function showFiles(container, files, current, { thumbnails, onOpen }) {
  container.replaceChildren();
  for (const file of files) {
    const button = element('button', { className: `file${file.path === current ? ' current' : ''}`, title: file.path });
    button.dataset.path = file.path;
    if (thumbnails) button.append(element('img', { src: sheetUrl(file.path), loading: 'lazy', alt: '' }));
    button.append(element('span', { textContent: file.path }));
    button.addEventListener('click', () => onOpen(file.path));
    container.append(button);
  }
}

// A facade's panels ({index, file, generation, bounds}): a click opens the subdivision at its generation.
export function showPanels(container, panels, onOpen) {
  container.replaceChildren();
  container.hidden = !panels?.length;
  if (!panels?.length) return;
  container.append(element('h3', { textContent: 'panels' }));
  for (const panel of panels) {
    const button = element('button', { className: 'link', textContent: `${panel.index}: ${panel.file}, generation ${panel.generation}` });
    button.addEventListener('click', () => onOpen(panel));
    container.append(button);
  }
}
