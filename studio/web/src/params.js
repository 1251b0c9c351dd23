// A slider for every `param` of the shown file, acting as `-D NAME=VALUE` does; the values reach the
// file only when the author writes them back into the text (and then saves).
import { element } from './dom.js';

// A slider's value as the text will hold it: no more digits than the slider's resolution shows.
export const formatValue = (v) => String(Number(v.toPrecision(6)));

// `param NAME = VALUE [in MIN .. MAX] [# comment]`: the span of VALUE in the line.
function valueSpan(text, name) {
  const m = new RegExp(`^(\\s*param\\s+${name}\\s*=\\s*)(.*?)(\\s+in\\s+[^#]*?)?\\s*(?:(?:#|//).*)?$`).exec(text);
  return m ? { from: m[1].length, to: m[1].length + m[2].length } : null;
}

export class Params {
  constructor(container, { onChange }) {
    this.container = container;
    this.onChange = onChange;
    this.defines = {};
    this.params = [];
    this.key = '';
  }

  // The run header's params ({name, value, default, min, max, line}); the sliders are rebuilt only
  // when the names or ranges change, so that one being dragged stays under the pointer.
  update(params) {
    const names = new Set(params.map((p) => p.name));
    for (const name of Object.keys(this.defines)) if (!names.has(name)) delete this.defines[name];
    this.params = params;
    const key = JSON.stringify(params.map((p) => [p.name, p.min, p.max, p.default]));
    if (key !== this.key) this.build();
    this.key = key;
    for (const p of params) {
      const { label, slider, output } = this.rows.get(p.name);
      if (document.activeElement !== slider) slider.value = p.value;
      output.textContent = formatValue(p.value);
      label.classList.toggle('changed', p.name in this.defines);
    }
  }

  build() {
    this.container.replaceChildren();
    this.rows = new Map();
    if (!this.params.length) this.container.append(element('p', { className: 'empty', textContent: 'no parameters' }));
    for (const p of this.params) {
      const slider = element('input', {
        type: 'range',
        min: p.min,
        max: p.max,
        step: (p.max - p.min) / 1000 || 'any',
        value: p.value,
      });
      slider.dataset.param = p.name;
      slider.title = `${p.name}: ${formatValue(p.min)} .. ${formatValue(p.max)}${p.range_declared ? '' : ' (the default range)'}, the file says ${formatValue(p.default)}`;
      const output = element('output', { textContent: formatValue(p.value) });
      const label = element(
        'label',
        { className: 'param' },
        element('span', { className: 'name', textContent: p.name }),
        slider,
        output,
      );
      slider.addEventListener('input', () => {
        this.defines[p.name] = Number(slider.value);
        output.textContent = formatValue(Number(slider.value));
        label.classList.add('changed');
        this.onChange();
      });
      this.container.append(label);
      this.rows.set(p.name, { label, slider, output });
    }
  }

  // The file's own values again.
  reset() {
    this.defines = {};
    this.onChange();
  }

  // The edits (CodeMirror changes) that write the sliders' values into the `param` lines of the text
  // held by `editor`; the sliders then act no more (the text says the same).
  writeBack(editor) {
    const changes = [];
    for (const p of this.params) {
      if (!(p.name in this.defines) || !p.line) continue;
      const line = editor.line(p.line);
      const span = valueSpan(line.text, p.name);
      if (span)
        changes.push({
          from: line.from + span.from,
          to: line.from + span.to,
          insert: formatValue(this.defines[p.name]),
        });
    }
    this.defines = {};
    return changes;
  }
}
