// present-view.js: what presentation mode changes beyond its stylesheet. For a prepared predator link (`#c=…&present`)
// the empty run status and the empty Figure 5 go while the run has nothing evaluated and the arena shows a chosen
// predator (body class `no-run`), so the arena and the table have the screen; they come back with the first
// generation. And presentation starts at the top of the page: a reload does not restore it scrolled down, where the
// resume offer would be off screen.

/** Keeps the body's `no-run` class and the scroll of presentation mode current with `store`. */
export function createPresentView(store) {
  const update = () => {
    const { run, following, shown } = store.state;
    const empty = run.latest_generation() === undefined && !run.is_loaded();
    document.body.classList.toggle('no-run', empty && !following && Boolean(shown.policy));
  };
  for (const topic of ['run', 'shown', 'generations', 'present']) store.on(topic, update);
  store.on('present', () => {
    const on = store.state.present;
    if ('scrollRestoration' in history) history.scrollRestoration = on ? 'manual' : 'auto';
    if (on) window.scrollTo(0, 0);
  });
  update();
}
