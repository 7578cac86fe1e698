// flash.test.mjs: the capture flash (www/motion.js). After a capture the arena animates a ring in steps of 50 ms, not
// on every animation frame (each redraw is a paint the page's thread pays for, time the workers lose at "As fast as
// possible"), and for a person who asks for reduced motion it stands still.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { setup, openApp, ROOT } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const gallery = JSON.parse(await readFile(path.join(ROOT, 'www', 'gallery.json'), 'utf8'));
const best = gallery.predators.find((p) => p.generation === 270).chromosome;

const frames = (page, n = 2) => page.evaluate((n) => new Promise((r) => {
  let k = 0;
  const f = () => (++k >= n ? r() : requestAnimationFrame(f));
  requestAnimationFrame(f);
}), n);

/** Counts the arena's canvas saves (every draw saves its state a fixed number of times) from now on. */
const countSaves = (page) => page.evaluate(() => {
  const proto = CanvasRenderingContext2D.prototype;
  if (!window.arenaSaves) {
    const save = proto.save;
    window.arenaSaves = 0;
    proto.save = function () { if (this.canvas.id === 'arena') window.arenaSaves += 1; return save.call(this); };
  }
  window.arenaSaves = 0;
});
const saves = (page) => page.evaluate(() => window.arenaSaves);

/** Animation frames and arena draws in `ms` of wall time, `perDraw` saves making one draw. */
async function drawsDuring(page, ms, perDraw) {
  await countSaves(page);
  const frameCount = await page.evaluate((ms) => new Promise((r) => {
    const t0 = performance.now();
    let n = 0;
    const f = (now) => { n += 1; if (now - t0 >= ms) r(n); else requestAnimationFrame(f); };
    requestAnimationFrame(f);
  }), ms);
  return { frames: frameCount, draws: (await saves(page)) / perDraw };
}

test('after a capture the flash redraws the arena 20 times a second, and not at all under reduced motion', async () => {
  const { context, page, errors } = await openApp(env, `#c=${best}&start=1`);
  try {
    // A start the predator captures the prey from.
    let captured = false;
    for (let start = 1; start <= 10 && !captured; start++) {
      await page.selectOption('#replay-start', String(start));
      await frames(page);
      captured = /captured at step/.test(await page.locator('#replay-step-text').textContent());
    }
    assert.ok(captured, 'one of the first fixed starts ends in a capture');
    // One draw of a step before the end (scrubbing pauses the replay): how many saves a draw makes.
    await page.locator('#replay-scrub').fill('1');
    await frames(page);
    await countSaves(page);
    await page.locator('#replay-scrub').fill('2');
    await frames(page, 3);
    const perDraw = await saves(page);
    assert.ok(perDraw >= 1, 'a draw saves the canvas state');
    const still = await drawsDuring(page, 500, perDraw);
    assert.equal(still.draws, 0, 'a paused step before the end is not redrawn');

    const last = await page.locator('#replay-scrub').getAttribute('max');
    await page.locator('#replay-scrub').fill(last);
    await frames(page);
    const flash = await drawsDuring(page, 1000, perDraw);
    assert.ok(flash.frames >= 30, `the page ran ${flash.frames} animation frames in a second`);
    assert.ok(flash.draws >= 10 && flash.draws <= 22, `the flash redrew the arena ${flash.draws} times in a second of ${flash.frames} frames`);

    await page.emulateMedia({ reducedMotion: 'reduce' });
    await frames(page, 3);
    const reduced = await drawsDuring(page, 700, perDraw);
    assert.equal(reduced.draws, 0, `under reduced motion the ring stands still (${reduced.draws} redraws in ${reduced.frames} frames)`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
