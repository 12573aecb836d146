//! Writing output files whole or not at all: write to a temporary file in the same
//! folder, flush it to the disk, then rename it over the target. A run killed midway
//! leaves at most a hidden `.NAME.tmp-PID` behind, never a partial `NAME`; the next
//! run in that folder removes such leftovers of processes that are gone.

use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Marks a temporary file: `.NAME.tmp-PID`.
const TMP: &str = ".tmp-";

/// Creates `dir` (and parents) if needed, and removes the temporary files that runs
/// no longer alive left in it.
pub fn ensure_dir(dir: &Path) -> miette::Result<()> {
    std::fs::create_dir_all(dir)
        .map_err(|e| miette::miette!("cannot create the folder {}: {e}", dir.display()))?;
    remove_stale_temps(dir);
    Ok(())
}

/// Writes `contents` to `path` atomically.
pub fn write_atomic(path: &Path, contents: &[u8]) -> miette::Result<PathBuf> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = path.with_file_name(format!(".{name}{TMP}{}", std::process::id()));
    let written = std::fs::File::create(&tmp).and_then(|mut f| {
        f.write_all(contents)?;
        f.sync_all()
    });
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(miette::miette!("cannot write {}: {e}", tmp.display()));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        miette::miette!("cannot move {} to {}: {e}", tmp.display(), path.display())
    })?;
    Ok(path.to_path_buf())
}

/// The process id in a temporary file's name, if it is one of ours.
fn temp_owner(name: &str) -> Option<u32> {
    let (_, pid) = name.strip_prefix('.')?.rsplit_once(TMP)?;
    pid.parse().ok()
}

/// Removes `dir`'s temporary files whose process has ended. Only where the process
/// table can be read (`/proc`); elsewhere they stay (hidden, and never an output).
fn remove_stale_temps(dir: &Path) {
    if !Path::new("/proc/self").exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if let Some(pid) = temp_owner(&name) {
            if pid != std::process::id() && !Path::new(&format!("/proc/{pid}")).exists() {
                let _ = std::fs::remove_file(entry.path());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leftovers_of_dead_runs_are_removed_and_live_ones_kept() {
        let dir = std::env::temp_dir().join(format!("sw-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        // No process has pid 4194305 (above Linux's largest, 2^22).
        let dead = dir.join(format!(".fig2.csv{TMP}4194305"));
        let live = dir.join(format!(".fig3.csv{TMP}{}", std::process::id()));
        std::fs::write(&dead, "par").unwrap();
        std::fs::write(&live, "par").unwrap();
        let out = write_atomic(&dir.join("fig2.csv"), b"a,b\n").unwrap();
        assert_eq!(std::fs::read(&out).unwrap(), b"a,b\n");
        ensure_dir(&dir).unwrap();
        if Path::new("/proc/self").exists() {
            assert!(!dead.exists());
        }
        assert!(live.exists());
        assert_eq!(temp_owner("fig2.csv"), None);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
