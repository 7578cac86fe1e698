// print.js: the printed page's caption (www/print.css lays the page out): the shown predator's name, what the arena
// shows and the predator's link written out, so a printout says which predator it is and how to open it again. The
// caption is kept current as the predator shown changes (and once more just before printing), hidden on screen.

/** Creates the caption in `.layout`; `linkOf()` gives the shown predator's address (null when there is none). */
export function createPrintCaption(linkOf) {
  const $ = (id) => document.getElementById(id);
  const caption = document.createElement('p');
  caption.id = 'print-caption';
  caption.className = 'print-caption';
  caption.hidden = true;
  const name = document.createElement('strong');
  const shows = document.createElement('span');
  const link = document.createElement('span');
  link.className = 'print-link';
  caption.append(name, ' ', shows, document.createElement('br'), link);
  document.querySelector('.layout')?.prepend(caption);

  const origin = $('policy-origin');
  const arena = $('arena-caption');
  /** Brings the caption up to date with the predator shown. */
  function update() {
    name.textContent = origin?.textContent?.trim() ?? '';
    shows.textContent = arena?.textContent?.trim() ?? '';
    const url = linkOf();
    link.textContent = url ? `Link: ${url}` : '';
  }
  const observer = new MutationObserver(update);
  for (const el of [origin, arena].filter(Boolean)) observer.observe(el, { childList: true, characterData: true, subtree: true });
  window.addEventListener('beforeprint', update);
  update();
  return { update };
}
