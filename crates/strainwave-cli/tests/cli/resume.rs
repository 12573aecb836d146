//! Killed runs leave whole files and resume to the same bytes.

use super::*;

/// A small xorshift generator seeded from the clock; the seed is printed.
struct Rng(u64);

impl Rng {
    fn new() -> Rng {
        let seed = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64)
            | 1;
        eprintln!("kill delays from seed {seed}");
        Rng(seed)
    }

    /// Uniform in [0, 1).
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Checks that every file under an output folder is whole: each CSV equal to the
/// uninterrupted run's (`reference`, by name), SVG, HTML and Markdown complete, each kept curve
/// a TOML file with its rows, nothing else but temporaries. Returns the number of
/// kept curves.
fn assert_whole(dir: &std::path::Path, reference: &std::path::Path) -> usize {
    let mut kept = 0;
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    for e in entries.flatten() {
        let path = e.path();
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with('.') && name.contains(".tmp-") {
            continue; // a temporary a killed run left: hidden, and removed by the next run
        }
        if name == ".checkpoints" {
            for c in std::fs::read_dir(&path).unwrap().flatten() {
                let cname = c.file_name().to_string_lossy().into_owned();
                if cname.starts_with('.') && cname.contains(".tmp-") {
                    continue;
                }
                let text = std::fs::read_to_string(c.path()).unwrap();
                let t: toml::Table = toml::from_str(&text)
                    .unwrap_or_else(|e| panic!("kept curve {cname} is not whole: {e}"));
                assert!(
                    t["rows"].as_array().is_some_and(|r| !r.is_empty()),
                    "{cname}"
                );
                kept += 1;
            }
            continue;
        }
        let bytes = std::fs::read(&path).unwrap();
        let text = String::from_utf8(bytes).unwrap();
        if name.ends_with(".csv") {
            let want = std::fs::read_to_string(reference.join(&name)).unwrap();
            assert_eq!(text, want, "{name} differs from the uninterrupted run's");
        } else if name.ends_with(".svg") {
            assert!(
                text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
                "{name} is cut"
            );
        } else if name.ends_with(".html") {
            assert!(text.trim_end().ends_with("</html>"), "{name} is cut");
        } else if name.ends_with(".md") {
            assert!(
                text.starts_with("strainwave ") && text.trim_end().ends_with('|'),
                "{name} is cut"
            );
        } else {
            panic!("unexpected file {name} in the output folder");
        }
    }
    kept
}

/// Runs `args` (with `--out DIR` last) into `reference` on one thread, then into
/// another folder on two threads, killed `kills` times at random moments up to the
/// reference run's duration, each run resuming the last; after each kill every file
/// is whole. The last run completes: the same CSV bytes as the reference (so also the
/// same with one and two threads), the kept curves resumed and then removed.
fn kill_and_resume(args: &[&str], name: &str, kills: usize) {
    let base = std::env::temp_dir().join(format!("sw-kill-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let (reference, killed) = (base.join("reference"), base.join("killed"));
    let run = |out: &std::path::Path, threads: &str| {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_strainwave"));
        c.args(args)
            .args(["--out", out.to_str().unwrap(), "--threads", threads])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null());
        c
    };
    let started = std::time::Instant::now();
    let status = run(&reference, "1").status().unwrap();
    assert!(status.success(), "the reference run failed: {status}");
    let duration = started.elapsed();
    let mut rng = Rng::new();
    for _ in 0..kills {
        let mut child = run(&killed, "2").arg("--resume").spawn().unwrap();
        let delay = duration.mul_f64(rng.next());
        std::thread::sleep(delay);
        let _ = child.kill();
        child.wait().unwrap();
        assert_whole(&killed, &reference);
    }
    let kept = assert_whole(&killed, &reference);
    let out = run(&killed, "2").arg("--resume").output().unwrap();
    assert!(out.status.success(), "the resumed run failed");
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert_eq!(assert_whole(&killed, &reference), 0, "checkpoints left");
    for e in std::fs::read_dir(&reference).unwrap().flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        if n.ends_with(".csv") {
            let a = std::fs::read(e.path()).unwrap();
            let b = std::fs::read(killed.join(&n)).unwrap();
            assert_eq!(
                a, b,
                "{n}: the resumed two-thread run differs from one thread"
            );
        }
    }
    let leftovers: Vec<String> = std::fs::read_dir(&killed)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // Each kept curve of the last killed run was taken up, not solved again.
    let resumed: usize = stdout
        .split(" resumed")
        .next()
        .and_then(|s| s.rsplit([' ', '(']).next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no resumed count in {stdout}"));
    assert!(
        resumed >= kept,
        "{resumed} points resumed, {kept} curves kept: {stdout}"
    );
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_killed_sweep_leaves_whole_files_and_resumes_to_the_same_bytes() {
    let mut args = vec![
        "sweep",
        "--preset",
        "paper-1",
        "--vary",
        "gears.shift_circular=4.34,4.38",
        "--vary",
        "load.output_torque_nm=300,600",
    ];
    args.extend(FAST);
    args.extend(["--set", "numerics.face_hats=4"]);
    kill_and_resume(&args, "sweep", 3);
}

/// The same for the quick study (issue: interrupted `reproduce`; one and two threads
/// give the same CSV bytes). A few minutes in a debug build.
#[test]
#[ignore]
fn a_killed_quick_reproduce_leaves_whole_files_and_resumes_to_the_same_bytes() {
    kill_and_resume(&["reproduce", "--quick"], "reproduce", 3);
}
