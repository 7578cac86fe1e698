// lesson-link.js: the guided tour's part of a link, `lesson=N` (docs/lesson.md): a setting of the page, like
// `present`, so it is taken out before the rest of the link is read (src/formats/link.rs knows nothing of it).

/**
 * Splits `hash` (location.hash) into the link without its `lesson=N` piece and the step it names: `{ hash, step,
 * error }`, `step` a whole number ≥ 1 or null when the link names none, `error` a one-line message when the piece
 * is not a step number (the rest of the link is still used).
 */
export function splitLessonLink(hash) {
  const text = String(hash ?? '').replace(/^#/, '');
  let step = null;
  let error = '';
  const kept = [];
  for (const piece of text.split('&')) {
    const m = /^lesson(?:=(.*))?$/.exec(piece);
    if (!m) { if (piece) kept.push(piece); continue; }
    const value = m[1] ?? '1';
    if (/^[0-9]{1,3}$/.test(value) && Number(value) >= 1) step = Number(value);
    else error = `The link's lesson=${value.slice(0, 20)} is not a step of the lesson (1, 2, …): the lesson was not opened.`;
  }
  return { hash: kept.length ? `#${kept.join('&')}` : '', step, error };
}

/** `hash` (a link, '' for none) with `&lesson=step` added when the tour is open (step ≥ 1). */
export function withLesson(hash, step) {
  if (!step) return hash;
  return hash ? `${hash}&lesson=${step}` : `#lesson=${step}`;
}
