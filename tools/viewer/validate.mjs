// Test helper (tests/test_gltf.py): validate a .glb with the Khronos glTF validator
// (npm gltf-validator) and print its report as JSON on stdout.
// Usage: node validate.mjs motion.glb
import fs from 'node:fs';
import { validateBytes } from 'gltf-validator';

const report = await validateBytes(new Uint8Array(fs.readFileSync(process.argv[2])),
  { maxIssues: 100 });
process.stdout.write(JSON.stringify(report));
