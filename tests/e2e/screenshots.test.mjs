// screenshots.test.mjs: screenshots at 1280×720, 1920×1080 and 390×844 (a phone) of the main view, a
// run in progress, the replay with the policy table, the About panel, presentation mode and the card
// that sums up a finished run, two predators compared (with the perception zones, the Compare dialog, the prey's
// rule and presentation mode), saved to
// test-artifacts/ for a person to look at; plus the layout checks a machine can make: nothing wider
// than the viewport, the main buttons visible and not overlapping, both canvases drawn at a visible size.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import {
  ROOT, setup, openApp, waitGeneration, settledStatus, waitIdle, screenshot, elementShot, canvasStats, runHash, SMALL, VIEWPORTS, chooseGeneration,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Layout facts the tests assert on. */
async function layout(page) {
  return page.evaluate(() => {
    const box = (id) => {
      const el = document.getElementById(id);
      if (!el) return null;
      const r = el.getBoundingClientRect();
      return { x: r.x, y: r.y + window.scrollY, w: r.width, h: r.height, right: r.right };
    };
    return {
      innerWidth: window.innerWidth,
      scrollWidth: document.documentElement.scrollWidth,
      buttons: Object.fromEntries(['start', 'step', 'reset', 'share', 'export'].map((id) => [id, box(id)])),
      arena: box('arena'),
      plot: box('plot'),
      // Elements that stick out past the right edge of the viewport (ignoring scroll boxes' contents).
      wide: [...document.querySelectorAll('body *')]
        .filter((el) => el.getClientRects().length && !el.closest('.table-scroll, dialog:not([open])'))
        .filter((el) => el.getBoundingClientRect().right > window.innerWidth + 1)
        .slice(0, 5)
        .map((el) => `${el.tagName.toLowerCase()}${el.id ? '#' + el.id : ''}${el.className ? '.' + String(el.className).split(' ')[0] : ''}`),
    };
  });
}

const overlaps = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;

for (const vp of VIEWPORTS) {
  test(`screenshots and layout at ${vp.width}×${vp.height} (${vp.name})`, async () => {
    const { context, page, errors } = await openApp(env, '', { viewport: { width: vp.width, height: vp.height } });
    try {
      // 1. The main view as it opens (paper settings).
      await page.waitForFunction(() => document.getElementById('loading')?.hidden === true);
      await screenshot(page, `${vp.name}-1-main`);
      await screenshot(page, `${vp.name}-1-main-full`, { fullPage: true });
      const l = await layout(page);
      assert.ok(l.scrollWidth <= l.innerWidth + 1,
        `nothing is wider than the ${vp.width}px viewport (page is ${l.scrollWidth}px wide; sticking out: ${l.wide.join(', ') || 'none found'})`);
      const names = Object.keys(l.buttons);
      for (const id of names) {
        const b = l.buttons[id];
        assert.ok(b && b.w > 0 && b.h > 0, `#${id} is visible`);
        assert.ok(b.x >= 0 && b.right <= l.innerWidth + 1, `#${id} lies inside the viewport horizontally (x ${b.x.toFixed(0)}..${b.right.toFixed(0)})`);
        assert.ok(b.h >= 24 && b.w >= 24, `#${id} is a usable target (${b.w.toFixed(0)}×${b.h.toFixed(0)} px)`);
      }
      for (let i = 0; i < names.length; i++) {
        for (let j = i + 1; j < names.length; j++) {
          assert.ok(!overlaps(l.buttons[names[i]], l.buttons[names[j]]), `#${names[i]} and #${names[j]} do not overlap`);
        }
      }
      for (const id of ['arena', 'plot']) {
        const c = l[id];
        assert.ok(c && c.w >= Math.min(250, vp.width - 60), `#${id} is shown at a visible size (${c?.w.toFixed(0)}px wide)`);
        assert.ok(c.x >= 0 && c.right <= l.innerWidth + 1, `#${id} fits the viewport width`);
      }

      // 2. During a run (paper settings), the top of the page.
      await page.getByRole('button', { name: 'Start', exact: true }).click();
      await waitGeneration(page, 3, { timeout: 30_000 });
      await screenshot(page, `${vp.name}-2-running`);
      await page.locator('#plot').scrollIntoViewIfNeeded();
      await screenshot(page, `${vp.name}-2-running-plot`);
      const plot = await canvasStats(page, 'plot');
      assert.ok(plot.distinct > 10, `the plot shows lines during the run (${plot.distinct} colours)`);
      await page.getByRole('button', { name: 'Pause', exact: true }).click();
      await settledStatus(page);
      await waitIdle(page);

      // 3. The replay of generation 1 with the policy table.
      await chooseGeneration(page, 1);
      await page.locator('#replay-scrub').fill('20');
      await page.locator('#arena-panel').scrollIntoViewIfNeeded();
      await screenshot(page, `${vp.name}-3-replay-viewport`);
      await elementShot(page.locator('#arena-panel'), `${vp.name}-3-replay`);
      await page.locator('#policy-panel').scrollIntoViewIfNeeded();
      await screenshot(page, `${vp.name}-3-policy-viewport`);
      await elementShot(page.locator('#policy-panel'), `${vp.name}-3-policy`);
      const action = (await page.locator('#replay-action').textContent()).trim();
      assert.ok(action.length > 1 && action !== '–', `the replay says what the predator does (got "${action}")`);
      const table = await page.evaluate(() => {
        const t = document.getElementById('policy-table').getBoundingClientRect();
        const s = document.querySelector('#policy-panel .table-scroll')?.getBoundingClientRect();
        const cell = document.querySelector('#policy-table button[data-state="0"]').getBoundingClientRect();
        return { tableW: t.width, scrollW: s?.width ?? t.width, cellW: cell.width, cellH: cell.height };
      });
      assert.ok(table.cellW >= 24 && table.cellH >= 24, `policy cells are usable targets (${table.cellW.toFixed(0)}×${table.cellH.toFixed(0)} px)`);

      // 4. The About panel, opened.
      await page.locator('#about > summary').click();
      await page.locator('#about').scrollIntoViewIfNeeded();
      await screenshot(page, `${vp.name}-4-about-viewport`);
      await elementShot(page.locator('#about'), `${vp.name}-4-about`);
      assert.equal(await page.locator('#about').evaluate((d) => d.open), true, 'the About panel opens');
      const l2 = await layout(page);
      assert.ok(l2.scrollWidth <= l2.innerWidth + 1,
        `with every panel shown nothing is wider than the viewport (page is ${l2.scrollWidth}px; sticking out: ${l2.wide.join(', ') || 'none found'})`);

      // 5. Presentation mode, with the replay of generation 1 looping.
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.getByRole('button', { name: 'Present', exact: true }).click();
      await page.waitForFunction(() => document.body.classList.contains('presenting'));
      await page.waitForTimeout(400); // the canvases follow their new size
      await screenshot(page, `${vp.name}-5-present`);
      const l3 = await layout(page);
      assert.ok(l3.scrollWidth <= l3.innerWidth + 1,
        `in presentation mode nothing is wider than the viewport (page is ${l3.scrollWidth}px; sticking out: ${l3.wide.join(', ') || 'none found'})`);
      await page.keyboard.press('Escape');

      // 6. A small run to its end: the card that sums it up, and the numbers behind Figure 5.
      // Opened in the address bar of the open page, a run link asks before it replaces the run in progress.
      await page.goto(env.base + runHash({ ...SMALL, generations: 20 }));
      await page.locator('#confirm-reset').waitFor({ state: 'visible', timeout: 10_000 });
      await page.locator('#confirm-discard').click();
      await page.waitForFunction(() => !document.getElementById('start').disabled
        && /of 20\b/.test(document.getElementById('status-generation').textContent));
      await page.selectOption('#speed', 'max');
      await page.getByRole('button', { name: 'Start', exact: true }).click();
      await page.locator('#summary').waitFor({ state: 'visible', timeout: 30_000 });
      await page.waitForFunction(() => /The run is finished/.test(document.getElementById('summary-title').textContent), null, { timeout: 30_000 });
      await screenshot(page, `${vp.name}-6-summary`);
      // The card stands under Figure 5 (it covers nothing), so it is scrolled to.
      await page.locator('#summary').scrollIntoViewIfNeeded();
      const card = await page.locator('#summary').boundingBox();
      assert.ok(card.x >= 0 && card.x + card.width <= vp.width + 1 && card.y >= 0 && card.y + card.height <= vp.height + 1,
        'the summary card fits the screen');
      await page.locator('#summary-close').click();
      await page.locator('#plot-data > summary').click();
      await page.locator('#plot-panel').scrollIntoViewIfNeeded();
      await elementShot(page.locator('#plot-panel'), `${vp.name}-6-plot-numbers`);

      // 7. Two predators compared (the paper's generations 1 and 270) with the perception zones shown, and the dialog
      // that chooses what to compare with.
      const { predators } = JSON.parse(await readFile(path.join(ROOT, 'www', 'gallery.json'), 'utf8'));
      const gen = (g) => predators.find((q) => q.generation === g).chromosome;
      await page.goto('about:blank');
      await page.goto(`${env.base}#c=${gen(1)}&vs=${gen(270)}&start=3`);
      await page.waitForFunction(() => !document.getElementById('start').disabled);
      await page.locator('#compare-panel').waitFor({ state: 'visible' });
      await page.locator('#show-zones').check();
      await page.locator('#compare-scrub').fill('20');
      await page.locator('#compare-panel').scrollIntoViewIfNeeded();
      await page.waitForTimeout(200);
      await screenshot(page, `${vp.name}-7-compare`);
      const l4 = await layout(page);
      assert.ok(l4.scrollWidth <= l4.innerWidth + 1,
        `comparing, nothing is wider than the viewport (page is ${l4.scrollWidth}px; sticking out: ${l4.wide.join(', ') || 'none found'})`);
      await page.getByRole('button', { name: 'Compare with…' }).click();
      await screenshot(page, `${vp.name}-7-compare-dialog`);
      await page.keyboard.press('Escape');
      await page.locator('#prey-rule summary').click();
      await page.locator('#arena-panel').scrollIntoViewIfNeeded();
      await screenshot(page, `${vp.name}-8-zones-prey-rule`);
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.getByRole('button', { name: 'Present', exact: true }).click();
      await page.waitForTimeout(300);
      await screenshot(page, `${vp.name}-9-compare-present`);
      assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
    } finally {
      await context.close();
    }
  });
}
