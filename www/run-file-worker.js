// run-file-worker.js: reads one opened file off the page's thread (open-file.js starts it for each file and ends it
// once it has answered). Given { file } (a File), it answers one of
// - { bytes }: a run file, parsed and checked by the core (RunFile::parse), as the compact bytes the page's RunBuilder
//   takes in (transferred, not copied);
// - { bands }: a sweep's bands file, its text, once the core has read it (the page shows it on Figure 5);
// - { error }: why the file cannot be opened, the sentence the page shows.
import init, { run_file_bytes, SweepBands } from '../pkg/predator_cga.js';

const ready = init();

self.onmessage = async (e) => {
  try {
    await ready;
    const text = await e.data.file.text();
    if (SweepBands.is_bands(text)) {
      SweepBands.open(text).free();
      self.postMessage({ bands: text });
      return;
    }
    const bytes = run_file_bytes(text);
    self.postMessage({ bytes }, [bytes.buffer]);
  } catch (err) {
    self.postMessage({ error: String(err?.message ?? err) });
  }
};
