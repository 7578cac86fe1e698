// links.test.mjs: malformed share links are explained (a visible message naming what is wrong)
// and the app still opens normally and runs; script-like text in a link or a pasted chromosome
// stays inert text.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, readStatus, waitGeneration, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** The visible notice text (waits for it to appear). */
async function noticeText(page) {
  await page.locator('#notice').waitFor({ state: 'visible', timeout: 5_000 }).catch(() => {});
  if (!(await page.locator('#notice').isVisible())) return null;
  return (await page.locator('#notice-text').textContent()).trim();
}

const MALFORMED = [
  // [hash, what the message must mention (all of these, case-insensitive), a name for the artifact]
  ['#c=123', [/\bc\b|chromosome/i, /64/, /\b3\b/], 'short-chromosome'],
  [`#c=${'0'.repeat(63)}9`, [/\bc\b|chromosome/i, /9/, /0-7|octal/i], 'digit-9'],
  ['#seed=abc', [/seed/i, /abc/], 'seed-abc'],
  ['#population=1', [/population/i, /\b1\b/, /range|at least|2/i], 'population-1'],
];

for (const [hash, mentions, name] of MALFORMED) {
  test(`a malformed link ${hash.length > 30 ? hash.slice(0, 30) + '…' : hash} shows what is wrong and the app still starts`, async () => {
    const { context, page, errors } = await openApp(env, hash);
    try {
      const text = await noticeText(page);
      assert.ok(text, `a visible message appears for ${hash}`);
      for (const re of mentions) assert.match(text, re, `the message names what is wrong (${re}); got "${text}"`);
      await screenshot(page, `malformed-link-${name}`);
      // The page opens with the paper's settings, as without a link.
      const s = await readStatus(page);
      assert.equal(s.generations, 300, `the run uses the paper's 300 generations (status: "${s.text}")`);
      assert.equal(s.trials, 5, 'and 5 trials');
      assert.equal(await page.locator('#param-population').inputValue(), '256', 'the parameters form shows population 256');
      // And Start works: generation 0 is evaluated.
      await page.getByRole('button', { name: 'Start', exact: true }).click();
      await waitGeneration(page, 0, { timeout: 20_000 });
      await page.getByRole('button', { name: 'Pause', exact: true }).click();
      // A link problem is not a program error.
      assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
    } finally {
      await context.close();
    }
  });
}

const PAYLOAD = '<img src=x onerror=window.__xss=1>';
const INJECTIONS = [
  `#c=${PAYLOAD}`,
  `#seed=${PAYLOAD}`,
  `#population=<script>window.__xss=1</script>`,
  `#${PAYLOAD}=1`,
  `#c=${'0'.repeat(64)}&start=<svg onload=window.__xss=1>`,
  `#mutation_rate=1/<img src=x onerror=window.__xss=1>`,
  `#fitness=<iframe src=javascript:window.__xss=1>`,
];

test('script-like text in a link stays inert: no element is created, nothing runs, the text is shown as text', async () => {
  const { context, page, errors } = await openApp(env, '', { wait: false });
  try {
    for (const hash of INJECTIONS) {
      await page.goto(env.base + 'index.html' + hash); // a new document each time
      await page.waitForFunction(() => !document.getElementById('start').disabled, null, { timeout: 20_000 });
      const text = await noticeText(page);
      assert.ok(text, `a message explains the bad link ${hash}`);
      // Give an injected handler every chance to fire.
      await page.evaluate(() => new Promise((r) => setTimeout(r, 100)));
      const found = await page.evaluate(() => ({
        xss: window.__xss,
        handlers: document.querySelectorAll('[onerror], [onload]').length,
        injected: document.querySelectorAll('img[src="x"], svg, iframe, script:not([src])').length,
        noticeElements: document.getElementById('notice-text').children.length,
      }));
      assert.equal(found.xss, undefined, `window.__xss stays undefined for ${hash}`);
      assert.equal(found.handlers, 0, `no element with an onerror/onload attribute exists for ${hash}`);
      assert.equal(found.injected, 0, `no injected img/svg/iframe/script element exists for ${hash}`);
      assert.equal(found.noticeElements, 0, 'the message is plain text');
      // The offending characters are shown as text (escaped), not swallowed or parsed.
      assert.match(text, /</, `the message shows the offending '<' literally (got "${text}")`);
    }
    await screenshot(page, 'xss-link-notice');

    // The same for a pasted chromosome.
    await page.locator('#chromosome-input').fill(PAYLOAD);
    await page.locator('#chromosome-load').click();
    await page.waitForFunction(() => document.getElementById('chromosome-error').textContent.length > 0, null, { timeout: 5_000 });
    const pasted = await page.evaluate(() => ({
      xss: window.__xss,
      handlers: document.querySelectorAll('[onerror], [onload]').length,
      children: document.getElementById('chromosome-error').children.length,
      text: document.getElementById('chromosome-error').textContent,
    }));
    assert.equal(pasted.xss, undefined, 'a pasted script-like chromosome runs nothing');
    assert.equal(pasted.handlers, 0, 'and creates no element');
    assert.equal(pasted.children, 0, 'its error message is plain text');
    assert.ok(pasted.text.length > 0, 'and explains why it was refused');
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});
