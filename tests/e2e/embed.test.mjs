// embed.test.mjs: `&embed` (www/embed.js, embed.css): a course page on another origin frames a predator link with
// `&embed` at 320×240 and 800×450. Framing is allowed (scripts/serve.mjs sends `frame-ancestors *`); in the frame
// the arena plays and pauses, nothing scrolls and nothing is cut off, Figure 5 is beside the arena only where it fits,
// axe finds no violation, and "Open in full page" opens the same predator without `&embed`. "Copy embed code" (under
// "Save, open and share") copies an <iframe> for what is shown. Screenshots of the view at 320×240, 800×450 and 1280×720.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import { canvasStats, elementShot, policyDigits, screenshot, setup, waitReady } from './helpers.mjs';
import { startStaticHost } from './static-host.mjs';

/** The paper's generation 130 predator (www/gallery.json). */
const CHROMOSOME = '1573146157314615731461573146157314615731461573146157314615731461';
const LINK = `#c=${CHROMOSOME}&start=3&embed`;
const AXE = await readFile(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

let env;
let course;
before(async () => {
  env = await setup();
  // The course page: another origin (localhost, another port) than the app's (127.0.0.1).
  course = await startStaticHost(null, { host: 'localhost' });
});
after(async () => { await course?.close(); await env?.close(); });

/** A course page framing `src` at width × height; resolves to {context, page, frame, errors}. */
async function framed(src, width, height) {
  const name = `/course-${width}x${height}.html`;
  course.html(name, `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A course page</title>
    <link rel="icon" href="data:,"></head>
    <body><h1>Week 3: evolving a controller</h1>
    <iframe src="${src.replace(/&/g, '&amp;')}" width="${width}" height="${height}" title="The predator robot" style="border:1px solid #888"></iframe>
    </body></html>`);
  const context = await env.browser.newContext({ viewport: { width: 1000, height: 700 } });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => {
    // Chromium says it ignores the reset question's `autofocus` in a cross-origin frame: that question never comes
    // in the frame view (it has no Reset), and it is the browser's note, not the page's error.
    if (m.type() === 'error' && !/^Blocked autofocusing on a <button> element in a cross-origin subframe/.test(m.text())) {
      errors.push(`console: ${m.text()}`);
    }
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.goto(course.url + name);
  const frame = await (await page.locator('iframe').elementHandle()).contentFrame();
  assert.ok(frame, 'the frame is there');
  await waitReady(frame);
  return { context, page, frame, errors };
}

/** What in the frame is shown and where: boxes of the line, the arena and Figure 5, the document's scroll size. */
function layout(frame) {
  return frame.evaluate(() => {
    const box = (sel) => {
      const el = document.querySelector(sel);
      if (!el) return null;
      const r = el.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden'
        ? { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height } : null;
    };
    const s = document.scrollingElement;
    return {
      width: innerWidth, height: innerHeight, scrollWidth: s.scrollWidth, scrollHeight: s.scrollHeight,
      bodyScroll: [document.body.scrollWidth, document.body.scrollHeight],
      bar: box('.embed-bar'), play: box('#embed-play'), open: box('#embed-open'), arena: box('#arena'), plot: box('#plot'),
      policy: box('#policy-table'), start: box('#start'),
    };
  });
}

/** The step the replay shows (its slider). */
const step = (frame) => frame.evaluate(() => Number(document.getElementById('replay-scrub').value));

for (const [width, height] of [[320, 240], [800, 450]]) {
  test(`framed at ${width}×${height} on another origin: the arena plays, nothing scrolls, no axe violation, the full page opens`, { timeout: 120_000 }, async () => {
    const { context, page, frame, errors } = await framed(env.base + LINK, width, height);
    try {
      const l = await layout(frame);
      assert.equal(l.width, width);
      assert.ok(l.scrollWidth <= width && l.scrollHeight <= height, `nothing scrolls (${l.scrollWidth}×${l.scrollHeight} in ${width}×${height})`);
      for (const [name, b] of Object.entries({ bar: l.bar, play: l.play, open: l.open, arena: l.arena })) {
        assert.ok(b, `${name} is shown`);
        assert.ok(b.left >= 0 && b.top >= 0 && b.right <= width + 0.5 && b.bottom <= height + 0.5, `${name} lies inside the frame: ${JSON.stringify(b)}`);
      }
      assert.ok(l.arena.width >= Math.min(width, height - 40) - 20, `the arena fills the frame (${l.arena.width} px)`);
      assert.equal(l.policy, null, 'no policy table');
      assert.equal(l.start, null, 'no evolution controls');
      // A predator's link plays one episode: its Figure 5 would stay empty, so the arena stands alone, centred.
      assert.equal(l.plot, null, 'no Figure 5 beside a predator\'s episode');
      assert.ok(Math.abs(l.arena.left + l.arena.right - width) < 4, `the arena is centred (${l.arena.left}–${l.arena.right})`);

      // The replay plays, pauses and plays again from the frame's one button.
      const play = frame.locator('#embed-play');
      if ((await play.textContent()).trim() === 'Play') await play.click();
      const s0 = await step(frame);
      const c0 = await canvasStats(frame, 'arena');
      await frame.waitForFunction((s) => Number(document.getElementById('replay-scrub').value) > s + 3, s0, { timeout: 10_000 });
      assert.notEqual((await canvasStats(frame, 'arena')).hash, c0.hash, 'the arena moves');
      assert.equal((await play.textContent()).trim(), 'Pause');
      await play.click();
      const s1 = await step(frame);
      await frame.waitForTimeout(400);
      assert.equal(await step(frame), s1, 'Pause stops it');
      assert.equal((await play.textContent()).trim(), 'Play');
      await play.click();
      await frame.waitForFunction((s) => Number(document.getElementById('replay-scrub').value) > s, s1, { timeout: 10_000 });
      await elementShot(page.locator('iframe'), `embed-${width}x${height}`);

      await frame.evaluate(AXE);
      const violations = await frame.evaluate(async () => {
        const experimental = window.axe.getRules(['experimental']).map((r) => r.ruleId);
        const result = await window.axe.run(document, { rules: Object.fromEntries(experimental.map((id) => [id, { enabled: true }])) });
        return result.violations.map((v) => `${v.id} ×${v.nodes.length} (${v.nodes[0].target.join(' ')}: ${v.nodes[0].failureSummary.replace(/\s+/g, ' ').slice(0, 160)})`);
      });
      assert.deepEqual(violations, [], 'axe finds no violation in the frame');

      const open = frame.getByRole('link', { name: 'Open in full page' });
      const href = await open.getAttribute('href');
      assert.ok(href.startsWith(env.base) && !/[#&]embed\b/.test(href), `the full page's link: ${href}`);
      const [full] = await Promise.all([context.waitForEvent('page'), open.click()]);
      await waitReady(full);
      assert.equal(await policyDigits(full), CHROMOSOME, 'the full page opens the same predator');
      assert.match(full.url(), /[#&]start=3\b/, 'from the same start');
      assert.equal(await full.evaluate(() => document.body.classList.contains('embedded')), false, 'as the full page');
      assert.deepEqual(errors, [], 'no console error');
    } finally {
      await context.close();
    }
  });
}

test('the view fills a full screen too, a run link plays its evolution with Figure 5, and "Copy embed code" copies an <iframe>', { timeout: 120_000 }, async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 }, permissions: ['clipboard-read', 'clipboard-write'] });
  try {
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
    await page.goto(`${env.base}#seed=42&population=24&generations=40&starts_per_generation=4&fixed_positions=8&fixed_interval=3&trials=1&embed`);
    await waitReady(page);
    const play = page.locator('#embed-play');
    assert.equal((await play.textContent()).trim(), 'Play', 'a run waits for Play');
    await play.click();
    await page.waitForFunction(() => /Generation (1\d|[2-9]\d)/.test(document.getElementById('status-generation').textContent), null, { timeout: 60_000 });
    await play.click();
    assert.equal((await play.textContent()).trim(), 'Play', 'and pauses');
    await page.waitForTimeout(800); // Figure 5's throttled redraw
    const l = await layout(page.mainFrame());
    assert.ok(l.scrollWidth <= 1280 && l.scrollHeight <= 720, 'nothing scrolls at 1280×720');
    assert.ok(l.arena.height >= 640 && l.plot?.width > 400, `the arena fills the height, Figure 5 beside it (${JSON.stringify([l.arena, l.plot])})`);
    await screenshot(page, 'embed-1280x720');
    assert.match(page.url(), /&embed$/, 'the address keeps &embed');

    // In the full page, "Copy embed code" under "Save, open and share" copies the <iframe> for the predator shown.
    const full = await context.newPage();
    await full.goto(`${env.base}#c=${CHROMOSOME}&start=3`);
    await waitReady(full);
    await full.locator('#files-panel > summary').click();
    await full.getByRole('button', { name: 'Copy embed code', exact: true }).click();
    const snippet = await full.evaluate(() => navigator.clipboard.readText());
    assert.match(snippet, /^<iframe src="[^"]+" width="\d+" height="\d+" title="[^"]+"/, snippet);
    const src = /src="([^"]+)"/.exec(snippet)[1].replace(/&amp;/g, '&');
    assert.ok(src.includes(`c=${CHROMOSOME}`) && src.endsWith('&embed'), src);
    assert.deepEqual(errors, [], 'no console error');
  } finally {
    await context.close();
  }
});

test('a comparison fills the frame with its two arenas side by side, at 320×240 and 800×450', { timeout: 60_000 }, async () => {
  const other = '0000000000000000000000000000000000000000000000000000000000000000';
  for (const [width, height] of [[320, 240], [800, 450]]) {
    const context = await env.browser.newContext({ viewport: { width, height } });
    try {
      const page = await context.newPage();
      await page.goto(`${env.base}#c=${CHROMOSOME}&vs=${other}&start=3&embed`);
      await waitReady(page);
      const boxes = await page.evaluate(() => ['compare-arena-0', 'compare-arena-1', 'embed-play'].map((id) => {
        const r = document.getElementById(id).getBoundingClientRect();
        return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width };
      }));
      const s = await page.evaluate(() => [document.scrollingElement.scrollWidth, document.scrollingElement.scrollHeight]);
      assert.ok(s[0] <= width && s[1] <= height, `nothing scrolls (${s})`);
      for (const b of boxes) assert.ok(b.width > 0 && b.left >= 0 && b.top >= 0 && b.right <= width + 0.5 && b.bottom <= height + 0.5, `inside the frame: ${JSON.stringify(b)}`);
      assert.ok(boxes[1].left >= boxes[0].right, 'side by side');
      if (width === 320) await screenshot(page, 'embed-compare-320x240');
    } finally {
      await context.close();
    }
  }
});
