// offline.js: the built page's offline use (dist/ only: scripts/build-dist.mjs adds it to index.html). Registers
// the service worker (dist/sw.js), and says in one line when this page is a newer build than the one this browser
// showed last. A build installed while a page is open is used from the next load on (dist/sw.js): an open page,
// and a run in it, never changes build.
const KEY = 'predator-cga-build';

/** This page's build: the content hash scripts/build-dist.mjs writes in `<meta name="build">`. */
const version = document.querySelector('meta[name="build"]')?.content ?? '';

/** Shows `text` in the one-line notice under the page's header (made here, dismissed by its button). */
function notice(text) {
  let box = document.getElementById('update-notice');
  if (!box) {
    box = document.createElement('div');
    box.id = 'update-notice';
    box.className = 'update-notice';
    box.setAttribute('role', 'status');
    const p = document.createElement('p');
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = 'OK';
    close.setAttribute('aria-label', 'Dismiss the notice');
    close.addEventListener('click', () => { box.hidden = true; });
    box.append(p, close);
    document.querySelector('.page-header')?.after(box);
  }
  box.querySelector('p').textContent = text;
  box.hidden = false;
}

/** The build this browser showed last, and this one recorded as such (null where storage is refused). */
function lastBuild() {
  try {
    const last = localStorage.getItem(KEY);
    localStorage.setItem(KEY, version);
    return last;
  } catch {
    return null;
  }
}

if (version) {
  const last = lastBuild();
  if (last && last !== version) notice(`This page has been updated since your last visit (version ${version}).`);
}

if ('serviceWorker' in navigator && version) {
  navigator.serviceWorker.register('sw.js', { scope: './' }).catch((e) => {
    // Offline use is a bonus: the page works without it (a private window, a browser that refuses workers).
    console.warn(`offline use is not available: ${e.message ?? e}`);
  });
}
