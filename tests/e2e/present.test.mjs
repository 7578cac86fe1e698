// present.test.mjs: presentation mode, for a class watching one screen. It is entered by the Present button, the
// key P, or `&present` in a link (so a prepared link opens in it), and left by Esc. The arena is the centrepiece
// (at 1920×1080 at least 800 px tall), the policy table beside it, Figure 5 smaller, the status in large type
// (≥ 24 px), every text ≥ 18 px, and the only controls are Start/Pause, Step, Reset, the speed, the Lesson (and the button
// that leaves). `#c=…&present` plays that predator's replay over and over from its start. And the normal view:
// at 1280×720 the arena and its replay controls fit above the fold; at 1920×1080 the arena is at least 600 px wide.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, knownChromosome, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const FULL_HD = { width: 1920, height: 1080 };

/** Boxes of the page's main parts, and facts about its text and controls. */
function facts(page) {
  return page.evaluate(() => {
    const box = (id) => {
      const r = document.getElementById(id).getBoundingClientRect();
      return { x: r.x, y: r.y, w: r.width, h: r.height, right: r.right, bottom: r.bottom };
    };
    const visible = (el) => el.checkVisibility({ visibilityProperty: true, opacityProperty: true })
      && el.getClientRects().length > 0 && !el.closest('.visually-hidden, [hidden]')
      && getComputedStyle(el).clipPath === 'none' && !/rect\(0/.test(getComputedStyle(el).clip)
      && el.getBoundingClientRect().width > 1 && el.getBoundingClientRect().right > 0; // (the skip link waits off-screen)
    // Every element that shows text of its own.
    const small = [];
    for (const el of document.body.querySelectorAll('*')) {
      if (!visible(el) || el.closest('svg, canvas')) continue;
      const own = [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
      if (!own) continue;
      const size = parseFloat(getComputedStyle(el).fontSize);
      if (size < 18) small.push(`${el.tagName.toLowerCase()}${el.id ? '#' + el.id : ''}.${el.className}: ${size}px "${el.textContent.trim().slice(0, 30)}"`);
    }
    const controls = [...document.querySelectorAll('button, select, input, textarea, summary, a[href]')]
      .filter((el) => visible(el) && !el.closest('#policy-table'))
      .map((el) => el.id || el.tagName.toLowerCase());
    return {
      presenting: document.body.classList.contains('presenting'),
      arena: box('arena'), policy: box('policy-table'), plot: box('plot'), scrub: box('replay-scrub'), play: box('replay-play'),
      statusSize: Math.min(...['status-state', 'status-generation', 'status-best'].map((id) => parseFloat(getComputedStyle(document.getElementById(id)).fontSize))),
      small, controls, scrollY: window.scrollY, innerHeight: window.innerHeight,
      presentLabel: document.getElementById('present').textContent.trim(),
    };
  });
}

test('presentation mode: the Present button and P enter it, Esc leaves it', async () => {
  const { context, page, errors } = await openApp(env, '', { viewport: FULL_HD });
  try {
    assert.equal((await facts(page)).presenting, false, 'the page opens in its normal view');
    await page.getByRole('button', { name: 'Present', exact: true }).click();
    let f = await facts(page);
    assert.equal(f.presenting, true, 'the Present button enters presentation mode');
    assert.equal(f.presentLabel, 'Leave presentation', 'and becomes the button that leaves it');
    await page.keyboard.press('Escape');
    assert.equal((await facts(page)).presenting, false, 'Esc leaves it');
    await page.locator('h1').click();
    await page.keyboard.press('p');
    assert.equal((await facts(page)).presenting, true, 'P enters it');
    await page.keyboard.press('p');
    assert.equal((await facts(page)).presenting, false, 'and P again leaves it');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('presentation mode at 1920×1080: a large arena, the policy table beside it, large type, four controls', async () => {
  const { context, page, errors } = await openApp(env, '#seed=3&present', { viewport: FULL_HD });
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Generation [1-9]/.test(document.getElementById('status-generation').textContent), null, { timeout: 30_000 });
    const f = await facts(page);
    await screenshot(page, 'present-1920x1080-running');
    assert.equal(f.presenting, true, '`&present` in the link opens in presentation mode');
    assert.ok(f.arena.h >= 800, `the arena is at least 800 px tall (${f.arena.h.toFixed(0)})`);
    assert.ok(f.arena.bottom <= f.innerHeight + 1 && f.scrollY === 0, `and fits the screen (bottom ${f.arena.bottom.toFixed(0)})`);
    assert.ok(f.policy.x >= f.arena.right && f.policy.y < f.arena.bottom && f.policy.bottom > f.arena.y,
      'the policy table stands beside the arena');
    assert.ok(f.plot.w * f.plot.h < 0.6 * f.arena.w * f.arena.h, `Figure 5 is smaller than the arena (${f.plot.w.toFixed(0)}×${f.plot.h.toFixed(0)})`);
    assert.ok(f.statusSize >= 24, `the status is in large type (${f.statusSize}px)`);
    assert.deepEqual(f.small, [], 'every text shown is at least 18 px');
    assert.deepEqual(f.controls.sort(), ['lesson-open', 'present', 'reset', 'speed', 'start', 'step'],
      'the only controls are Start/Pause, Step, Reset, the speed, the Lesson (docs/lesson.md) and the button that leaves');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('#c=…&present plays that predator\'s replay over and over from its start', async () => {
  const { context, page, errors } = await openApp(env, `#c=${knownChromosome()}&start=2&present`, { viewport: FULL_HD });
  try {
    assert.equal((await facts(page)).presenting, true);
    // The replay's speed is not among presentation mode's controls: set it as a person would have before.
    await page.evaluate(() => { document.getElementById('replay-speed').value = '60'; });
    const step = () => page.evaluate(() => Number(document.getElementById('replay-scrub').value));
    const max = await page.evaluate(() => Number(document.getElementById('replay-scrub').max));
    // It reaches its last step, then starts again from step 0 of the same start.
    await page.waitForFunction((m) => Number(document.getElementById('replay-scrub').value) === m, max, { timeout: 10_000 });
    await page.waitForFunction(() => Number(document.getElementById('replay-scrub').value) < 5, null, { timeout: 5_000 });
    await page.waitForFunction(() => Number(document.getElementById('replay-scrub').value) > 10, null, { timeout: 5_000 });
    assert.ok(await step() > 0, 'and plays on');
    assert.match(await page.locator('#arena-caption').textContent(), /fixed start 2 of 100/, 'from the same start');
    await page.keyboard.press('Escape');
    assert.equal((await facts(page)).presenting, false);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the normal view: at 1280×720 the arena and its replay controls fit above the fold; at 1920×1080 the arena is at least 600 px wide', async () => {
  for (const [vp, check] of [
    [{ width: 1280, height: 720 }, (f) => {
      assert.ok(f.scrub.bottom <= 720 && f.play.bottom <= 720 && f.arena.bottom <= 720,
        `the arena (bottom ${f.arena.bottom.toFixed(0)}) and its controls (bottom ${f.scrub.bottom.toFixed(0)}) are above the fold`);
      assert.ok(f.arena.w >= 380, `at a good size (${f.arena.w.toFixed(0)} px)`);
    }],
    [FULL_HD, (f) => assert.ok(f.arena.w >= 600, `the arena is at least 600 px wide (${f.arena.w.toFixed(0)})`)],
  ]) {
    const { context, page, errors } = await openApp(env, '', { viewport: vp });
    try {
      await page.waitForFunction(() => document.getElementById('loading').hidden);
      check(await facts(page));
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  }
});
