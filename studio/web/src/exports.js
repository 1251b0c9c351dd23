// Downloads of the shown generation made by the CLI's writers, and the `anygeo-run` command that makes
// the same file.
import { exportFile } from './client.js';

export const FORMATS = [['OBJ', 'obj'], ['PLY', 'ply'], ['glTF', 'glb'], ['DXF', 'dxf'], ['SVG', 'svg'], ['PNG', 'png']];

export function download(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = Object.assign(document.createElement('a'), { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// Makes `format` of `request` (the shown run) and downloads it; the command is shown in `commandBox`.
export async function exportAndDownload(request, format, colorBy, commandBox) {
  commandBox.textContent = `making ${format.toUpperCase()}…`;
  try {
    const { blob, filename, command } = await exportFile(request, format, colorBy);
    commandBox.textContent = command;
    download(blob, filename);
  } catch (error) {
    commandBox.textContent = `export failed: ${error.message}`;
  }
}

export function showExports(container, { request, colorBy, commandBox }) {
  container.replaceChildren();
  for (const [label, format] of FORMATS) {
    const button = Object.assign(document.createElement('button'), { textContent: label });
    button.dataset.format = format;
    button.addEventListener('click', () => exportAndDownload(request(), format, colorBy(), commandBox));
    container.append(button);
  }
}
