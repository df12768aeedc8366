#!/usr/bin/env node
// Validates a glTF binary (.glb) with the Khronos glTF validator and exits
// non-zero when it reports any error or warning (infos and hints are
// printed as counts only). Usage: node validate_glb.js FILE.glb
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function main() {
  const file = process.argv[2];
  if (!file) {
    console.error('usage: node validate_glb.js FILE.glb');
    return 2;
  }
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 1000,
    // A .glb holds everything; an external resource would be an error anyway.
    externalResourceFunction: (uri) => Promise.reject(new Error(`unexpected external resource ${uri}`)),
  });
  const issues = report.issues;
  for (const m of issues.messages) {
    if (m.severity <= 1) console.log(`${['error', 'warning'][m.severity]} ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  const info = report.info || {};
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints; ` +
              `${info.animationCount || 0} animations, ${info.materialCount || 0} materials, ${info.drawCallCount || 0} draw calls`);
  return issues.numErrors === 0 && issues.numWarnings === 0 ? 0 : 1;
}

main().then((code) => process.exit(code), (err) => {
  console.error(`validate_glb: ${err && err.message ? err.message : err}`);
  process.exit(2);
});
