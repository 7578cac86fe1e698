// zones.test.mjs: what the states mean (issue 10, section 4, last point). "Show perception zones" draws the
// predator's perception zones in the arena (the target wedges and the obstacle bands, from the run's thresholds),
// the policy table lights the row and column headings of the state the replay is in, and "How the prey decides"
// explains the prey's rule with the run's hazard distance.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { setup, openApp, ROOT, canvasStats, elementShot, screenshot } from './helpers.mjs';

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

/** The arena's picture at `step`, with the zones shown or not. */
async function picture(page, step, zones) {
  await page.locator('#show-zones').setChecked(zones);
  await showStep(page, step);
  return canvasStats(page, 'arena');
}

test('Show perception zones draws the zones, from the run\'s thresholds, and explains them', async () => {
  const { context, page, errors } = await openApp(env, `#c=${best}&start=4`, { viewport: { width: 1920, height: 1080 } });
  try {
    assert.equal(await page.locator('#zones-key').isHidden(), true, 'no key while the zones are not shown');
    const plain = await picture(page, 0, false);
    const zoned = await picture(page, 0, true);
    assert.notEqual(zoned.hash, plain.hash, 'ticking the box draws the zones');
    assert.ok(zoned.distinct > plain.distinct, 'in colours of their own');
    assert.equal(await page.locator('#zones-key').isVisible(), true, 'and says what they mean');
    await showStep(page, 12);
    await page.locator('#arena').scrollIntoViewIfNeeded();
    await screenshot(page, 'zones-1920x1080');
    await elementShot(page.locator('#arena'), 'zones-arena');
    assert.equal((await picture(page, 0, false)).hash, plain.hash, 'unticking it takes them away');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  // The same start with another target_near and obstacle_near: the robots stand where they did, the zones differ.
  const other = await openApp(env, `#c=${best}&start=4&target_near=50&obstacle_near=10`, { viewport: { width: 1920, height: 1080 } });
  try {
    const plain = await picture(other.page, 0, false);
    const zoned = await picture(other.page, 0, true);
    const first = await openApp(env, `#c=${best}&start=4`, { viewport: { width: 1920, height: 1080 } });
    try {
      assert.equal((await picture(first.page, 0, false)).hash, plain.hash, 'without the zones the two starts look the same');
      assert.notEqual((await picture(first.page, 0, true)).hash, zoned.hash, 'with them, the other thresholds show');
    } finally {
      await first.context.close();
    }
    assert.deepEqual(other.errors, []);
  } finally {
    await other.context.close();
  }
});

test('the policy table lights the headings of the current row and column as the replay plays', async () => {
  const { context, page, errors } = await openApp(env, `#c=${best}&start=3`);
  try {
    const lit = () => page.evaluate(() => ({
      rows: [...document.querySelectorAll('#policy-table tbody th.current')].map((th) => th.textContent.replace(/\u200b/g, '')),
      columns: [...document.querySelectorAll('#policy-table thead th.current')].map((th) => th.textContent.replace(/\u200b/g, '')),
      obstacle: document.getElementById('replay-obstacle').textContent,
      target: document.getElementById('replay-target').textContent,
      cell: document.querySelector('#policy-table .cell.current')?.dataset.state,
      state: document.getElementById('replay-state').textContent,
    }));
    const seen = new Set();
    for (let step = 0; step <= 12; step++) {
      await showStep(page, step);
      const l = await lit();
      assert.deepEqual(l.rows, [l.obstacle], `step ${step}: the row of the obstacle situation is lit`);
      assert.deepEqual(l.columns, [l.target], `step ${step}: the column of the target situation is lit`);
      assert.equal(l.state.split(' ')[0], l.cell, 'beside the lit cell');
      seen.add(`${l.obstacle}/${l.target}`);
    }
    assert.ok(seen.size > 1, 'the lit headings move as the episode goes on');
    await screenshot(page, 'zones-policy-headings');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('How the prey decides: the rule in words, with the run\'s prey hazard distance and the tie rule', async () => {
  for (const [hash, hazard] of [['', '40'], ['#seed=2&prey_hazard=55.5', '55.5']]) {
    const { context, page, errors } = await openApp(env, hash);
    try {
      await page.locator('#prey-rule summary').click();
      const text = await page.locator('#prey-rule-text').textContent();
      assert.match(text, new RegExp(`If that is ${hazard.replace('.', '\\.')} units away or more .*, it waits where it is`));
      assert.match(text, /farthest from that guess/);
      assert.match(text, /facing most directly away from the hazard/, 'the tie rule');
      assert.match(text, /Forwards, Right-Forward, Left-Forward, Rotate-Right, Rotate-Left, Backup-Right, Backup-Left/);
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  }
});
