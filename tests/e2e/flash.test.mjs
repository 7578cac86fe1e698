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

/** Counts the arena's draws (ArenaView.draw, the module the page imported) from now on. */
const countDraws = (page) => page.evaluate(async () => {
  const { ArenaView } = await import('/pkg/predator_cga.js');
  if (!window.arenaDrawsCounted) {
    window.arenaDrawsCounted = true;
    const draw = ArenaView.prototype.draw;
    ArenaView.prototype.draw = function (...args) { window.arenaDraws += 1; return draw.apply(this, args); };
  }
  window.arenaDraws = 0;
});
const draws = (page) => page.evaluate(() => window.arenaDraws);

/** Animation frames and arena draws in `ms` of wall time. */
async function drawsDuring(page, ms) {
  await countDraws(page);
  const frameCount = await page.evaluate((ms) => new Promise((r) => {
    const t0 = performance.now();
    let n = 0;
    const f = (now) => { n += 1; if (now - t0 >= ms) r(n); else requestAnimationFrame(f); };
    requestAnimationFrame(f);
  }), ms);
  return { frames: frameCount, draws: await draws(page) };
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
    // Under reduced motion the last step (the capture) is drawn once, then stands still.
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.locator('#replay-scrub').fill('1');
    await frames(page);
    await countDraws(page);
    const last = await page.locator('#replay-scrub').getAttribute('max');
    await page.locator('#replay-scrub').fill(last);
    await frames(page, 3);
    assert.equal(await draws(page), 1, 'the capture is drawn once');
    const reduced = await drawsDuring(page, 700);
    assert.equal(reduced.draws, 0, `under reduced motion the ring stands still (${reduced.draws} redraws in ${reduced.frames} frames)`);

    // Without it, the ring grows, redrawn 20 times a second (60 a second, every frame, before www/motion.js).
    await page.emulateMedia({ reducedMotion: 'no-preference' });
    const flash = await drawsDuring(page, 1000);
    assert.ok(flash.draws >= 5 && flash.draws <= 1000 / 50 + 2, `the flash redrew the arena ${flash.draws} times in a second of ${flash.frames} frames`);
    await page.locator('#replay-scrub').fill('2');
    await frames(page);
    const paused = await drawsDuring(page, 500);
    assert.equal(paused.draws, 0, 'a paused step before the end is not redrawn');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
