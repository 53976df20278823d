#!/usr/bin/env node
// Validates glTF files with the Khronos glTF-Validator (npm package gltf-validator).
// Usage: node validate-gltf.mjs [--verbose] FILE...
// Prints one line per file: "<file>: N errors, N warnings, N infos, N hints"; with --verbose
// every issue below it. Exits 1 when any file has errors or cannot be read, 2 on bad usage.
// .gltf files load their buffers and images beside them through the resource loader, so
// the validator checks those too.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

function resourceLoader(file) {
  const folder = path.dirname(path.resolve(file));
  return async (uri) => new Uint8Array(await readFile(path.resolve(folder, decodeURIComponent(uri))));
}

async function validate(file, verbose) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: resourceLoader(file),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  if (verbose || issues.numErrors > 0) {
    const names = ['error', 'warning', 'info', 'hint'];
    for (const message of issues.messages) {
      if (!verbose && message.severity !== 0) continue;
      console.log(`  ${names[message.severity]} ${message.code} ${message.pointer ?? ''}: ${message.message}`);
    }
  }
  return issues.numErrors === 0;
}

const args = process.argv.slice(2);
const verbose = args.includes('--verbose');
const files = args.filter((arg) => arg !== '--verbose');
if (files.length === 0) {
  console.error('usage: node validate-gltf.mjs [--verbose] FILE...');
  process.exit(2);
}
let ok = true;
for (const file of files) {
  try {
    ok = (await validate(file, verbose)) && ok;
  } catch (error) {
    console.log(`${file}: cannot validate: ${error}`);
    ok = false;
  }
}
process.exit(ok ? 0 : 1);
