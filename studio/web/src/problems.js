// Diagnostics of imported files, which the editor cannot underline: each with the chain of imports
// that reached it and a link that opens the file at its line.

const element = (tag, props) => Object.assign(document.createElement(tag), props);
const at = (d) => `${d.file}:${d.line}:${d.column}`;

export function showProblems(container, diagnostics, onOpen) {
  container.replaceChildren();
  container.hidden = !diagnostics.length;
  if (!diagnostics.length) return;
  container.append(element('h3', { textContent: 'in imported files' }));
  for (const d of diagnostics) {
    const item = element('div', { className: `problem ${d.severity}` });
    const link = element('button', { className: 'link', textContent: at(d) });
    link.addEventListener('click', () => onOpen(d.file, d.line));
    item.append(link, element('span', { textContent: `: ${d.severity}: ${d.message}` }));
    for (const from of d.imported_from || []) item.append(element('div', { className: 'chain', textContent: `imported from ${at(from)}` }));
    container.append(item);
  }
}
