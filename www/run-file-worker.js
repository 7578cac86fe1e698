// run-file-worker.js: reads one opened file off the page's thread (open-file.js starts it for each file and ends it
// once it has answered). Given { file } (a File), it answers one of
// - { bytes }: a run file or a sweep's bands file, parsed and checked by the core (src/opened.rs), as the compact
//   bytes the page's FileBuilder takes in (transferred, not copied);
// - { error }: why the file cannot be opened, the sentence the page shows.
import init, { file_bytes } from '../pkg/predator_cga.js';

const ready = init();

self.onmessage = async (e) => {
  try {
    await ready;
    const bytes = file_bytes(await e.data.file.text());
    self.postMessage({ bytes }, [bytes.buffer]);
  } catch (err) {
    self.postMessage({ error: String(err?.message ?? err) });
  }
};
