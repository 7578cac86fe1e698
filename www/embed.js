// embed.js: the view for a frame (`&embed` in any link, docs/url-format.md): only the arena (or the two arenas of
// a comparison) and, when the frame is wide enough, Figure 5, under one line with Play/Pause, what is shown and
// "Open in full page" (the same link without `&embed`). The page's other parts stay in the document, hidden by
// www/embed.css under body.embedded; Play/Pause presses the button of what is shown (the comparison's, the
// replay's, or Start/Pause of a run that is being followed). Nothing here reads from the parent page.
import { el } from './dom.js';

/** Whether a fragment asks for the frame view: `embed` is one of its `&`-separated pieces. */
export function wantsEmbed(hash) {
  return (hash ?? '').replace(/^#/, '').split('&').includes('embed');
}

// The frame shows its view from the first paint after the modules load, not only once the wasm is ready.
if (wantsEmbed(location.hash)) {
  document.documentElement.classList.add('embedded');
  document.body.classList.add('embedded');
}

/** Figure 5 is shown beside the arena when at least this much width (CSS px) is left beside the square arena. */
const FIGURE_MIN = 280;

/**
 * Wires "Copy embed code" (it copies the `<iframe>` for what is shown now) and, when `embedded`, turns the page into
 * the frame view for the rest of its life. `sharing` is www/share.js's: its page links and its copying.
 */
export function createEmbed(store, sharing, embedded) {
  const $ = (id) => document.getElementById(id);
  $('share-embed')?.addEventListener('click', () => sharing.copyText(iframeSnippet(sharing.pageLink(true)), 'Code to embed this view'));
  if (embedded) frameView(store, () => sharing.pageLink(false));
}

/** Turns the page into the frame view; `pageLink()` gives the full page's address for what is shown now. */
function frameView(store, pageLink) {
  const $ = (id) => document.getElementById(id);

  const play = el('button', { type: 'button', id: 'embed-play', className: 'primary' }, 'Play');
  const caption = el('p', { className: 'embed-caption', id: 'embed-caption' });
  const open = el('a', { id: 'embed-open', target: '_blank', rel: 'noopener' }, 'Open in full page');
  const bar = el('div', { className: 'embed-bar', role: 'group', 'aria-label': 'Embedded view' }, play, caption, open);
  $('main').prepend(bar);

  /** The button Play/Pause stands for now. */
  const comparing = () => document.body.classList.contains('comparing');
  function target() {
    if (comparing()) return $('compare-play');
    if (store.state.following) return $('start');
    return $('replay-play');
  }

  /** Play/Pause, the caption and the full page's address follow what is shown. */
  function refresh() {
    const t = target();
    const pausing = /Pause/.test(t?.textContent ?? '');
    play.textContent = pausing ? 'Pause' : 'Play';
    play.setAttribute('aria-label', `${pausing ? 'Pause' : 'Play'} ${store.state.following && !comparing() ? 'the evolution' : 'the episode'}`);
    play.disabled = !t || t.disabled;
    const text = (comparing() ? $('compare-start') : $('arena-caption'))?.textContent?.trim() ?? '';
    if (caption.textContent !== text) { caption.textContent = text; caption.title = text; }
    const href = pageLink();
    if (open.getAttribute('href') !== href) open.href = href;
  }

  play.addEventListener('click', () => { target()?.click(); refresh(); });
  for (const ev of ['pointerenter', 'focus', 'click']) open.addEventListener(ev, refresh);
  // The buttons Play/Pause stands for change their words and state as episodes end and runs pause.
  const watched = ['start', 'replay-play', 'compare-play', 'arena-caption', 'compare-start'].map($).filter(Boolean);
  const observer = new MutationObserver(() => refresh());
  for (const node of watched) observer.observe(node, { childList: true, characterData: true, subtree: true, attributes: true, attributeFilter: ['disabled'] });
  for (const topic of ['shown', 'run', 'compare', 'running', 'present']) store.on(topic, refresh);

  /**
   * Figure 5 beside the square arena where it has room, while the run is followed (a predator's or a comparison's
   * link plays an episode, and its Figure 5 would stay empty).
   */
  function layout() {
    const side = Math.min(window.innerWidth, window.innerHeight - bar.offsetHeight);
    const room = window.innerWidth - side >= FIGURE_MIN;
    document.body.classList.toggle('embed-wide', room && store.state.following && !comparing());
  }
  window.addEventListener('resize', layout);
  new ResizeObserver(layout).observe(bar);
  for (const topic of ['shown', 'compare']) store.on(topic, layout);
  layout();
  refresh();
}

/** The `<iframe>` that embeds `src` (a link with `&embed`), for a course page or a slide. */
export function iframeSnippet(src) {
  const attr = (s) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
  return `<iframe src="${attr(src)}" width="800" height="450" title="Evolving a predator robot (Parker &amp; Gulcu)" `
    + 'style="border: 0" allow="fullscreen" loading="lazy"></iframe>';
}
