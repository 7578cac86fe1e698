// browser.mjs: shared e2e helpers: launchBrowser() (playwright-core + Debian Chromium) and startServer(port).
import { chromium } from 'playwright-core';
export { startServer } from '../../scripts/serve.mjs';

// Without the background-networking flags Chromium keeps dialing out on this offline machine.
export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run',
];

/** Launch headless Debian Chromium (never a Playwright-downloaded browser). */
export function launchBrowser(options = {}) {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
    ...options,
  });
}
