// text-scale.js: how much larger the canvases write their text in presentation mode, so a projector's back row reads
// it. The drawings take it as their style's text scale (the arena scene's `text_scale`, src/scene/arena.rs, and
// Figure 5's, src/figure5/style.rs): their words and the room kept for them grow, their lines and robots do not.
// Outside presentation mode the scale is 1.

/**
 * The scale for the view now, at most `most`: 1, or in presentation mode on a tall screen (over 820 px, as style.css's
 * compact presentation begins below that) the window's size over 960×540, up to 2. The drawings' smallest fonts are
 * 11 px on the arena and 12 px on Figure 5, so 1.85 and 1.7 bring them past 20 px; a larger scale would only take
 * Figure 5's room from its lines.
 */
export function textScale(most = 2) {
  if (!document.body.classList.contains('presenting') || window.innerHeight <= 820) return 1;
  return Math.max(1, Math.min(most, 2, window.innerWidth / 960, window.innerHeight / 540));
}
