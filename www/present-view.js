// present-view.js: what presentation mode changes beyond its stylesheet. For a prepared predator link (`#c=…&present`)
// the empty run status and the empty Figure 5 go while the run has nothing evaluated and the arena shows a chosen
// predator (body class `no-run`), so the arena and the table have the screen; they come back with the first
// generation. And presentation starts at the top of the page: a reload does not restore it scrolled down, where the
// resume offer would be off screen. And it fits the screen: the arena as tall as the window leaves it below the
// status, Figure 5 the height left under the policy table (measured, as the toolbar, the status and the table's
// headings wrap differently on every screen), so the three are on screen with no scrolling.

/** Figure 5 is never shorter than this in presentation mode (px). */
const MIN_PLOT = 150;
/** Nor the arena smaller (px). */
const MIN_ARENA = 240;

/** Keeps the body's `no-run` class and the scroll of presentation mode current with `store`. */
export function createPresentView(store) {
  const update = () => {
    const { run, following, shown } = store.state;
    const st = run.status();
    const empty = st.latest_generation === undefined && !st.loaded;
    document.body.classList.toggle('no-run', empty && !following && Boolean(shown.policy));
  };
  for (const topic of ['run', 'shown', 'generations', 'present']) store.on(topic, update);
  store.on('present', () => {
    const on = store.state.present;
    if ('scrollRestoration' in history) history.scrollRestoration = on ? 'manual' : 'auto';
    if (on) window.scrollTo(0, 0);
    fit();
  });
  update();

  const body = document.body;
  /** Sizes the arena and Figure 5 to the room the window leaves them (twice: each changes the other's room). */
  function fit() {
    if (!store.state.present) {
      body.style.removeProperty('--present-arena');
      body.style.removeProperty('--present-plot');
      return;
    }
    for (let pass = 0; pass < 2; pass++) {
      const arena = document.getElementById('arena').getBoundingClientRect();
      const panel = document.getElementById('arena-panel').getBoundingClientRect();
      const pad = parseFloat(getComputedStyle(body).paddingBottom) || 0;
      // What is under the arena in its panel (the caption) stays on screen too.
      const below = Math.max(0, panel.bottom - arena.bottom);
      const top = arena.top + scrollY;
      const width = document.getElementById('arena-panel').clientWidth;
      body.style.setProperty('--present-arena', `${Math.max(MIN_ARENA, Math.floor(innerHeight - top - below - pad - 2))}px`);
      const plot = document.getElementById('plot').getBoundingClientRect();
      const plotPanel = document.getElementById('plot-panel').getBoundingClientRect();
      if (plot.height > 0) {
        const under = Math.max(0, plotPanel.bottom - plot.bottom);
        body.style.setProperty('--present-plot', `${Math.max(MIN_PLOT, Math.floor(innerHeight - (plot.top + scrollY) - under - pad - 2))}px`);
      }
      if (width === document.getElementById('arena-panel').clientWidth && pass > 0) break;
    }
  }
  window.addEventListener('resize', fit);
  new ResizeObserver(() => fit()).observe(document.getElementById('policy-panel'));
  for (const topic of ['run', 'shown', 'compare', 'lesson']) store.on(topic, () => requestAnimationFrame(fit));
}
