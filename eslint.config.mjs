// ESLint for the app, the scripts and the tests (scripts/lint.sh): the recommended rules,
// ES modules, the globals of the browser, workers and Node. Formatting is prettier's job.
import js from '@eslint/js';
import globals from 'globals';

export default [
  // web/vendor holds third-party code kept as its authors wrote it
  { ignores: ['build/', 'dist/', 'node_modules/', 'web/wasm/', 'web/vendor/', 'tests/e2e/artifacts/'] },
  js.configs.recommended,
  {
    files: ['**/*.mjs', '**/*.js'],
    languageOptions: {
      ecmaVersion: 2023,
      sourceType: 'module',
      // nodeBuiltin: Node's globals without CommonJS's require and __dirname, as in a module
      globals: { ...globals.browser, ...globals.worker, ...globals.nodeBuiltin },
    },
    rules: {
      'no-unused-vars': ['error', { argsIgnorePattern: '^_', caughtErrors: 'none' }],
    },
  },
  {
    // code the browser tests run inside the page reads the page's own globals
    files: ['tests/e2e/**/*.mjs', 'tests/bench/**/*.mjs'],
    languageOptions: { globals: { demo: 'readonly' } },
  },
  {
    // prepended to the generated module, whose code reads these variables
    files: ['wasm-bindings/node-shim.js'],
    rules: { 'no-unused-vars': 'off' },
  },
];
