// a11y.test.mjs: accessibility (axe-core is injected, so these pages bypass the CSP; csp.test.mjs checks the policy). axe-core (npm, run in the page) finds no violation, its experimental rules included
// (label-content-name-mismatch among them), at load, with every panel open and a predator in the table, in
// presentation mode and on a phone. The keyboard's focus ring has at least 3:1 against what is around it and is
// not the lit cell's colour (both show at once on the same cell); the arrows of the policy table have at least
// 4.5:1 on their visit shading, the strongest included.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, stepTo, axeViolations, chooseGeneration } from './helpers.mjs';


let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Relative luminance and contrast of CSS colours (rgb/rgba strings), alpha composed over `under`. */
function parse(c) {
  const m = /rgba?\(([^)]+)\)/.exec(c);
  const [r, g, b, a = 1] = m[1].split(/[ ,/]+/).filter(Boolean).map(Number);
  return [r, g, b, a];
}
function over([r, g, b, a], [R, G, B]) {
  return [r * a + R * (1 - a), g * a + G * (1 - a), b * a + B * (1 - a), 1];
}
function luminance([r, g, b]) {
  const f = (v) => { const s = v / 255; return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; };
  return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
}
function contrast(a, b) {
  const [x, y] = [luminance(a), luminance(b)].sort((p, q) => q - p);
  return (x + 0.05) / (y + 0.05);
}

test('axe-core finds no violation at load, nor with every panel open and a predator in the table', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 2, trials: 1 }), { bypassCSP: true });
  try {
    assert.deepEqual(await axeViolations(page), [], 'at load');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.locator('#summary').waitFor({ state: 'visible', timeout: 20_000 }); // the end-of-run card, too
    await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
    await chooseGeneration(page, 1);
    await page.locator('#cell-5').focus();
    await page.keyboard.press('3'); // an edited cell (the card covers the table's corner, so by the keyboard)
    assert.deepEqual(await axeViolations(page), [], 'with every panel open');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('axe-core finds no violation in presentation mode (1920×1080) and on a phone (390×844)', async () => {
  const { context, page, errors } = await openApp(env, `${runHash({ ...SMALL, generations: 300 })}&present`, { viewport: { width: 1920, height: 1080 }, bypassCSP: true });
  try {
    await stepTo(page, 1);
    assert.deepEqual(await axeViolations(page), [], 'in presentation mode');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  const phone = await env.browser.newContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, bypassCSP: true });
  try {
    const { page, errors } = await openApp(env, runHash({ ...SMALL, generations: 300 }), { context: phone });
    assert.deepEqual(await axeViolations(page), [], 'on a phone at load');
    await stepTo(page, 1);
    await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
    assert.deepEqual(await axeViolations(page), [], 'on a phone with a predator and every panel open');
    assert.deepEqual(errors, []);
  } finally {
    await phone.close();
  }
});

test('axe-core finds no violation comparing two predators: the Compare dialog, the zones, the prey\'s rule, presenting, on a phone', async () => {
  const edited = '2'.repeat(64);
  const hash = `#c=${edited}&vs=${'0'.repeat(64)}&start=2`;
  const { context, page, errors } = await openApp(env, hash, { viewport: { width: 1280, height: 720 }, bypassCSP: true });
  try {
    await page.locator('#compare-panel').waitFor({ state: 'visible' });
    await page.locator('#show-zones').check();
    await page.locator('#prey-rule summary').click();
    await page.locator('#cell-9').click(); // an edit to undo, so Undo and Revert are live
    assert.deepEqual(await axeViolations(page), [], 'comparing, with the zones and the prey\'s rule shown');
    await page.getByRole('button', { name: 'Compare with…' }).click();
    assert.deepEqual(await axeViolations(page), [], 'with the Compare dialog open');
    await page.keyboard.press('Escape');
    await page.getByRole('button', { name: 'Present', exact: true }).click();
    assert.deepEqual(await axeViolations(page), [], 'presenting the comparison');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  const phone = await env.browser.newContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, bypassCSP: true });
  try {
    const { page, errors } = await openApp(env, hash, { context: phone });
    await page.locator('#compare-panel').waitFor({ state: 'visible' });
    assert.deepEqual(await axeViolations(page), [], 'comparing on a phone');
    assert.deepEqual(errors, []);
  } finally {
    await phone.close();
  }
});

test('the focus ring has 3:1 against its background and differs from the lit cell; arrows have 4.5:1 on their shading', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 300 }), { bypassCSP: true });
  try {
    await stepTo(page, 1);
    // Keyboard focus on a toolbar button, and on the lit cell of the policy table.
    await page.locator('h1').click();
    // Start, the first control after the heading (and the glossary's link in the subtitle).
    for (let i = 0; i < 3 && await page.evaluate(() => document.activeElement?.id !== 'start'); i++) await page.keyboard.press('Tab');
    const ring = await page.evaluate(() => {
      const el = document.activeElement;
      const cs = getComputedStyle(el);
      return { id: el.id, colour: cs.outlineColor, width: parseFloat(cs.outlineWidth), style: cs.outlineStyle, page: getComputedStyle(document.body).backgroundColor, root: getComputedStyle(document.documentElement).backgroundColor };
    });
    assert.equal(ring.id, 'start');
    assert.equal(ring.style, 'solid');
    assert.ok(ring.width >= 2, `a ring at least 2 px wide (${ring.width})`);
    const paper = over(parse(ring.root), [255, 255, 255]);
    assert.ok(contrast(parse(ring.colour), paper) >= 3, `the ring has ${contrast(parse(ring.colour), paper).toFixed(2)}:1 on the page`);
    assert.ok(contrast(parse(ring.colour), [255, 255, 255]) >= 3, 'and on a white panel');

    const lit = await page.evaluate(() => {
      const cell = document.querySelector('#policy-table .cell.current') ?? document.getElementById('cell-0');
      cell.tabIndex = 0;
      return cell.id;
    });
    await page.locator(`#${lit}`).focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowLeft'); // the keyboard brings focus back onto it
    const cell = await page.evaluate((id) => {
      const el = document.getElementById(id);
      el.classList.add('current'); // lit, as the replay lights it
      const cs = getComputedStyle(el);
      return { focused: document.activeElement === el, ring: cs.outlineColor, ringStyle: cs.outlineStyle, shadow: cs.boxShadow };
    }, lit);
    assert.ok(cell.focused, 'the cell has the keyboard focus');
    assert.equal(cell.ringStyle, 'solid', 'and shows the focus ring');
    const litColour = /rgba?\([^)]+\)/.exec(cell.shadow)?.[0];
    assert.ok(litColour, `the lit cell is marked by its own ring (${cell.shadow})`);
    assert.ok(contrast(parse(cell.ring), parse(litColour)) >= 1.5 && cell.ring !== litColour,
      `the focus ring (${cell.ring}) is not the lit cell's (${litColour})`);

    // Every arrow on its cell's shading, and on the strongest shading there can be.
    const glyphs = await page.evaluate(() => [...document.querySelectorAll('#policy-table .cell')].map((b) => {
      const g = b.querySelector('.glyph');
      return { id: b.id, colour: getComputedStyle(g).color, background: getComputedStyle(b).backgroundColor };
    }));
    let worst = Infinity;
    for (const g of glyphs) {
      const bg = over(parse(g.background), [255, 255, 255]);
      const c = contrast(parse(g.colour), bg);
      worst = Math.min(worst, c);
      assert.ok(c >= 4.5, `${g.id}: arrow ${g.colour} on ${g.background} has ${c.toFixed(2)}:1`);
      const strongest = over([255, 160, 0, 0.62], [255, 255, 255]);
      assert.ok(contrast(parse(g.colour), strongest) >= 4.5, `${g.id}: and ${contrast(parse(g.colour), strongest).toFixed(2)}:1 on the strongest shading`);
    }
    assert.ok(worst < Infinity);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
