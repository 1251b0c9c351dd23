// Hover and completion in the editor, from the library's analysis of the file (each run's
// `symbols`, as `anygeo-run --symbols` and the language server have them) and the language's
// words (the workspace's `words`): a name's declaration as written, a parameter's value as run, a
// built-in's meaning; the names in scope at the cursor, the rules after `->`.
import { hoverTooltip } from '@codemirror/view';
import { autocompletion } from '@codemirror/autocomplete';

// "rules/./lib/../q.rules" and "rules/q.rules" are one file.
function normal(path) {
  const parts = [];
  for (const part of path.split('/')) {
    if (part === '..' && parts.length && parts[parts.length - 1] !== '..') parts.pop();
    else if (part !== '.' && part !== '') parts.push(part);
  }
  return parts.join('/');
}

// A place ({line, column, end_column}, 1-based) as document offsets.
function span(doc, { line, column, end_column: end }) {
  if (line < 1 || line > doc.lines) return null;
  const l = doc.line(line);
  return { from: Math.min(l.from + column - 1, l.to), to: Math.min(l.from + end - 1, l.to) };
}

function inFile(place, path) {
  return normal(place.file) === normal(path);
}

// The symbol named at `pos` of this file, and the span that names it there.
function symbolAt(doc, symbols, path, pos) {
  for (const s of symbols)
    for (const place of [s.definition, ...s.uses]) {
      if (!inFile(place, path)) continue;
      const at = span(doc, place);
      if (at && pos >= at.from && pos <= at.to) return { symbol: s, ...at };
    }
  return null;
}

const KIND_WORDS = {
  param: 'parameter',
  rule: 'rule',
  corner: 'corner',
  node: 'node',
  let: 'scalar',
  loop: 'loop variable',
};

function card(code, line) {
  const box = document.createElement('div');
  box.className = 'cm-name-card';
  const pre = document.createElement('pre');
  pre.textContent = code;
  const text = document.createElement('div');
  text.textContent = line;
  box.append(pre, text);
  return { dom: box };
}

function described(s, path) {
  const from = inFile(s.definition, path) ? '' : `, from ${s.definition.file.split('/').pop()}`;
  const uses = s.uses.length === 0 ? 'never used' : s.uses.length === 1 ? 'used once' : `used ${s.uses.length} times`;
  return `${KIND_WORDS[s.kind]} ${s.name}${from}, line ${s.definition.line}; ${uses}`;
}

function wordAt(doc, pos) {
  const line = doc.lineAt(pos);
  let from = pos - line.from,
    to = from;
  while (from > 0 && /\w/.test(line.text[from - 1])) from -= 1;
  while (to < line.text.length && /\w/.test(line.text[to])) to += 1;
  return from === to ? null : { from: line.from + from, to: line.from + to, text: line.text.slice(from, to) };
}

// The rule of this file whose body `pos` is in: the last whose name comes before it.
function ruleAround(doc, symbols, path, pos) {
  let best = null;
  for (const s of symbols) {
    if (s.kind !== 'rule' || !inFile(s.definition, path)) continue;
    const at = span(doc, s.definition);
    if (at && at.from <= pos && (!best || at.from > best.at.from)) best = { symbol: s, at };
  }
  return best?.symbol || null;
}

const COMPLETION_TYPES = { keyword: 'keyword', construction: 'function', function: 'function', face_value: 'variable' };
const SYMBOL_TYPES = {
  param: 'constant',
  rule: 'class',
  corner: 'property',
  node: 'variable',
  let: 'variable',
  loop: 'variable',
};

// `names` gives, when asked, {symbols, words, path}: the last analysis, the words, the file open.
export function namesExtension(names) {
  const hover = hoverTooltip((view, pos) => {
    const { symbols, words, path } = names();
    const doc = view.state.doc;
    const hit = symbolAt(doc, symbols, path, pos);
    if (hit)
      return {
        pos: hit.from,
        end: hit.to,
        above: true,
        create: () => card(hit.symbol.detail, described(hit.symbol, path)),
      };
    const word = wordAt(doc, pos);
    const known = word && words.find((w) => w.name === word.text);
    if (!known) return null;
    return { pos: word.from, end: word.to, above: true, create: () => card(known.written, known.meaning) };
  });

  const complete = (context) => {
    const { symbols, words, path } = names();
    const typed = context.matchBefore(/\w*/);
    if (!typed || (typed.from === typed.to && !context.explicit)) return null;
    const doc = context.state.doc;
    const before = doc.sliceString(doc.lineAt(typed.from).from, typed.from);
    const options = [];
    const seen = new Set();
    const add = (label, type, detail, info) => {
      if (seen.has(label)) return;
      seen.add(label);
      options.push({ label, type, detail, info });
    };
    const rules = () =>
      symbols.filter((s) => s.kind === 'rule' && (inFile(s.definition, path) || s.uses.some((u) => inFile(u, path))));
    if (/->\s*$/.test(before)) {
      for (const s of rules()) add(s.name, SYMBOL_TYPES.rule, s.detail);
      for (const w of words.filter((w) => w.name === 'keep' || w.name === 'drop'))
        add(w.name, 'keyword', w.written, w.meaning);
      return { from: typed.from, options };
    }
    const rule = ruleAround(doc, symbols, path, typed.from);
    for (const w of words) add(w.name, COMPLETION_TYPES[w.kind], w.written, w.meaning);
    for (const s of symbols) {
      if (!inFile(s.definition, path)) continue;
      if (s.kind === 'param' || s.kind === 'rule') add(s.name, SYMBOL_TYPES[s.kind], s.detail);
      // A rule's own names, those defined above the cursor.
      else if (
        rule &&
        ruleAround(doc, symbols, path, span(doc, s.definition)?.from ?? -1) === rule &&
        span(doc, s.definition)?.to < typed.from
      )
        add(s.name, SYMBOL_TYPES[s.kind], s.detail);
    }
    return { from: typed.from, options };
  };

  return [hover, autocompletion({ override: [complete] })];
}
