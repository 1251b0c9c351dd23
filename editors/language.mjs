// The highlighting of rule files and facades, in one place: the words of grammar/*.hpp and the
// TextMate grammars built from them. editors/generate.mjs writes the grammars out for VS Code,
// Sublime Text and GitHub; studio/web/src/rules_language.js runs the same grammars in CodeMirror,
// so that the studio and the editors colour a file alike.

// The words, as grammar/rules.hpp, grammar/facade.hpp and grammar/file.hpp spell them.
export const words = {
  rules: {
    // rules::keyword: never a name in a rule file, so a keyword wherever it stands.
    reserved: ['param', 'start', 'default', 'rule', 'let', 'node', 'aux', 'face', 'import', 'from', 'expect',
      'when', 'and', 'or', 'not', 'material'],
    // rules::top_keyword: an item begins with one (a syntax error skips to the next).
    items: ['param', 'start', 'default', 'rule', 'import', 'expect'],
    // A guard's words (rules::guard), and where a face goes (rules::label): `keep` and `drop` are
    // words only after '->'.
    conditions: ['and', 'or', 'not'],
    labels: ['keep', 'drop'],
    // compiler/face_values.hpp, kFaceValues: names a user's own names shadow.
    faceValues: ['generation', 'area', 'perimeter', 'jaggedness', 'corners', 'index', 'random'],
    // The statements that define a name inside a rule.
    definitions: ['let', 'node', 'aux'],
    // rules::kw_for: a keyword where a statement begins (a name elsewhere, as in older files).
    loops: ['for'],
    // Node constructions (rules::construction).
    constructions: ['edge', 'centroid', 'mid', 'point'],
    // What an expectation counts (compiler/expectations.cpp, program/face_sizes.cpp), each also
    // singular, besides "N-gons".
    counts: ['faces', 'nodes', 'triangles', 'quads', 'pentagons', 'hexagons', 'heptagons', 'octagons'],
  },
  facade: {
    // facade::keyword, never a name, and the rule file's items, which begin items in a facade too
    // (facade::top_keyword; the compiler refuses each, saying where it belongs).
    reserved: ['param', 'mesh', 'panel', 'rule', 'import', 'expect', 'start'],
    // The grid's statements, items too; in expressions the same words are the grid's size.
    layout: ['columns', 'rows'],
    // What selects panels (facade::selector) and what a panel statement sets (facade::panel_property).
    selectors: ['columns', 'rows', 'faces'],
    properties: ['all', 'every', 'use', 'generation', 'mirror', 'rotate'],
    // A panel's place, defined for its expressions (compiler/facade.cpp, panel_scope).
    places: ['column', 'row', 'columns', 'rows', 'face', 'faces'],
  },
  // compiler/functions.hpp, kFunctions.
  functions: ['sqrt', 'length', 'length_xy', 'distance', 'distance_xy'],
};

const name = '[A-Za-z_][A-Za-z0-9_]*';
const anyOf = (list) => `\\b(?:${list.join('|')})\\b`;
const captured = (list) => `\\b(${list.join('|')})\\b`;

// The scope of each class of token; a theme colours these standard names.
function scopes(language) {
  const s = (scope) => `${scope}.anygeo-${language}`;
  return {
    comment: s('comment.line'),
    string: s('string.quoted.double'),
    number: s('constant.numeric.decimal'),
    keyword: (word) => s(`keyword.other.${word}`),
    module: (word) => s(`keyword.control.${word}`),
    unit: s('keyword.other.unit'),
    ruleDefinition: s('entity.name.function.rule'),
    ruleReference: s('variable.function.rule'),
    variableDefinition: (kind) => s(`entity.name.variable.${kind}`),
    corner: s('variable.parameter.corner'),
    argument: s('variable.parameter.argument'),
    builtin: s('support.function.builtin'),
    construction: s('support.function.construction'),
    call: s('variable.function'),
    place: s('variable.language.place'),
    faceValue: s('variable.language.face-value'),
    comparison: s('keyword.operator.comparison'),
    arrow: s('keyword.operator.label'),
    variable: s('variable.other'),
    property: s('variable.other.property'),
    axis: s('constant.language.axis'),
    range: s('keyword.operator.range'),
    spread: s('keyword.operator.spread'),
    arithmetic: s('keyword.operator.arithmetic'),
    assignment: s('keyword.operator.assignment'),
    accessor: s('punctuation.accessor'),
    comma: s('punctuation.separator.comma'),
    unclosed: s('invalid.illegal.unclosed-string'),
    stray: s('invalid.illegal.character'),
    meta: (what) => s(`meta.${what}`),
    punctuation: (what) => s(`punctuation.${what}`),
  };
}

// What both kinds of file share: comments, strings, numbers, expressions.
function shared(language, scope) {
  return {
    comment: {
      patterns: [
        { match: '(#).*$', name: scope.comment.replace('comment.line', 'comment.line.number-sign'),
          captures: { 1: { name: scope.punctuation('definition.comment') } } },
        { match: '(//).*$', name: scope.comment.replace('comment.line', 'comment.line.double-slash'),
          captures: { 1: { name: scope.punctuation('definition.comment') } } },
      ],
    },
    // A file's name, which ends on its line (grammar/file.hpp, import_path).
    string: {
      patterns: [
        { match: '(")[^"\\r\\n]*(")', name: scope.string,
          captures: { 1: { name: scope.punctuation('definition.string.begin') }, 2: { name: scope.punctuation('definition.string.end') } } },
        { match: '"[^"\\r\\n]*$', name: scope.unclosed },
      ],
    },
    // grammar/expressions.hpp, number: in `0..1` the dots are a range's.
    number: {
      match: '(?<![A-Za-z0-9_])(?:[0-9]+(?:\\.(?!\\.)[0-9]*)?|\\.[0-9]+)(?:[eE][+-]?[0-9]+)?[fF]?(?![A-Za-z0-9_])',
      name: scope.number,
    },
    argument: { match: `\\b${name}(?=\\s*=)`, name: scope.argument },
    expression: {
      patterns: [
        { include: '#number' },
        { match: `${captured(words.functions)}(?=\\s*\\()`, captures: { 1: { name: scope.builtin } } },
        ...(language === 'rules' ? [{ match: `${captured(words.rules.constructions)}(?=\\s*\\()`, captures: { 1: { name: scope.construction } } }] : []),
        ...(language === 'facade' ? [{ match: captured(words.facade.places), captures: { 1: { name: scope.place } } }] : []),
        ...(language === 'rules' ? [{ match: captured(words.rules.faceValues), captures: { 1: { name: scope.faceValue } } }] : []),
        // A keyword where its statement cannot stand: a mistake, but still no name.
        { match: captured(words[language].reserved), captures: { 1: { name: scope.keyword('misplaced') } } },
        { match: `\\b${name}(?=\\s*\\()`, name: scope.call },
        { match: `\\b(${name})(\\.)([xyz])\\b`,
          captures: { 1: { name: scope.variable }, 2: { name: scope.accessor }, 3: { name: scope.property } } },
        // A rule for any polygon's spread, `P...`, and elements, `P[i + 1]`.
        ...(language === 'rules' ? [
          { match: '\\.\\.\\.', name: scope.spread },
          { match: '\\[', name: scope.punctuation('section.brackets.begin') },
          { match: '\\]', name: scope.punctuation('section.brackets.end') },
        ] : []),
        { match: '\\.\\.', name: scope.range },
        { match: '[-+*/]', name: scope.arithmetic },
        { match: '=', name: scope.assignment },
        { match: ',', name: scope.comma },
        { match: '\\(', name: scope.punctuation('section.parens.begin') },
        { match: '\\)', name: scope.punctuation('section.parens.end') },
        { match: `\\b${name}\\b`, name: scope.variable },
        // What no item of the language holds (a byte-order mark is ignored, as the compiler ignores it).
        { match: '[^\\sA-Za-z0-9_"#/.,()<>{}=+\\-*\\uFEFF]', name: scope.stray },
      ],
    },
  };
}

// `param NAME = VALUE [in MIN .. MAX]`, to the next item.
function param(scope, itemEnd) {
  return {
    begin: `\\b(param)\\b(?:\\s+(${name}))?`,
    beginCaptures: { 1: { name: scope.keyword('param') }, 2: { name: scope.variableDefinition('param') } },
    end: itemEnd,
    name: scope.meta('param'),
    patterns: [
      { include: '#comment' },
      { match: '\\b(in)\\b', captures: { 1: { name: scope.keyword('in') } } },
      { include: '#expression' },
    ],
  };
}

function rulesGrammar() {
  const scope = scopes('rules');
  const itemEnd = `(?=${anyOf(words.rules.items)})`;
  const blockEnd = `(\\})|${itemEnd}`;
  const open = { match: '\\{', name: scope.punctuation('section.block.begin') };
  const blockEndCaptures = { 1: { name: scope.punctuation('section.block.end') } };
  const definition = (word) => ({
    match: `\\b(${word})\\b(?:\\s+(${name}))?`,
    captures: { 1: { name: scope.keyword(word) }, 2: { name: scope.variableDefinition(word) } },
  });
  const statements = [
    open,
    ...words.rules.definitions.map(definition),
    { match: '\\b(face)\\b', captures: { 1: { name: scope.keyword('face') } } },
    { match: '\\b(material)\\b', captures: { 1: { name: scope.keyword('material') } } },
    { include: '#string' },
    {
      match: `(->)\\s*(?:${captured(words.rules.labels)}|\\b(${name})\\b)?`,
      captures: { 1: { name: scope.arrow }, 2: { name: scope.keyword('label') }, 3: { name: scope.ruleReference } },
    },
    { include: '#expression' },
  ];
  // Its braces close the loop, not the rule.
  const loop = {
    begin: `\\b(${words.rules.loops.join('|')})\\b(?:\\s+(${name}))?\\s*(\\{)`,
    beginCaptures: {
      1: { name: scope.keyword('for') }, 2: { name: scope.variableDefinition('loop') },
      3: { name: scope.punctuation('section.block.begin') },
    },
    end: blockEnd,
    endCaptures: blockEndCaptures,
    name: scope.meta('loop'),
    patterns: [{ include: '#comment' }, ...statements],
  };
  const countWords = words.rules.counts.map((w) => `${w.slice(0, -1)}s?`);
  return {
    name: 'anygeo rules',
    scopeName: 'source.anygeo-rules',
    fileTypes: ['rules'],
    patterns: [
      { include: '#comment' },
      { include: '#param' },
      { include: '#import' },
      { include: '#start' },
      { include: '#rule' },
      { include: '#expect' },
      { include: '#expression' },
    ],
    repository: {
      ...shared('rules', scope),
      param: param(scope, itemEnd),
      // `import A, B from "FILE" (ARGUMENTS)`: the names are rules this file takes as its own.
      import: {
        begin: '\\b(import)\\b',
        beginCaptures: { 1: { name: scope.module('import') } },
        end: itemEnd,
        name: scope.meta('import'),
        patterns: [
          { include: '#comment' },
          {
            begin: '\\b(from)\\b',
            beginCaptures: { 1: { name: scope.module('from') } },
            end: itemEnd,
            patterns: [{ include: '#comment' }, { include: '#string' }, { include: '#argument' }, { include: '#expression' }],
          },
          { match: `\\b${name}\\b`, name: scope.ruleDefinition },
          { match: ',', name: scope.comma },
          { include: '#expression' },
        ],
      },
      start: {
        begin: '\\b(start)\\b',
        beginCaptures: { 1: { name: scope.keyword('start') } },
        end: blockEnd,
        endCaptures: blockEndCaptures,
        name: scope.meta('start'),
        patterns: [
          { include: '#comment' },
          open,
          { match: '\\b(face)\\b', captures: { 1: { name: scope.keyword('face') } } },
          { include: '#expression' },
        ],
      },
      // `[default] rule NAME <CORNERS> [when CONDITION] { STATEMENTS }`, with `for i { STATEMENTS }` inside.
      rule: {
        begin: `\\b(?:(default)\\s+)?(rule)\\b(?:\\s+(${name}))?`,
        beginCaptures: { 1: { name: scope.keyword('default') }, 2: { name: scope.keyword('rule') }, 3: { name: scope.ruleDefinition } },
        end: blockEnd,
        endCaptures: blockEndCaptures,
        name: scope.meta('rule'),
        patterns: [
          { include: '#comment' },
          {
            begin: '\\b(when)\\b',
            beginCaptures: { 1: { name: scope.keyword('when') } },
            end: `(?=\\{)|${itemEnd}`,
            name: scope.meta('guard'),
            patterns: [
              { include: '#comment' },
              { match: captured(words.rules.conditions), captures: { 1: { name: scope.keyword('condition') } } },
              { match: '<=|>=|==|!=|<|>', name: scope.comparison },
              { include: '#expression' },
            ],
          },
          {
            begin: '<',
            beginCaptures: { 0: { name: scope.punctuation('definition.corners.begin') } },
            end: '(>)|(?=\\{)|$',
            endCaptures: { 1: { name: scope.punctuation('definition.corners.end') } },
            patterns: [{ match: `\\b${name}\\b`, name: scope.corner }, { include: '#expression' }],
          },
          loop,
          ...statements,
        ],
      },
      // `expect rule NAME { COUNTS }`, `expect generation N { COUNTS }`.
      expect: {
        begin: `\\b(expect)\\b(?:\\s+(?:(rule)\\b(?:\\s+(${name}))?|(generation)\\b(?:\\s+([0-9]+))?))?`,
        beginCaptures: {
          1: { name: scope.keyword('expect') }, 2: { name: scope.keyword('rule') }, 3: { name: scope.ruleReference },
          4: { name: scope.keyword('generation') }, 5: { name: scope.number },
        },
        end: blockEnd,
        endCaptures: blockEndCaptures,
        name: scope.meta('expect'),
        patterns: [
          { include: '#comment' },
          open,
          { match: '\\b(tiles)\\b', captures: { 1: { name: scope.keyword('tiles') } } },
          { match: `\\b(?:[0-9]+-gons?|${countWords.join('|')})\\b`, name: scope.unit },
          { include: '#expression' },
        ],
      },
    },
  };
}

function facadeGrammar() {
  const scope = scopes('facade');
  const layoutItems = words.facade.layout;
  // `columns` and `rows` begin a statement at a line's start, or after a finished expression
  // (`columns 22 of bay rows (a, b)`); anywhere else they are the grid's size.
  const itemEnd = `(?=${anyOf(words.facade.reserved)})|(?=^\\s*${anyOf(layoutItems)})`;
  const layoutEnd = `${itemEnd}|(?<=[A-Za-z0-9_)])(?<!\\bof)(?=\\s+${anyOf(layoutItems)})`;
  const keyword = (word) => ({ match: `\\b(${word})\\b`, captures: { 1: { name: scope.keyword(word) } } });
  return {
    name: 'anygeo facade',
    scopeName: 'source.anygeo-facade',
    fileTypes: ['facade'],
    patterns: [
      { include: '#comment' },
      { include: '#param' },
      { include: '#layout' },
      { include: '#mesh' },
      { include: '#panel' },
      { include: '#expression' },
    ],
    repository: {
      ...shared('facade', scope),
      param: param(scope, itemEnd),
      // `columns N of SIZE`, `rows (a, b, ...)`.
      layout: {
        begin: captured(layoutItems),
        beginCaptures: { 1: { name: scope.keyword('layout') } },
        end: layoutEnd,
        name: scope.meta('layout'),
        patterns: [{ include: '#comment' }, keyword('of'), { include: '#expression' }],
      },
      mesh: {
        begin: '\\b(mesh)\\b',
        beginCaptures: { 1: { name: scope.keyword('mesh') } },
        end: itemEnd,
        name: scope.meta('mesh'),
        patterns: [{ include: '#comment' }, { include: '#string' }, { include: '#expression' }],
      },
      // `panel SELECTION PROPERTIES`.
      panel: {
        begin: '\\b(panel)\\b',
        beginCaptures: { 1: { name: scope.keyword('panel') } },
        end: itemEnd,
        name: scope.meta('panel'),
        patterns: [
          { include: '#comment' },
          { include: '#string' },
          { match: `${captured(words.facade.selectors)}(?=\\s*[0-9])`, captures: { 1: { name: scope.keyword('selector') } } },
          { match: '\\b(mirror)\\b(?:\\s+([xy])\\b)?', captures: { 1: { name: scope.keyword('mirror') }, 2: { name: scope.axis } } },
          ...words.facade.properties.filter((w) => w !== 'mirror').map(keyword),
          { include: '#argument' },
          { include: '#expression' },
        ],
      },
    },
  };
}

export const grammars = { rules: rulesGrammar(), facade: facadeGrammar() };

// Each scope's CodeMirror tag (as @lezer/highlight names them), by the scope's longest listed
// prefix; a scope listed as null takes its enclosing scope's tag (a comment's '#', a string's quotes).
export const tagsOfScopes = [
  ['comment', 'lineComment'],
  ['string', 'string'],
  ['constant.numeric', 'number'],
  ['constant.language', 'atom'],
  ['keyword.operator.range', 'operator'],
  ['keyword.operator.comparison', 'compareOperator'],
  ['keyword.operator.label', 'operator'],
  ['keyword.operator.spread', 'operator'],
  ['keyword.operator.arithmetic', 'arithmeticOperator'],
  ['keyword.operator.assignment', 'definitionOperator'],
  ['keyword.other.unit', 'unit'],
  ['keyword.control', 'moduleKeyword'],
  ['keyword', 'keyword'],
  ['entity.name.function', 'variableName.function.definition'],
  ['entity.name.variable', 'variableName.definition'],
  ['variable.parameter', 'variableName.local'],
  ['variable.function', 'variableName.function'],
  ['support.function', 'variableName.function.standard'],
  ['variable.language', 'variableName.standard'],
  ['variable.other.property', 'propertyName'],
  ['variable', 'variableName'],
  ['punctuation.definition.corners', 'angleBracket'],
  ['punctuation.definition', null],
  ['punctuation.accessor', 'derefOperator'],
  ['punctuation.separator', 'separator'],
  ['punctuation.section.parens', 'paren'],
  ['punctuation.section.brackets', 'squareBracket'],
  ['punctuation.section.block', 'brace'],
  ['invalid', 'invalid'],
];

// The tag of a token inside these scopes, outermost first; undefined for none (meta, source).
export function tagOfScopes(scopeStack) {
  for (let i = scopeStack.length - 1; i >= 0; --i) {
    let best;
    for (const [prefix, tag] of tagsOfScopes)
      if ((scopeStack[i] === prefix || scopeStack[i].startsWith(`${prefix}.`)) && (!best || prefix.length > best[0].length))
        best = [prefix, tag];
    if (best && best[1] !== null) return best[1];
  }
  return undefined;
}
