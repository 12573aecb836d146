//! Bad input is an error that names the key, never a panic (docs/model.md §2).
//!
//! Besides the cases tried by hand, a property: random drives built from the presets
//! (any key set to values across and beyond its range, wrong types, keys and tables
//! removed, unknown keys, `--set` overrides, numbers and bytes of the text edited) go
//! through parsing, validation, the geometry and one unloaded solve, and every one
//! either gives finite numbers or a refusal that names its key. The normal suite runs
//! a fixed thousand cases at a reduced resolution; `fuzz_many_drives` (ignored) runs
//! 10⁵ or `STRAINWAVE_FUZZ_CASES` (docs/robustness.md has the count and the time).

use std::collections::BTreeMap;
use std::time::Instant;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use strainwave::analysis::unloaded::Unloaded;
use strainwave::drive::{self, schema, spans};
use strainwave::geometry::DriveGeometry;
use strainwave::presets;
use strainwave::Error;

fn load_err(sets: &[&str]) -> strainwave::Error {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    drive::load(presets::find("paper-1").unwrap().text, &sets).unwrap_err()
}

#[test]
fn teeth_difference_other_than_two() {
    let e = load_err(&["gears.teeth_circular=200"]);
    assert_eq!(e.key(), Some("gears.teeth_circular"), "{e}");
}

#[test]
fn negative_module() {
    let e = load_err(&["gears.module_mm=-0.8"]);
    assert_eq!(e.key(), Some("gears.module_mm"), "{e}");
}

#[test]
fn a_direction_tolerance_outside_its_range_names_its_key() {
    for v in ["0", "-1e-3", "0.5", "nan"] {
        let e = load_err(&[&format!("numerics.direction_tolerance={v}")]);
        assert_eq!(e.key(), Some("numerics.direction_tolerance"), "{v}: {e}");
    }
}

#[test]
fn nan_and_infinity() {
    for v in ["nan", "inf", "-inf"] {
        let e = load_err(&[&format!("gears.shift_circular={v}")]);
        assert_eq!(e.key(), Some("gears.shift_circular"), "{v}: {e}");
    }
}

#[test]
fn unknown_key_in_a_file_has_a_span() {
    let text = "[gears]\nmodule_mm = 0.8\nmodul = 1\n";
    match drive::load(text, &[]).unwrap_err() {
        strainwave::Error::Parse { message, span, key } => {
            assert!(message.contains("modul"), "{message}");
            assert_eq!(key.as_deref(), Some("gears.modul"));
            let span = span.expect("span");
            assert_eq!(&text[span], "modul");
        }
        e => panic!("unexpected {e}"),
    }
}

#[test]
fn unknown_section_and_wrong_type() {
    assert!(drive::load("[gear]\nmodule_mm = 1\n", &[]).is_err());
    assert!(drive::load("[gears]\nteeth_flexspline = \"many\"\n", &[]).is_err());
    assert!(drive::load("[gears]\nteeth_flexspline = 196.5\n", &[]).is_err());
}

#[test]
fn misspelt_preset() {
    let e = presets::find("paper_1").unwrap_err().to_string();
    assert!(e.contains("paper_1") && e.contains("paper-1"), "{e}");
}

#[test]
fn pointed_undercut_and_unfit_bearing() {
    // Standard tips of the u = 69 drive are pointed.
    let text = presets::find("ratio-69")
        .unwrap()
        .text
        .replace("tip_diameter_flexspline_mm = 164.2", "");
    let e = drive::load(&text, &[]).unwrap_err();
    assert_eq!(e.key(), Some("gears.shift_flexspline"), "{e}");
    assert!(e.to_string().contains("pointed"), "{e}");
    // A small negative shift on few teeth undercuts.
    let e = load_err(&[
        "gears.teeth_flexspline=30",
        "gears.teeth_circular=32",
        "gears.shift_flexspline=-1.0",
    ]);
    assert_eq!(e.key(), Some("gears.shift_flexspline"), "{e}");
    assert!(e.to_string().contains("undercut"), "{e}");
    let e = load_err(&["bearing.outer_diameter_mm=156"]);
    assert_eq!(e.key(), Some("bearing.outer_diameter_mm"), "{e}");
}

#[test]
fn clearance_that_swallows_the_wave() {
    // Found by the fuzz run: a clearance above w_0 left every ball unloaded and the
    // unloaded solve failed with "no tooth engages"; now it is refused by key.
    let e = load_err(&["bearing.radial_clearance_mm=45"]);
    assert_eq!(e.key(), Some("bearing.radial_clearance_mm"), "{e}");
    let e = load_err(&["bearing.radial_clearance_mm=0.75"]);
    assert_eq!(e.key(), Some("bearing.radial_clearance_mm"), "{e}");
    assert!(drive::load(
        presets::find("paper-1").unwrap().text,
        &["bearing.radial_clearance_mm=0.01".into()]
    )
    .is_ok());
}

#[test]
fn moduli_outside_any_material() {
    // Found by the fuzz run: a bearing modulus of 5e-324 MPa passed as positive and
    // no ball carried load.
    for key in ["bearing.young_modulus_mpa", "flexspline.young_modulus_mpa"] {
        for v in ["5e-324", "0.5", "1e300"] {
            let e = load_err(&[&format!("{key}={v}")]);
            assert_eq!(e.key(), Some(key), "{e}");
        }
    }
}

#[test]
fn walls_far_from_thin() {
    // Found by the fuzz run: a wall of 1.6·10⁶ mm passed validation and the shell
    // refused it with an undocumented key (`flexspline.ends`, now `flexspline.kind`).
    for key in [
        "flexspline.wall_thickness_mm",
        "flexspline.rim_thickness_mm",
    ] {
        let e = load_err(&[&format!("{key}=1.6e6")]);
        assert_eq!(e.key(), Some(key), "{e}");
    }
    // …and a length of 1.8·10³⁰⁸ mm that left the shell without stiffness.
    let e = load_err(&["flexspline.length_mm=1.7976931348623157e308"]);
    assert_eq!(e.key(), Some("flexspline.length_mm"), "{e}");
    let e = load_err(&["flexspline.wall_thickness_mm=9"]);
    assert!(e.to_string().contains("thin-shell"), "{e}");
}

#[test]
fn lengths_far_below_a_micrometre_and_unused_cam_terms() {
    // Found by the fuzz run: widths, walls and balls of 10⁻³⁰⁰ mm passed as positive
    // and the solve failed or refused an internal key.
    for key in [
        "bearing.width_mm",
        "bearing.ball_diameter_mm",
        "flexspline.face_width_mm",
        "flexspline.wall_thickness_mm",
    ] {
        let e = load_err(&[&format!("{key}=1e-300")]);
        assert_eq!(e.key(), Some(key), "{e}");
    }
    // …and Fourier terms with NaN rode along on a four-force cam.
    let e = load_err(&["cam.fourier=[{ n = 6, cos = nan, sin = 0.0 }]"]);
    assert_eq!(e.key(), Some("cam.fourier[0]"), "{e}");
    let e = load_err(&["cam.table=[{ angle_deg = 0, radial = 1 }]"]);
    assert_eq!(e.key(), Some("cam.table"), "{e}");
}

#[test]
fn physically_impossible_bearings_and_tooth_pairs_are_refused_by_key() {
    // Found by fuzzing the CLI: valid by schema, each ended in a solver
    // non-convergence that named no input.
    let load = |preset: &str, sets: &[&str]| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        drive::load(presets::find(preset).unwrap().text, &sets).unwrap_err()
    };
    let e = load("paper-1", &["bearing.outer_ring_thickness_mm=0.003"]);
    assert_eq!(e.key(), Some("bearing.outer_ring_thickness_mm"), "{e}");
    assert!(e.to_string().contains("D_w"), "{e}");
    let e = load("paper-1", &["bearing.inner_ring_thickness_mm=0.1"]);
    assert_eq!(e.key(), Some("bearing.inner_ring_thickness_mm"), "{e}");
    let e = load(
        "paper-2",
        &["bearing.width_mm=0.024", "flexspline.face_width_mm=3"],
    );
    assert_eq!(e.key(), Some("bearing.width_mm"), "{e}");
    assert!(e.to_string().contains("narrower than its balls"), "{e}");
    for c in ["2e9", "0.01", "-3"] {
        let e = load(
            "paper-2",
            &[&format!("mesh.tooth_pair_stiffness_n_per_mm_um={c}")],
        );
        assert_eq!(
            e.key(),
            Some("mesh.tooth_pair_stiffness_n_per_mm_um"),
            "{e}"
        );
    }
    // The bounds themselves are physical: the presets and c′ of plastics to steel pass.
    for c in ["0.2", "14", "50"] {
        let sets = vec![format!("mesh.tooth_pair_stiffness_n_per_mm_um={c}")];
        assert!(drive::load(presets::find("paper-2").unwrap().text, &sets).is_ok());
    }
}

#[test]
fn a_wave_that_leaves_the_major_axis_out_of_mesh_names_its_key() {
    // Found by the fuzz run: ratio-99 with the four forces at β = 61° is valid, but
    // the tooth on the major axis is out of mesh after the unloaded solve; the error
    // named no key. It names the wave's depth now.
    let mut sets: Vec<String> = FAST.iter().map(|s| s.to_string()).collect();
    sets.push("cam.beta_deg=61.165608410887955".into());
    let d = drive::load(presets::find("ratio-99").unwrap().text, &sets)
        .unwrap()
        .drive;
    let e = Unloaded::solve(&d, 0.0)
        .and_then(|u| u.interference(&d))
        .unwrap_err();
    assert!(matches!(e, Error::NoEngagement { .. }), "{e:?}");
    assert_eq!(e.key(), Some("cam.deformation_ratio"), "{e}");
    assert!(e.to_string().starts_with("`cam.deformation_ratio`"), "{e}");
}

/// Replaces the `i`-th number in the text by `value`.
fn replace_number(text: &str, i: usize, value: &str) -> String {
    let mut out = String::new();
    let mut count = 0;
    let mut chars = text.char_indices().peekable();
    while let Some((_, c)) = chars.next() {
        if c.is_ascii_digit() || (c == '-' && chars.peek().is_some_and(|(_, d)| d.is_ascii_digit()))
        {
            let mut num = c.to_string();
            while let Some(&(_, d)) = chars.peek() {
                if d.is_ascii_digit() || d == '.' || d == 'e' {
                    num.push(d);
                    chars.next();
                } else {
                    break;
                }
            }
            if count == i {
                out.push_str(value);
            } else {
                out.push_str(&num);
            }
            count += 1;
        } else {
            out.push(c);
        }
    }
    out
}

/// A value of any TOML type, across and beyond the range of a key whose preset value
/// is `base` (0 if the key is absent or not a number).
fn value(base: f64) -> BoxedStrategy<toml::Value> {
    use toml::Value as V;
    let factor = prop::sample::select(vec![
        -1.0, -1e-3, 0.0, 1e-300, 1e-6, 0.5, 0.9, 0.99, 1.0, 1.01, 1.1, 2.0, 10.0, 1e6, 1e300,
    ]);
    let special = prop::sample::select(vec![
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        5e-324,
        1e-308,
        f64::MAX,
        -f64::MAX,
        0.5,
        1.0,
        -1.0,
        45.0,
        90.0,
        360.0,
    ]);
    let int = prop_oneof![
        prop::sample::select(vec![
            i64::MIN,
            -1,
            0,
            1,
            2,
            3,
            4,
            7,
            8,
            20,
            100_000,
            i64::MAX
        ]),
        -1000i64..1000,
    ];
    let word = prop::sample::select(vec![
        "",
        "x",
        "cup",
        "pipe",
        "shell",
        "ring",
        "four-force",
        "cos2",
        "ellipse",
        "fourier",
        "table",
        "circular",
        "flexspline",
        "active-set",
        "restoring-forces",
        "signed",
        "printed",
        "nan",
    ]);
    prop_oneof![
        4 => (factor, -0.2f64..0.2).prop_map(move |(f, d)| V::Float(base * f + d * base.abs())),
        2 => special.prop_map(V::Float),
        2 => int.prop_map(V::Integer),
        1 => (0i64..300).prop_map(|i| V::Float(i as f64 + 0.5)),
        1 => word.prop_map(|w| V::String(w.to_string())),
        1 => any::<bool>().prop_map(V::Boolean),
        1 => Just(V::Array(vec![V::Integer(1), V::Integer(2)])),
        1 => Just(V::Table(toml::Table::from_iter([("a".to_string(), V::Integer(1))]))),
        1 => Just("1979-05-27".parse::<toml::value::Datetime>().map(V::Datetime).unwrap_or(V::Boolean(true))),
        2 => terms().prop_map(V::Array),
    ]
    .boxed()
}

/// Arrays of inline tables shaped like `cam.fourier` terms or `cam.table` points, with
/// fields missing, extra, of the wrong type or out of range.
fn terms() -> impl Strategy<Value = Vec<toml::Value>> {
    use toml::Value as V;
    let num = prop::sample::select(vec![
        f64::NAN,
        f64::INFINITY,
        -1.0,
        0.0,
        0.3,
        1.0,
        90.0,
        180.0,
        360.0,
        400.0,
        1e300,
    ]);
    let n = prop::sample::select(vec![-1i64, 0, 1, 2, 3, 4, 6, 64, 5000, i64::MAX]);
    let fourier = (n, num.clone(), num.clone(), any::<bool>()).prop_map(|(n, c, s, extra)| {
        let mut t = toml::Table::from_iter([
            ("n".to_string(), V::Integer(n)),
            ("cos".to_string(), V::Float(c)),
            ("sin".to_string(), V::Float(s)),
        ]);
        if extra {
            t.insert("phase".into(), V::Float(1.0));
        }
        V::Table(t)
    });
    let point = (num.clone(), num, any::<bool>()).prop_map(|(a, r, drop)| {
        let mut t = toml::Table::from_iter([
            ("angle_deg".to_string(), V::Float(a)),
            ("radial".to_string(), V::Float(r)),
        ]);
        if drop {
            t.remove("radial");
        }
        V::Table(t)
    });
    prop_oneof![
        prop::collection::vec(fourier, 0..5),
        prop::collection::vec(point, 0..8),
    ]
}

/// One change to a drive.
#[derive(Debug, Clone)]
enum Edit {
    /// Set a documented key (by index into [`schema::KEYS`]) in the file.
    Set(usize, toml::Value),
    /// The same as a `--set` override.
    Override(usize, toml::Value),
    /// A `--set` override given as raw text (a bare word, a misspelt key, no `=`).
    RawOverride(String),
    /// Remove a key from the file.
    Remove(usize),
    /// Remove a whole section.
    DropSection(usize),
    /// Replace a section by a value of another type.
    SectionValue(usize, toml::Value),
    /// Add a key that the schema does not know to a section, or a new section.
    Unknown(usize, String),
}

/// A drive file and its `--set` overrides, before any edit of the text itself.
#[derive(Debug, Clone)]
struct Case {
    preset: &'static str,
    edits: Vec<Edit>,
    /// Replace the i-th number of the text by a value.
    number: Option<(usize, &'static str)>,
    /// Overwrite one byte of the text.
    byte: Option<(usize, u8)>,
}

/// The value of a key in a preset's complete drive (0 if not a number). The complete
/// drives are built once: strategies call this again while shrinking.
fn preset_value(name: &str, key: &str) -> f64 {
    static COMPLETE: std::sync::OnceLock<Vec<(&'static str, toml::Table)>> =
        std::sync::OnceLock::new();
    let all = COMPLETE.get_or_init(|| {
        presets::PRESETS
            .iter()
            .map(|p| {
                let text = p.complete_toml().expect("a preset loads");
                (
                    p.name,
                    toml::from_str(&text).expect("a complete preset is TOML"),
                )
            })
            .collect()
    });
    let table = all.iter().find(|(n, _)| *n == name).map(|(_, t)| t);
    match table.and_then(|t| schema::lookup(t, key)) {
        Some(toml::Value::Float(x)) => *x,
        Some(toml::Value::Integer(i)) => *i as f64,
        _ => 0.0,
    }
}

fn edit(preset: &'static str) -> impl Strategy<Value = Edit> {
    let n = schema::KEYS.len();
    let sections = schema::sections().len();
    let keyed = (0..n).prop_flat_map(move |i| {
        let base = preset_value(preset, schema::KEYS[i].key);
        (Just(i), value(base), any::<bool>())
    });
    prop_oneof![
        6 => keyed.prop_map(|(i, v, as_override)| if as_override { Edit::Override(i, v) } else { Edit::Set(i, v) }),
        1 => prop::sample::select(vec![
            "gears.modul_mm=1", "gear.module_mm=1", "gears.module_mm", "=3", "cam.shape=square",
            "cam.shape=cos2", "gears=1", "numerics.solver=newton", "cam.fourier=[{n=2}]",
            "load.output_torque_nm=-5", "cam.fourier.n=2",
        ]).prop_map(|s| Edit::RawOverride(s.to_string())),
        1 => (0..n).prop_map(Edit::Remove),
        1 => (0..sections).prop_map(Edit::DropSection),
        1 => (0..sections, value(1.0)).prop_map(|(i, v)| Edit::SectionValue(i, v)),
        1 => (0..sections + 1, "[a-z_]{1,12}").prop_map(|(i, k)| Edit::Unknown(i, k)),
    ]
}

fn case(
    resolution: &'static [&'static str],
) -> impl Strategy<Value = (Case, &'static [&'static str])> {
    let names: Vec<&'static str> = presets::PRESETS.iter().map(|p| p.name).collect();
    prop::sample::select(names).prop_flat_map(move |preset| {
        (
            prop::collection::vec(edit(preset), 0..4),
            prop::option::weighted(
                0.15,
                (
                    0usize..80,
                    prop::sample::select(vec![
                        "0", "-1", "1e300", "-1e-300", "nan", "inf", "2", "199", "0.5", "1000",
                        "-0.6", "4.5", "1e9", "\"x\"",
                    ]),
                ),
            ),
            prop::option::weighted(
                0.1,
                (
                    0usize..3000,
                    prop::sample::select(vec![
                        b'=', b'[', b']', b'"', b'\n', b'x', b'-', b'9', b'.', b'#', b'{', 0xff,
                    ]),
                ),
            ),
        )
            .prop_map(move |(edits, number, byte)| {
                (
                    Case {
                        preset,
                        edits,
                        number,
                        byte,
                    },
                    resolution,
                )
            })
    })
}

/// Sets a dotted key in a table, making the sections it needs (a section that is not a
/// table is replaced).
fn set_in(table: &mut toml::Table, key: &str, v: toml::Value) {
    let (section, leaf) = key.split_once('.').unwrap_or(("gears", key));
    let entry = table
        .entry(section.to_string())
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    if !entry.is_table() {
        *entry = toml::Value::Table(toml::Table::new());
    }
    if let toml::Value::Table(t) = entry {
        t.insert(leaf.to_string(), v);
    }
}

/// The drive text and overrides of a case, at the given resolution (overrides that
/// come first, so that the edits may change them).
fn build(case: &Case, resolution: &[&str]) -> (String, Vec<String>) {
    let preset = presets::find(case.preset).expect("preset");
    let mut sets: Vec<String> = resolution.iter().map(|s| s.to_string()).collect();
    let file_edits = case
        .edits
        .iter()
        .any(|e| !matches!(e, Edit::Override(..) | Edit::RawOverride(_)));
    let mut text = if file_edits {
        let mut table: toml::Table = toml::from_str(preset.text).expect("preset TOML");
        let sections = schema::sections();
        for e in &case.edits {
            match e {
                Edit::Set(i, v) => set_in(&mut table, schema::KEYS[*i].key, v.clone()),
                Edit::Remove(i) => {
                    let (s, leaf) = schema::KEYS[*i].key.split_once('.').expect("dotted");
                    if let Some(toml::Value::Table(t)) = table.get_mut(s) {
                        t.remove(leaf);
                    }
                }
                Edit::DropSection(i) => {
                    table.remove(sections[*i]);
                }
                Edit::SectionValue(i, v) => {
                    table.insert(sections[*i].to_string(), v.clone());
                }
                Edit::Unknown(i, k) => {
                    let s = sections.get(*i).copied().unwrap_or("extras");
                    set_in(&mut table, &format!("{s}.{k}"), toml::Value::Integer(1));
                }
                Edit::Override(..) | Edit::RawOverride(_) => {}
            }
        }
        toml::to_string(&table).expect("a table writes as TOML")
    } else {
        preset.text.to_string()
    };
    for e in &case.edits {
        match e {
            Edit::Override(i, v) => sets.push(format!("{}={v}", schema::KEYS[*i].key)),
            Edit::RawOverride(s) => sets.push(s.clone()),
            _ => {}
        }
    }
    if let Some((i, v)) = case.number {
        text = replace_number(&text, i, v);
    }
    if let Some((pos, byte)) = case.byte {
        let mut bytes = text.into_bytes();
        let p = pos % bytes.len().max(1);
        if let Some(b) = bytes.get_mut(p) {
            *b = byte;
        }
        text = String::from_utf8_lossy(&bytes).into_owned();
    }
    (text, sets)
}

/// What became of a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Outcome {
    /// Refused while reading or validating, naming a key.
    Refused,
    /// Refused as text that is not TOML (the error has the line, no key).
    NotToml,
    /// Valid, but its resolution is too costly to solve in a fuzz run.
    ValidNotSolved,
    /// Valid and solved unloaded: geometry, state and interference all finite.
    Solved,
    /// Valid, but refused by the model while solving, naming a documented key.
    RefusedBySolve,
    /// Valid, but the unloaded solve ended in a typed solver error.
    SolverError,
}

/// Resolution above which a valid drive is only validated, not solved (a fuzz case
/// must take milliseconds; the solver's cost grows with these counts).
fn cheap(d: &drive::DriveSpec) -> bool {
    let n = &d.numerics;
    n.harmonics <= 64
        && n.shell_harmonics <= 32
        && n.axial_elements <= 32
        && n.bore_hats <= 96
        && n.flank_samples <= 64
        && n.axial_stations <= 9
}

fn finite_debug(what: &str, x: &impl std::fmt::Debug) -> Result<(), TestCaseError> {
    let s = format!("{x:?}");
    prop_assert!(
        !s.contains("NaN") && !s.contains("inf"),
        "{what} has a NaN or an infinity: {s:.2000}"
    );
    Ok(())
}

/// The property: `load` refuses naming a key, or the drive's geometry, unloaded state
/// and interference are finite (or the solver fails with a typed error).
fn check(text: &str, sets: &[String]) -> Result<Outcome, TestCaseError> {
    let loaded = match drive::load(text, sets) {
        Ok(l) => l,
        Err(e) => {
            let shown = e.to_string();
            if let Error::Override { assignment, .. } = &e {
                // An override is named as given (`=3` has no key to name).
                prop_assert!(shown.contains(assignment.as_str()), "{shown}");
            }
            let Some(key) = e.key() else {
                if let Error::Override { assignment, .. } = &e {
                    prop_assert!(
                        !assignment.contains('=') || assignment.trim().starts_with('='),
                        "{shown}"
                    );
                    return Ok(Outcome::Refused);
                }
                // Only text that is not TOML has no key; its error has the place.
                let not_toml = toml::from_str::<toml::Table>(text).is_err();
                prop_assert!(
                    matches!(e, Error::Parse { span: Some(_), .. }) && not_toml,
                    "a refusal names no key: {e:?}"
                );
                return Ok(Outcome::NotToml);
            };
            prop_assert!(
                shown.contains(key),
                "`{shown}` does not show its key `{key}`"
            );
            let root = spans::key_root(key);
            let known = schema::find(root).is_some() || schema::sections().contains(&root);
            if let Error::Invalid { .. } = e {
                prop_assert!(known, "refused an undocumented key `{key}`: {shown}");
            } else {
                let leaf = root.rsplit('.').next().unwrap_or(root);
                let given = text.contains(leaf) || sets.iter().any(|s| s.contains(leaf));
                prop_assert!(
                    known || given,
                    "named `{key}`, which is neither documented nor in the input: {shown}"
                );
            }
            return Ok(Outcome::Refused);
        }
    };
    let d = &loaded.drive;
    finite_debug("the drive", d)?;
    finite_debug("the geometry", &DriveGeometry::new(d))?;
    if !cheap(d) {
        return Ok(Outcome::ValidNotSolved);
    }
    match Unloaded::solve(d, 0.0).and_then(|u| Ok((u.interference(d)?, u))) {
        Ok((i, u)) => {
            finite_debug("the unloaded state", &u.state)?;
            finite_debug("the interference", &i)?;
            Ok(Outcome::Solved)
        }
        Err(e @ (Error::Invalid { .. } | Error::NoEngagement { .. })) => {
            let key = e.key().unwrap_or_default();
            prop_assert!(
                schema::find(spans::key_root(key)).is_some() && e.to_string().contains(key),
                "the solve refused an undocumented key: {e}"
            );
            Ok(Outcome::RefusedBySolve)
        }
        Err(e) => {
            prop_assert!(
                matches!(
                    e,
                    Error::SolveFailed { .. }
                        | Error::NoConvergence { .. }
                        | Error::SingularContactSystem { .. }
                ),
                "a valid drive failed with an error that is not the solver's: {e}"
            );
            Ok(Outcome::SolverError)
        }
    }
}

/// Runs `cases` random cases at `resolution`; returns how many ended how.
fn fuzz(cases: u32, rng: TestRng, resolution: &'static [&'static str]) -> BTreeMap<Outcome, usize> {
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 500,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(config, rng);
    let tally = std::cell::RefCell::new(BTreeMap::new());
    // STRAINWAVE_FUZZ_SURVEY=1: go on past failures and list them at the end (the
    // kinds of failure, one case each), to find several bugs in one run.
    let survey = std::env::var_os("STRAINWAVE_FUZZ_SURVEY").is_some();
    let found = std::cell::RefCell::new(BTreeMap::<String, String>::new());
    let result = runner.run(&case(resolution), |(c, res)| {
        let (text, sets) = build(&c, res);
        let outcome = check(&text, &sets).map_err(|e| {
            TestCaseError::fail(format!(
                "{e}\n--- drive file:\n{text}\n--- overrides: {sets:?}"
            ))
        });
        let outcome = match outcome {
            Err(e) if survey => {
                let kind: String = e.to_string().chars().take(100).collect();
                found.borrow_mut().entry(kind).or_insert(e.to_string());
                return Ok(());
            }
            other => other?,
        };
        *tally.borrow_mut().entry(outcome).or_insert(0) += 1;
        Ok(())
    });
    for (i, e) in found.borrow().values().enumerate() {
        eprintln!("=== failure {i}:\n{e}");
    }
    assert!(
        found.borrow().is_empty(),
        "{} kinds of failure",
        found.borrow().len()
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    tally.into_inner()
}

/// The resolution of the fast subset: few harmonics and elements, so that a thousand
/// unloaded solves take seconds in a debug build.
const FAST: &[&str] = &[
    "numerics.harmonics=24",
    "numerics.shell_harmonics=8",
    "numerics.bore_hats=24",
    "numerics.axial_elements=4",
    "numerics.flank_samples=8",
    "numerics.axial_stations=3",
];

#[test]
fn random_drives_are_refused_by_key_or_solve_finite() {
    let tally = fuzz(1000, TestRng::deterministic_rng(RngAlgorithm::ChaCha), FAST);
    eprintln!("outcomes of 1000 cases: {tally:?}");
    // The cases reach every stage: some are refused, some solve.
    assert!(
        tally.get(&Outcome::Refused).copied().unwrap_or(0) > 100,
        "{tally:?}"
    );
    assert!(
        tally.get(&Outcome::Solved).copied().unwrap_or(0) > 100,
        "{tally:?}"
    );
}

/// The long run: 10⁵ cases (or `STRAINWAVE_FUZZ_CASES`) from a random seed (printed;
/// `STRAINWAVE_FUZZ_SEED` repeats it), at the fast subset's resolution, which the
/// cases' own edits of the numerics keys may raise up to [`cheap`]'s bounds. Run it
/// with `cargo test -p strainwave --test bad_input -- --ignored --nocapture`.
#[test]
#[ignore]
fn fuzz_many_drives() {
    let cases = std::env::var("STRAINWAVE_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    let started = Instant::now();
    let tally = fuzz(
        cases,
        TestRng::from_seed(RngAlgorithm::ChaCha, &seed()),
        FAST,
    );
    eprintln!(
        "{cases} cases in {:.0} s: {tally:?}",
        started.elapsed().as_secs_f64()
    );
}

/// A seed from the clock, printed so that a failing run can be repeated.
fn seed() -> [u8; 32] {
    let t = std::env::var("STRAINWAVE_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos() as u64)
        });
    eprintln!("fuzz seed STRAINWAVE_FUZZ_SEED={t}");
    let mut s = [0u8; 32];
    s[..8].copy_from_slice(&t.to_le_bytes());
    s
}
