// Downloads of the shown generation made by the CLI's writers, and the `anygeo-run` command that makes
// the same file.
import { exportFile } from './client.js';
import { element } from './dom.js';

const FORMATS = [
  ['OBJ', 'obj'],
  ['PLY', 'ply'],
  ['glTF', 'glb'],
  ['DXF', 'dxf'],
  ['SVG', 'svg'],
  ['PNG', 'png'],
];

// Offers `blob` as a file named `filename`, as a link with `download` does.
export function download(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = element('a', { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// Makes `format` of what is shown (`request()`, coloured by `colorBy()` where the format has colours)
// and downloads it; the command that makes the same file goes to `commandBox`.
export async function exportAndDownload({ request, colorBy, commandBox }, format) {
  commandBox.textContent = `making ${format.toUpperCase()}…`;
  try {
    const { blob, filename, command } = await exportFile(request(), format, colorBy());
    commandBox.textContent = command;
    download(blob, filename);
  } catch (error) {
    commandBox.textContent = `export failed: ${error.message}`;
  }
}

// A button per format (or per format of `only`, where a build writes fewer), for exportAndDownload.
export function exportButtons(shown, only) {
  return element(
    'div',
    { className: 'buttons' },
    ...FORMATS.filter(([, format]) => !only || only.includes(format)).map(([label, format]) => {
      const button = element('button', { textContent: label });
      button.dataset.format = format;
      button.addEventListener('click', () => exportAndDownload(shown, format));
      return button;
    }),
  );
}
