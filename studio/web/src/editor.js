// The code editor (CodeMirror 6): line numbers, history, search, the rule language's highlighting,
// the compiler's diagnostics inline (an underline from column to end_column, a gutter marker,
// the CLI's message), and hover and completion from the analysis's names (names.js). Ctrl+S is the page's, not the editor's: it saves wherever the focus is.
import { EditorState, Compartment } from '@codemirror/state';
import {
  EditorView,
  keymap,
  lineNumbers,
  highlightActiveLine,
  highlightActiveLineGutter,
  drawSelection,
  highlightSpecialChars,
} from '@codemirror/view';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { searchKeymap, highlightSelectionMatches } from '@codemirror/search';
import { syntaxHighlighting, defaultHighlightStyle, bracketMatching } from '@codemirror/language';
import { lintGutter, setDiagnostics, lintKeymap } from '@codemirror/lint';
import { rulesLanguage, facadeLanguage } from './rules_language.js';
import { namesExtension } from './names.js';

// A diagnostic of the compiler (1-based line and columns, end_column past the last) as a range of
// the document; a zero-width one covers the character it points at.
function range(doc, { line, column, end_column: endColumn }) {
  const l = doc.line(Math.min(Math.max(line, 1), doc.lines));
  const from = Math.min(l.from + Math.max(column, 1) - 1, l.to);
  let to = Math.min(l.from + Math.max(endColumn || column, column) - 1, l.to);
  if (to === from && to < doc.length) to += 1;
  return { from, to };
}

export class Editor {
  // `names` gives the file's analysis and the language's words when hover or completion asks.
  constructor(parent, { onChange, names }) {
    this.names = namesExtension(names);
    this.language = new Compartment();
    this.silent = false;
    this.view = new EditorView({
      parent,
      state: this.state('', rulesLanguage),
      dispatch: (transaction) => {
        this.view.update([transaction]);
        if (transaction.docChanged && !this.silent) onChange(this.text);
      },
    });
  }

  state(text, language) {
    return EditorState.create({
      doc: text,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        highlightSpecialChars(),
        history(),
        drawSelection(),
        highlightActiveLine(),
        highlightSelectionMatches(),
        bracketMatching(),
        syntaxHighlighting(defaultHighlightStyle, { fallback: true }),
        this.language.of(language),
        lintGutter(),
        this.names,
        keymap.of([...defaultKeymap, ...historyKeymap, ...searchKeymap, ...lintKeymap, indentWithTab]),
        EditorView.theme({ '&': { height: '100%' }, '.cm-scroller': { fontFamily: 'ui-monospace, monospace' } }),
      ],
    });
  }

  get text() {
    return this.view.state.doc.toString();
  }

  // A file opened: a fresh history; `kind` is "rules" or "facade".
  open(text, kind) {
    this.view.setState(this.state(text, kind === 'facade' ? facadeLanguage : rulesLanguage));
  }

  // The file changed on disk while the buffer had no edits: its new text, in the same history, the
  // cursor kept where it can be; no change event (the caller runs it).
  replace(text) {
    const head = Math.min(this.view.state.selection.main.head, text.length);
    this.silent = true;
    this.view.dispatch({
      changes: { from: 0, to: this.view.state.doc.length, insert: text },
      selection: { anchor: head },
    });
    this.silent = false;
  }

  // Edits that the author may undo, such as parameter values written back; a change event follows.
  change(changes) {
    this.view.dispatch({ changes });
  }

  // The compiler's diagnostics of this file; `extra` are CodeMirror diagnostics made elsewhere (an
  // import's failure shown on its import line).
  showDiagnostics(diagnostics, extra = []) {
    const doc = this.view.state.doc;
    const list = diagnostics.map((d) => ({
      ...range(doc, d),
      severity: d.severity === 'warning' ? 'warning' : d.severity === 'note' ? 'info' : 'error',
      message: d.message,
    }));
    this.view.dispatch(setDiagnostics(this.view.state, [...list, ...extra.map((d) => ({ ...range(doc, d), ...d }))]));
  }

  // Line `n` (1-based) of the text.
  line(n) {
    return this.view.state.doc.line(n);
  }

  reveal(line) {
    const l = this.line(Math.min(Math.max(line, 1), this.view.state.doc.lines));
    this.view.dispatch({ selection: { anchor: l.from }, scrollIntoView: true });
    this.view.focus();
  }
}
