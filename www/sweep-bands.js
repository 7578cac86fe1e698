// sweep-bands.js: a sweep's bands file (`cga sweep report`'s report/bands.json, docs/sweeps.md) opened through
// Open run file… (read and checked in a worker, taken in by open-file.js): Figure 5 shows each setting's median over
// seeds inside its bootstrap 95% band, one colour a setting, its legend naming each setting's parameters, drawn by
// the same code as bands.svg. The run is kept; the plot returns to it when the run changes (Reset, a new run, a run
// file opened).

/** Shows `bands` (a SweepBands, owned) on the plot and says so. */
export function openBands(plot, bands, name, say) {
  const settings = bands.settings();
  plot.showBands(bands);
  say(`Opened ${name}: a sweep's bands, ${settings} setting${settings === 1 ? '' : 's'}, on Figure 5 (median over seeds, 95% band). Reset or open a run file to see the run's Figure 5 again.`);
}
