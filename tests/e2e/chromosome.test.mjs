// chromosome.test.mjs: a chromosome round-trips through copy → edit → paste → copy and through
// the JSON export → import; a share link #c=<64 digits> opens that chromosome in the policy
// table and the replay.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import {
  setup, openApp, runHash, SMALL, MOVES, readStatus, settledStatus, stepTo,
  policyCells, policyDigits, cellCode, knownChromosome, screenshot, ARTIFACTS, chooseGeneration,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Clicks "Copy chromosome"; returns {field, clipboard} (the text field and the clipboard). */
async function copyChromosome(page) {
  await page.evaluate(() => navigator.clipboard.writeText(''));
  await page.locator('#chromosome-copy').click();
  await page.waitForFunction(() => /^[0-7]{64}$/.test(document.getElementById('chromosome-input').value), null, { timeout: 5_000 })
    .catch(() => {});
  const field = await page.locator('#chromosome-input').inputValue();
  const clipboard = await page.evaluate(() => navigator.clipboard.readText()).catch((e) => `clipboard unreadable: ${e}`);
  return { field, clipboard };
}

test('copy → edit a cell → copy → paste a known chromosome → copy round-trips the text', async () => {
  const { context, page, errors } = await openApp(env, runHash(SMALL));
  try {
    // Evaluate two generations so there is a best predator to show.
    await stepTo(page, 1);
    assert.equal((await policyCells(page)).count, 64, 'the policy table has 64 cell buttons');

    const first = await copyChromosome(page);
    assert.match(first.field, /^[0-7]{64}$/, `Copy chromosome puts 64 octal digits in the field (got "${first.field}")`);
    assert.equal(first.clipboard, first.field, 'and on the clipboard');
    assert.equal(await policyDigits(page), first.field, 'the policy table shows the copied chromosome');

    // Click cell 9 (obstacle near_right, target near_right): its movement moves to the next code.
    const cell = 9;
    const was = Number(first.field[cell]);
    await page.locator(`#policy-table button[data-state="${cell}"]`).click();
    await page.waitForFunction(([s, code]) => {
      const b = document.querySelector(`#policy-table button[data-state="${s}"]`);
      return b && !b.getAttribute('aria-label').includes(`: ${code};`);
    }, [cell, MOVES[was]], { timeout: 5_000 }).catch(() => {});
    const edited = await policyDigits(page);
    const want = first.field.slice(0, cell) + String((was + 1) % 8) + first.field.slice(cell + 1);
    assert.equal(edited, want, `clicking cell ${cell} changes only it, from ${MOVES[was]} to ${MOVES[(was + 1) % 8]}`);
    const second = await copyChromosome(page);
    assert.equal(second.field, want, 'Copy chromosome gives the edited chromosome');
    assert.equal(second.clipboard, want, 'and the clipboard holds it');

    // Paste a known chromosome and load it.
    const known = knownChromosome();
    await page.locator('#chromosome-input').fill(known);
    await page.locator('#chromosome-load').click();
    await page.waitForFunction((k) => {
      const cells = [...document.querySelectorAll('#policy-table button[data-state]')];
      return cells.length === 64 && cells.every((b) => b.getAttribute('aria-label')?.includes(`: ${k[Number(b.dataset.state)]};`));
    }, [...known].map((d) => MOVES[Number(d)]), { timeout: 5_000 }).catch(() => {});
    assert.equal(await policyDigits(page), known, 'Load chromosome shows the pasted chromosome in the table');
    assert.equal(await page.locator('#chromosome-error').textContent(), '', 'no error for a valid chromosome');
    const third = await copyChromosome(page);
    assert.equal(third.field, known, 'copying it again gives the same 64 digits');
    assert.equal(third.clipboard, known, 'on the clipboard too');

    // A malformed paste is explained beside the field and changes nothing.
    await page.locator('#chromosome-input').fill(known.slice(0, 63) + '8');
    await page.locator('#chromosome-load').click();
    await page.waitForFunction(() => document.getElementById('chromosome-error').textContent.length > 0, null, { timeout: 5_000 }).catch(() => {});
    const message = await page.locator('#chromosome-error').textContent();
    assert.match(message, /64|'8'|"8"|0-7/, `a chromosome with an 8 is refused with a reason (got "${message}")`);
    assert.equal(await policyDigits(page), known, 'and the table still shows the last good chromosome');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('Export downloads the run as JSON; opening that file shows the same run (fingerprint, best chromosomes)', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 5 }));
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 30_000 });
    const done = await settledStatus(page);
    const [download] = await Promise.all([
      page.waitForEvent('download', { timeout: 10_000 }),
      page.getByRole('button', { name: 'Export', exact: true }).click(),
    ]);
    const file = path.join(ARTIFACTS, download.suggestedFilename() || 'run.json');
    await download.saveAs(file);
    const json = JSON.parse(await readFile(file, 'utf8'));
    assert.equal(json.fingerprint, done.fingerprint, 'the exported file carries the fingerprint the status line shows');
    assert.equal(json.seed, 42, 'and the seed');
    assert.equal(json.trials.length, 2, 'and both trials');

    // Open it again (in a fresh page, so nothing is replaced without asking).
    const other = await openApp(env, '', { context });
    await other.page.locator('#files-panel > summary').click();
    await other.page.locator('#import-file').setInputFiles(file);
    await other.page.waitForFunction((fp) => document.getElementById('fingerprint').textContent.trim() === fp, done.fingerprint, { timeout: 10_000 })
      .catch(() => {});
    const opened = await readStatus(other.page);
    assert.equal(opened.fingerprint, done.fingerprint, 'the opened file shows the same fingerprint');
    assert.match(opened.state, /file/i, `the status says the run was opened from a file (got "${opened.state}")`);
    assert.equal(await other.page.locator('#import-error').textContent(), '', 'no import error');
    // The best predator of the last generation of trial 2, as the file holds it.
    const last = json.trials[1].history.at(-1);
    const chromosome = last.best_chromosome ?? last.best;
    await other.page.selectOption('#replay-trial', '1');
    await chooseGeneration(other.page, last.generation);
    await other.page.waitForFunction((c) => {
      const cells = [...document.querySelectorAll('#policy-table button[data-state]')];
      return cells.length === 64 && cells.every((b) => b.getAttribute('aria-label')?.includes(`: ${c[Number(b.dataset.state)]};`));
    }, [...String(chromosome)].map((d) => MOVES[Number(d)]), { timeout: 5_000 }).catch(() => {});
    assert.equal(await policyDigits(other.page), String(chromosome),
      `the replayed generation ${last.generation} of trial 2 shows the file's best chromosome`);
    assert.deepEqual(other.errors, [], 'no errors while opening the file');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a share link #c=<64 digits> opens that chromosome in the policy table and the replay', async () => {
  const known = knownChromosome();
  const { context, page, errors } = await openApp(env, `#c=${known}`);
  try {
    await page.waitForFunction(() => document.querySelectorAll('#policy-table button[data-state]').length === 64);
    const { labels, texts } = await policyCells(page);
    // A few cells by hand, against the movement codes of Table 1.
    for (const s of [0, 1, 7, 8, 19, 36, 45, 63]) {
      const code = Number(known[s]);
      assert.equal(cellCode(labels[s]), code,
        `cell ${s} (obstacle ${s >> 3}, target ${s & 7}) names ${MOVES[code]} for digit ${code} (label: "${labels[s]}")`);
      assert.ok(texts[s].length > 0, `cell ${s} shows something visible`);
    }
    assert.equal(await policyDigits(page), known, 'every cell matches the link\'s digits');
    assert.equal(await page.locator('#chromosome-input').inputValue(), known, 'the chromosome field shows the link\'s digits');
    assert.equal(await page.evaluate(() => location.hash), `#c=${known}&start=1`, 'the address keeps the link (with the start it opened at)');

    // The replay read-out agrees with the table: at step 0 the predator does its state's movement.
    await page.locator('#replay-scrub').fill('0');
    await page.waitForFunction(() => /^0 of/.test(document.getElementById('replay-step-text').textContent), null, { timeout: 5_000 });
    const shown = await page.evaluate(() => ({
      state: document.getElementById('replay-state').textContent,
      action: document.getElementById('replay-action').textContent,
      obstacle: document.getElementById('replay-obstacle').textContent,
      target: document.getElementById('replay-target').textContent,
    }));
    const state = Number(/^(\d+)/.exec(shown.state)?.[1]);
    assert.ok(state >= 0 && state < 64, `the replay names the predator's state (got "${shown.state}")`);
    assert.ok(shown.action.includes(MOVES[Number(known[state])]),
      `in state ${state} the replay says the predator does ${MOVES[Number(known[state])]} (got "${shown.action}")`);
    assert.ok(shown.obstacle.length > 1 && shown.target.length > 1, 'the situation is given in words');
    await screenshot(page, 'share-link-chromosome', { fullPage: true });

    // The copy button gives back the same digits.
    const copied = await copyChromosome(page);
    assert.equal(copied.field, known, 'Copy chromosome gives back the link\'s digits');

    // With a start position: #c=…&start=3 replays from fixed start 3.
    const p2 = await openApp(env, `#c=${known}&start=3`, { context });
    await p2.page.waitForFunction(() => document.getElementById('replay-start').value === '3', null, { timeout: 5_000 }).catch(() => {});
    assert.equal(await p2.page.locator('#replay-start').inputValue(), '3', 'start=3 selects fixed start 3');
    assert.equal(await policyDigits(p2.page), known, 'and shows the same chromosome');
    assert.deepEqual(p2.errors, []);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
