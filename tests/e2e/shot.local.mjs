import { setup, openApp, screenshot } from './helpers.mjs';
const env = await setup();
const hash = process.argv[2] ?? '';
for (const [w, h] of [[1280, 720], [1920, 1080], [390, 844]]) {
  const { context, page, errors } = await openApp(env, hash, { viewport: { width: w, height: h } });
  if (process.env.START) { await page.click('#start'); await page.waitForTimeout(Number(process.env.START)); }
  if (process.env.KEY) { await page.keyboard.press(process.env.KEY); await page.waitForTimeout(500); }
  await screenshot(page, `probe-${w}`);
  const boxes = await page.evaluate(() => Object.fromEntries(['arena', 'replay-scrub', 'plot', 'policy-table', 'status'].map((id) => {
    const r = document.getElementById(id).getBoundingClientRect(); return [id, [Math.round(r.x), Math.round(r.y), Math.round(r.width), Math.round(r.height)]];
  })));
  console.log(w, h, JSON.stringify(boxes), errors);
  await context.close();
}
await env.close();
