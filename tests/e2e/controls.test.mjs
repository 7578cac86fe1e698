// controls.test.mjs: Start makes the generation counter climb and Pause stops it; Step advances
// exactly one generation; the keyboard (Space, N, R, Tab) and the buttons' accessible names.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  setup, openApp, runHash, SMALL, readStatus, waitGeneration, settledStatus, confirmResetIfAsked,
} from './helpers.mjs';

// Long enough that no run finishes during a test (a finished run disables Start).
const LONG = { ...SMALL, generations: 300 };

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Waits `n` animation frames in the page (time for the loop to do something, were it running). */
const frames = (page, n) => page.evaluate((k) => new Promise((r) => {
  let i = 0; const f = () => (++i >= k ? r() : requestAnimationFrame(f)); requestAnimationFrame(f);
}), n);

const startLabel = (page) => page.locator('#start').textContent().then((t) => t.trim());

test('Start makes the generation counter climb, Pause stops it', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const s0 = await readStatus(page);
    assert.equal(s0.generation, -1, `nothing is evaluated before Start (status: "${s0.text}")`);
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    assert.equal(await startLabel(page), 'Pause', 'the Start button reads "Pause" while running');
    await waitGeneration(page, 4, { timeout: 20_000 }); // "> 3"
    const running = await readStatus(page);
    assert.match(running.state, /Running/, 'the status says Running');
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    assert.equal(await startLabel(page), 'Start', 'the button reads "Start" again after Pause');
    const paused = await settledStatus(page);
    assert.ok(paused.generation > 3, `generation > 3 after running (got ${paused.generation})`);
    assert.match(paused.state, /Paused/, 'the status says Paused');
    await frames(page, 40); // ~0.7 s of animation frames: a running loop would add generations
    const later = await readStatus(page);
    assert.equal(later.generation, paused.generation, 'the counter does not move while paused');
    assert.equal(later.fingerprint, paused.fingerprint, 'the fingerprint does not change while paused');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('Step advances exactly one generation while paused', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const step = page.getByRole('button', { name: 'Step', exact: true });
    let before = await readStatus(page);
    assert.equal(before.generation, -1, 'nothing evaluated yet');
    for (let i = 0; i < 3; i++) {
      await step.click();
      await waitGeneration(page, before.generation + 1, { timeout: 10_000 });
      const after = await settledStatus(page, 20);
      assert.equal(after.generation, before.generation + 1,
        `one Step goes from generation ${before.generation} to ${before.generation + 1} (got ${after.generation})`);
      assert.notEqual(after.fingerprint, before.fingerprint, 'the fingerprint changes with each generation');
      assert.equal(await startLabel(page), 'Start', 'Step does not start the run');
      before = after;
    }
    // Step on a running evolution pauses it and completes one generation.
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, before.generation + 2, { timeout: 10_000 });
    await step.click();
    const s1 = await settledStatus(page, 20);
    assert.equal(await startLabel(page), 'Start', 'Step pauses a running evolution');
    await frames(page, 30);
    assert.equal((await readStatus(page)).generation, s1.generation, 'and nothing more happens after that step');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('Step shows one generation more even when pressed while the shown one is on its fixed evaluation', async () => {
  // The paper's settings: generation 0 also runs the 100 fixed starts, in ten parts.
  const { context, page, errors } = await openApp(env, '#seed=5');
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    // Pause (as the button does) in the very frame that finds generation 0 recorded and its fixed
    // evaluation under way.
    await page.waitForFunction(() => {
      const app = window.predatorApp;
      const r = app.run;
      if (r.status().latest_generation === 0 && r.status().current_generation === 0 && r.status().progress > 0 && r.status().progress < 1) {
        app.setRunning(false);
        return true;
      }
      return false;
    }, null, { timeout: 30_000, polling: 'raf' });
    const paused = await settledStatus(page, 10);
    assert.equal(paused.generation, 0, 'paused with generation 0 shown');
    assert.ok(await page.evaluate(() => window.predatorApp.run.status().progress > 0), 'and its fixed evaluation under way');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    await waitGeneration(page, 1, { timeout: 20_000 });
    const stepped = await settledStatus(page, 20);
    assert.equal(stepped.generation, 1, 'one Step shows generation 1 (it finished generation 0 on the way)');
    assert.match(stepped.state, /Paused/);
    assert.equal(await page.evaluate(() => window.predatorApp.run.status().progress), 0, 'and generation 1 is complete');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('keyboard: Space starts and pauses, N steps, R resets (after confirming), Tab reaches the main buttons', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    // The buttons' accessible names.
    for (const name of ['Start', 'Step', 'Reset', 'Share', 'Export']) {
      assert.equal(await page.getByRole('button', { name, exact: true }).count(), 1,
        `exactly one button has the accessible name "${name}"`);
    }

    // Shortcuts act when focus is on the page, not in a field.
    await page.locator('h1').click();
    await page.keyboard.press('Space');
    await page.waitForFunction(() => document.getElementById('start').textContent.trim() === 'Pause', null, { timeout: 5_000 })
      .catch(() => {});
    assert.equal(await startLabel(page), 'Pause', 'Space starts the run');
    await waitGeneration(page, 2, { timeout: 10_000 });
    await page.keyboard.press('Space');
    await page.waitForFunction(() => document.getElementById('start').textContent.trim() === 'Start', null, { timeout: 5_000 })
      .catch(() => {});
    assert.equal(await startLabel(page), 'Start', 'Space pauses the run');
    const paused = await settledStatus(page, 20);

    await page.keyboard.press('n');
    await waitGeneration(page, paused.generation + 1, { timeout: 10_000 }).catch(() => {});
    const stepped = await settledStatus(page, 20);
    assert.equal(stepped.generation, paused.generation + 1, 'N steps exactly one generation');

    // R: the run has progress, so the page asks first (a <dialog>, or window.confirm which
    // openApp accepts); a reset run has nothing evaluated and the starting fingerprint.
    const fresh = await env.browser.newPage();
    await fresh.goto(env.base + runHash(LONG));
    await fresh.waitForFunction(() => !document.getElementById('start').disabled);
    const freshFingerprint = (await fresh.locator('#fingerprint').textContent()).trim();
    await fresh.close();
    // First "Keep it": nothing changes.
    await page.keyboard.press('r');
    const dialog = page.locator('#confirm-reset');
    await dialog.waitFor({ state: 'visible', timeout: 5_000 }).catch(() => {});
    assert.equal(await dialog.isVisible(), true, 'R on a run with progress asks before discarding it (#confirm-reset)');
    await page.locator('#confirm-keep').click();
    await dialog.waitFor({ state: 'hidden', timeout: 5_000 });
    const kept = await settledStatus(page, 10);
    assert.equal(kept.generation, stepped.generation, '"Keep it" keeps the run');
    assert.equal(kept.fingerprint, stepped.fingerprint, '"Keep it" keeps the fingerprint');
    // Then R again and discard.
    await page.locator('h1').click();
    await page.keyboard.press('r');
    assert.equal(await confirmResetIfAsked(page), true, 'the second R asks again');
    await page.waitForFunction(() => /not yet evaluated/.test(document.getElementById('status-generation').textContent), null, { timeout: 5_000 })
      .catch(() => {});
    const reset = await readStatus(page);
    assert.equal(reset.generation, -1, `R resets the run (status: "${reset.text}")`);
    assert.equal(reset.fingerprint, freshFingerprint, 'a reset run has the fingerprint of a fresh one');

    // Tab from the top of the page reaches Start, Step, Reset, Share and Export, in that order.
    await page.evaluate(() => { document.activeElement?.blur(); window.scrollTo(0, 0); });
    const seen = [];
    for (let i = 0; i < 40 && !seen.includes('export'); i++) {
      await page.keyboard.press('Tab');
      seen.push(await page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName));
    }
    const order = ['start', 'step', 'reset', 'share', 'export'].map((id) => seen.indexOf(id));
    assert.ok(order.every((k) => k >= 0), `Tab reaches every main button (focus went: ${seen.join(', ')})`);
    assert.deepEqual([...order].sort((a, b) => a - b), order, 'in the order Start, Step, Reset, Share, Export');
    // Space on a focused button activates that button (not the page shortcut): focus Step.
    await page.locator('#step').focus();
    const beforeSpace = await readStatus(page);
    await page.keyboard.press('Space');
    await waitGeneration(page, beforeSpace.generation + 1, { timeout: 10_000 });
    const afterSpace = await settledStatus(page, 20);
    assert.equal(afterSpace.generation, beforeSpace.generation + 1, 'Space on the focused Step button steps once');
    assert.equal(await startLabel(page), 'Start', 'and does not start the run');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
