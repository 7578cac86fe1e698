// classroom.test.mjs: the page in a student's words and the defects a teacher met (issue 19). The policy table and
// the replay's read-out speak plainly (no `near_right`, no state formula, no bits); the glossary's every term is
// reached, focusable, from where it first appears. Prepared links keep their names (#c= of the paper's predator) and
// show no empty run in presentation; the comparison offers no predator as its own opponent and does not point at a
// table presentation hides; a reload in presentation opens at the top, the resume offer in view; a prey run's
// caption and status say what evolves; a pressed CIAO cell is the pair chosen in the list; on a phone the toolbar
// stays at hand, what a finger presses is big enough, and the table's help speaks of no keys.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { setup, openApp, runHash, SMALL, ROOT, stepOnce, waitIdle, axeViolations, canvasStats } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const gallery = JSON.parse(await readFile(path.join(ROOT, 'www', 'gallery.json'), 'utf8'));
const paper = (g) => gallery.predators.find((p) => p.generation === g).chromosome;
const visible = (page, sel) => page.evaluate((s) => [...document.querySelectorAll(s)].some((el) => el.getClientRects().length > 0
  && el.checkVisibility({ visibilityProperty: true }) && el.textContent.trim() !== ''), sel);

test('plain words: the table\'s headings and the read-out; the glossary reached from each term, focusable', async () => {
  const { context, page, errors } = await openApp(env, `#c=${paper(270)}&start=1`, { bypassCSP: true });
  try {
    const words = await page.evaluate(() => ({
      heads: [...document.querySelectorAll('#policy-table th')].map((th) => th.textContent),
      state: document.getElementById('replay-state').textContent,
      action: document.getElementById('replay-action').textContent,
    }));
    assert.ok(!words.heads.some((h) => h.includes('_')), `no code words in the table's headings (${words.heads.slice(0, 4)})`);
    assert.ok(words.heads.includes('near, on the right') && words.heads.includes('far ahead'), 'the situations in plain words');
    assert.doesNotMatch(words.state, /×|=/, `the state without its formula (${words.state})`);
    assert.doesNotMatch(words.action, /\([01]{3}\)/, `the move without its bits (${words.action})`);
    const { TERMS } = await import('../../www/glossary.js');
    for (const [id, term] of TERMS) {
      const link = page.locator(`a.term[href="#term-${id}"]`);
      assert.equal(await link.count(), 1, `${term} is linked where it first appears`);
      // (The CIAO matrix's words are in its panel, shown in a co-evolution only.)
      if (!(await link.isVisible())) continue;
      await link.focus();
      await page.keyboard.press('Enter');
      const at = await page.evaluate(() => ({ focus: document.activeElement?.id, open: document.getElementById('glossary').open, hash: location.hash }));
      assert.equal(at.focus, `term-${id}`, `Enter on "${term}" gives its definition the focus`);
      assert.ok(at.open, 'in the glossary, opened');
      assert.doesNotMatch(at.hash, /term-/, 'the address still names what is shown');
      await page.evaluate(() => { document.getElementById('glossary').open = false; });
    }
    await page.evaluate(() => { document.getElementById('glossary').open = true; });
    assert.deepEqual(await axeViolations(page), [], 'axe with the glossary open');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('defect 4: a link to the paper\'s predator keeps its name; in presentation a predator link shows no empty run', async () => {
  const { context, page, errors } = await openApp(env, `#c=${paper(130)}&start=8`);
  try {
    await page.waitForFunction(() => /paper's generation 130/.test(document.getElementById('arena-caption').textContent), null, { timeout: 10_000 });
    const caption = await page.locator('#arena-caption').textContent();
    assert.doesNotMatch(caption, /shared by a link/);
    assert.match(await page.locator('#policy-origin').textContent(), /paper's generation 130/);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  const presenting = await openApp(env, `#c=${paper(130)}&present`);
  try {
    assert.ok(!(await visible(presenting.page, '#plot')), 'no empty Figure 5');
    assert.ok(!(await visible(presenting.page, '#status-generation')), 'no "Generation 0 of 300 not yet evaluated"');
    assert.ok(await presenting.page.locator('#arena').isVisible() && await presenting.page.locator('#policy-table').isVisible(), 'the arena and the table stay');
  } finally {
    await presenting.context.close();
  }
});

test('defect 5: the comparison offers no predator as its own opponent, and presenting it points at no hidden table', async () => {
  const { context, page, errors } = await openApp(env, `#c=${paper(130)}`);
  try {
    await page.waitForFunction(() => /paper's generation 130/.test(document.getElementById('arena-caption').textContent), null, { timeout: 10_000 });
    await page.locator('#compare-open').click();
    const offered = await page.evaluate(() => [...document.querySelectorAll('#compare-gallery-buttons button')]
      .map((b) => ({ name: b.textContent, disabled: b.disabled })));
    assert.deepEqual(offered.filter((b) => b.disabled).map((b) => b.name), ['Generation 130'], 'the predator shown is not offered');
    await page.locator('#compare-cancel').click();
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  const shown = await openApp(env, `#c=${paper(130)}&vs=${paper(270)}&present`);
  try {
    await shown.page.waitForFunction(() => !document.getElementById('compare-panel').hidden, null, { timeout: 10_000 });
    assert.ok(!(await visible(shown.page, '.compare-label .in-table')), 'no "in the policy table" while presenting');
  } finally {
    await shown.context.close();
  }
});

test('defect 6: a reload in presentation opens at the top, with the resume offer in view', async () => {
  const { context, page, errors } = await openApp(env, '#present', { viewport: { width: 390, height: 844 } });
  try {
    await stepOnce(page);
    await page.evaluate(() => window.scrollTo(0, 600));
    assert.ok(await page.evaluate(() => scrollY) > 100, 'the page was scrolled down');
    await page.reload();
    await page.waitForFunction(() => !document.getElementById('resume').hidden, null, { timeout: 20_000 });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const at = await page.evaluate(() => ({ y: scrollY, offer: document.getElementById('resume').getBoundingClientRect().bottom, h: innerHeight }));
    assert.equal(at.y, 0, 'the page opens at the top');
    assert.ok(at.offer <= at.h, 'the resume offer is on screen');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('defect 7: a prey run\'s caption and note say what evolves, its status which rate is the fittest\'s', async () => {
  const hash = `${runHash({ ...SMALL, trials: 1 })}&mode=prey&against=${paper(270)}`;
  const { context, page, errors } = await openApp(env, hash);
  try {
    await stepOnce(page);
    await stepOnce(page);
    await page.waitForFunction(() => /Following the evolution/.test(document.getElementById('arena-caption').textContent), null, { timeout: 20_000 });
    const caption = await page.locator('#arena-caption').textContent();
    assert.match(caption, /best prey, against the fixed predator/, caption);
    assert.doesNotMatch(caption, /best predator/);
    const note = await page.locator('#mode-note').textContent();
    assert.doesNotMatch(note, /[0-7]{64}/, `the note names the predator, not its 64 digits (${note})`);
    assert.match(note, /paper's generation 270/);
    assert.match(await page.locator('#status').textContent(), /escape rate [\d.]+% \(fittest [\d.]+%\)/);
    // The fittest's rate, which can be below the population's, is explained where it stands: a link to its meaning.
    const fittest = page.locator('#status a.term', { hasText: 'fittest' });
    await fittest.click();
    assert.match(await page.evaluate(() => document.activeElement.parentElement.nextElementSibling.textContent), /can be below the population's/);
    // A generation chosen to replay is its best prey's episode, not a "best predator"'s.
    await page.evaluate(() => {
      const { store, replay } = window.predatorApp;
      store.actions.showBest({ trial: 0, generation: 1, start: { fixed: 1 }, ...replay.pairOf(0, 1) });
    });
    const chosen = await page.locator('#arena-caption').textContent();
    assert.match(chosen, /generation 1's best prey, against the fixed predator/, chosen);
    assert.doesNotMatch(await page.locator('#policy-origin').textContent(), /^Best predator/, 'the table\'s heading names the fixed predator');
    // Every choice of predator is readable whole in the list, at 1280 px and on a phone.
    for (const width of [1280, 390]) {
      await page.setViewportSize({ width, height: 800 });
      const cut = await page.evaluate(() => {
        const select = document.getElementById('mode-against');
        const cs = getComputedStyle(select);
        const ctx = document.createElement('canvas').getContext('2d');
        ctx.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
        const room = select.clientWidth - 28; // the padding and the arrow
        return [...select.options].filter((o) => ctx.measureText(o.textContent).width > room).map((o) => o.textContent);
      });
      assert.deepEqual(cut, [], `at ${width} px no choice is cut`);
    }
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('defect 8: a pressed CIAO cell is the pair chosen in the list, and replayed, marked on the matrix and in its numbers; cells of 24 px and more', async () => {
  const hash = `${runHash({ ...SMALL, trials: 1, generations: 33 })}&mode=coevolve`;
  const { context, page, errors } = await openApp(env, hash, { viewport: { width: 1280, height: 720 } });
  try {
    await page.locator('#speed').selectOption('max');
    await page.keyboard.press('Space');
    await page.waitForFunction(() => document.getElementById('status-state').textContent.trim() === 'Finished', null, { timeout: 60_000 });
    await page.waitForFunction(() => window.predatorApp.ciao.grid()?.is_complete(), null, { timeout: 30_000 });
    await page.locator('#summary-close').click().catch(() => {});
    await page.locator('#ciao').scrollIntoViewIfNeeded();
    const box = await page.locator('#ciao').boundingBox();
    // Twelve champions a side: each cell at least 24 px wide at 1280×720 (the core says which cell is under a pixel).
    const runs = await page.evaluate(({ w, h }) => {
      const g = window.predatorApp.ciao.grid();
      const lengths = new Map();
      for (let x = 0; x < w; x++) {
        const c = g.cell_at(x, h * 0.45);
        if (c.length === 2) lengths.set(c[1], (lengths.get(c[1]) ?? 0) + 1);
      }
      return [...lengths.values()];
    }, { w: box.width, h: box.height });
    assert.equal(runs.length, 12, `twelve columns (${runs})`);
    assert.ok(Math.min(...runs) >= 24, `each at least 24 px wide (${runs})`);
    const before = await canvasStats(page, 'ciao');
    await page.mouse.click(box.x + box.width * 0.55, box.y + box.height * 0.45);
    await page.waitForFunction(() => document.getElementById('ciao-cell').value !== '', null, { timeout: 5_000 });
    const chosen = await page.evaluate(() => {
      const s = document.getElementById('ciao-cell');
      return { text: s.selectedOptions[0].textContent, caption: document.getElementById('arena-caption').textContent };
    });
    const [, p, q] = /Predator of generation (\d+) against prey of generation (\d+)/.exec(chosen.text);
    assert.ok(chosen.caption.includes(`predator champion of generation ${p} against the prey champion of generation ${q}`),
      `the list names the pair the arena replays (${chosen.text} / ${chosen.caption})`);
    // Marked: outlined on the matrix, named in the canvas's description, and the current cell of its numbers.
    await page.waitForFunction((h) => window.predatorApp && document.getElementById('ciao').getAttribute('aria-label').includes('The pair chosen'), before.hash, { timeout: 5_000 });
    assert.notEqual((await canvasStats(page, 'ciao')).hash, before.hash, 'the matrix is drawn again, the cell outlined');
    const current = await page.evaluate(() => [...document.querySelectorAll('#ciao-table td[aria-current="true"]')].map((td) => {
      const row = td.parentElement.querySelector('th').textContent;
      const col = td.closest('table').tHead.rows[0].cells[td.cellIndex].textContent;
      return `${row}/${col}`;
    }));
    assert.deepEqual(current, [`${p}/${q}`], 'the numbers mark the same pair as current');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('defect 10: on a phone the toolbar stays at hand, targets are big enough, the help speaks of no keys', async () => {
  const context = await env.browser.newContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
  const { page, errors } = await openApp(env, `#c=${paper(270)}`, { context });
  try {
    const sizes = await page.evaluate(() => {
      const r = (el) => el.getBoundingClientRect();
      return {
        checkbox: r(document.getElementById('follow')), scrub: r(document.getElementById('replay-scrub')),
        toggle: r(document.querySelector('#prey-rule > summary')), plotToggle: r(document.querySelector('#plot-data > summary')),
        keys: [...document.querySelectorAll('#policy-help .key-help')].some((el) => el.getClientRects().length > 0),
      };
    });
    assert.ok(sizes.checkbox.width >= 24 && sizes.checkbox.height >= 24, `checkboxes at least 24 px (${sizes.checkbox.width})`);
    assert.ok(sizes.scrub.height >= 44, `the step slider at least 44 px tall (${sizes.scrub.height})`);
    assert.ok(sizes.toggle.height >= 44 && sizes.plotToggle.height >= 44, `the panels' toggles at least 44 px tall (${sizes.toggle.height}, ${sizes.plotToggle.height})`);
    assert.ok(!sizes.keys, 'the table\'s help says nothing of Shift or typing 0–7 on a touch screen');
    // Down at Figure 5, Start is still on screen.
    await page.locator('#plot-panel').scrollIntoViewIfNeeded();
    const start = await page.evaluate(() => {
      const b = document.getElementById('start').getBoundingClientRect();
      return { top: b.top, bottom: b.bottom, y: scrollY };
    });
    assert.ok(start.y > 500 && start.top >= 0 && start.bottom <= 844, `Start stays at hand at Figure 5 (${JSON.stringify(start)})`);
    await waitIdle(page);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
