// Step 5b of scripts/npm.sh: node scripts/npm-strip-comments.mjs TYPESCRIPT DIR
// Takes the comments out of every .js file under DIR (the package's dist):
// the documentation stays in the .d.ts files next to them, which is where
// editors read it; the JavaScript a page loads shrinks by about 6 KB
// gzipped (a fifth of the glue and half of the TypeScript layer are doc
// comments). TypeScript's own printer does it (`removeComments`, no other
// change: same target, same modules), so nothing in a string or a regular
// expression is touched.
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';

const [typescript, dir] = process.argv.slice(2);
if (!dir) throw new Error('usage: npm-strip-comments.mjs TYPESCRIPT_PACKAGE_DIR DIST_DIR');
const ts = createRequire(import.meta.url)(typescript);

const files = readdirSync(dir, { recursive: true }).filter((f) => f.endsWith('.js'));
if (files.length === 0) throw new Error(`no .js files under ${dir}`);
for (const file of files) {
  const path = join(dir, file);
  const source = readFileSync(path, 'utf8');
  const { outputText, diagnostics } = ts.transpileModule(source, {
    fileName: file,
    reportDiagnostics: true,
    compilerOptions: {
      allowJs: true,
      removeComments: true,
      target: ts.ScriptTarget.ESNext,
      module: ts.ModuleKind.ESNext,
      verbatimModuleSyntax: false,
    },
  });
  if (diagnostics?.length) {
    throw new Error(`${file}: ${diagnostics.map((d) => ts.flattenDiagnosticMessageText(d.messageText, '\n')).join('; ')}`);
  }
  writeFileSync(path, outputText);
}
