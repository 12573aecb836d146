//! The front door (issue 31): from a TOML drive file on disk to an efficiency with
//! nothing but the crate's root items, as a user's program would — and a bad key in
//! the file is an error that names it.
//!
//! The drive is `examples/drives/paper-1.toml` (the complete file that
//! `strainwave preset paper-1` prints). To keep the debug suite fast the circular
//! spline's shift is raised to X_b = 4.34, where the teeth hardly overlap, and the
//! period mean takes the coarsest sampling [`Options`] allows: two generator positions,
//! the warm chain.

use strainwave::{Drive, Error, Model, Options};

/// The paper's drive 1 as a complete drive file.
const DRIVE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/drives/paper-1.toml");

/// The coarsest sampling of the generator angle.
const COARSE: Options = Options {
    progress: None,
    warm_start: None,
    generator_positions: Some(2),
    branch_steps: Some(0),
};

#[test]
fn a_drive_file_gives_the_efficiency_of_its_preset() -> Result<(), Error> {
    let file = Drive::from_path(DRIVE)?.with("gears.shift_circular", 4.34)?;
    let preset = Drive::preset("paper-1")?.with("gears.shift_circular", 4.34)?;
    assert_eq!(file.source(), DRIVE);
    assert_eq!(
        file.spec(),
        preset.spec(),
        "the file is the preset, every key"
    );

    let e = Model::new(&file)?.efficiency_with(800.0, &COARSE)?;
    assert_eq!(e.positions.len(), 2);
    for (name, eta) in [
        ("η_H", e.eta_generator),
        ("η_mesh", e.eta_mesh),
        ("η", e.eta_total()),
    ] {
        assert!(eta > 0.0 && eta < 1.0, "{name} = {eta}");
    }
    let p = Model::new(&preset)?.efficiency_with(800.0, &COARSE)?;
    assert_eq!(e.eta_generator.to_bits(), p.eta_generator.to_bits());
    assert_eq!(e.eta_mesh.to_bits(), p.eta_mesh.to_bits());
    assert_eq!(e, p, "the same drive, the same bits");
    Ok(())
}

/// `text` written to a file of its own, read back with [`Drive::from_path`].
fn read_back(name: &str, text: &str) -> Result<Drive, Error> {
    let path = std::env::temp_dir().join(format!(
        "strainwave-front-door-{}-{name}.toml",
        std::process::id()
    ));
    std::fs::write(&path, text).expect("the temporary directory is writable");
    let drive = Drive::from_path(&path);
    let _ = std::fs::remove_file(&path);
    drive
}

#[test]
fn a_bad_key_in_a_drive_file_is_an_error_naming_the_key() {
    let text = std::fs::read_to_string(DRIVE).expect("the example drive file");
    let with = |from: &str, to: &str| {
        assert!(text.contains(from), "the file has `{from}`");
        text.replacen(from, to, 1)
    };

    // A misspelt key: a parse error on that key, its span in the text.
    let bad = with("face_width_mm = 30.0", "face_widht_mm = 30.0");
    match read_back("unknown", &bad) {
        Err(Error::Parse { key, span, .. }) => {
            assert_eq!(key.as_deref(), Some("flexspline.face_widht_mm"));
            let span = span.expect("a span");
            assert!(bad[span].contains("face_widht_mm"));
        }
        other => panic!("expected a parse error, got {other:?}"),
    }

    // A value the model refuses: an invalid-value error on that key.
    let bad = with("teeth_flexspline = 196", "teeth_flexspline = -196");
    let err = read_back("invalid", &bad).expect_err("a negative tooth count");
    assert!(
        matches!(&err, Error::Invalid { key, .. } if key == "gears.teeth_flexspline"),
        "{err:?}"
    );
    assert!(err.to_string().contains("gears.teeth_flexspline"), "{err}");

    // A file that is not there: an I/O error naming the path.
    let err = Drive::from_path("no/such/drive.toml").expect_err("no file");
    assert!(matches!(&err, Error::Io { path, .. } if path == "no/such/drive.toml"));
}
