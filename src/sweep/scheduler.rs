//! A sweep as a scheduler's array of independent tasks, each told its index:
//! [`slurm`] prints a Slurm job array with the report as a job after it
//! (`--dependency=afterok`), [`kubernetes`] a Kubernetes Indexed Job. Both run
//! `cga sweep run PLAN --out DIR` with no `--index`: the task reads its index from the
//! scheduler's variable ([`INDEX_VARIABLES`]).

use serde_json::json;

/// The variables a task's index is read from, in this order: Slurm's job array,
/// Kubernetes' Indexed Job, PBS Pro's and AWS Batch's arrays, and `CGA_SWEEP_INDEX` for
/// any other (HTCondor: `environment = "CGA_SWEEP_INDEX=$(Process)"`). Each counts
/// from 0 as the scripts here submit them.
pub const INDEX_VARIABLES: [&str; 5] = [
    "SLURM_ARRAY_TASK_ID",
    "JOB_COMPLETION_INDEX",
    "PBS_ARRAY_INDEX",
    "AWS_BATCH_JOB_ARRAY_INDEX",
    "CGA_SWEEP_INDEX",
];

/// `text` quoted for a POSIX shell.
pub fn shell_quote(text: &str) -> String {
    if !text.is_empty()
        && text
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"/._-+=:,".contains(&b))
    {
        text.to_string()
    } else {
        format!("'{}'", text.replace('\'', "'\\''"))
    }
}

/// A job-array script for `runs` runs of `cga` (the program's path), `plan` and `out`
/// (absolute paths, as the nodes see them). Run it with `bash`: it submits itself as the
/// array (`#SBATCH --array=0-(runs-1)`), then the report as a job that starts when every
/// task has ended well (`--dependency=afterok`); each task runs its run. The paths
/// must hold no white space, quote, dollar, backquote or backslash ([`slurm_path`]).
pub fn slurm(cga: &str, plan: &str, out: &str, runs: u64, job: &str) -> String {
    let (cga, plan_q, out_q) = (shell_quote(cga), shell_quote(plan), shell_quote(out));
    let last = runs.saturating_sub(1);
    let logs = shell_quote(&format!("{out}/slurm"));
    format!(
        "#!/bin/bash
# A cga sweep as a Slurm job array: {runs} runs of {plan}, into {out}.
# Submit it with:  bash THIS_FILE   (the array, then the report after it)
# Each task runs one run; a task whose run is finished already exits at once.
#SBATCH --job-name={job}
#SBATCH --array=0-{last}
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output={out}/slurm/run-%a.out
set -euo pipefail
if [ -z \"${{SLURM_ARRAY_TASK_ID:-}}\" ]; then
  mkdir -p {logs}
  array=$(sbatch --parsable \"$0\")
  array=${{array%%;*}}
  report=$(sbatch --parsable --job-name={job}-report --dependency=afterok:\"$array\" \\
    --ntasks=1 --cpus-per-task=1 --output={out}/slurm/report.out \\
    --wrap=\"{cga} sweep report {plan_q} --out {out_q}\")
  echo \"submitted array $array ({runs} runs) and report ${{report%%;*}}\"
  exit 0
fi
exec {cga} sweep run {plan_q} --out {out_q}
"
    )
}

/// A Kubernetes Indexed Job (`completionMode: Indexed`, `completions` = `runs`) whose
/// pods run `cga sweep run PLAN --out OUT` from `image`, with the sweep's directory on
/// the volume claim `claim` mounted at `out`, and the plan's text in a ConfigMap.
/// JSON, which `kubectl apply -f` takes as it takes YAML.
pub fn kubernetes(
    name: &str,
    plan_text: &str,
    out: &str,
    runs: u64,
    image: &str,
    claim: &str,
    parallelism: u64,
) -> String {
    let manifest = json!({
        "apiVersion": "v1",
        "kind": "List",
        "items": [
            {
                "apiVersion": "v1",
                "kind": "ConfigMap",
                "metadata": {"name": format!("{name}-plan")},
                "data": {"plan.toml": plan_text},
            },
            {
                "apiVersion": "batch/v1",
                "kind": "Job",
                "metadata": {"name": name},
                "spec": {
                    "completionMode": "Indexed",
                    "completions": runs,
                    "parallelism": parallelism.min(runs).max(1),
                    "backoffLimitPerIndex": 2,
                    "template": {
                        "spec": {
                            "restartPolicy": "Never",
                            "containers": [{
                                "name": "run",
                                "image": image,
                                "command": ["cga", "sweep", "run", "/plan/plan.toml", "--out", out],
                                "resources": {"requests": {"cpu": "1"}},
                                "volumeMounts": [
                                    {"name": "plan", "mountPath": "/plan", "readOnly": true},
                                    {"name": "sweep", "mountPath": out},
                                ],
                            }],
                            "volumes": [
                                {"name": "plan", "configMap": {"name": format!("{name}-plan")}},
                                {"name": "sweep", "persistentVolumeClaim": {"claimName": claim}},
                            ],
                        }
                    }
                }
            }
        ]
    });
    serde_json::to_string_pretty(&manifest).expect("a manifest serialises") + "\n"
}

/// Checks that a path can stand in a Slurm script unquoted (`#SBATCH --output=` takes
/// no quotes): no white space, quote, dollar, backquote or backslash.
pub fn slurm_path(path: &str) -> Result<(), String> {
    match path
        .chars()
        .find(|c| c.is_whitespace() || "'\"$`\\".contains(*c))
    {
        Some(c) => Err(format!(
            "{}: a Slurm script cannot hold a path with {c:?} in it",
            crate::quote::shown(path)
        )),
        None => Ok(()),
    }
}
