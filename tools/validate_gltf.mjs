// Validates a .glb with the Khronos glTF validator; prints the issue counts as JSON and exits 1
// on any error.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
const require = createRequire(import.meta.url);
const validator = require('gltf-validator');
const bytes = new Uint8Array(readFileSync(process.argv[2]));
const report = await validator.validateBytes(bytes);
console.log(JSON.stringify({ errors: report.issues.numErrors, warnings: report.issues.numWarnings,
                             messages: report.issues.messages.slice(0, 5).map(m => `${m.code}: ${m.message}`) }));
process.exit(report.issues.numErrors > 0 ? 1 : 0);
