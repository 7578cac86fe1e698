// text-scale.js: how much larger the canvases draw their text in presentation mode, so a projector's back row reads
// it. The drawing (src/wasm/arena_view.rs, src/wasm/plot.rs) sets its fonts in CSS pixels of the size it is given;
// asking it to draw a canvas `1/s` as large at `s` times the device pixels gives the same sharp picture with text
// and lines `s` times as large. Outside presentation mode the scale is 1.

/**
 * The scale for the view now: 1, or in presentation mode on a tall screen (over 820 px, as style.css's compact
 * presentation begins below that) the window's size over 960×540, up to 2.
 */
export function textScale() {
  if (!document.body.classList.contains('presenting') || window.innerHeight <= 820) return 1;
  return Math.max(1, Math.min(2, window.innerWidth / 960, window.innerHeight / 540));
}

/**
 * The size (CSS pixels, as the drawing is asked for it) and device pixels per CSS pixel for a canvas `css` wide, its
 * text scaled by at most `most`: the drawing's smallest fonts are 11 px on the arena and 12 px on Figure 5, so 1.85 and
 * 1.7 bring them past 20 px, and a larger scale would only take Figure 5's room from its lines.
 */
export function scaled(css, most = 2, dpr = window.devicePixelRatio || 1) {
  const s = Math.min(textScale(), most);
  return { css: css / s, dpr: dpr * s, s };
}
