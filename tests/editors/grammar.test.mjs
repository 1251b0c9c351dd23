// The TextMate grammars (editors/*.tmLanguage.json, editors/sublime/*.tmLanguage) on every file of
// the catalog, tokenized by vscode-textmate as VS Code tokenizes them.
import assert from 'node:assert/strict';
import { readFileSync, realpathSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';

import { stale } from '../../editors/generate.mjs';
import { words } from '../../editors/language.mjs';
import { catalog, editors, languageOf, lex, oddCases, pegtl, read, registry, tokenize, words as pegtlWords } from './catalog.mjs';

const has = (scopes, prefix) => (scopes || []).some((s) => s.startsWith(prefix));
const where = (path, t) => `${path}:${t.line + 1}:${t.start + 1}: '${t.text}'`;

async function eachToken(paths, check) {
  const failures = [];
  for (const path of paths) {
    const text = read(path);
    const lines = await tokenize(text, languageOf(path));
    for (const t of lex(text)) {
      const message = check(t, lines[t.line].scopes.slice(t.start, t.end), languageOf(path));
      if (message) failures.push(`${where(path, t)} ${message}`);
    }
  }
  assert.deepEqual(failures, []);
}

test('the committed grammars are what editors/generate.mjs writes from editors/language.mjs', () => {
  assert.deepEqual(stale(), []);
});

test("the grammars' words are grammar/*.hpp's and compiler/functions.hpp's", () => {
  const sorted = (list) => [...list].sort();
  assert.deepEqual(sorted(words.rules.reserved), sorted(pegtlWords('rules.hpp', 'keyword')));
  assert.deepEqual(sorted(words.rules.items), sorted(pegtlWords('rules.hpp', 'top_keyword')));
  assert.deepEqual(sorted(words.rules.constructions), sorted(pegtl.constructions));
  assert.deepEqual(sorted([...words.facade.reserved, ...words.facade.layout]), sorted(pegtlWords('facade.hpp', 'top_keyword')));
  assert.ok(pegtlWords('facade.hpp', 'keyword').every((w) => words.facade.reserved.includes(w)));
  const functions = [...readFileSync(join(editors, '..', 'compiler', 'functions.hpp'), 'utf8').matchAll(/\{Function::\w+, "(\w+)"/g)].map((m) => m[1]);
  assert.deepEqual(sorted(words.functions), sorted(functions));
  const faceValues = [...readFileSync(join(editors, '..', 'compiler', 'face_values.hpp'), 'utf8').matchAll(/\{FaceValue::\w+, "(\w+)"/g)].map((m) => m[1]);
  assert.deepEqual(sorted(words.rules.faceValues), sorted(faceValues));
});

// The language server's completion and hover (api/language_words.cpp) offer the same words.
test("the language server's words are the grammar's", () => {
  const table = readFileSync(join(editors, '..', 'api', 'language_words.cpp'), 'utf8');
  const of = (kind) => [...table.matchAll(new RegExp(`\\{"(\\w+)", WordKind::${kind}`, 'g'))].map((m) => m[1]).sort();
  // `generation` is a keyword in `expect generation 2` and a per-face value elsewhere: offered as the value.
  assert.deepEqual([...of('keyword'), 'generation'].sort(), [...pegtl.rules].sort());
  assert.deepEqual(of('construction'), [...pegtl.constructions].sort());
});

test('the catalog is there to be tokenized', () => {
  assert.ok(catalog.filter((p) => p.endsWith('.rules')).length > 80, catalog.length);
  assert.ok(catalog.filter((p) => p.endsWith('.facade')).length >= 6, catalog.length);
  assert.ok(pegtl.rules.includes('expect') && pegtl.rules.includes('tiles') && pegtl.facade.includes('rotate'));
});

test('every keyword the PEGTL grammar defines is in a keyword scope wherever the catalog uses it', async () => {
  await eachToken(catalog, (t, scopes, language) => {
    if (t.kind !== 'word') return null;
    const contextual = language === 'facade' && pegtl.facadeContextual.includes(t.text);
    const keyword = contextual ? t.first || t.previous === 'panel' : pegtl[language].includes(t.text);
    // `generation` is a keyword after `expect` and a per-face value in a rule's expressions.
    const faceValue = (s) => words.rules.faceValues.includes(t.text) && has(s, 'variable.language.face-value');
    if (keyword && !scopes.every((s) => has(s, 'keyword.') || faceValue(s))) return `is a keyword, scoped ${scopes[0]}`;
    if (!keyword && scopes.some((s) => has(s, 'keyword.other.') && !has(s, 'keyword.other.unit'))) return `is not a keyword, scoped ${scopes[0]}`;
    return null;
  });
});

test('node constructions and the functions of compiler/functions.hpp are scoped as functions', async () => {
  await eachToken(catalog, (t, scopes) => {
    if (t.kind !== 'word' || ![...words.functions, ...pegtl.constructions].includes(t.text)) return null;
    return scopes.every((s) => has(s, 'support.function.')) ? null : `is a function, scoped ${scopes[0]}`;
  });
});

test('every comment is wholly in a comment scope, and nothing else is', async () => {
  await eachToken([...catalog, ...oddCases], (t, scopes) => {
    const comment = scopes.every((s) => has(s, 'comment.line.'));
    if (t.kind === 'comment' && !comment) return 'is a comment, not wholly scoped as one';
    if (t.kind !== 'comment' && scopes.some((s) => has(s, 'comment.'))) return 'is not a comment, scoped as one';
    return null;
  });
});

test('numbers are numeric, counted sizes are units, file names are strings', async () => {
  await eachToken(catalog, (t, scopes) => {
    const want = { number: 'constant.numeric.', unit: 'keyword.other.unit.', string: 'string.quoted.double.' }[t.kind];
    return !want || scopes.every((s) => has(s, want)) ? null : `wants ${want}, scoped ${scopes[0]}`;
  });
});

test('no token of the catalog is invalid', async () => {
  await eachToken(catalog, (t, scopes) => (scopes.some((s) => has(s, 'invalid.')) ? `scoped ${scopes.find((s) => has(s, 'invalid.'))}` : null));
});

test('rule definitions and imports name the rule; node, aux, let and param definitions name the variable', async () => {
  let rules = 0;
  let variables = 0;
  await eachToken(catalog, (t, scopes, language) => {
    if (t.kind !== 'word' || language !== 'rules') return null;
    const rule = t.previous === 'rule' || t.previous === 'import' || (t.previous === ',' && /^\s*import\b/.test(t.before) && !/\bfrom\b/.test(t.before));
    if (rule && !scopes.every((s) => has(s, 'entity.name.function.rule.') || has(s, 'variable.function.rule.'))) return `names a rule, scoped ${scopes[0]}`;
    if (rule) rules += 1;
    if (['node', 'aux', 'let', 'param'].includes(t.previous)) {
      if (!scopes.every((s) => has(s, `entity.name.variable.${t.previous}.`))) return `is defined, scoped ${scopes[0]}`;
      variables += 1;
    }
    return null;
  });
  assert.ok(rules > 150 && variables > 300, `${rules} rules, ${variables} variables`);
});

test('an unclosed file name is invalid, and the next line is highlighted as before', async () => {
  const lines = await tokenize('import T from "lib/t1.rules\nrule T <A B C> { face A B C }', 'rules');
  assert.ok(lines[0].scopes.slice(14).every((s) => has(s, 'invalid.illegal.unclosed-string')));
  assert.ok(has(lines[1].scopes[0], 'keyword.other.rule') && has(lines[1].scopes[5], 'entity.name.function.rule'));
});

const golden = (lines) => lines.map(({ line, tokens }) => tokens
  .filter((t) => line.slice(t.startIndex, t.endIndex).trim())
  .map((t) => `${line.slice(t.startIndex, t.endIndex)} ${t.scopes.at(-1).replace(/\.anygeo-\w+$/, '')}`));

test('a rule file tokenizes as it did (golden lines)', async () => {
  const sample = [
    'param w1 = .66f in 0..1  // a weight',
    'import Q12, T1 from "lib/q12.rules" (w1 = w1 * 2)',
    'rule T9 <A B C> {',
    '  node m = edge(A, B, sqrt(w1)) + A.z',
    '  face A m C',
    '}',
    'expect rule T9 { 2 triangles, 9-gons 0, 4 nodes, tiles }',
  ].join('\n');
  assert.deepEqual(golden(await tokenize(sample, 'rules')), [
    ['param keyword.other.param', 'w1 entity.name.variable.param', '= keyword.operator.assignment', '.66f constant.numeric.decimal',
      'in keyword.other.in', '0 constant.numeric.decimal', '.. keyword.operator.range', '1 constant.numeric.decimal',
      '// punctuation.definition.comment', ' a weight comment.line.double-slash'],
    ['import keyword.control.import', 'Q12 entity.name.function.rule', ', punctuation.separator.comma', 'T1 entity.name.function.rule',
      'from keyword.control.from', '" punctuation.definition.string.begin', 'lib/q12.rules string.quoted.double',
      '" punctuation.definition.string.end', '( punctuation.section.parens.begin', 'w1 variable.parameter.argument',
      '= keyword.operator.assignment', 'w1 variable.other', '* keyword.operator.arithmetic', '2 constant.numeric.decimal',
      ') punctuation.section.parens.end'],
    ['rule keyword.other.rule', 'T9 entity.name.function.rule', '< punctuation.definition.corners.begin', 'A variable.parameter.corner',
      'B variable.parameter.corner', 'C variable.parameter.corner', '> punctuation.definition.corners.end', '{ punctuation.section.block.begin'],
    ['node keyword.other.node', 'm entity.name.variable.node', '= keyword.operator.assignment', 'edge support.function.construction',
      '( punctuation.section.parens.begin', 'A variable.other', ', punctuation.separator.comma', 'B variable.other',
      ', punctuation.separator.comma', 'sqrt support.function.builtin', '( punctuation.section.parens.begin', 'w1 variable.other',
      ') punctuation.section.parens.end', ') punctuation.section.parens.end', '+ keyword.operator.arithmetic', 'A variable.other',
      '. punctuation.accessor', 'z variable.other.property'],
    ['face keyword.other.face', 'A variable.other', 'm variable.other', 'C variable.other'],
    ['} punctuation.section.block.end'],
    ['expect keyword.other.expect', 'rule keyword.other.rule', 'T9 variable.function.rule', '{ punctuation.section.block.begin',
      '2 constant.numeric.decimal', 'triangles keyword.other.unit', ', punctuation.separator.comma', '9-gons keyword.other.unit',
      '0 constant.numeric.decimal', ', punctuation.separator.comma', '4 constant.numeric.decimal', 'nodes keyword.other.unit',
      ', punctuation.separator.comma', 'tiles keyword.other.tiles', '} punctuation.section.block.end'],
  ]);
});

test('a guard, a label and a material tokenize as what they are', async () => {
  const sample = 'default rule Q <A B C D> when area > 0.001 and not (generation != 6) {\n  face A B C -> Frame material "brass"\n  face A C D -> keep\n}';
  const lines = golden(await tokenize(sample, 'rules'));
  assert.deepEqual(lines[0], ['default keyword.other.default', 'rule keyword.other.rule', 'Q entity.name.function.rule',
    '< punctuation.definition.corners.begin', 'A variable.parameter.corner', 'B variable.parameter.corner', 'C variable.parameter.corner',
    'D variable.parameter.corner', '> punctuation.definition.corners.end', 'when keyword.other.when', 'area variable.language.face-value',
    '> keyword.operator.comparison', '0.001 constant.numeric.decimal', 'and keyword.other.condition', 'not keyword.other.condition',
    '( punctuation.section.parens.begin', 'generation variable.language.face-value', '!= keyword.operator.comparison',
    '6 constant.numeric.decimal', ') punctuation.section.parens.end', '{ punctuation.section.block.begin']);
  assert.deepEqual(lines[1], ['face keyword.other.face', 'A variable.other', 'B variable.other', 'C variable.other', '-> keyword.operator.label',
    'Frame variable.function.rule', 'material keyword.other.material', '" punctuation.definition.string.begin', 'brass string.quoted.double',
    '" punctuation.definition.string.end']);
  assert.deepEqual(lines[2].slice(-2), ['-> keyword.operator.label', 'keep keyword.other.label']);
});

test('a facade tokenizes as it did (golden lines)', async () => {
  const sample = [
    'columns 22 of bay rows (2.4, 3)',
    'panel columns 1..22 every 2 use "q10.rules" (u = 0.2 + column / columns) generation 3 mirror x',
  ].join('\n');
  assert.deepEqual(golden(await tokenize(sample, 'facade')), [
    ['columns keyword.other.layout', '22 constant.numeric.decimal', 'of keyword.other.of', 'bay variable.other', 'rows keyword.other.layout',
      '( punctuation.section.parens.begin', '2.4 constant.numeric.decimal', ', punctuation.separator.comma', '3 constant.numeric.decimal',
      ') punctuation.section.parens.end'],
    ['panel keyword.other.panel', 'columns keyword.other.selector', '1 constant.numeric.decimal', '.. keyword.operator.range',
      '22 constant.numeric.decimal', 'every keyword.other.every', '2 constant.numeric.decimal', 'use keyword.other.use',
      '" punctuation.definition.string.begin', 'q10.rules string.quoted.double', '" punctuation.definition.string.end',
      '( punctuation.section.parens.begin', 'u variable.parameter.argument', '= keyword.operator.assignment', '0.2 constant.numeric.decimal',
      '+ keyword.operator.arithmetic', 'column variable.language.place', '/ keyword.operator.arithmetic', 'columns variable.language.place',
      ') punctuation.section.parens.end', 'generation keyword.other.generation', '3 constant.numeric.decimal', 'mirror keyword.other.mirror',
      'x constant.language.axis'],
  ]);
});

test("Sublime Text's property lists tokenize every file as the JSON grammars do", async () => {
  const plists = registry((language) => join(editors, 'sublime', `anygeo-${language}.tmLanguage`));
  for (const path of [...catalog, ...oddCases]) {
    const text = read(path);
    const json = await tokenize(text, languageOf(path));
    const plist = await tokenize(text, languageOf(path), plists);
    assert.deepEqual(plist.map((l) => l.tokens), json.map((l) => l.tokens), path);
  }
});

test("the VS Code extension's languages and grammars are these files", () => {
  const extension = join(editors, 'vscode');
  const manifest = JSON.parse(readFileSync(join(extension, 'package.json'), 'utf8'));
  const languages = Object.fromEntries(manifest.contributes.languages.map((l) => [l.id, l]));
  assert.deepEqual(languages['anygeo-rules'].extensions, ['.rules']);
  assert.deepEqual(languages['anygeo-facade'].extensions, ['.facade']);
  for (const g of manifest.contributes.grammars) {
    const file = join(extension, g.path);
    assert.equal(realpathSync(file), realpathSync(join(editors, `${g.language}.tmLanguage.json`)));
    assert.equal(JSON.parse(readFileSync(file, 'utf8')).scopeName, g.scopeName);
    const configuration = JSON.parse(readFileSync(join(extension, languages[g.language].configuration), 'utf8'));
    assert.equal(configuration.comments.lineComment, '#');
  }
});
