// ESLint for the project's JavaScript: the scene page's viewer (browser modules) and the
// Node.js test and benchmark scripts (which also hand functions to the browser to run).
import js from '@eslint/js';
import globals from 'globals';

export default [
  { ignores: ['build*/**', 'node_modules/**', 'demo-output/**'] },
  js.configs.recommended,
  {
    files: ['Rendering/WebViewer/src/**/*.js'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: globals.browser },
  },
  {
    files: ['Testing/**/*.mjs', 'Rendering/WebViewer/*.mjs', 'eslint.config.mjs'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...globals.node, ...globals.browser } },
  },
  { rules: { 'no-unused-vars': ['error', { argsIgnorePattern: '^_' }], eqeqeq: 'error', 'prefer-const': 'error' } },
];
