// eslint's findings as file:line:col: message (rule), one a line, like the compilers' and
// clang-tidy's, for scripts/lint (eslint 9 no longer ships a formatter that prints them so).
import path from 'node:path';

export default function format(results) {
  return results
    .flatMap((r) => r.messages.map((m) =>
      `${path.relative(process.cwd(), r.filePath)}:${m.line ?? 0}:${m.column ?? 0}: ${m.message} (${m.ruleId ?? 'parse'})`))
    .join('\n');
}
