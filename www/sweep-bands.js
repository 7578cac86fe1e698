// sweep-bands.js: a sweep's bands file (`cga sweep report`'s report/bands.json, docs/sweeps.md) opened through
// Open run file…: Figure 5 shows each setting's median over seeds inside its bootstrap 95% band, one colour a
// setting, its legend naming each setting's parameters, drawn by the same code as bands.svg. The run is kept; the
// plot returns to it when the run changes (Reset, a new run, a run file opened).

/**
 * Shows `text` on the plot if it is a bands file and returns true (a bad one is explained in `errorBox`); returns
 * false for anything else, which is then read as a run file.
 */
export function openBands(wasm, plot, text, name, say, errorBox) {
  if (!wasm.SweepBands.is_bands(text)) return false;
  let bands;
  try {
    bands = wasm.SweepBands.open(text);
  } catch (e) {
    errorBox.textContent = e.message ?? String(e);
    return true;
  }
  const settings = bands.settings();
  plot.showBands(bands);
  say(`Opened ${name}: a sweep's bands, ${settings} setting${settings === 1 ? '' : 's'}, on Figure 5 (median over seeds, 95% band). Reset or open a run file to see the run's Figure 5 again.`);
  return true;
}
