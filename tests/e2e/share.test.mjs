// share.test.mjs: Share copies a link that, opened in a fresh browser, sets up the same run and
// reproduces its fingerprint; Share predator copies a #c= link that opens the shown predator with
// the same chromosome and start position.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, settledStatus, policyDigits, waitIdle, stepOnce, chooseGeneration } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Clicks `button` and returns the link it copied (clipboard, or the "Last link" box). */
async function copiedLink(page, name) {
  await page.evaluate(() => navigator.clipboard.writeText(''));
  await page.getByRole('button', { name, exact: true }).click();
  await page.waitForFunction(() => document.getElementById('share-output').value.length > 0, null, { timeout: 5_000 });
  const box = await page.locator('#share-output').inputValue();
  const clip = await page.evaluate(() => navigator.clipboard.readText());
  assert.equal(clip, box, `${name}: the clipboard holds the link shown in the "Last link" box`);
  return box;
}

test('Share gives a link that reproduces the run and its fingerprint', async () => {
  const params = { ...SMALL, seed: 9, generations: 5, mutation_rate: '1/100' };
  const { context, page, errors } = await openApp(env, runHash(params));
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 30_000 });
    const done = await settledStatus(page);
    const link = await copiedLink(page, 'Share');
    const url = new URL(link);
    assert.equal(url.origin + url.pathname, new URL(env.base).origin + new URL(env.base).pathname, 'the link points at this page');
    const hash = decodeURIComponent(url.hash);
    for (const part of ['seed=9', 'population=24', 'generations=5', 'trials=2', 'starts_per_generation=4', 'fixed_positions=8', 'fixed_interval=3']) {
      assert.ok(hash.split(/[#&]/).includes(part), `the link names ${part} (${url.hash})`);
    }
    assert.ok(!/steps=|elitism=|fitness=/.test(hash), `the link names only the changed parameters (${url.hash})`);

    const other = await env.browser.newContext({ permissions: ['clipboard-read', 'clipboard-write'] });
    try {
      const p2 = await other.newPage();
      const e2 = [];
      p2.on('pageerror', (e) => e2.push(e.message));
      await p2.goto(link);
      await p2.waitForFunction(() => !document.getElementById('start').disabled, null, { timeout: 20_000 });
      await p2.getByRole('button', { name: 'Start', exact: true }).click();
      await p2.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 30_000 });
      const again = await settledStatus(p2);
      assert.equal(again.fingerprint, done.fingerprint, 'the shared link reproduces the fingerprint');
      assert.equal(await p2.locator('#param-mutation_rate').inputValue(), '1/100', 'and the mutation rate');
      assert.deepEqual(e2, []);
    } finally {
      await other.close();
    }
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('Share predator gives a #c= link that opens the same predator from the same start', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, seed: 11 }));
  try {
    await stepOnce(page);
    await stepOnce(page);
    await waitIdle(page);
    await chooseGeneration(page, 1);
    await page.selectOption('#replay-start', '4');
    await page.waitForFunction(() => /fixed start 4/.test(document.getElementById('arena-caption').textContent), null, { timeout: 5_000 });
    const digits = await policyDigits(page);
    assert.match(digits, /^[0-7]{64}$/, 'the table shows a whole chromosome');
    const link = await copiedLink(page, 'Share predator');
    const hash = new URL(link).hash;
    assert.ok(hash.includes(`c=${digits}`), `the link carries the shown chromosome (${hash})`);
    assert.ok(/(^#|&)start=4(&|$)/.test(hash), `and start 4 (${hash})`);

    const p2 = await context.newPage();
    await p2.goto(link);
    await p2.waitForFunction(() => !document.getElementById('start').disabled, null, { timeout: 20_000 });
    await p2.waitForFunction(() => document.getElementById('replay-start').value === '4', null, { timeout: 5_000 }).catch(() => {});
    assert.equal(await policyDigits(p2), digits, 'the link opens the same chromosome');
    assert.equal(await p2.locator('#replay-start').inputValue(), '4', 'from the same start position');
    // The same world: the distance at step 0 of the replay is the same as in the original page.
    const d = async (p) => {
      await p.locator('#replay-scrub').fill('0');
      await p.waitForFunction(() => /^0 of/.test(document.getElementById('replay-step-text').textContent), null, { timeout: 5_000 });
      return p.locator('#replay-distance').textContent();
    };
    assert.equal(await d(p2), await d(page), 'the replay starts from the same positions (same distance at step 0)');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
