//! The record beside each finished run (`DIR/runs/N/sweep-run.json`): which run it is
//! (index, setting, seed and its `cga` command line), its fingerprint, wall time, the
//! program's version and a digest of every file the run wrote.
//!
//! A run is finished when its record is there and checks out ([`RunRecord::check`]):
//! it describes this plan's run N, each file it lists is there with the same length and
//! FNV-1a digest, and `run.json`'s fingerprint is the record's. The record is written
//! last, through a temporary file and a rename, so a run killed half way has none and is
//! run again; one whose files were changed since, or whose plan changed, is run again.

use crate::cga::fingerprint::Fingerprint;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The record's file name in a run's directory.
pub const RECORD_FILE: &str = "sweep-run.json";
/// The `kind` that marks a record.
pub const KIND: &str = "cga sweep run";

/// One file of a run: its name, length and FNV-1a digest (16 hex digits).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileDigest {
    pub name: String,
    pub bytes: u64,
    pub fnv1a: String,
}

/// A finished run's record.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunRecord {
    pub kind: String,
    pub index: u64,
    /// The setting's varied values, e.g. "prey_hazard=30".
    pub setting: String,
    pub seed: u64,
    /// The run's command line after `cga`, less its `--out DIR`.
    pub arguments: Vec<String>,
    /// The run's fingerprint (16 hex digits), as `cga` printed it and run.json holds it.
    pub fingerprint: String,
    /// How long the run took; the report never reads it.
    pub wall_seconds: f64,
    /// The program that ran it, e.g. "cga 0.1.0".
    pub program: String,
    pub files: Vec<FileDigest>,
}

/// The digest of one file's bytes.
pub fn digest(bytes: &[u8]) -> String {
    format!("{:016x}", Fingerprint::default().bytes(bytes).finish())
}

/// The digests of every file in `dir` but the record (and its temporary file), by name.
pub fn digests(dir: &Path) -> Result<Vec<FileDigest>, String> {
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
    let mut names: Vec<String> = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if entry.path().is_file() && !name.starts_with(RECORD_FILE) {
            names.push(name);
        }
    }
    names.sort();
    names
        .into_iter()
        .map(|name| {
            let bytes = std::fs::read(dir.join(&name))
                .map_err(|e| format!("cannot read {}: {e}", dir.join(&name).display()))?;
            Ok(FileDigest {
                bytes: bytes.len() as u64,
                fnv1a: digest(&bytes),
                name,
            })
        })
        .collect()
}

impl RunRecord {
    /// Writes the record into `dir`: to a temporary file, then renamed over the record,
    /// so a reader sees the whole record or none.
    pub fn write(&self, dir: &Path) -> Result<(), String> {
        let text = serde_json::to_string_pretty(self).expect("a record always serialises") + "\n";
        let tmp = dir.join(format!("{RECORD_FILE}.tmp"));
        std::fs::write(&tmp, text).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, dir.join(RECORD_FILE))
            .map_err(|e| format!("cannot write {}: {e}", dir.join(RECORD_FILE).display()))
    }

    /// The record in `dir` if it describes run `index` with `arguments` and every file
    /// it lists is unchanged; otherwise why the run is not finished.
    pub fn check(dir: &Path, index: u64, arguments: &[String]) -> Result<RunRecord, String> {
        let path = dir.join(RECORD_FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err("not run yet (no record)".into())
            }
            Err(e) => return Err(format!("its record cannot be read: {e}")),
        };
        let record: RunRecord =
            serde_json::from_str(&text).map_err(|e| format!("its record is damaged: {e}"))?;
        if record.kind != KIND || record.index != index || record.arguments != arguments {
            return Err("its record is of another run (the plan changed)".into());
        }
        let now = digests(dir)?;
        for f in &record.files {
            match now.iter().find(|d| d.name == f.name) {
                None => return Err(format!("{} is missing", f.name)),
                Some(d) if d != f => return Err(format!("{} changed since the run", f.name)),
                Some(_) => {}
            }
        }
        let run: serde_json::Value = std::fs::read_to_string(dir.join("run.json"))
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok())
            .ok_or("its run.json is missing or damaged")?;
        match run.get("fingerprint").and_then(|f| f.as_str()) {
            Some(f) if f == record.fingerprint => Ok(record),
            Some(f) => Err(format!(
                "run.json's fingerprint {f} is not the record's {}",
                record.fingerprint
            )),
            None => Err("its run.json has no fingerprint".into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_checks_its_files_and_fingerprint() {
        let dir = std::env::temp_dir().join(format!("cga-record-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let args = vec!["experiment".to_string(), "--seed".into(), "1".into()];
        assert_eq!(
            RunRecord::check(&dir, 0, &args).unwrap_err(),
            "not run yet (no record)"
        );
        std::fs::write(
            dir.join("run.json"),
            "{\"fingerprint\": \"00000000000000aa\"}",
        )
        .unwrap();
        std::fs::write(dir.join("fixed.csv"), "a\n").unwrap();
        let record = RunRecord {
            kind: KIND.into(),
            index: 0,
            setting: "x=1".into(),
            seed: 1,
            arguments: args.clone(),
            fingerprint: "00000000000000aa".into(),
            wall_seconds: 1.5,
            program: "cga test".into(),
            files: digests(&dir).unwrap(),
        };
        record.write(&dir).unwrap();
        assert_eq!(record.files.len(), 2);
        assert_eq!(RunRecord::check(&dir, 0, &args).unwrap(), record);
        assert!(RunRecord::check(&dir, 1, &args)
            .unwrap_err()
            .contains("another run"));
        std::fs::write(dir.join("fixed.csv"), "b\n").unwrap();
        assert_eq!(
            RunRecord::check(&dir, 0, &args).unwrap_err(),
            "fixed.csv changed since the run"
        );
        std::fs::write(dir.join("fixed.csv"), "a\n").unwrap();
        std::fs::write(
            dir.join("run.json"),
            "{\"fingerprint\": \"00000000000000bb\"}",
        )
        .unwrap();
        assert!(RunRecord::check(&dir, 0, &args)
            .unwrap_err()
            .contains("run.json changed"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
