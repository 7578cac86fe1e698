// motion.js: how the page moves. The capture flash (the ring that grows around a capture, src/wasm/arena_view.rs)
// is redrawn in steps of FLASH_STEP_MS rather than on every animation frame (each redraw costs the page's thread a
// paint, and at "As fast as possible" that time is the workers'); for a person whose system asks for reduced motion
// the ring stands still and the page jumps rather than scrolls smoothly.

/** The flash moves on in steps this long (ms): 20 a second, smooth enough for a ring that grows 24 px in 600 ms. */
export const FLASH_STEP_MS = 50;

const reducedMotion = typeof matchMedia === 'function' ? matchMedia('(prefers-reduced-motion: reduce)') : null;

/** Whether the person's system asks for reduced motion (read each time: it can change while the page is open). */
export const prefersReducedMotion = () => reducedMotion?.matches ?? false;

/**
 * The time (ms) to draw the flash at, for a view that shows a capture (`flashing`) at `now`: `now` in whole steps, 0
 * (a still ring) under reduced motion, -1 while there is no flash. A view redraws when it changes.
 */
export function flashClock(flashing, now) {
  if (!flashing) return -1;
  return prefersReducedMotion() ? 0 : Math.floor(now / FLASH_STEP_MS) * FLASH_STEP_MS;
}

/** How a scroll the page starts itself moves: smoothly, unless reduced motion is asked for. */
export const scrollBehavior = () => (prefersReducedMotion() ? 'auto' : 'smooth');
