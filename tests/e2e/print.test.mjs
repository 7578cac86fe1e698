// print.test.mjs: the print stylesheet (www/print.css) and caption (www/print.js): Chromium's PDF of the page, on
// A4 and on Letter, is one page holding the arena, Figure 5 and the policy table under a caption with the
// predator's name and its link as text, and no control. The A4 page is turned into a PNG (pdftoppm) to look at.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { mkdir } from 'node:fs/promises';
import path from 'node:path';
import { promisify } from 'node:util';
import { ARTIFACTS, openApp, settledStatus, setup } from './helpers.mjs';

const run = promisify(execFile);
const GOLDEN = '#seed=42&population=24&generations=6&starts_per_generation=4&fixed_positions=8&fixed_interval=3&trials=2';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

test('the printed page is one A4 or Letter page: caption, arena with its trail, Figure 5, policy table, no button', { timeout: 180_000 }, async () => {
  const { context, page, errors } = await openApp(env, GOLDEN);
  try {
    await page.selectOption('#speed', 'max');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 90_000 });
    await settledStatus(page);
    // The best predator of the last generation, replayed to its end: the whole trail.
    await page.locator('#replay-generation-paper button').first().click();
    await page.waitForFunction(() => {
      const s = document.getElementById('replay-scrub');
      return Number(s.value) > 10 && (Number(s.value) === Number(s.max) || /Play/.test(document.getElementById('replay-play').textContent));
    }, null, { timeout: 30_000 });
    if (/Pause/.test(await page.locator('#replay-play').textContent())) await page.locator('#replay-play').click();
    await page.waitForTimeout(800); // Figure 5's throttled redraw

    await page.emulateMedia({ media: 'print' });
    const shown = await page.evaluate(() => {
      const visible = (el) => el && el.getBoundingClientRect().width > 0 && getComputedStyle(el).visibility !== 'hidden';
      return {
        buttons: [...document.querySelectorAll('button, select, input, summary')].filter((b) => visible(b) && !b.classList.contains('cell'))
          .map((b) => b.id || b.textContent.trim()),
        arena: visible(document.getElementById('arena')),
        plot: visible(document.getElementById('plot')),
        table: visible(document.getElementById('policy-table')),
        caption: visible(document.getElementById('print-caption')) ? document.getElementById('print-caption').textContent : null,
        origin: document.getElementById('policy-origin').textContent.trim(),
      };
    });
    await page.emulateMedia({ media: null }); // page.pdf() prints with the print media unless told otherwise
    assert.deepEqual(shown.buttons, [], 'no control is printed');
    assert.ok(shown.arena && shown.plot && shown.table, `arena, Figure 5 and the policy table are printed: ${JSON.stringify(shown)}`);
    assert.ok(shown.caption?.includes(shown.origin), `the caption names the predator: ${shown.caption}`);
    assert.match(shown.caption, /Link: http:\/\/127\.0\.0\.1:\d+\/#c=[0-7]{64}/, 'and gives its link as text');

    await mkdir(ARTIFACTS, { recursive: true });
    for (const format of ['A4', 'Letter']) {
      const file = path.join(ARTIFACTS, `print-${format}.pdf`);
      await page.pdf({ path: file, format, printBackground: true });
      const info = (await run('pdfinfo', [file])).stdout;
      assert.match(info, /^Pages:\s+1$/m, `${format}: one page (${/Pages:.*/.exec(info)?.[0]})`);
      const text = (await run('pdftotext', ['-layout', file, '-'])).stdout;
      const flat = text.replace(/\s+/g, '');
      for (const words of ['The arena', 'Figure 5', 'The policy table', shown.origin.replace(/\.$/, ''), 'Link: http']) {
        assert.ok(flat.includes(words.replace(/\s+/g, '')), `${format}: the page says "${words}"`);
      }
      assert.ok(flat.includes(/#c=[0-7]{64}/.exec(shown.caption)[0]), `${format}: the link names the predator's chromosome`);
      for (const control of ['Start', 'Reset', 'Share', 'Export', 'Present', 'Download', 'Evaluate on the fixed starts', 'Load chromosome']) {
        assert.ok(!new RegExp(`\\b${control}\\b`).test(text), `${format}: no "${control}" button`);
      }
      const images = (await run('pdfimages', ['-list', file])).stdout.trim().split('\n').slice(2);
      assert.ok(images.length >= 2, `${format}: the arena and Figure 5 are in it as pictures (${images.length})`);
    }
    await run('pdftoppm', ['-png', '-r', '70', '-singlefile', path.join(ARTIFACTS, 'print-A4.pdf'), path.join(ARTIFACTS, 'print-A4')]);
    assert.deepEqual(errors, [], 'no console error');
  } finally {
    await context.close();
  }
});
