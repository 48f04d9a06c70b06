// Validates .glb files with the Khronos glTF-Validator (npm gltf-validator,
// installed in web/node_modules). Prints one summary line per file and
// exits 1 when any file has an error.
//   node scripts/validate-gltf.mjs FILE.glb [FILE.glb ...]
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';

const require = createRequire(new URL('../web/package.json', import.meta.url));
const validator = require('gltf-validator');

let failed = false;
for (const file of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), {
    maxIssues: 20,
  });
  const { numErrors, numWarnings, numInfos, messages } = report.issues;
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos`);
  for (const m of messages.filter((m) => m.severity <= 1)) {
    console.log(`  [${m.severity === 0 ? 'error' : 'warning'}] ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  }
  if (numErrors > 0) failed = true;
}
if (process.argv.length < 3) {
  console.error('usage: node scripts/validate-gltf.mjs FILE.glb [...]');
  process.exit(2);
}
process.exit(failed ? 1 : 0);
