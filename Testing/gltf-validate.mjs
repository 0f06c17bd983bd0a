// The Khronos glTF validator on .glb files: prints each file's error and warning counts as JSON
// and exits 1 when any file has an error or a warning (infos and hints are allowed).
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node gltf-validate.mjs FILE.glb...');
  process.exit(2);
}
let failed = false;
const results = [];
for (const file of files) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, { uri: basename(file), maxIssues: 100 });
  const { numErrors, numWarnings } = report.issues;
  results.push({
    file,
    errors: numErrors,
    warnings: numWarnings,
    messages: report.issues.messages
      .filter((m) => m.severity <= 1)
      .map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`),
  });
  failed = failed || numErrors > 0 || numWarnings > 0;
}
console.log(JSON.stringify(results, null, 2));
process.exit(failed ? 1 : 0);
