// lesson.test.mjs: the guided tour of the paper (www/lesson.js, its script www/lesson.json). The Lesson button opens
// step 1; Next/Back (buttons and arrow keys) walk every step, each a labelled region that takes the focus, sets the
// page up (the predator shown, the comparison, Step and Start) and outlines the part it is about, and the address
// says `lesson=N`; Esc leaves. Walked end to end at 1280×720 and on a phone (390×844), axe finding no violation at
// any step; every step opens from its own link; the tour works in presentation mode.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { setup, openApp, axeViolations, runHash, SMALL, ROOT, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const script = JSON.parse(await readFile(path.join(ROOT, 'www', 'lesson.json'), 'utf8'));
const STEPS = script.steps.length;
/** A small run, so that the steps that press Step and Start keep the machine free. */
const SMALL_RUN = runHash(SMALL);

/** What the tour shows now. */
function tour(page) {
  return page.evaluate(() => {
    const panel = document.getElementById('lesson');
    const pointed = [...document.querySelectorAll('.lesson-point')];
    const label = (panel.getAttribute('aria-labelledby') ?? '').split(/\s+/)
      .map((id) => document.getElementById(id)?.textContent.trim() ?? '').join(' ');
    const r = pointed[0]?.getBoundingClientRect();
    return {
      open: !panel.hidden && panel.getClientRects().length > 0,
      role: panel.tagName === 'SECTION' && panel.hasAttribute('aria-labelledby') ? 'region' : panel.getAttribute('role'),
      label,
      count: document.getElementById('lesson-count').textContent.trim(),
      title: document.getElementById('lesson-title').textContent.trim(),
      focusInPanel: panel.contains(document.activeElement),
      focus: document.activeElement?.id ?? '',
      pointed: pointed.map((el) => el.id || el.className),
      // On screen, and not under the tour (a sheet at the bottom of a narrow screen).
      pointedOnScreen: Boolean(r) && r.bottom > 0 && r.top < Math.min(innerHeight, panel.getBoundingClientRect().top || innerHeight) - 20
        && r.right > 0 && r.left < innerWidth,
      hash: location.hash,
      caption: document.getElementById('arena-caption').textContent,
      comparing: !document.getElementById('compare-panel').hidden,
      compareLabels: [0, 1].map((i) => document.getElementById(`compare-label-${i}`).textContent),
      back: document.getElementById('lesson-back').disabled,
      next: document.getElementById('lesson-next').disabled,
      presenting: document.body.classList.contains('presenting'),
      status: document.getElementById('status-state').textContent,
    };
  });
}

/** Waits until the tour shows step `n`, set up and pointed (a frame after the step). */
async function waitStep(page, n) {
  await page.waitForFunction((k) => {
    const c = document.getElementById('lesson-count')?.textContent ?? '';
    return new RegExp(`step ${k} of`).test(c) && document.getElementById('lesson').contains(document.activeElement);
  }, n, { timeout: 10_000 });
  return tour(page);
}

/** Checks what step `n` must show (its text from the script, its setup). */
function checkStep(t, n, where) {
  const s = script.steps[n - 1];
  assert.ok(t.open, `${where}: the tour is open at step ${n}`);
  assert.equal(t.role, 'region', `${where}: step ${n} is a region`);
  assert.match(t.label, new RegExp(`step ${n} of ${STEPS}`), `${where}: the region's name says which step`);
  assert.ok(t.label.includes(s.title), `${where}: and its title (${t.label})`);
  assert.equal(t.title, s.title, `${where}: step ${n}'s title is the script's`);
  assert.ok(t.focusInPanel, `${where}: the focus moved to step ${n} (it is on ${t.focus})`);
  assert.ok(t.pointed.length === 1, `${where}: step ${n} points at one part of the page (${t.pointed})`);
  assert.match(t.hash, new RegExp(`lesson=${n}(&|$)`), `${where}: the address opens step ${n} (${t.hash})`);
  assert.equal(t.back, n === 1, `${where}: Back is off only at the first step`);
  assert.equal(t.next, n === STEPS, `${where}: Next is off only at the last step`);
  const { predator, versus } = s.setup;
  if (versus) {
    assert.ok(t.comparing, `${where}: step ${n} compares two predators`);
    assert.ok(t.compareLabels[0].includes(`generation ${predator.gallery}`) && t.compareLabels[1].includes(`generation ${versus.gallery}`),
      `${where}: the paper's generations ${predator.gallery} and ${versus.gallery} side by side (${t.compareLabels})`);
  } else {
    assert.ok(!t.comparing, `${where}: step ${n} compares nothing`);
    if (predator?.gallery) assert.match(t.caption, new RegExp(`paper's generation ${predator.gallery}\\b`), `${where}: step ${n} shows the paper's generation ${predator.gallery} (${t.caption})`);
  }
}

for (const viewport of [{ width: 1280, height: 720, name: 'desktop' }, { width: 390, height: 844, name: 'phone' }]) {
  test(`the tour walks end to end at ${viewport.width}×${viewport.height}, with no axe violation at any step`, async () => {
    const { context, page, errors } = await openApp(env, SMALL_RUN, { viewport, bypassCSP: true });
    try {
      await page.getByRole('button', { name: 'Lesson', exact: true }).click();
      for (let n = 1; n <= STEPS; n++) {
        const t = await waitStep(page, n);
        checkStep(t, n, `${viewport.name}, forwards`);
        if (n === 8) assert.equal(t.status.trim(), 'Running', 'step 8 presses Start');
        // The part pointed at is brought into view (beside the tour, or above it on a phone).
        assert.ok(t.pointedOnScreen, `${viewport.name}: the part step ${n} is about is on screen (${t.pointed})`);
        assert.deepEqual(await axeViolations(page), [], `${viewport.name}: axe at step ${n}`);
        if (n === 1 || n === 9) await screenshot(page, `lesson-${viewport.name}-step${n}`);
        if (n < STEPS) {
          // Next by button and by the arrow key, in turn.
          if (n % 2) await page.locator('#lesson-next').click();
          else await page.keyboard.press('ArrowRight');
        }
      }
      // At the last step Next does nothing; Back and ArrowLeft walk back.
      await page.keyboard.press('ArrowRight');
      checkStep(await tour(page), STEPS, `${viewport.name}, past the end`);
      await page.keyboard.press('ArrowLeft');
      checkStep(await waitStep(page, STEPS - 1), STEPS - 1, `${viewport.name}, backwards`);
      await page.locator('#lesson-back').click();
      checkStep(await waitStep(page, STEPS - 2), STEPS - 2, `${viewport.name}, backwards`);
      // Esc leaves: the tour closes, the address forgets it and the focus goes back to the Lesson button.
      await page.keyboard.press('Escape');
      const t = await tour(page);
      assert.ok(!t.open, 'Esc leaves the tour');
      assert.doesNotMatch(t.hash, /lesson/, 'and the address no longer opens it');
      assert.equal(t.focus, 'lesson-open', 'the focus goes back to the Lesson button');
      assert.equal(t.pointed.length, 0, 'nothing is pointed at any more');
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  });
}

test('every step opens from its link (`lesson=N`, alone or in any link), a bad one is said', async () => {
  for (let n = 1; n <= STEPS; n++) {
    const hash = n % 3 === 0 ? `${SMALL_RUN}&lesson=${n}` : `#lesson=${n}`;
    const { context, page, errors } = await openApp(env, hash);
    try {
      checkStep(await waitStep(page, n), n, `link ${hash}`);
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  }
  // In a predator's link, and past the end (the last step opens, and the page says so).
  const { context, page } = await openApp(env, `#c=${'0'.repeat(64)}&start=2&lesson=99`);
  try {
    checkStep(await waitStep(page, STEPS), STEPS, 'lesson=99');
    assert.match(await page.locator('#notice-text').textContent(), new RegExp(`The lesson has ${STEPS} steps`));
  } finally {
    await context.close();
  }
  const bad = await openApp(env, '#lesson=two');
  try {
    assert.match(await bad.page.locator('#notice-text').textContent(), /lesson=two is not a step of the lesson/);
    assert.ok(!(await tour(bad.page)).open, 'a bad step opens no tour');
  } finally {
    await bad.context.close();
  }
});

test('the tour works in presentation mode: Esc leaves the tour first, then presentation', async () => {
  for (const viewport of [{ width: 1280, height: 720 }, { width: 1920, height: 1080 }]) {
    const { context, page, errors } = await openApp(env, `${SMALL_RUN}&present&lesson=2`, { viewport, bypassCSP: true });
    try {
      let t = await waitStep(page, 2);
      assert.ok(t.presenting, 'the link opens presentation mode and the tour together');
      checkStep(t, 2, `presenting ${viewport.width}`);
      assert.match(t.hash, /lesson=2&present|present.*lesson=2/);
      // The tour's text is readable on a projector, and it covers none of the arena.
      const f = await page.evaluate(() => {
        const lesson = document.getElementById('lesson').getBoundingClientRect();
        const arena = document.getElementById('arena').getBoundingClientRect();
        const sizes = [...document.querySelectorAll('#lesson p, #lesson blockquote, #lesson button')].map((el) => parseFloat(getComputedStyle(el).fontSize));
        return { overlap: lesson.left < arena.right && arena.left < lesson.right && lesson.top < arena.bottom && arena.top < lesson.bottom, smallest: Math.min(...sizes) };
      });
      assert.ok(!f.overlap, `presenting at ${viewport.width}: the tour does not cover the arena`);
      assert.ok(f.smallest >= 18, `presenting at ${viewport.width}: the tour's text is at least 18 px (${f.smallest})`);
      assert.deepEqual(await axeViolations(page), [], `axe presenting at ${viewport.width}`);
      await screenshot(page, `lesson-present-${viewport.width}`);
      await page.keyboard.press('ArrowRight');
      t = await waitStep(page, 3);
      checkStep(t, 3, 'presenting');
      await page.keyboard.press('Escape');
      t = await tour(page);
      assert.ok(!t.open && t.presenting, 'Esc leaves the tour, presentation stays');
      await page.keyboard.press('Escape');
      assert.ok(!(await tour(page)).presenting, 'a second Esc leaves presentation');
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  }
});
