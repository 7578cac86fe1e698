// load.test.mjs: the page loads cleanly (no console or page errors), and both canvases are drawn
// (the arena and the live Figure 5), the plot changing as generations complete.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  setup, openApp, runHash, SMALL, canvasStats, waitGeneration, settledStatus, screenshot,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

test('the page loads with no console errors and no page errors', async () => {
  const { context, page, errors } = await openApp(env);
  try {
    // Loaded: the loading line is gone, the controls are enabled, the status line is filled.
    await page.waitForFunction(() => document.getElementById('loading')?.hidden === true);
    assert.equal(await page.locator('#start').isEnabled(), true, 'Start is enabled once the wasm is loaded');
    const fp = (await page.locator('#fingerprint').textContent()).trim();
    assert.match(fp, /^[0-9a-f]{16}$/, `the status line shows a 16-hex-digit fingerprint (got "${fp}")`);
    // Let a few frames of the animation loop run: errors thrown there count too.
    await page.evaluate(() => new Promise((r) => { let n = 0; const f = () => (++n > 30 ? r() : requestAnimationFrame(f)); f(); }));
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});

test('the arena and the plot canvases are drawn, and the plot changes as the run goes on', async () => {
  const { context, page, errors } = await openApp(env, runHash(SMALL));
  try {
    // The plot is redrawn at most every 300 ms after a change; give the first drawing time.
    await page.waitForFunction(() => {
      const c = document.getElementById('plot');
      return c && c.width > 0 && c.height > 0;
    });
    const countColours = async (id, want) => {
      await page.waitForFunction(([cid, n]) => {
        const c = document.getElementById(cid);
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        const seen = new Set();
        for (let i = 0; i < d.length; i += 4) { seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2] | (d[i + 3] << 24)); if (seen.size >= n) return true; }
        return false;
      }, [id, want], { timeout: 10_000 }).catch(() => {});
      return canvasStats(page, id);
    };
    const arena0 = await countColours('arena', 20);
    const plot0 = await countColours('plot', 5);
    assert.ok(!arena0.missing && !plot0.missing, 'both canvases #arena and #plot exist');
    assert.ok(arena0.distinct >= 20, `the arena shows many colours before the run (${arena0.distinct} distinct)`);
    assert.ok(arena0.nonBackground > 0.02, `the arena is not blank before the run (${(100 * arena0.nonBackground).toFixed(1)}% drawn)`);
    assert.ok(plot0.distinct >= 5, `the plot has its axes before the run (${plot0.distinct} distinct colours)`);
    assert.ok(plot0.nonBackground > 0.005, `the plot is not blank before the run (${(100 * plot0.nonBackground).toFixed(2)}% drawn)`);

    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 12, { timeout: 30_000 });
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    await settledStatus(page);
    // Wait for the plot's redraw of the generations just evaluated (≤ 300 ms throttle).
    await page.waitForFunction((h) => {
      const c = document.getElementById('plot');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let x = 2166136261;
      for (let i = 0; i < d.length; i += 16) { x ^= d[i] | (d[i + 1] << 8) | (d[i + 2] << 16); x = Math.imul(x, 16777619); }
      return (x >>> 0) !== h;
    }, plot0.hash, { timeout: 10_000 }).catch(() => {});
    const arena1 = await canvasStats(page, 'arena');
    const plot1 = await canvasStats(page, 'plot');
    await screenshot(page, 'load-canvases-after-run');
    assert.notEqual(plot1.hash, plot0.hash, 'the plot changed after 12 generations');
    assert.ok(plot1.distinct > plot0.distinct, `the plot gained colours (lines) after the run: ${plot0.distinct} → ${plot1.distinct}`);
    assert.ok(plot1.nonBackground > plot0.nonBackground, `the plot has more drawn pixels after the run: ${(100 * plot0.nonBackground).toFixed(2)}% → ${(100 * plot1.nonBackground).toFixed(2)}%`);
    assert.ok(arena1.distinct >= 20 && arena1.nonBackground > 0.02, `the arena is still drawn (${arena1.distinct} colours)`);
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});
