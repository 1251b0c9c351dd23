// The page's modules run in the browser; the tests under tests/studio and tests/editors run in node
// and hand functions to the browser (page.evaluate), so they see both sets of globals; this file,
// the formatter beside it and the benchmarks' scripts run in node; the npm package (js/) runs in
// both, its tests (tests/npm) in node; the playground's page and worker (playground/) and the
// configurator's page (configurator/) in the browser, their builders in node; the language
// server's tests (tests/lsp) in node, and the VS Code extension (editors/vscode) in VS Code's node.
// scripts/lint runs this from the repository root: eslint --config studio/web/eslint.config.js.
import js from '@eslint/js';
import globals from 'globals';

export default [
  js.configs.recommended,
  {
    files: ['studio/web/src/**/*.js'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: globals.browser },
  },
  {
    files: ['tests/studio/**/*.mjs', 'tests/editors/**/*.mjs', 'tests/playground/**/*.mjs', 'tests/configurator/**/*.mjs', 'tests/fabrication/**/*.mjs'],
    languageOptions: { ecmaVersion: 2024, sourceType: 'module', globals: { ...globals.node, ...globals.browser } },
  },
  {
    files: ['playground/*.js', 'configurator/*.js'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...globals.browser, ...globals.worker } },
  },
  {
    files: ['playground/worker.js'],
    languageOptions: { sourceType: 'script' },
  },
  {
    files: ['js/*.js'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...globals.node, ...globals.browser } },
  },
  {
    files: ['studio/web/*.js', 'bench/**/*.mjs', 'js/*.mjs', 'playground/*.mjs', 'configurator/*.mjs', 'tests/npm/**/*.mjs', 'tests/lsp/**/*.mjs'],
    languageOptions: { ecmaVersion: 2024, sourceType: 'module', globals: globals.node },
  },
  {
    files: ['editors/vscode/*.js'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'commonjs', globals: globals.node },
  },
];
