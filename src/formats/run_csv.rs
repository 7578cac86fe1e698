//! The run's statistics as CSV (the page's "Download statistics (CSV)"): one row per
//! trial and generation, with the fixed evaluation's columns filled where there was one.
//! Numbers are in their shortest exact form, so the file reads back to the same bits.

use super::run_file::RunFile;

impl RunFile {
    /// The statistics as CSV, one row per trial and generation.
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "trial,seed,generation,best,mean,capture_rate,best_capture_rate,mean_steps_to_capture,\
             fixed_mean,fixed_best,fixed_capture_rate,fixed_best_capture_rate,best_chromosome\n",
        );
        let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
        for t in &self.trials {
            for r in &t.history {
                let (s, f) = (&r.stats, r.fixed.as_ref());
                let fields = [
                    (t.trial + 1).to_string(),
                    t.seed.to_string(),
                    r.generation.to_string(),
                    s.best.to_string(),
                    s.mean.to_string(),
                    s.capture_rate.to_string(),
                    s.best_capture_rate.to_string(),
                    opt(s.mean_steps_to_capture),
                    opt(f.map(|f| f.mean)),
                    opt(f.map(|f| f.best)),
                    opt(f.map(|f| f.capture_rate)),
                    opt(f.map(|f| f.best_capture_rate)),
                    r.best_chromosome.to_string(),
                ];
                out += &fields.join(",");
                out.push('\n');
            }
        }
        out
    }
}
