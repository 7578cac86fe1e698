// arena-svg.test.mjs: "Download arena (SVG)" saves the arena as the canvas shows it (issue 22): an SVG of the
// core's scene at the step shown, as large as the canvas, holding both robots, both trails and the step in words,
// with the perception zones when they are shown, and the sensors only when they are.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { setup, openApp, ROOT, ARTIFACTS } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const gallery = JSON.parse(await readFile(path.join(ROOT, 'www', 'gallery.json'), 'utf8'));
const best = gallery.predators.find((p) => p.generation === 270).chromosome;

/** Shows step `step` of the replay (paused) and waits for it to be drawn. */
async function showStep(page, step) {
  await page.locator('#replay-scrub').fill(String(step));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Presses the download button; resolves to the suggested name and the file's text. */
async function download(page, name) {
  const [d] = await Promise.all([page.waitForEvent('download', { timeout: 10_000 }), page.locator('#export-arena-svg').click()]);
  const file = path.join(ARTIFACTS, name);
  await d.saveAs(file);
  return { suggested: d.suggestedFilename(), text: await readFile(file, 'utf8') };
}

test('Download arena (SVG) saves the arena shown, with both robots', async () => {
  const { context, page, errors } = await openApp(env, `#c=${best}&start=4`);
  try {
    await page.locator('#replay-play').waitFor({ state: 'visible' });
    if ((await page.locator('#replay-play').textContent()).includes('Pause')) await page.locator('#replay-play').click();
    await showStep(page, 12);
    const side = await page.locator('#arena').evaluate((c) => c.clientWidth);
    const plain = await download(page, 'arena-step12.svg');
    assert.equal(plain.suggested, 'arena-step12.svg', 'named for the step shown');
    assert.match(plain.text, new RegExp(`^<svg xmlns="http://www.w3.org/2000/svg" width="${side}" height="${side}"`),
      `an SVG picture as large as the canvas (${side} px)`);
    for (const part of ['body predator', 'body prey', 'legs predator', 'legs prey', 'trail predator', 'trail prey']) {
      assert.equal((plain.text.match(new RegExp(`class="${part}"`, 'g')) ?? []).length, 1, `with the ${part}`);
    }
    assert.ok(plain.text.includes('>step 12 of 100</text>'), 'and the step in words');
    assert.ok(/class="sensor predator/.test(plain.text), 'the predator\'s sensors, as shown');
    assert.ok(!/class="zone /.test(plain.text), 'no zones while they are not shown');

    await page.locator('#show-zones').setChecked(true);
    await page.locator('#show-predator-sensors').setChecked(false);
    const zoned = await download(page, 'arena-step12-zones.svg');
    assert.equal((zoned.text.match(/class="zone /g) ?? []).length, 7, 'the seven target zones when shown');
    assert.ok(!/class="sensor predator/.test(zoned.text), 'and no predator sensors once they are hidden');
    assert.ok(/class="sensor prey/.test(zoned.text), 'while the prey\'s stay');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
