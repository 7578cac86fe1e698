// build-dist.mjs: writes dist/, the page as static files for any web server or folder (docs/hosting.md), from
// index.html, www/ and the wasm build in pkg/ (scripts/build-wasm.sh first; `npm run build` does both).
//
//   dist/index.html             the page, its URLs relative, pointing into this build's folder
//   dist/sw.js                  the service worker (www/sw.js with this build's version and file list)
//   dist/manifest.webmanifest   the web app manifest (name, icons, standalone window)
//   dist/<version>/www/…        the ES modules, styles, gallery and icons
//   dist/<version>/pkg/…        the wasm and its JS glue
//
// <version> is a hash of every file's content: the modules import each other by relative URLs, so one folder per
// build keeps them together, and a browser never mixes a cached file of one build with another build's page.
// Usage: node scripts/build-dist.mjs [--out DIR]   (default dist/; an existing DIR must be an earlier build or empty)
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { mkdir, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
/** The file in every build's root that says a folder is one (so an earlier build may be replaced). */
const MARK = '.predator-cga-dist';
/** The wasm build's files the page loads (not its TypeScript declarations or package.json). */
const PKG = ['predator_cga.js', 'predator_cga_bg.wasm'];
/** Files of www/ that are not the page's: the service worker goes to the root. */
const NOT_SHIPPED = new Set(['sw.js']);

/** The files under `dir` (relative paths, sorted). */
async function walk(dir, base = dir) {
  const out = [];
  for (const entry of await readdir(dir, { withFileTypes: true })) {
    const full = path.join(dir, entry.name);
    if (entry.name.startsWith('.')) continue;
    if (entry.isDirectory()) out.push(...await walk(full, base));
    else out.push(path.relative(base, full).split(path.sep).join('/'));
  }
  return out.sort();
}

/** Stops the build with a one-line reason. */
function fail(message) {
  throw new Error(message);
}

/** The output folder from `--out DIR`, else dist/. */
function outDir(args) {
  const i = args.indexOf('--out');
  if (i < 0) return path.join(ROOT, 'dist');
  if (!args[i + 1]) fail('--out needs a folder');
  return path.resolve(args[i + 1]);
}

/**
 * Builds into `out`; resolves to {version, files} (files: the page's paths relative to `out`). `stamp` (a line of
 * text, optional) goes into index.html as a comment, so the same sources give another version (the tests' new build).
 */
export async function buildDist(out, { stamp = '' } = {}) {
  for (const f of PKG) {
    if (!existsSync(path.join(ROOT, 'pkg', f))) fail(`pkg/${f} is missing: run bash scripts/build-wasm.sh first`);
  }
  const sources = [
    ...(await walk(path.join(ROOT, 'www'))).filter((f) => !NOT_SHIPPED.has(f)).map((f) => `www/${f}`),
    ...PKG.map((f) => `pkg/${f}`),
  ];
  const contents = new Map();
  for (const f of sources) contents.set(f, await readFile(path.join(ROOT, f)));
  let html = await readFile(path.join(ROOT, 'index.html'), 'utf8');
  if (stamp) html = html.replace('</head>', `  <!-- ${stamp.replace(/--/g, '- -')} -->\n</head>`);
  const worker = await readFile(path.join(ROOT, 'www', 'sw.js'), 'utf8');

  const hash = createHash('sha256');
  for (const [f, bytes] of [...contents, ['index.html', html], ['sw.js', worker]]) hash.update(`${f}\0`).update(bytes).update('\0');
  const version = hash.digest('hex').slice(0, 12);

  if (existsSync(out)) {
    const inside = await readdir(out);
    if (inside.length > 0 && !inside.includes(MARK)) fail(`${out} is not empty and is not an earlier build: not replacing it`);
    await rm(out, { recursive: true, force: true });
  }
  await mkdir(out, { recursive: true });
  for (const [f, bytes] of contents) {
    const to = path.join(out, version, f);
    await mkdir(path.dirname(to), { recursive: true });
    await writeFile(to, bytes);
  }

  // The page: its own files from this build's folder; the manifest, icon, build version and offline.js added.
  const page = html.replace(/(href|src)="www\//g, `$1="${version}/www/`);
  const head = [
    `<meta name="build" content="${version}">`,
    '<meta name="theme-color" content="#1f5fa8">',
    '<link rel="manifest" href="manifest.webmanifest">',
    `<link rel="apple-touch-icon" href="${version}/www/icons/icon-192.png">`,
    `<script type="module" src="${version}/www/offline.js"></script>`,
  ].map((l) => `  ${l}\n`).join('');
  if (!page.includes('</head>')) fail('index.html has no </head>');
  const built = page.replace('<link rel="icon" href="data:,">', `<link rel="icon" href="${version}/www/icons/icon.svg" type="image/svg+xml">`)
    .replace('</head>', `${head}</head>`);
  if (/(href|src)="(?!https?:|data:|#|[0-9a-f]{12}\/|manifest\.webmanifest)/.test(built.replace(/<a [^>]*>/g, ''))) {
    fail('index.html refers to a file outside www/: add it to the build');
  }
  await writeFile(path.join(out, 'index.html'), built);

  const manifest = {
    name: 'Evolving a predator robot (Parker & Gulcu)',
    short_name: 'Predator CGA',
    description: 'A cyclic genetic algorithm evolves the control program of a hexapod predator robot that hunts a prey.',
    start_url: './',
    scope: './',
    display: 'standalone',
    background_color: '#fbfaf6',
    theme_color: '#1f5fa8',
    icons: [
      { src: `${version}/www/icons/icon-192.png`, sizes: '192x192', type: 'image/png' },
      { src: `${version}/www/icons/icon-512.png`, sizes: '512x512', type: 'image/png' },
      { src: `${version}/www/icons/icon.svg`, sizes: 'any', type: 'image/svg+xml' },
    ],
  };
  await writeFile(path.join(out, 'manifest.webmanifest'), `${JSON.stringify(manifest, null, 2)}\n`);

  const files = ['index.html', 'manifest.webmanifest', ...[...contents.keys()].map((f) => `${version}/${f}`)];
  const placeholder = "const BUILD = { version: 'dev', files: [] };";
  if (!worker.includes(placeholder)) fail('www/sw.js has lost its BUILD line');
  await writeFile(path.join(out, 'sw.js'), worker.replace(placeholder, `const BUILD = ${JSON.stringify({ version, files })};`));
  await writeFile(path.join(out, MARK), `${version}\n`);
  return { version, files };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  try {
    const out = outDir(process.argv.slice(2));
    const { version, files } = await buildDist(out);
    let bytes = 0;
    for (const f of files) bytes += (await readFile(path.join(out, f))).length;
    console.log(`build-dist: ${path.relative(process.cwd(), out) || '.'}/ version ${version}: ${files.length} files, ${Math.round(bytes / 1024)} KiB`);
  } catch (e) {
    console.error(`build-dist: ${e.message}`);
    process.exit(1);
  }
}
