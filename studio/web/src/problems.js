// Diagnostics of imported files, which the editor cannot underline: each with the chain of imports
// that reached it and a link that opens the file at its line.
import { element } from './dom.js';

const at = (d) => `${d.file}:${d.line}:${d.column}`;

export function showProblems(container, diagnostics, onOpen) {
  container.replaceChildren();
  container.hidden = !diagnostics.length;
  if (!diagnostics.length) return;
  container.append(
    element('h3', { textContent: 'in imported files' }),
    ...diagnostics.map((d) => {
      const link = element('button', { className: 'link', textContent: at(d) });
      link.addEventListener('click', () => onOpen(d.file, d.line));
      return element(
        'div',
        { className: `problem ${d.severity}` },
        link,
        element('span', { textContent: `: ${d.severity}: ${d.message}` }),
        ...(d.imported_from || []).map((from) =>
          element('div', { className: 'chain', textContent: `imported from ${at(from)}` }),
        ),
      );
    }),
  );
}
