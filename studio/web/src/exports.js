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
  ['cut SVG', 'cut-svg'],
  ['cut DXF', 'cut-dxf'],
];
// Formats of solids and of a laser's cut sheets, made with the fields beside the buttons
// (docs/fabrication.md).
const SOLIDS = ['stl', '3mf'];
const CUT_SHEETS = ['cut-svg', 'cut-dxf'];
// The file format a button writes: a cut sheet's is its drawing's.
const fileFormat = (format) => format.replace(/^cut-/, '');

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
export async function exportAndDownload({ request, colorBy, commandBox, solid, cutSheet }, format) {
  commandBox.textContent = `making ${format.toUpperCase()}…`;
  try {
    const shape = SOLIDS.includes(format)
      ? { solid: solid() }
      : CUT_SHEETS.includes(format)
        ? { cut_sheet: cutSheet() }
        : {};
    const { blob, filename, command } = await exportFile(request(), fileFormat(format), colorBy(), shape);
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

// What STL, 3MF and cut sheets are made with: the scale, a thickness in millimetres, a frame width
// (empty: whole faces) and a cut sheet's size, as --scale, --solid, --frame-width and --sheet-size say.
function solidFields() {
  const [scale, scaleLabel] = numberField('scale', 'scale ×', '100', 'every coordinate times this, in millimetres');
  const [thickness, thicknessLabel] = numberField('thickness', 'thick', '1', 'each shell this many millimetres thick');
  const [frame, frameLabel] = numberField('frame', 'frame', '', 'each face a frame this wide around an opening');
  const sheet = element('input', { type: 'text', value: '600x400', size: 7, title: 'a cut sheet, W x H mm' });
  sheet.name = 'sheet';
  const sheetLabel = element('label', { className: 'solid-field', title: sheet.title }, 'sheet ', sheet);
  const frameWidth = () => (frame.value === '' ? null : Number(frame.value));
  const read = () => ({ scale: Number(scale.value) || 1, thickness: Number(thickness.value), frame: frameWidth() });
  const readSheet = () => {
    const [width, height] = sheet.value.split('x').map(Number);
    return { scale: Number(scale.value) || 1, frame: frameWidth(), width, height };
  };
  const fields = element('div', { className: 'solid-fields' }, scaleLabel, thicknessLabel, frameLabel, sheetLabel);
  return { read, readSheet, fields };
}

// A button per format (or per format of `only`, where a build writes fewer), for exportAndDownload;
// with solids, their fields.
export function exportButtons(shown, only) {
  const formats = FORMATS.filter(([, format]) => !only || only.includes(format));
  const shaped = [...SOLIDS, ...CUT_SHEETS];
  const solid = formats.some(([, format]) => shaped.includes(format)) ? solidFields() : null;
  const exporting = { ...shown, solid: () => solid.read(), cutSheet: () => solid.readSheet() };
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
