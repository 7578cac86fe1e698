// csp.test.mjs: the page runs under its Content-Security-Policy (index.html's meta tag, and the same
// policy as a header from scripts/serve.mjs): only its own scripts and WebAssembly, no inline script
// or style. It loads, runs generations in its Web Worker and draws Figure 5 (whose text is measured on
// the canvas, not with an inline-styled <span>) with no `securitypolicyviolation` event and no console
// error, and a script, a style attribute or a wasm compile the policy does not allow is refused.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, waitGeneration, settledStatus } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const POLICY = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; "
  + "img-src 'self' data: blob:; object-src 'none'; base-uri 'none'; form-action 'none'";

/** A context whose pages record every CSP violation in window.__violations, from the first script on. */
async function recordingContext() {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  await context.addInitScript(() => {
    window.__violations = [];
    document.addEventListener('securitypolicyviolation', (e) => {
      window.__violations.push(`${e.violatedDirective}: ${e.blockedURI || e.sample || '(inline)'}`);
    });
  });
  return context;
}

test('the server sends the policy on every response, the worker script included', async () => {
  for (const path of ['', 'index.html', 'www/main.js', 'www/evaluation-worker.js', 'pkg/predator_cga_bg.wasm', 'nothing']) {
    const res = await fetch(env.base + path);
    const csp = res.headers.get('content-security-policy') ?? '';
    assert.ok(csp.startsWith(POLICY), `${path || '/'}: ${csp}`);
    assert.match(csp, /frame-ancestors \*/, `${path || '/'}: frame-ancestors * (any page may embed it: docs/hosting.md)`);
  }
  const html = await (await fetch(env.base)).text();
  assert.ok(html.includes(`<meta http-equiv="Content-Security-Policy" content="${POLICY}">`), 'index.html sets the same policy');
  assert.ok(!/\sstyle=|<style|\son[a-z]+=/i.test(html), 'index.html has no inline style or event handler');
  assert.ok(!/<script(?![^>]*\ssrc=)/i.test(html), 'index.html has no inline script');
});

test('the page loads and runs generations with no policy violation and no console error', async () => {
  const context = await recordingContext();
  const { page, errors } = await openApp(env, runHash(SMALL), { context });
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 6, { timeout: 30_000 });
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    await settledStatus(page);
    assert.equal(await page.evaluate(() => window.predatorApp.evolver.inWorker()), true,
      'the evaluation ran in the Web Worker, whose wasm the policy allows');
    // Figure 5 is drawn (its labels measured) after the generations: let its throttled redraw run.
    await page.waitForTimeout(700);
    const plot = await page.evaluate(() => {
      const c = document.getElementById('plot');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let drawn = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) drawn++;
      return drawn / (d.length / 4);
    });
    assert.ok(plot > 0.005, `Figure 5 is drawn (${(100 * plot).toFixed(2)}% of it)`);
    assert.deepEqual(await page.evaluate(() => window.__violations), [], 'no Content-Security-Policy violation');
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});

test('what the policy does not allow is refused', async () => {
  const context = await recordingContext();
  const { page } = await openApp(env, '', { context });
  try {
    const refused = await page.evaluate(async () => {
      const out = {};
      // An inline script added to the page does not run.
      window.__ran = false;
      const s = document.createElement('script');
      s.textContent = 'window.__ran = true';
      document.body.append(s);
      out.inlineScript = window.__ran;
      // A style attribute set from script is not applied.
      const span = document.createElement('span');
      span.setAttribute('style', 'display: inline-block; width: 123px');
      document.body.append(span);
      out.styleAttribute = span.offsetWidth === 123;
      span.remove();
      // WebAssembly compiles ('wasm-unsafe-eval'). (eval is not tried: Playwright's own
      // evaluation is allowed it whatever the policy; the policy names no 'unsafe-eval'.)
      const empty = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0]);
      out.wasm = (await WebAssembly.compile(empty)) instanceof WebAssembly.Module;
      await new Promise((r) => setTimeout(r, 50));
      return out;
    });
    assert.deepEqual(refused, { inlineScript: false, styleAttribute: false, wasm: true });
    const violations = await page.evaluate(() => window.__violations);
    assert.ok(violations.some((v) => v.startsWith('script-src')), `the inline script is reported: ${violations}`);
    assert.ok(violations.some((v) => v.startsWith('style-src')), `the style attribute is reported: ${violations}`);
  } finally {
    await context.close();
  }
});
