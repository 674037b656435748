// Runs the Khronos glTF validator (npm package gltf-validator) on each FILE and fails on any
// error or warning; infos and hints are listed but pass. External buffers and images are loaded
// from beside the file, so their contents are validated too.
//
// usage: node scripts/validate_gltf.mjs [--modules DIR] FILE.gltf|FILE.glb...
//   DIR: the node_modules folder that holds gltf-validator (default: build/node/node_modules
//   of this checkout, where `./dev.sh install` puts it)
//
// Exit codes: 0 every file is clean, 1 a file has errors or warnings (or cannot be read),
// 2 usage, 3 the validator is not installed.

import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
let modules = path.join(here, '..', 'build', 'node', 'node_modules');
const files = [];
const args = process.argv.slice(2);
for (let i = 0; i < args.length; ++i) {
    if (args[i] === '--modules' && i + 1 < args.length) {
        modules = args[++i];
    } else if (args[i].startsWith('-')) {
        console.error(`validate_gltf: unknown option ${args[i]}`);
        process.exit(2);
    } else {
        files.push(args[i]);
    }
}
if (files.length === 0) {
    console.error('usage: node scripts/validate_gltf.mjs [--modules DIR] FILE.gltf|FILE.glb...');
    process.exit(2);
}

let validator;
try {
    validator = createRequire(path.join(path.resolve(modules), 'cliphud.cjs'))('gltf-validator');
} catch {
    console.error(`validate_gltf: the glTF validator is not installed in ${modules}: ` +
                  'run ./dev.sh install (it runs npm ci --prefix build/node on scripts/node)');
    process.exit(3);
}

const severities = ['error', 'warning', 'info', 'hint'];
let failed = false;
for (const file of files) {
    let bytes;
    try {
        bytes = new Uint8Array(await readFile(file));
    } catch (e) {
        console.error(`validate_gltf: ${file}: cannot be read (${e.code ?? e})`);
        failed = true;
        continue;
    }
    const report = await validator.validateBytes(bytes, {
        uri: path.basename(file),
        maxIssues: 0,
        writeTimestamp: false,
        externalResourceFunction: async (uri) =>
            new Uint8Array(await readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)))),
    });
    const issues = report.issues;
    const counts = `${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
                   `${issues.numInfos} infos, ${issues.numHints} hints`;
    const bad = issues.numErrors > 0 || issues.numWarnings > 0;
    console.log(`${file}: ${bad ? 'FAILED' : 'ok'} (glTF validator ${validator.version()}: ${counts})`);
    for (const m of issues.messages) {
        console.log(`  ${severities[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? '/'}: ${m.message}`);
    }
    failed = failed || bad;
}
process.exit(failed ? 1 : 0);
