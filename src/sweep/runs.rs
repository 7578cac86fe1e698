//! A plan's finished runs read back (`DIR/runs/N/`): each run's Figure 5 curve from its
//! fixed-evaluation CSV, grouped by setting in the plan's order, with the runs not
//! finished. What the report ([`super::report`]) and the criteria ([`super::criteria`])
//! are computed from.

use super::plan::{setting_label, Plan};
use super::record::RunRecord;
use std::path::Path;

/// One finished run, as the report uses it.
#[derive(Clone, Debug)]
pub struct RunData {
    pub seed: u64,
    /// The fixed-evaluation generations.
    pub generations: Vec<u32>,
    /// The Figure 5 mean at each: the mean over the run's trials.
    pub mean: Vec<f64>,
    /// Each trial's own curve.
    pub trials: Vec<Vec<f64>>,
    /// The last generation's best individual's rate, averaged over the trials.
    pub final_best_rate: f64,
}

impl RunData {
    pub fn final_fitness(&self) -> f64 {
        self.mean.last().copied().unwrap_or(f64::NAN)
    }
}

/// One setting and its finished runs.
#[derive(Clone, Debug)]
pub struct SettingData {
    pub index: u64,
    pub values: Vec<(String, String)>,
    pub runs: Vec<RunData>,
}

impl SettingData {
    pub fn label(&self) -> String {
        setting_label(&self.values)
    }
}

/// The runs not finished: `(index, why)`.
pub type Missing = Vec<(u64, String)>;

/// Reads a run's fixed-evaluation CSV (`trial,seed,generation,mean,best,RATE,best_RATE,…`).
pub fn read_fixed(text: &str, rate: &str, seed: u64) -> Result<RunData, String> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let best = format!("best_{rate}");
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or(format!("no column {name}"))
    };
    let (ct, cg, cm, cb) = (col("trial")?, col("generation")?, col("mean")?, col(&best)?);
    let mut trials: Vec<Vec<(u32, f64, f64)>> = Vec::new();
    for (i, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let bad = || format!("line {} is not a row of the fixed evaluations", i + 2);
        let get = |c: usize| f.get(c).copied().ok_or_else(bad);
        let trial: usize = get(ct)?.parse().map_err(|_| bad())?;
        let g: u32 = get(cg)?.parse().map_err(|_| bad())?;
        let m: f64 = get(cm)?.parse().map_err(|_| bad())?;
        let b: f64 = get(cb)?.parse().map_err(|_| bad())?;
        if trial > trials.len() {
            return Err(bad());
        }
        if trial == trials.len() {
            trials.push(Vec::new());
        }
        trials[trial].push((g, m, b));
    }
    let first = trials
        .first()
        .ok_or("no fixed evaluation (fixed_positions is 0?)")?;
    let generations: Vec<u32> = first.iter().map(|p| p.0).collect();
    if trials
        .iter()
        .any(|t| t.iter().map(|p| p.0).ne(generations.iter().copied()))
    {
        return Err("its trials have different generations".into());
    }
    let n = trials.len() as f64;
    let mean = (0..generations.len())
        .map(|k| trials.iter().map(|t| t[k].1).sum::<f64>() / n)
        .collect();
    let final_best_rate = trials.iter().map(|t| t[t.len() - 1].2).sum::<f64>() / n;
    Ok(RunData {
        seed,
        generations,
        mean,
        trials: trials
            .iter()
            .map(|t| t.iter().map(|p| p.1).collect())
            .collect(),
        final_best_rate,
    })
}

/// Every setting of `plan` with its runs finished in `out/runs/`, and the runs missing.
pub fn read_runs(plan: &Plan, out: &Path) -> Result<(Vec<SettingData>, Missing), String> {
    let mut settings: Vec<SettingData> = Vec::new();
    let mut missing = Vec::new();
    for index in 0..plan.run_count() {
        let run = plan.run(index).ok_or("a run past the plan's end")?;
        if settings.last().is_none_or(|s| s.index != run.setting) {
            settings.push(SettingData {
                index: run.setting,
                values: run.values.clone(),
                runs: Vec::new(),
            });
        }
        let dir = out.join("runs").join(index.to_string());
        match RunRecord::check(&dir, index, &plan.arguments(&run)?) {
            Ok(_) => {
                let file = dir.join(plan.command.fixed_file());
                let text =
                    std::fs::read_to_string(&file).map_err(|e| format!("run {index}: {e}"))?;
                let data = read_fixed(&text, plan.command.rate(), run.seed)
                    .map_err(|e| format!("run {index}: {}: {e}", file.display()))?;
                if let Some(other) = settings.iter().flat_map(|s| &s.runs).next() {
                    if other.generations != data.generations {
                        return Err(format!("run {index}: its fixed evaluations are at other generations than run 0's"));
                    }
                }
                settings.last_mut().expect("pushed above").runs.push(data);
            }
            Err(why) => missing.push((index, why)),
        }
    }
    Ok((settings, missing))
}
