// Builds the report *template*: one self-contained HTML file with the app, three.js, uPlot and all CSS
// inline. hsm's C++ side replaces the one placeholder with the run's data JSON.
//   node report/build.mjs OUT_FILE
import * as esbuild from 'esbuild';
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
export const PLACEHOLDER = '__HSM_REPORT_DATA_JSON__';

// The inlined libraries' notices (MIT licences ask for them); uPlot's own header is not a legal
// comment, so esbuild would drop it.
function notices() {
  const pkg = (n) => JSON.parse(readFileSync(join(here, 'node_modules', n, 'package.json'), 'utf8'));
  const t = pkg('three'), u = pkg('uplot');
  return `/*! hsm report. Inlined: three.js ${t.version} (${t.license}, Copyright 2010-2026 Three.js Authors); ` +
         `uPlot ${u.version} (${u.license}, Copyright (c) 2025 Leon Sorokin). */`;
}

export async function buildTemplate() {
  const js = await esbuild.build({
    banner: { js: notices() },
    entryPoints: [join(here, 'src/main.js')], bundle: true, format: 'iife', minify: true, write: false,
    target: ['es2020'], legalComments: 'eof', logLevel: 'warning',
  });
  const jsText = js.outputFiles[0].text;
  const cssIn = readFileSync(join(here, 'node_modules/uplot/dist/uPlot.min.css'), 'utf8') + '\n' +
                readFileSync(join(here, 'src/style.css'), 'utf8');
  const css = (await esbuild.transform(cssIn, { loader: 'css', minify: true })).code;

  // The inline blocks must not end their own element, and only the data block may hold the placeholder.
  if (/<\/script/i.test(jsText)) throw new Error('bundled JS contains "</script": it cannot be inlined');
  if (/<\/style/i.test(css)) throw new Error('CSS contains "</style": it cannot be inlined');
  if (jsText.includes(PLACEHOLDER) || css.includes(PLACEHOLDER)) throw new Error('bundle contains the data placeholder');

  const html = readFileSync(join(here, 'src/index.html'), 'utf8')
    .replace('/*__CSS__*/', () => css)      // functions: "$" in the bundle must not act as a pattern
    .replace('/*__JS__*/', () => jsText);
  const count = html.split(PLACEHOLDER).length - 1;
  if (count !== 1) throw new Error(`template has the placeholder ${count} times, expected exactly once`);
  if (/\b(src|href)\s*=\s*["']?(https?:)?\/\//i.test(html)) throw new Error('template refers to an external URL');
  return html;
}

if (import.meta.url === pathToFileURL(process.argv[1] || '').href) {
  const out = process.argv[2];
  if (!out) { console.error('usage: node report/build.mjs OUT_FILE'); process.exit(2); }
  try {
    const html = await buildTemplate();
    mkdirSync(dirname(resolve(out)), { recursive: true });
    writeFileSync(out, html);
    console.log(`report template: ${out} (${(html.length / 1024).toFixed(0)} KiB)`);
  } catch (e) {
    console.error(`report/build.mjs: error: ${e.message}`);
    process.exit(1);
  }
}
