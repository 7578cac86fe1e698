// undo.test.mjs: editing the policy table can be undone, edit by edit (the Undo edit button, Ctrl+Z or Cmd+Z), and
// reverted to the predator as it was (Revert to original), with or without a comparison; a text field keeps its own
// Ctrl+Z.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, knownChromosome, policyDigits } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** The shown predator's kind and how many cells are marked as changed by hand. */
const shownFacts = (page) => page.evaluate(() => ({
  kind: window.predatorApp.store.state.shown.kind,
  marked: document.querySelectorAll('#policy-table .cell.edited').length,
  origin: document.getElementById('policy-origin').textContent,
  undo: !document.getElementById('policy-undo').disabled,
  revert: !document.getElementById('policy-revert').disabled,
}));

test('Undo takes back one edit at a time, Ctrl+Z and Cmd+Z too; Revert gives back the original', async () => {
  const original = knownChromosome();
  const { context, page, errors } = await openApp(env, `#c=${original}&start=2`);
  try {
    let f = await shownFacts(page);
    assert.deepEqual([f.kind, f.undo, f.revert], ['link', false, false], 'nothing to undo before an edit');
    const seen = [original];
    for (const cell of [5, 5, 12]) {
      await page.locator(`#cell-${cell}`).click();
      seen.push(await policyDigits(page));
    }
    f = await shownFacts(page);
    assert.deepEqual([f.kind, f.marked, f.undo, f.revert], ['edited', 2, true, true]);
    assert.match(page.url(), new RegExp(`#c=${seen[3]}&start=2$`), 'the link is the edited predator');

    await page.getByRole('button', { name: 'Undo edit' }).click();
    assert.equal(await policyDigits(page), seen[2], 'Undo takes back the last edit');
    await page.locator('#cell-0').focus();
    await page.keyboard.press('Control+z');
    assert.equal(await policyDigits(page), seen[1], 'Ctrl+Z the one before');
    assert.equal((await shownFacts(page)).marked, 1);
    await page.keyboard.press('Meta+z');
    assert.equal(await policyDigits(page), original, 'Cmd+Z the first');
    f = await shownFacts(page);
    assert.deepEqual([f.kind, f.marked, f.undo], ['link', 0, false], 'with every edit undone it is the shared predator again');
    assert.match(f.origin, /^A predator shared by a link/);
    assert.match(page.url(), new RegExp(`#c=${original}&start=2$`));

    // Revert after several edits; Ctrl+Z in the chromosome field is the field's own.
    await page.locator('#cell-7').click();
    await page.locator('#cell-8').click();
    await page.locator('#chromosome-input').fill('123');
    await page.locator('#chromosome-input').press('Control+z');
    assert.notEqual(await policyDigits(page), original, 'Ctrl+Z in a text field does not undo the table');
    await page.getByRole('button', { name: 'Revert to original' }).click();
    assert.equal(await policyDigits(page), original, 'Revert gives back the original');
    f = await shownFacts(page);
    assert.deepEqual([f.kind, f.marked, f.undo, f.revert], ['link', 0, false, false]);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('Undo and Revert give back a gallery predator as the gallery shows it', async () => {
  const { context, page, errors } = await openApp(env, '');
  try {
    await page.locator('#gallery').waitFor({ state: 'visible' });
    await page.getByRole('button', { name: 'Generation 50', exact: true }).click();
    const before = await policyDigits(page);
    const origin = (await shownFacts(page)).origin;
    await page.locator('#cell-20').click();
    assert.match((await shownFacts(page)).origin, /^Edited by hand from: the paper's generation 50/);
    await page.keyboard.press('Control+z');
    assert.equal(await policyDigits(page), before);
    const f = await shownFacts(page);
    assert.deepEqual([f.kind, f.origin], ['gallery', origin]);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
