// coevolution-views.test.mjs: the views beyond the paper (docs/model.md section 10) for a person and for
// assistive technology: screenshots of a finished co-evolution (the CIAO matrix beside Figure 5, the pair in the
// arena, the prey's table) and of a prey run, at 1920×1080, 1280×720 and 390×844, saved to test-artifacts/ for a
// person to look at, with the layout checks a machine can make (nothing wider than the viewport, the matrix beside
// Figure 5 on a laptop's and a projector's screen and under it on a phone, both drawn at a visible size); and axe-core (injected, so these pages bypass the CSP) finds no violation in them, its
// experimental rules included.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, screenshot, elementShot, canvasStats, axeViolations, VIEWPORTS } from './helpers.mjs';

const SMALL = { seed: 3, population: 16, generations: 30, starts_per_generation: 3, fixed_positions: 5, trials: 1, fixed_interval: 5 };
const FIGURE_4 = '1573146157314615731461573146157314615731461573146157314615731461';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Elements sticking out past the viewport's right edge (scroll boxes' contents aside). */
const tooWide = (page) => page.evaluate(() => [...document.querySelectorAll('body *')]
  .filter((el) => el.getClientRects().length && !el.closest('.table-scroll, dialog:not([open])'))
  .filter((el) => el.getBoundingClientRect().right > window.innerWidth + 1)
  .slice(0, 5)
  .map((el) => `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}`));

async function finish(page) {
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 120_000 });
  // The end-of-run card closed as a keyboard would (on a phone the card scrolls under the pointer).
  if (await page.locator('#summary').isVisible()) {
    await page.locator('#summary-close').focus();
    await page.keyboard.press('Enter');
  }
}

for (const vp of VIEWPORTS) {
  test(`a finished co-evolution and a prey run at ${vp.width}×${vp.height}: screenshots, layout, axe-core`, { timeout: 300_000 }, async () => {
    const phone = vp.name === 'phone';
    const context = await env.browser.newContext({
      viewport: { width: vp.width, height: vp.height }, isMobile: phone, hasTouch: phone, bypassCSP: true,
    });
    try {
      const { page, errors } = await openApp(env, runHash({ mode: 'coevolve', ...SMALL }), { context });
      await finish(page);
      await page.waitForFunction(() => window.predatorApp.ciao.grid()?.is_complete() && window.predatorApp.ciao.grid().view().square.generations.length === 7,
        null, { timeout: 60_000 });
      await page.selectOption('#ciao-cell', '6,0');
      await page.evaluate(() => window.scrollTo(0, 0));
      await screenshot(page, `coevolution-${vp.name}-1-viewport`);
      await screenshot(page, `coevolution-${vp.name}-2-page`, { fullPage: true });
      await elementShot(page.locator('#ciao-panel'), `coevolution-${vp.name}-3-ciao`);
      await elementShot(page.locator('#prey-panel'), `coevolution-${vp.name}-4-prey-table`);
      await elementShot(page.locator('.figures'), `coevolution-${vp.name}-5-figures`);
      // The CIAO matrix grows beside Figure 5 on a laptop's and a projector's screen, under it on a phone.
      const [plot, matrix] = await page.evaluate(() => ['plot-panel', 'ciao-panel'].map((id) => {
        const r = document.getElementById(id).getBoundingClientRect();
        return { left: r.left, right: r.right, top: r.top, bottom: r.bottom };
      }));
      if (phone) {
        assert.ok(matrix.top >= plot.bottom, `the matrix is below Figure 5 on a phone (${JSON.stringify({ plot, matrix })})`);
      } else {
        assert.ok(matrix.left >= plot.right && matrix.top < plot.bottom && Math.abs(matrix.top - plot.top) < 2,
          `the matrix is beside Figure 5, tops aligned (${JSON.stringify({ plot, matrix })})`);
      }
      const plotStats = await canvasStats(page, 'plot');
      assert.ok(plotStats.height >= 2 * 280, `Figure 5's two panels have room (${JSON.stringify(plotStats)})`);
      const stats = await canvasStats(page, 'ciao');
      assert.ok(stats.width >= 200 && stats.distinct > 20, `the matrix is drawn at a visible size (${JSON.stringify(stats)})`);
      assert.deepEqual(await tooWide(page), [], 'nothing is wider than the viewport');
      await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
      assert.deepEqual(await axeViolations(page), [], 'axe-core: the co-evolution with every panel open');

      // A prey run against the paper's champion.
      await page.selectOption('#mode', 'prey');
      const dialog = page.locator('#confirm-reset');
      await dialog.waitFor({ state: 'visible' });
      await page.locator('#confirm-discard').click();
      await page.waitForFunction(() => window.predatorApp.run.status().mode === 'prey');
      await page.getByRole('button', { name: 'Step', exact: true }).click();
      await page.waitForFunction(() => window.predatorApp.run.status().latest_generation !== undefined);
      await page.waitForFunction(() => !document.getElementById('prey-panel').hidden);
      await page.evaluate(() => window.scrollTo(0, 0));
      await screenshot(page, `prey-${vp.name}-1-viewport`);
      assert.equal(await page.locator('#ciao-panel').isHidden(), true, 'no CIAO matrix for one population');
      assert.deepEqual(await tooWide(page), [], 'nothing is wider than the viewport in a prey run');
      assert.deepEqual(await axeViolations(page), [], 'axe-core: the prey run');
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  });
}

test('a pair link shows the predator and the evolved prey with its table', { timeout: 60_000 }, async () => {
  const PREY = '2360271330706422004022270040003776227500302053673330656737675712';
  const { page, errors, context } = await openApp(env, `#c=${FIGURE_4}&prey=${PREY}&start=2`, { bypassCSP: true, viewport: { width: 1280, height: 720 } });
  try {
    await page.waitForFunction(() => !document.getElementById('prey-panel').hidden);
    assert.match(await page.locator('#prey-origin').textContent(), /The prey shared by the link/);
    await elementShot(page.locator('#prey-panel'), 'pair-link-prey-table');
    assert.deepEqual(await axeViolations(page), [], 'axe-core: a pair link');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
