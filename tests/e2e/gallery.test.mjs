// gallery.test.mjs: the gallery of the paper's predators. www/gallery.json is exactly what `cga gallery` prints (the
// best of generations 1, 50, 130, 270 and 300 of seed 1, trial 1), so the page's gallery can always be made again
// from the code; and each of its buttons shows that predator in the arena and the policy table.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { access, readFile } from 'node:fs/promises';
import path from 'node:path';
import { setup, openApp, ROOT, policyDigits, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Runs `cga gallery` (CGA_BIN, else the release build, else `cargo run --release`); resolves to its standard output. */
async function cgaGallery() {
  const release = path.join(ROOT, 'target', 'release', 'cga');
  const bin = process.env.CGA_BIN ?? await access(release).then(() => release, () => null);
  const [cmd, args] = bin ? [bin, ['gallery']] : ['cargo', ['run', '--release', '--quiet', '--bin', 'cga', '--', 'gallery']];
  const env2 = { ...process.env, PATH: `${process.env.HOME}/.cargo/bin:${process.env.PATH}` };
  return new Promise((resolve, reject) => {
    const p = spawn(cmd, args, { cwd: ROOT, env: env2, stdio: ['ignore', 'pipe', 'pipe'] });
    let out = ''; let err = '';
    p.stdout.on('data', (d) => { out += d; });
    p.stderr.on('data', (d) => { err += d; });
    p.on('error', reject);
    p.on('close', (code) => (code === 0 ? resolve(out) : reject(new Error(`${cmd} ${args.join(' ')} failed (${code}): ${err}`))));
  });
}

test('www/gallery.json is what `cga gallery` prints', { timeout: 600_000 }, async () => {
  const [printed, file] = await Promise.all([cgaGallery(), readFile(path.join(ROOT, 'www', 'gallery.json'), 'utf8')]);
  assert.equal(file, printed, 'the committed gallery is the command\'s output, byte for byte (remake it with `cga gallery > www/gallery.json`)');
  const g = JSON.parse(file);
  assert.deepEqual(g.predators.map((p) => p.generation), [1, 50, 130, 270, 300]);
  assert.deepEqual([g.seed, g.trial], [1, 1]);
});

test('each button of the gallery shows that predator', async () => {
  const { context, page, errors } = await openApp(env, '');
  try {
    const g = JSON.parse(await readFile(path.join(ROOT, 'www', 'gallery.json'), 'utf8'));
    await page.locator('#gallery').waitFor({ state: 'visible', timeout: 5_000 });
    const names = await page.locator('#gallery-buttons button').allTextContents();
    assert.deepEqual(names, ['Generation 1', 'Generation 50', 'Generation 130', 'Generation 270', 'Generation 300']);
    for (const p of [g.predators[3], g.predators[1]]) {
      await page.getByRole('button', { name: `Generation ${p.generation}`, exact: true }).click();
      assert.equal(await policyDigits(page), p.chromosome, `generation ${p.generation}'s predator is in the table`);
      assert.match(await page.locator('#policy-origin').textContent(), new RegExp(`The paper's generation ${p.generation}: the best predator of generation ${p.generation} of seed 1, trial 1`));
      assert.equal(await page.evaluate(() => window.predatorApp.store.state.shown.kind), 'gallery');
    }
    // The default run is seed 1: its trial 1 world is the gallery's, so the evaluation repeats the file's numbers.
    await page.getByRole('button', { name: 'Evaluate on the fixed starts' }).click();
    const p = g.predators[1];
    assert.match(await page.locator('#policy-score').textContent(), new RegExp(`fitness ${p.fitness.toFixed(1)}, captured the prey in ${Math.round(p.capture_rate * 100)} of 100`));
    await screenshot(page, 'gallery');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
