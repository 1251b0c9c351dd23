// The highlighting of .rules and .facade files in the page's editor: editors/language.mjs's
// TextMate grammars (the ones VS Code and Sublime Text read), run line by line as a CodeMirror
// stream parser, each scope given its @lezer/highlight tag there. One grammar, so the studio and
// the editors colour every token alike (tests/editors/codemirror.test.mjs compares them).
import { LanguageSupport, StreamLanguage } from '@codemirror/language';

import { grammars, tagOfScopes } from '../../../editors/language.mjs';

// The grammar's rules with includes resolved and regexes built; a region (begin/end) is known by
// its index in `regions`, which is what the parser's state holds.
function compile(grammar) {
  const regions = [];
  const compiled = new Map();
  const regex = (source) => new RegExp(source, 'dg');
  const leaves = (patterns) =>
    patterns.flatMap((p) => {
      if (p.include) return leaves([p.include === '$self' ? grammar : grammar.repository[p.include.slice(1)]]);
      if (!p.match && !p.begin) return leaves(p.patterns);
      return [rule(p)];
    });
  const rule = (p) => {
    if (compiled.has(p)) return compiled.get(p);
    const r = { name: p.name };
    compiled.set(p, r);
    if (p.match) {
      r.match = regex(p.match);
      r.captures = p.captures;
    } else {
      r.begin = regex(p.begin);
      r.beginCaptures = p.beginCaptures;
      r.end = regex(p.end);
      r.endCaptures = p.endCaptures;
      r.id = regions.push(r) - 1;
      r.patterns = leaves(p.patterns || []);
    }
    return r;
  };
  return { root: leaves(grammar.patterns), regions, scopeName: grammar.scopeName };
}

// The first match at or after `from` of the region's end or of its patterns, the end first at
// equal positions (as vscode-textmate orders them).
function firstMatch(line, from, end, patterns) {
  let best = null;
  const consider = (re, r, isEnd) => {
    re.lastIndex = from;
    const m = re.exec(line);
    if (m && (!best || m.index < best.m.index)) best = { m, r, isEnd };
  };
  if (end) consider(end, null, true);
  for (const r of patterns) consider(r.match || r.begin, r, false);
  return best;
}

function streamParser(grammar) {
  const { root, regions, scopeName } = compile(grammar);
  const scopesOf = (stack) => [scopeName, ...stack.map((id) => regions[id].name).filter(Boolean)];

  // The match's pieces as [end, tag] pairs: its captures, and between them the rule's own scope.
  const pieces = (m, base, name, captures) => {
    const outer = name ? [...base, name] : base;
    const start = m.index,
      stop = m.index + m[0].length;
    const out = [];
    let at = start;
    for (const [group, { name: scope }] of Object.entries(captures || {})) {
      const span = m.indices[group];
      if (!span || span[0] === span[1]) continue;
      if (span[0] > at) out.push(span[0], tagOfScopes(outer) || null);
      out.push(span[1], tagOfScopes([...outer, scope]) || null);
      at = span[1];
    }
    if (stop > at || out.length === 0) out.push(stop, tagOfScopes(outer) || null);
    return out;
  };

  const popEmptyEnds = (state, line, pos) => {
    for (;;) {
      const top = regions[state.stack[state.stack.length - 1]];
      if (!top) return;
      top.end.lastIndex = pos;
      const m = top.end.exec(line);
      if (!m || m.index !== pos || m[0].length) return;
      state.stack.pop();
    }
  };

  return {
    name: grammar.scopeName.replace('source.', ''),
    startState: () => ({ stack: [], pending: [] }),
    blankLine: (state) => popEmptyEnds(state, '', 0),
    token(stream, state) {
      const tag = next(stream, state);
      // A region that ends at the line's end ends there, though nothing is left to read.
      if (stream.eol() && !state.pending.length) popEmptyEnds(state, stream.string, stream.pos);
      return tag;
    },
    languageData: { commentTokens: { line: '#' } },
  };

  function next(stream, state) {
    if (state.pending.length) {
      const [end, tag] = state.pending.splice(0, 2);
      stream.pos = end;
      return tag;
    }
    const line = stream.string;
    for (;;) {
      const top = regions[state.stack[state.stack.length - 1]];
      const base = scopesOf(state.stack);
      const found = firstMatch(line, stream.pos, top && top.end, top ? top.patterns : root);
      if (!found) {
        stream.skipToEnd();
        return tagOfScopes(base) || null;
      }
      const { m, r, isEnd } = found;
      if (m.index > stream.pos) {
        stream.pos = m.index;
        return tagOfScopes(base) || null;
      }
      if (m[0].length === 0) {
        // A region ending before its next item: close it and look again from here. An empty match
        // of anything else would not advance, so it is taken as no match.
        if (isEnd) {
          state.stack.pop();
          continue;
        }
        stream.next();
        return tagOfScopes(base) || null;
      }
      let out;
      if (isEnd) {
        out = pieces(m, scopesOf(state.stack.slice(0, -1)), top.name, top.endCaptures);
        state.stack.pop();
      } else if (r.match) {
        out = pieces(m, base, r.name, r.captures);
      } else {
        out = pieces(m, base, r.name, r.beginCaptures);
        state.stack.push(r.id);
      }
      state.pending = out.slice(2);
      stream.pos = out[0];
      return out[1];
    }
  }
}

export const rulesLanguage = new LanguageSupport(StreamLanguage.define(streamParser(grammars.rules)));
export const facadeLanguage = new LanguageSupport(StreamLanguage.define(streamParser(grammars.facade)));

// The language of a file by its name: .facade files are facades, anything else a rule file.
export function languageForPath(path) {
  return /\.facade$/i.test(path) ? facadeLanguage : rulesLanguage;
}
