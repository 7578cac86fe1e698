// open-file.js: opening a file off the page's thread. A worker of its own (run-file-worker.js) reads the file and
// has the core parse and check it; a run or a sweep's bands come back as compact bytes (src/opened.rs), which the
// page's wasm takes in a chunk per task (a FileBuilder) and checks again as a whole, so the page never parses the JSON
// and no task of it is long, whatever the file. The worker goes when it has answered, and its memory with it.

/** Bytes taken in per task: about 1,100 records of a run, 9,000 points of bands, a few milliseconds. */
const CHUNK = 1 << 18;

/** Lets the page paint and answer between two chunks. */
const nextTask = () => new Promise((resolve) => {
  const channel = new MessageChannel();
  channel.port1.onmessage = () => resolve();
  channel.port2.postMessage(null);
});

/** What the worker answers for `file`: { bytes } for a run file or a sweep's bands file, or { error }. */
function readInWorker(file) {
  return new Promise((resolve) => {
    let worker;
    try {
      worker = new Worker(new URL('./run-file-worker.js', import.meta.url), { type: 'module', name: 'run file' });
    } catch (e) {
      resolve({ error: `This file cannot be opened: no worker could start to read it (${e.message ?? e}).` });
      return;
    }
    const done = (answer) => { worker.terminate(); resolve(answer); };
    worker.onmessage = (e) => done(e.data ?? {});
    worker.onerror = (e) => {
      e.preventDefault?.();
      done({ error: `This file cannot be opened: reading it failed${e.message ? ` (${e.message})` : ''}.` });
    };
    worker.postMessage({ file });
  });
}

/**
 * Reads `file`: resolves to { run } (a Run, owned) or { bands } (a SweepBands, owned); a file
 * that is neither, or not whole, rejects with the sentence to show.
 */
export async function openFile(wasm, file) {
  if (file.size > wasm.constants().max_run_file_bytes) {
    throw new Error(`This file cannot be opened: it is ${Math.round(file.size / 1e6)} MB, more than a run file can be.`);
  }
  const answer = await readInWorker(file);
  if (answer.error) throw new Error(answer.error);
  const bytes = answer.bytes;
  const builder = new wasm.FileBuilder();
  try {
    for (let at = 0; at < bytes.length; at += CHUNK) {
      builder.push(bytes.subarray(at, at + CHUNK));
      await nextTask();
    }
  } catch (e) {
    builder.free();
    throw e;
  }
  const opened = builder.finish();
  // Checking the whole run took a task of its own; showing it takes the next.
  await nextTask();
  return opened instanceof wasm.SweepBands ? { bands: opened } : { run: opened };
}
