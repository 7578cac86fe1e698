// sw.js: the service worker of the built page (dist/sw.js; scripts/build-dist.mjs fills in BUILD). After one visit
// the page opens, runs and replays with the network off. Every file of a build lives under its own folder (its
// content hash), so a page only ever asks for its own build's files and builds never mix. A page (a navigation) is
// fetched from the network first, so a new build reaches a returning visitor at the next load, and from the cache
// when the network is off or too slow. A new build's worker takes over at once but changes nothing in an open page:
// that page keeps asking for its own folder, whose files stay cached until the build after next.
const BUILD = { version: 'dev', files: [] }; // BUILD: replaced by scripts/build-dist.mjs
const PREFIX = 'predator-cga-';
const CACHE = `${PREFIX}${BUILD.version}`;
/** How long a page waits for the network before it opens from the cache (ms). */
const NETWORK_WAIT = 4000;

self.addEventListener('install', (event) => {
  event.waitUntil((async () => {
    const cache = await caches.open(CACHE);
    // `reload`: past the browser's HTTP cache, so nothing of an older build gets in.
    await cache.addAll(BUILD.files.map((f) => new Request(f, { cache: 'reload' })));
    await self.skipWaiting();
  })());
});

self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    // Keep this build and the newest older one (a page of it may still be open); drop the rest.
    const ours = (await caches.keys()).filter((k) => k.startsWith(PREFIX) && k !== CACHE);
    await Promise.all(ours.slice(0, -1).map((k) => caches.delete(k)));
    await self.clients.claim();
  })());
});

/** A page: from the network (a new build shows at once), else from this build's cache. */
async function page(request) {
  const cached = () => caches.match(new URL('index.html', self.registration.scope).href, { cacheName: CACHE });
  const network = fetch(request);
  network.catch(() => {}); // when the cache answers first, a failure later is no one's concern
  const slow = new Promise((resolve) => { setTimeout(() => resolve(null), NETWORK_WAIT); });
  try {
    const first = await Promise.race([network, slow]);
    if (first) return first;
    return (await cached()) ?? await network;
  } catch {
    const hit = await cached();
    if (hit) return hit;
    throw new Error('offline, and this page was never opened online');
  }
}

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  if (request.mode === 'navigate') {
    event.respondWith(page(request));
    return;
  }
  // Any build's file from any cache of ours (an open page of the build before still finds its own), else the network.
  event.respondWith(caches.match(request).then((hit) => hit ?? fetch(request)));
});
