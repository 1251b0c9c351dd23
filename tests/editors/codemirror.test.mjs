// The studio's highlighting (studio/web/src/rules_language.js, a CodeMirror stream parser) on every
// file of the catalog: the same tags, character for character, as the TextMate grammars' scopes
// give through editors/language.mjs's table.
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { test } from 'node:test';
import { pathToFileURL } from 'node:url';

import { tagOfScopes, tagsOfScopes, words } from '../../editors/language.mjs';
import { catalog, languageOf, lex, nodeModules, oddCases, pegtl, read, root, tokenize } from './catalog.mjs';

const warnings = [];
const warn = console.warn;
console.warn = (...args) => warnings.push(args.join(' '));
const { facadeLanguage, languageForPath, rulesLanguage } = await import(pathToFileURL(join(root, 'studio', 'web', 'src', 'rules_language.js')));
const { EditorState } = await import(pathToFileURL(join(nodeModules, '@codemirror', 'state', 'dist', 'index.js')));
const { highlightTree, tagHighlighter, tags } = await import(pathToFileURL(join(nodeModules, '@lezer', 'highlight', 'dist', 'index.js')));

// A highlighter whose class for a tag is the tag's name in editors/language.mjs's table.
const names = [...new Set(tagsOfScopes.map(([, tag]) => tag).filter(Boolean))];
const tagOf = (name) => name.split('.').slice(1).reduce((tag, modifier) => tags[modifier](tag), tags[name.split('.')[0]]);
const byName = tagHighlighter(names.map((name) => ({ tag: tagOf(name), class: name })));

// Each character's tag name, line by line, as the page's editor highlights the file.
function highlight(text, language) {
  const tree = (language === 'facade' ? facadeLanguage : rulesLanguage).language.parser.parse(text);
  const flat = new Array(text.length);
  highlightTree(tree, byName, (from, to, name) => flat.fill(name, from, to));
  let at = 0;
  return text.split('\n').map((line) => {
    const out = flat.slice(at, at + line.length);
    at += line.length + 1;
    return out;
  });
}

test('every tag of the table is one @lezer/highlight knows, and none is unknown to the stream parser', () => {
  for (const name of names) assert.ok(tagOf(name), name);
  highlight(read('rules/lib/o10.rules'), 'rules');
  highlight(read('examples/crown-hall/building.facade'), 'facade');
  console.warn = warn;
  assert.deepEqual(warnings, []);
});

// Text the catalog does not hold: mistakes half typed, as an editor shows them on the way.
const typing = [
  ['rules', 'rule T <A B C\n  face A B C\n}\nrule Q <A B\n\nC D> { }'],
  ['rules', 'import T from "lib/t1.rules\nparam a = 1; b @ 2\nexpect generation { 3 7-gon, nodes 4 tiles }'],
  ['rules', '\uFEFFparam w = 1e-3F in -1 .. 1e+2 // r\nstart { face (0, 0, 0) (1, 0, 0) (0, 1, 0)\nrule'],
  ['facade', 'columns 3 of 2 rows 4 of columns / 2\npanel rows 2..3 every 2\n  mirror z rotate 45 use "a.rules" (w = face)\nmesh "x.obj'],
];

test('the studio tags every character of the catalog as the TextMate grammars scope it', async () => {
  const failures = [];
  const files = [...catalog, ...oddCases].map((path) => [languageOf(path), read(path), path]);
  for (const [language, text, path = 'typing'] of [...files, ...typing]) {
    const cm = highlight(text, language);
    const tm = await tokenize(text, language);
    tm.forEach(({ line, scopes }, n) => {
      for (let i = 0; i < line.length && failures.length < 20; ++i) {
        const want = tagOfScopes(scopes[i]) ?? undefined;
        if (cm[n][i] !== want) failures.push(`${path}:${n + 1}:${i + 1}: '${line[i]}' is ${cm[n][i]}, TextMate's ${want} (${scopes[i].at(-1)})`);
      }
    });
  }
  assert.deepEqual(failures, []);
});

test('keywords, comments and numbers of the catalog get their tags in the studio', () => {
  const failures = [];
  for (const path of catalog) {
    const text = read(path);
    const language = languageOf(path);
    const cm = highlight(text, language);
    for (const t of lex(text)) {
      const got = new Set(cm[t.line].slice(t.start, t.end));
      const contextual = language === 'facade' && pegtl.facadeContextual.includes(t.text);
      const keyword = t.kind === 'word' && (contextual ? t.first || t.previous === 'panel' : pegtl[language].includes(t.text));
      // `generation` is a keyword after `expect` and a per-face value in a rule's expressions.
      const faceValue = language === 'rules' && words.rules.faceValues.includes(t.text) ? ['variableName.standard'] : [];
      const want = keyword ? ['keyword', 'moduleKeyword', ...faceValue] : { comment: ['lineComment'], number: ['number'], string: ['string'] }[t.kind];
      if (want && ![...got].every((g) => want.includes(g))) failures.push(`${path}:${t.line + 1}:${t.start + 1}: '${t.text}' is ${[...got]}`);
    }
  }
  assert.deepEqual(failures, []);
});

test('a rule and a node are tagged as definitions where they are defined', () => {
  const [line] = highlight('rule T9 <A B C> { node m = mid(A, B) face A m C }', 'rules');
  const at = (i) => line[i];
  assert.equal(at(0), 'keyword');
  assert.equal(at(5), 'variableName.function.definition');
  assert.equal(at(9), 'variableName.local');
  assert.equal(at(23), 'variableName.definition');
  assert.equal(at(27), 'variableName.function.standard');
});

test('a facade file gets the facade language, any other file the rule language', () => {
  assert.equal(languageForPath('examples/crown-hall/building.facade'), facadeLanguage);
  assert.equal(languageForPath('rules/lib/q12.rules'), rulesLanguage);
  const state = EditorState.create({ doc: 'rule T <A B C> {}', extensions: [rulesLanguage] });
  assert.deepEqual(state.languageDataAt('commentTokens', 0), [{ line: '#' }]);
});
