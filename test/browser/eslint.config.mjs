// Lints the console page's JavaScript (app/web/) and this folder's test scripts:
//   test/browser/node_modules/.bin/eslint -c test/browser/eslint.config.mjs app/web test/browser
import js from './node_modules/@eslint/js/src/index.js';

const browser = { window: 'readonly', document: 'readonly', WebSocket: 'readonly', fetch: 'readonly',
  URLSearchParams: 'readonly', Image: 'readonly', setTimeout: 'readonly', console: 'readonly', performance: 'readonly' };
const node = { process: 'readonly', console: 'readonly', setTimeout: 'readonly', URL: 'readonly',
  clearTimeout: 'readonly', Buffer: 'readonly' };

export default [
  { ignores: ['test/browser/node_modules/**', 'app/web/vendor/**'] },
  js.configs.recommended,
  {
    files: ['app/web/**/*.js', 'app/web/**/*.mjs'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: browser },
    rules: { 'no-var': 'error', 'prefer-const': 'error', eqeqeq: 'error' },
  },
  {
    files: ['app/web/test/**/*.mjs', 'test/browser/**/*.mjs'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...node, ...browser } },
    rules: { 'no-var': 'error', 'prefer-const': 'error', eqeqeq: 'error' },
  },
];
