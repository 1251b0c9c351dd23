// The workspace's files, each with its contact sheet (generations 0 to 4) as a thumbnail, and a
// facade's panels; a click opens the file.
import { sheetUrl } from './client.js';
import { element } from './dom.js';

// Sheets are made by the server in the slots that live runs use too (two): they load one at a time,
// those in view first, so that the edited file's runs always find a slot free.
const waiting = [];
let loading = false;
const visible = new IntersectionObserver((entries) => {
  for (const { target, isIntersecting } of entries) {
    if (!isIntersecting) continue;
    visible.unobserve(target);
    waiting.push(target);
  }
  loadNext();
});

function loadNext() {
  if (loading || !waiting.length) return;
  const img = waiting.shift();
  if (!img.isConnected) return loadNext();
  loading = true;
  img.onload = img.onerror = () => {
    loading = false;
    loadNext();
  };
  img.src = img.dataset.src;
}

function thumbnail(path) {
  const img = element('img', { alt: '' });
  img.dataset.src = sheetUrl(path);
  visible.observe(img);
  return img;
}

// The list is made once (its sheets load once); markCurrent follows the file opened.
export function showFiles(container, files, { thumbnails, onOpen }) {
  for (const img of container.querySelectorAll('img')) visible.unobserve(img);
  container.replaceChildren(
    ...files.map((file) => {
      const button = element(
        'button',
        { className: 'file', title: file.path },
        ...(thumbnails && file.kind !== 'facade' ? [thumbnail(file.path)] : []),
        element('span', { textContent: file.path }),
      );
      button.dataset.path = file.path;
      button.addEventListener('click', () => onOpen(file.path));
      return button;
    }),
  );
}

export function markCurrent(container, path) {
  for (const button of container.querySelectorAll('button.file'))
    button.classList.toggle('current', button.dataset.path === path);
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
  container.append(
    element('h3', { textContent: 'panels' }),
    ...[...uses.values()].map(({ panel, count }) => {
      const button = element('button', {
        className: 'link',
        textContent: `${panel.file}, generation ${panel.generation} (${count} panel${count === 1 ? '' : 's'})`,
      });
      button.addEventListener('click', () => onOpen(panel));
      return button;
    }),
  );
}
