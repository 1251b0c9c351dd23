// What both highlighting tests read: the catalog's files, the words grammar/*.hpp makes keywords,
// a lexer of comments, strings, words and numbers that knows nothing of the highlighting, and the
// TextMate grammars tokenized by vscode-textmate, the engine of VS Code (and of GitHub's Linguist).
import { readdirSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const nodeModules = join(root, 'studio', 'web', 'node_modules');
const require = createRequire(join(nodeModules, 'index.js'));

function filesUnder(folder, extensions) {
  return readdirSync(join(root, folder), { recursive: true })
    .filter((f) => extensions.some((e) => f.endsWith(e)))
    .map((f) => join(folder, f))
    .sort();
}

export const languageOf = (path) => (path.endsWith('.facade') ? 'facade' : 'rules');
export const read = (path) => readFileSync(join(root, path), 'utf8').replace(/^\uFEFF/, '');

// The catalog and the examples: every file that `--check` passes. The diagnostics' inputs are
// odd on purpose (syntax errors, a byte-order mark), so they are only checked for what holds
// whatever the text: comments stay comments.
export const catalog = [...filesUnder('rules', ['.rules']), ...filesUnder('examples', ['.rules', '.facade'])];
export const oddCases = filesUnder('tests/diagnostics', ['.rules', '.facade']);

// The words the PEGTL grammar spells with key<...>, by the header that spells them.
function keys(header) {
  const text = readFileSync(join(root, 'grammar', header), 'utf8');
  return [...text.matchAll(/key<TAO_PEGTL_STRING\("(\w+)"\)>/g)].map((m) => m[1]);
}
function keysIn(header, struct) {
  const line = readFileSync(join(root, 'grammar', header), 'utf8').split('\n').find((l) => l.startsWith(`struct ${struct} :`));
  return [...line.matchAll(/key<TAO_PEGTL_STRING\("(\w+)"\)>/g)].map((m) => m[1]);
}
const constructions = [...readFileSync(join(root, 'grammar', 'rules.hpp'), 'utf8')
  .matchAll(/key<TAO_PEGTL_STRING\("(\w+)"\)>, _, one<'\('>/g)].map((m) => m[1]);
export const pegtl = {
  // A rule file's keywords: the words of file.hpp and rules.hpp, but the node constructions
  // (`edge(`, highlighted as functions) and the facade's words (names in a rule file).
  rules: [...new Set([...keys('file.hpp'), ...keys('rules.hpp')])]
    .filter((w) => !constructions.includes(w) && !keysIn('rules.hpp', 'facade_keyword').includes(w)),
  constructions,
  // A facade's: file.hpp's and facade.hpp's, and the rule file's items it refuses.
  facade: [...new Set([...keys('file.hpp'), ...keys('facade.hpp'), 'rule', 'import', 'expect', 'start'])],
  // Words that are keywords only where a statement or a selection begins; in an expression they
  // are the grid's size.
  facadeContextual: ['columns', 'rows', 'faces'],
};

// A line's comments, strings and words, as grammar/*.hpp reads them: a comment runs from '#' or
// '//' to the line's end, a file name from '"' to '"' on its line; the rest is code.
export function lex(text) {
  const out = [];
  text.split('\n').forEach((line, index) => {
    let at = 0;
    let previous = null;
    const code = /"[^"\n]*"?|#.*|\/\/.*|[0-9]+-gons?\b|\.\.|[A-Za-z_][A-Za-z0-9_]*|(?:[0-9]+(?:\.(?!\.)[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?[fF]?|\S/g;
    for (const m of line.matchAll(code)) {
      const t = m[0];
      const kind = t[0] === '"' ? 'string' : t[0] === '#' || t.startsWith('//') ? 'comment'
        : /^[0-9]+-gon/.test(t) ? 'unit' : /^[A-Za-z_]/.test(t) ? 'word' : /^\.?[0-9]/.test(t) ? 'number' : 'other';
      out.push({ line: index, start: m.index, end: m.index + t.length, text: t, kind, first: at === 0, previous, before: line.slice(0, m.index) });
      at += 1;
      previous = t;
    }
  });
  return out;
}

// vscode-textmate's tokens of a file: for each line, each character's scopes.
const textmate = require('vscode-textmate');
const oniguruma = require('vscode-oniguruma');
await oniguruma.loadWASM(readFileSync(join(nodeModules, 'vscode-oniguruma', 'release', 'onig.wasm')).buffer);

export function registry(grammarFile) {
  return new textmate.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
      createOnigString: (s) => new oniguruma.OnigString(s),
    }),
    loadGrammar: async (scopeName) => {
      const path = grammarFile(scopeName.replace('source.anygeo-', ''));
      return textmate.parseRawGrammar(readFileSync(path, 'utf8'), path);
    },
  });
}

export const editors = join(root, 'editors');
const jsonGrammars = registry((language) => join(editors, `anygeo-${language}.tmLanguage.json`));

export async function tokenize(text, language, from = jsonGrammars) {
  const grammar = await from.loadGrammar(`source.anygeo-${language}`);
  let state = textmate.INITIAL;
  return text.split('\n').map((line) => {
    const result = grammar.tokenizeLine(line, state);
    state = result.ruleStack;
    const scopes = new Array(line.length);
    for (const t of result.tokens) for (let i = t.startIndex; i < Math.min(t.endIndex, line.length); ++i) scopes[i] = t.scopes;
    return { line, tokens: result.tokens, scopes };
  });
}
