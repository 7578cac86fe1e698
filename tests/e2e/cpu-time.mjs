// cpu-time.mjs: CPU seconds by who spent them, read from Linux's /proc, for the benchmark's account of where the
// page's experiment time goes: every thread of every Chromium process (the Web Workers, the page's own thread, the
// compositor, raster and GPU threads), and the finished children of this Node process (the CLI).
import { readFileSync, readdirSync } from 'node:fs';

/** Clock ticks a second (USER_HZ: 100 on every Linux this runs on). */
const HZ = 100;

/** Fields after the command name of a /proc …/stat line (field 3, the state, is index 0). */
function statFields(text) {
  return text.slice(text.lastIndexOf(')') + 2).split(' ');
}

/** The thread's name (without a trailing number) from a /proc …/stat line. */
function threadName(text) {
  return text.slice(text.indexOf('(') + 1, text.lastIndexOf(')')).replace(/[\d:]+$/, '').trim();
}

/**
 * A snapshot of every Chromium thread's CPU: Map "pid:tid" → { process (its --type, or "browser"), thread, ticks }.
 * Empty where /proc cannot be read (not Linux).
 */
export function chromiumThreads() {
  const out = new Map();
  let pids = [];
  try { pids = readdirSync('/proc').filter((d) => /^\d+$/.test(d)); } catch { return out; }
  for (const pid of pids) {
    let cmd;
    try { cmd = readFileSync(`/proc/${pid}/cmdline`, 'utf8'); } catch { continue; }
    if (!/chrom/.test(cmd.split('\0')[0])) continue;
    const type = /--type=([a-z-]+)/.exec(cmd)?.[1] ?? 'browser';
    let tids = [];
    try { tids = readdirSync(`/proc/${pid}/task`); } catch { continue; }
    for (const tid of tids) {
      try {
        const text = readFileSync(`/proc/${pid}/task/${tid}/stat`, 'utf8');
        const f = statFields(text);
        out.set(`${pid}:${tid}`, { process: type, thread: threadName(text), ticks: Number(f[11]) + Number(f[12]) });
      } catch { /* the thread ended */ }
    }
  }
  return out;
}

/**
 * CPU seconds spent between two snapshots, by role: `workers` (the renderer's Web Workers), `page` (the renderer's
 * main thread), `rest` (everything else: compositor, raster, GPU, browser, network threads), and `threads` (the
 * largest few, "process/thread seconds", for the report). Threads that ended in between are not counted.
 */
export function chromiumCpuBetween(before, after) {
  const sums = new Map();
  const roles = { workers: 0, page: 0, rest: 0 };
  for (const [key, t] of after) {
    const d = (t.ticks - (before.get(key)?.ticks ?? 0)) / HZ;
    if (d <= 0) continue;
    const role = t.process !== 'renderer' ? 'rest'
      : t.thread === 'DedicatedWorker' ? 'workers' : t.thread === 'chromium' || t.thread === 'CrRendererMain' ? 'page' : 'rest';
    roles[role] += d;
    const name = `${t.process}/${t.thread}`;
    sums.set(name, (sums.get(name) ?? 0) + d);
  }
  const threads = [...sums].sort((a, b) => b[1] - a[1]).slice(0, 6).map(([name, s]) => ({ name, seconds: s }));
  return { ...roles, threads };
}

/** CPU seconds (user + system) of this process's finished and reaped children so far, or NaN off Linux. */
export function childrenCpuSeconds() {
  try {
    const f = statFields(readFileSync('/proc/self/stat', 'utf8'));
    return (Number(f[13]) + Number(f[14])) / HZ; // cutime, cstime
  } catch {
    return NaN;
  }
}
