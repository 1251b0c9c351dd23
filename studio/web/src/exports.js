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
  ['STL', 'stl'],
  ['3MF', '3mf'],
];
// Formats of solids, made with the fields beside the buttons (docs/fabrication.md).
const SOLIDS = ['stl', '3mf'];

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
export async function exportAndDownload({ request, colorBy, commandBox, solid }, format) {
  commandBox.textContent = `making ${format.toUpperCase()}…`;
  try {
    const made = SOLIDS.includes(format) ? solid() : undefined;
    const { blob, filename, command } = await exportFile(request(), format, colorBy(), made);
    commandBox.textContent = command;
    download(blob, filename);
  } catch (error) {
    commandBox.textContent = `export failed: ${error.message}`;
  }
}

// A number field of the solid's, labelled; empty where `value` is.
function numberField(name, label, value, title) {
  const input = element('input', { type: 'number', min: '0', step: 'any', value, title });
  input.name = name;
  return [input, element('label', { className: 'solid-field', title }, `${label} `, input)];
}

// What STL and 3MF are made with: the scale, a thickness in millimetres, and a frame width (empty:
// whole faces), as --scale, --solid and --frame-width say.
function solidFields() {
  const [scale, scaleLabel] = numberField('scale', 'scale ×', '100', 'every coordinate times this, in millimetres');
  const [thickness, thicknessLabel] = numberField('thickness', 'thick', '1', 'each shell this many millimetres thick');
  const [frame, frameLabel] = numberField('frame', 'frame', '', 'each face a frame this wide around an opening');
  const read = () => ({
    scale: Number(scale.value) || 1,
    thickness: Number(thickness.value),
    frame: frame.value === '' ? null : Number(frame.value),
  });
  return { read, fields: element('div', { className: 'solid-fields' }, scaleLabel, thicknessLabel, frameLabel) };
}

// A button per format (or per format of `only`, where a build writes fewer), for exportAndDownload;
// with solids, their fields.
export function exportButtons(shown, only) {
  const formats = FORMATS.filter(([, format]) => !only || only.includes(format));
  const solid = formats.some(([, format]) => SOLIDS.includes(format)) ? solidFields() : null;
  const exporting = { ...shown, solid: () => solid.read() };
  return element(
    'div',
    { className: 'buttons' },
    ...formats.map(([label, format]) => {
      const button = element('button', { textContent: label });
      button.dataset.format = format;
      button.addEventListener('click', () => exportAndDownload(exporting, format));
      return button;
    }),
    ...(solid ? [solid.fields] : []),
  );
}
