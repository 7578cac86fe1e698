// compare.test.mjs: two predators compared side by side (issue 10, section 3). "Compare with…" next to the replay
// offers the paper's predators, another generation of the run, or an edited copy of the one shown; the two arenas
// replay from the same start and one transport steps both; each arena is captioned with its predator; the
// comparison is a link (`#c=…&vs=…&start=N`) kept in the address bar; it works stacked on a phone and in
// presentation mode. Both episodes are the core's: each arena's distances are the CLI's `cga replay` trace.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { setup, openApp, ROOT, knownChromosome, runCga, canvasStats, policyDigits, screenshot, stepTo, chooseGeneration } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const gallery = JSON.parse(await readFile(path.join(ROOT, 'www', 'gallery.json'), 'utf8'));
const byGeneration = Object.fromEntries(gallery.predators.map((p) => [p.generation, p.chromosome]));

/** The distance after each step of `cga replay --link LINK`, by step (index 0 is step 1). */
async function cliDistances(link) {
  const csv = await runCga(['replay', '--link', link]);
  const [head, ...rows] = csv.trim().split('\n');
  const col = head.split(',').indexOf('distance');
  return rows.map((r) => Number(r.split(',')[col]));
}

/** What the comparison shows: both captions, read-outs and the scrub position. */
function readCompare(page) {
  return page.evaluate(() => {
    const t = (id) => document.getElementById(id).textContent.trim();
    return {
      visible: !document.getElementById('compare-panel').hidden,
      labels: [t('compare-label-0'), t('compare-label-1')],
      readouts: [t('compare-readout-0'), t('compare-readout-1')],
      scrub: Number(document.getElementById('compare-scrub').value),
      outcome: t('compare-outcome'),
      hash: decodeURIComponent(location.hash),
    };
  });
}

/** The step and distance a read-out names ("step 3 of 100 · distance 120.7 · …"). */
function parseReadout(text) {
  const m = /step (\d+) of (\d+) · distance ([\d.]+)/.exec(text);
  assert.ok(m, `a read-out names its step and distance: ${text}`);
  return { step: Number(m[1]), steps: Number(m[2]), distance: Number(m[3]) };
}

/** Pauses both replays (if they play) and shows step `step`. */
async function pauseAt(page, step) {
  if ((await page.locator('#compare-play').textContent()) === 'Pause both') await page.locator('#compare-play').click();
  await page.locator('#compare-scrub').fill(String(step));
}

/** Waits for both arenas to have drawn (their pictures differ from a blank canvas). */
async function waitDrawn(page) {
  await page.waitForFunction(() => !document.getElementById('compare-panel').hidden
    && /distance/.test(document.getElementById('compare-readout-1').textContent), null, { timeout: 10_000 });
}

test('Compare with… the paper\'s generation 270: two arenas from the same start, stepped together, as the CLI traces them', { timeout: 120_000 }, async () => {
  const mine = byGeneration[1];
  const { context, page, errors } = await openApp(env, `#c=${mine}&start=3`);
  try {
    await page.getByRole('button', { name: 'Compare with…' }).click();
    const dialog = page.getByRole('dialog', { name: 'Compare this predator with…' });
    await dialog.waitFor({ state: 'visible' });
    await dialog.getByRole('button', { name: 'Generation 270', exact: true }).click();
    await waitDrawn(page);
    let c = await readCompare(page);
    assert.equal(c.visible, true, 'the comparison is shown');
    assert.match(c.labels[0], /^the paper's generation 1 · in the policy table$/);
    assert.match(c.labels[1], /^the paper's generation 270$/);
    assert.equal(c.hash, `#c=${mine}&vs=${byGeneration[270]}&start=3`, 'the address bar holds the comparison\'s link');
    assert.equal(await policyDigits(page), mine, 'the policy table still shows the predator of the left arena');

    // One transport for both: pause, go to the start, then step forward together.
    await pauseAt(page, 0);
    c = await readCompare(page);
    const [a0, b0] = c.readouts.map(parseReadout);
    assert.equal(a0.step, 0);
    assert.equal(b0.step, 0);
    assert.equal(a0.distance, b0.distance, 'both start from the same positions');
    const [cliA, cliB] = await Promise.all([
      cliDistances(`#c=${mine}&start=3`), cliDistances(`#c=${byGeneration[270]}&start=3`),
    ]);
    for (let k = 1; k <= 5; k++) {
      await page.getByRole('button', { name: 'Forward one step' }).click();
      c = await readCompare(page);
      const [a, b] = c.readouts.map(parseReadout);
      assert.equal(a.step, Math.min(k, cliA.length), 'the left arena moved on one step');
      assert.equal(b.step, Math.min(k, cliB.length), 'and so did the right one');
      assert.equal(a.distance.toFixed(1), cliA[a.step - 1].toFixed(1), `left, step ${k}: the CLI's distance`);
      assert.equal(b.distance.toFixed(1), cliB[b.step - 1].toFixed(1), `right, step ${k}: the CLI's distance`);
    }
    await page.getByRole('button', { name: 'Back one step' }).click();
    c = await readCompare(page);
    assert.deepEqual(c.readouts.map((r) => parseReadout(r).step), [4, 4], 'Back steps both back');
    assert.equal(c.scrub, 4);
    // The end of the longer episode; the shorter one stays on its last step.
    await page.locator('#compare-scrub').fill(String(Math.max(cliA.length, cliB.length)));
    c = await readCompare(page);
    const ends = c.readouts.map(parseReadout);
    assert.deepEqual(ends.map((e) => e.step), [cliA.length, cliB.length]);
    assert.match(c.outcome, /^The paper's generation 1 .*; the paper's generation 270 /, 'one sentence says how each episode ended');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const [left, right] = [await canvasStats(page, 'compare-arena-0'), await canvasStats(page, 'compare-arena-1')];
    assert.ok(left.distinct > 50 && right.distinct > 50, 'both arenas are drawn');
    assert.notEqual(left.hash, right.hash, 'and they differ');
    await screenshot(page, 'compare-1280x720');

    await page.getByRole('button', { name: 'Close comparison' }).click();
    c = await readCompare(page);
    assert.equal(c.visible, false, 'Close comparison closes it');
    assert.equal(c.hash, `#c=${mine}&start=3`, 'and the address goes back to the predator\'s link');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a comparison link opens the comparison, and a reload keeps it', async () => {
  const mine = knownChromosome();
  const hash = `#c=${mine}&vs=${byGeneration[130]}&start=2`;
  const { context, page, errors } = await openApp(env, hash);
  try {
    await waitDrawn(page);
    // The caption names the paper's generation once www/gallery.json has loaded (it relabels then).
    await page.waitForFunction(() => /paper's generation/.test(document.getElementById('compare-label-1').textContent));
    let c = await readCompare(page);
    assert.equal(c.visible, true);
    assert.deepEqual(c.labels, ['the shared predator · in the policy table', 'the paper\'s generation 130']);
    assert.match(await page.locator('#compare-start').textContent(), /fixed start 2 of 100/);
    assert.equal(c.hash, hash, 'the fragment is kept');
    await page.reload();
    await page.waitForFunction(() => !document.getElementById('start').disabled);
    await waitDrawn(page);
    c = await readCompare(page);
    assert.equal(c.visible, true, 'a reload shows the same comparison');
    assert.equal(c.hash, hash);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  // A malformed `vs` is refused like any bad link: nothing of it is used.
  const bad = await openApp(env, `#c=${mine}&vs=12x`);
  try {
    await bad.page.waitForFunction(() => !document.getElementById('notice').hidden);
    assert.match(await bad.page.locator('#notice-text').textContent(), /parameter 'vs' \(the predator compared with\)/);
    assert.equal(await bad.page.locator('#compare-panel').isHidden(), true);
    assert.deepEqual(bad.errors, []);
  } finally {
    await bad.context.close();
  }
});

test('an edited copy: the original beside the copy, edits to the copy replayed at once, Undo and Revert', async () => {
  const mine = byGeneration[270];
  const { context, page, errors } = await openApp(env, `#c=${mine}&start=1`);
  try {
    await page.getByRole('button', { name: 'Compare with…' }).click();
    await page.getByRole('button', { name: 'Compare with an edited copy' }).click();
    await waitDrawn(page);
    let c = await readCompare(page);
    assert.deepEqual(c.labels, ['original', 'the paper\'s generation 270 · in the policy table']);
    // Change the cell of the state the copy is in at the start, so its episode differs from the first step on.
    await pauseAt(page, 3);
    const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await frame();
    const before = { picture: await canvasStats(page, 'compare-arena-1'), readout: (await readCompare(page)).readouts[1] };
    const state = await page.evaluate(() => window.predatorApp.replay.world().replay(window.predatorApp.store.state.shown.policy, 1).frame(0).state);
    await page.locator(`#cell-${state}`).click();
    await page.waitForFunction(() => /edited copy/.test(document.getElementById('compare-label-1').textContent));
    await frame();
    c = await readCompare(page);
    assert.deepEqual(c.labels, ['original', 'edited copy · in the policy table']);
    const edited = (await policyDigits(page));
    assert.notEqual(edited, mine, 'the table shows the edited copy');
    assert.equal(c.hash, `#c=${edited}&vs=${mine}&start=1`, 'the link names the copy and the original');
    assert.equal(parseReadout(c.readouts[1]).step, 3, 'the comparison stays on the step shown');
    assert.notEqual(c.readouts[1], before.readout, 'the copy\'s episode is its new one');
    assert.notEqual((await canvasStats(page, 'compare-arena-1')).hash, before.picture.hash, 'and its arena shows it');
    assert.equal(parseReadout(c.readouts[0]).distance, parseReadout(before.readout).distance, 'the original\'s is unchanged');
    // Two more edits, then Undo (button and Ctrl+Z) and Revert.
    await page.locator('#cell-0').click();
    const once = await policyDigits(page);
    await page.locator('#cell-0').click();
    assert.notEqual(await policyDigits(page), once);
    await page.getByRole('button', { name: 'Undo edit' }).click();
    assert.equal(await policyDigits(page), once, 'Undo takes back the last edit');
    await page.locator('#cell-0').focus();
    await page.keyboard.press('Control+z');
    assert.equal(await policyDigits(page), edited, 'Ctrl+Z takes back the one before');
    await page.getByRole('button', { name: 'Revert to original' }).click();
    assert.equal(await policyDigits(page), mine, 'Revert gives back the original');
    c = await readCompare(page);
    assert.equal(c.labels[1], 'the paper\'s generation 270 · in the policy table');
    assert.equal(await page.locator('#policy-undo').isDisabled(), true, 'nothing is left to undo');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('another generation of this run, from the Compare dialog', { timeout: 120_000 }, async () => {
  const { context, page, errors } = await openApp(env, '#seed=42&population=24&generations=40&starts_per_generation=4&fixed_positions=8&fixed_interval=3&trials=2');
  try {
    await stepTo(page, 3);
    await chooseGeneration(page, 1);
    await page.getByRole('button', { name: 'Compare with…' }).click();
    await page.locator('#compare-generation').selectOption('0/3');
    await page.getByRole('button', { name: 'Compare with this generation' }).click();
    await waitDrawn(page);
    const c = await readCompare(page);
    assert.deepEqual(c.labels, ['generation 1 (trial 1) · in the policy table', 'generation 3 (trial 1)']);
    const best3 = await page.evaluate(() => window.predatorApp.run.best_policy(0, 3).text());
    assert.match(c.hash, new RegExp(`&vs=${best3}&start=\\d+&seed=42&`), 'the link names generation 3\'s best and the run\'s world');
    // Following the evolution again ends the comparison.
    await page.locator('#follow').check();
    assert.equal(await page.locator('#compare-panel').isHidden(), true);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('on a phone the two arenas are stacked; in presentation mode they are the centrepiece', async () => {
  const hash = `#c=${byGeneration[1]}&vs=${byGeneration[270]}&start=1`;
  for (const [name, viewport, extra] of [
    ['compare-390x844', { width: 390, height: 844 }, ''],
    ['compare-1920x1080', { width: 1920, height: 1080 }, ''],
    ['compare-present-1920x1080', { width: 1920, height: 1080 }, '&present'],
    ['compare-present-1280x720', { width: 1280, height: 720 }, '&present'],
  ]) {
    const { context, page, errors } = await openApp(env, hash + extra, { viewport });
    try {
      await waitDrawn(page);
      const boxes = await page.evaluate(() => ['compare-arena-0', 'compare-arena-1', 'compare-play', 'arena-panel'].map((id) => {
        const r = document.getElementById(id).getBoundingClientRect();
        return { x: r.x, y: r.y, w: r.width, h: r.height, bottom: r.bottom, right: r.right };
      }));
      const [a, b, play, single] = boxes;
      await screenshot(page, name);
      if (viewport.width < 600) {
        assert.ok(b.y >= a.bottom, 'stacked: the second arena is under the first');
        assert.ok(a.w >= 300 && a.right <= viewport.width, `each arena takes the phone's width (${a.w})`);
      } else {
        assert.ok(Math.abs(a.y - b.y) < 1 && b.x >= a.right, `side by side (${name}: ${JSON.stringify([a, b])})`);
        assert.ok(play.bottom <= viewport.height, 'the transport is above the fold');
      }
      if (extra) {
        assert.equal(single.w, 0, 'presenting a comparison, the single arena makes way');
        assert.ok(a.h >= (viewport.height >= 1000 ? 680 : 330), `the arenas are large (${a.h.toFixed(0)})`);
      }
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  }
});

test('compared with an edited copy at 1280×720 the table to edit is right under the comparison; presenting two predators names no hidden table', async () => {
  const { context, page, errors } = await openApp(env, `#c=${byGeneration[270]}&start=1`, { viewport: { width: 1280, height: 720 } });
  try {
    await page.getByRole('button', { name: 'Compare with…' }).click();
    await page.getByRole('button', { name: 'Compare with an edited copy' }).click();
    await waitDrawn(page);
    const box = (id) => page.evaluate((i) => {
      const r = document.getElementById(i).getBoundingClientRect();
      return { top: r.top + scrollY, bottom: r.bottom + scrollY, h: r.height };
    }, id);
    const [panel, policy, a0, a1, l1] = [await box('compare-panel'), await box('policy-panel'), await box('compare-arena-0'), await box('compare-arena-1'), await box('compare-label-1')];
    assert.ok(policy.top >= panel.bottom && policy.top - panel.bottom < 40, `the policy table's panel follows the comparison (${policy.top - panel.bottom} px under it)`);
    assert.ok(l1.h > 30, `the copy's caption wraps (${l1.h} px)`);
    assert.equal(a0.top, a1.top, 'and the arenas stay level all the same');
    await screenshot(page, 'compare-copy-1280x720');
    // Closing the comparison puts the table back in its place.
    await page.getByRole('button', { name: 'Close comparison' }).click();
    assert.ok((await box('policy-panel')).top > (await box('plot-panel')).top, 'closed, the table is back beside the arena');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  const presenting = await openApp(env, `#c=${byGeneration[1]}&vs=${byGeneration[270]}&start=1&present`, { viewport: { width: 1280, height: 720 } });
  try {
    await waitDrawn(presenting.page);
    const seen = await presenting.page.evaluate(() => ({
      table: document.getElementById('policy-panel').getClientRects().length > 0,
      labels: [0, 1].map((i) => document.getElementById(`compare-label-${i}`).textContent),
    }));
    assert.equal(seen.table, false, 'presenting two predators, the table is put away');
    assert.ok(!seen.labels.some((l) => /policy table/.test(l)), `and no caption names it (${seen.labels})`);
    assert.deepEqual(presenting.errors, []);
  } finally {
    await presenting.context.close();
  }
});

test('the Compare dialog does not offer the predator shown as its own opponent, however it came', async () => {
  const { context, page, errors } = await openApp(env, '#seed=42&population=24&generations=40&starts_per_generation=4&fixed_positions=8&fixed_interval=3&trials=2');
  try {
    await stepTo(page, 3);
    // Generation 2's best, pasted in as a chromosome: the same predator by another road.
    const digits = await page.evaluate(() => window.predatorApp.run.best_policy(0, 2).text());
    const others = await page.evaluate(() => [0, 1, 3].filter((g) => window.predatorApp.run.best_policy(0, g).text() !== window.predatorApp.run.best_policy(0, 2).text()));
    await page.locator('#files-panel summary').click();
    await page.locator('#chromosome-input').fill(digits);
    await page.locator('#chromosome-load').click();
    await page.getByRole('button', { name: 'Compare with…' }).click();
    const offered = await page.locator('#compare-generation option').evaluateAll((os) => os.map((o) => o.value));
    assert.ok(!offered.includes('0/2'), `generation 2, the predator shown, is not offered (${offered})`);
    for (const g of others) assert.ok(offered.includes(`0/${g}`), `generation ${g} is (${offered})`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
