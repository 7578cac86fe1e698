// projector.test.mjs: presentation mode on a projector. At 1280×720 and at 1920×1080 the arena, the policy table and
// Figure 5 are all on screen with no scrolling (a run under way, and a finished one); at 1920×1080 no text drawn on a
// canvas is under 20 px on screen (measured from the drawing calls: the font in effect times the canvas's scale) and
// no page text under 18 px; a capture is said large on the arena ("Captured at step N").
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Before the page's scripts: records the on-screen size (CSS px) of every text drawn on a canvas, by canvas id. */
function recordCanvasText() {
  const sizes = {};
  window.canvasTextSizes = sizes;
  const wrap = (name) => {
    const original = CanvasRenderingContext2D.prototype[name];
    CanvasRenderingContext2D.prototype[name] = function drawText(text, ...rest) {
      const c = this.canvas;
      const px = Number(/(\d+(?:\.\d+)?)px/.exec(this.font)?.[1] ?? NaN);
      const t = this.getTransform();
      const scale = Math.hypot(t.a, t.b) * (c.clientWidth > 0 ? c.clientWidth / c.width : 1);
      if (String(text).trim()) {
        const list = (sizes[c.id || 'unnamed'] ??= []);
        list.push({ text: String(text).slice(0, 20), size: px * scale });
        if (list.length > 400) list.shift();
      }
      return original.call(this, text, ...rest);
    };
  };
  wrap('fillText');
  wrap('strokeText');
}

/** Where the three parts are and whether the page scrolls. */
function layout(page) {
  return page.evaluate(() => {
    const box = (id) => {
      const r = document.getElementById(id).getBoundingClientRect();
      return { top: r.top, left: r.left, bottom: r.bottom, right: r.right, h: r.height, w: r.width };
    };
    return {
      arena: box('arena'), table: box('policy-table'), plot: box('plot'),
      width: innerWidth, height: innerHeight,
      scrollHeight: document.documentElement.scrollHeight, scrollWidth: document.documentElement.scrollWidth,
    };
  });
}

const VIEWS = [{ width: 1280, height: 720 }, { width: 1920, height: 1080 }];

test('presenting at 1280×720 and 1920×1080: the arena, the table and Figure 5 are all on screen, no scrolling', async () => {
  for (const viewport of VIEWS) {
    for (const [what, hash] of [['the paper\'s run', '#present'], ['a finished run', `${runHash({ ...SMALL, trials: 1, generations: 12 })}&present`]]) {
      const { context, page, errors } = await openApp(env, hash, { viewport });
      try {
        if (what === 'a finished run') {
          await page.locator('#speed').selectOption('max');
          await page.keyboard.press('Space');
          await page.waitForFunction(() => document.getElementById('status-state').textContent.trim() === 'Finished', null, { timeout: 60_000 });
          await page.locator('#summary-close').click().catch(() => {});
        } else {
          await page.keyboard.press('n');
          await page.waitForFunction(() => !/not yet/.test(document.getElementById('status-generation').textContent), null, { timeout: 60_000 });
        }
        const l = await layout(page);
        const where = `${what} at ${viewport.width}×${viewport.height}`;
        for (const part of ['arena', 'table', 'plot']) {
          const b = l[part];
          assert.ok(b.h > 100 && b.top >= 0 && b.left >= 0 && b.bottom <= l.height + 0.5 && b.right <= l.width + 0.5,
            `${where}: the ${part} is on screen (${JSON.stringify(b)})`);
        }
        assert.ok(l.scrollHeight <= l.height + 1, `${where}: the page does not scroll (${l.scrollHeight} px tall)`);
        assert.ok(l.scrollWidth <= l.width + 1, `${where}: nor sideways (${l.scrollWidth} px wide)`);
        await screenshot(page, `projector-${what === 'a finished run' ? 'finished' : 'run'}-${viewport.width}`);
        assert.deepEqual(errors, []);
      } finally {
        await context.close();
      }
    }
  }
});

test('presenting at 1920×1080: no canvas text under 20 px, no page text under 18 px, a capture said large', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1920, height: 1080 } });
  await context.addInitScript(recordCanvasText);
  const { page, errors } = await openApp(env, '', { context });
  try {
    // The paper's generation 270 from a start it captures from, with its zones, then a run's Figure 5.
    await page.locator('#show-zones').check();
    await page.locator('#gallery-buttons button', { hasText: 'Generation 270' }).click();
    await page.keyboard.press('p');
    await page.keyboard.press('n');
    await page.waitForFunction(() => !/not yet/.test(document.getElementById('status-generation').textContent), null, { timeout: 60_000 });
    // Play the replay to its end: the capture is said large on the arena while the end is shown.
    const banner = await (await page.waitForFunction(() => {
      const captured = /captured at step (\d+)/.exec(document.getElementById('replay-step-text').textContent)?.[1];
      if (!captured || !/caught the prey/.test(document.getElementById('replay-action').textContent)) return false;
      const b = document.querySelector('.capture-banner');
      return { captured, shown: Boolean(b) && !b.hidden, text: b?.textContent, size: b ? parseFloat(getComputedStyle(b).fontSize) : 0 };
    }, null, { timeout: 30_000, polling: 'raf' })).jsonValue();
    assert.ok(banner.shown, 'a capture is said on the arena');
    assert.equal(banner.text, `Captured at step ${banner.captured}`);
    assert.ok(banner.size >= 40, `in large type (${banner.size} px)`);
    await page.evaluate(() => { window.canvasTextSizes.arena = []; window.canvasTextSizes.plot = []; });
    await page.evaluate(() => new Promise((r) => setTimeout(r, 800)));
    await page.evaluate(() => window.predatorApp.plot.draw());
    const sizes = await page.evaluate(() => window.canvasTextSizes);
    for (const id of ['arena', 'plot']) {
      const list = sizes[id] ?? [];
      assert.ok(list.length > 0, `text is drawn on the ${id}`);
      const smallest = list.reduce((a, b) => (b.size < a.size ? b : a));
      assert.ok(smallest.size >= 20, `the ${id}'s smallest text is at least 20 px on screen (${smallest.size.toFixed(1)} px: "${smallest.text}")`);
    }
    // Page text: every element with text of its own, on screen.
    const small = await page.evaluate(() => [...document.body.querySelectorAll('*')].filter((el) => {
      if (el.closest('canvas, svg, .visually-hidden, [hidden]') || el.getClientRects().length === 0) return false;
      if (!el.checkVisibility({ visibilityProperty: true, opacityProperty: true })) return false;
      const r = el.getBoundingClientRect();
      if (r.width <= 1 || r.right <= 0 || /rect\(0/.test(getComputedStyle(el).clip)) return false;
      return [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim()) && parseFloat(getComputedStyle(el).fontSize) < 18;
    }).map((el) => `${el.tagName} ${el.id || el.className} ${getComputedStyle(el).fontSize} "${el.textContent.trim().slice(0, 30)}"`));
    assert.deepEqual(small, [], 'no page text under 18 px');
    await screenshot(page, 'projector-1920-canvas-text');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
