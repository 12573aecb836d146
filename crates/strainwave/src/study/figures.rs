//! The paper's figures 2–8 as studies on the built-in drives (docs/model.md §7).
//!
//! Choices the paper does not state, named here and in docs/results.md:
//! - torques 100–1600 N·m (the paper's axes reach 1600 N·m; 0 is left out, where the
//!   cam does no work and η is 0 by definition);
//! - figure 2 adds to the paper's three printed X_b (predictions) the tested drive's
//!   effective X_b, [`EFFECTIVE_SHIFT_CIRCULAR`] (a calibration, docs/calibration.md);
//! - figures 5, 7 and 8 hold the interference that effective X_b gives drive 1
//!   ([`held_interference`], on the major axis), not the nominal 0.191 mm: the paper
//!   holds "the interference of the tested drive" and the measured levels force the
//!   smaller one (docs/results.md); figure 7 holds it while w_0 varies, as figure 5
//!   does (with X_b fixed the interference would grow by ~0.1 mm per 0.1 w_0/m);
//! - figure 8 moves the flexspline tip circle with X_g (d_a = 164.3 + 2 m ΔX_g, the
//!   preset's truncation kept), at 800 N·m;
//! - resolution: [`Resolution`]; the output names it.

use std::str::FromStr;

use super::{Study, Vary, PRESET_KEY, TORQUE_KEY};
use crate::efficiency::Efficiency;
use crate::error::{Error, Result};
use crate::presets;

/// Which efficiency a figure shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    /// η_H.
    EtaGenerator,
    /// η_mesh.
    EtaMesh,
    /// η = η_H · η_mesh.
    EtaTotal,
}

impl Metric {
    /// Axis label.
    pub fn label(self) -> &'static str {
        match self {
            Metric::EtaGenerator => "generator efficiency η_H",
            Metric::EtaMesh => "mesh efficiency η_mesh",
            Metric::EtaTotal => "efficiency η = η_H η_mesh",
        }
    }

    /// The measured range the paper quotes for this efficiency (its experiment on
    /// drive 1, docs/model.md §7): η_H 0.80–0.85, η_mesh 0.97–0.99; none for η.
    pub fn measured_band(self) -> Option<(f64, f64)> {
        match self {
            Metric::EtaGenerator => Some((0.80, 0.85)),
            Metric::EtaMesh => Some((0.97, 0.99)),
            Metric::EtaTotal => None,
        }
    }

    /// The value in an efficiency result.
    pub fn of(self, e: &Efficiency) -> f64 {
        match self {
            Metric::EtaGenerator => e.eta_generator,
            Metric::EtaMesh => e.eta_mesh,
            Metric::EtaTotal => e.eta_total(),
        }
    }
}

impl FromStr for Metric {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "eta-generator" => Ok(Metric::EtaGenerator),
            "eta-mesh" => Ok(Metric::EtaMesh),
            "eta-total" => Ok(Metric::EtaTotal),
            _ => Err(Error::invalid(
                "metric",
                s,
                "expected eta-generator, eta-mesh or eta-total",
            )),
        }
    }
}

/// Resolution of the studies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Resolution {
    /// What `reproduce` runs: 64 harmonics, 64 bore hats, 6 face hats (the default
    /// is 8; 6 keep the full run shorter, at ≈ 10 % in M_d at one angle but < 1 % in
    /// the efficiencies at X_b = 4.34, docs/loaded.md), 6 generator positions, seven
    /// torques, and each position warm from the previous one (`branch_steps` 0, not
    /// the default least-potential rule, which costs 5–6 times as much: on drive 1 at
    /// 800 N·m it moves η_H by +0.004 and η_mesh by +0.007 at X_b = 4.306, and at
    /// 3.95 the chain reaches the rule's state; docs/loaded.md), and the loaded solves
    /// converged to a direction change of 3·10⁻³ instead of the default 10⁻³ (the
    /// means move by at most 5·10⁻⁵ relative against 3·10⁻⁴, for 7–14 % less work on a
    /// wedge load curve; docs/performance.md), and 12 samples along each flank instead
    /// of 24 (the samples only find the flank gap's local minima, which Brent's runs
    /// refine: every value of a whole `reproduce` within 4.1·10⁻⁶ of 24 samples', 8
    /// samples within 1.1·10⁻⁶ at a position on four test efficiencies and 48 within
    /// 7.6·10⁻⁷ on two, the floor at which any rounding moves them; 4 % less work;
    /// docs/performance.md).
    Study,
    /// A smoke run (CI): 32 harmonics, 32 bore hats, 4 face hats, 2 positions, the
    /// study's direction limit, one torque (800 N·m), two values of each varied shape
    /// parameter. Its conclusions mean nothing.
    Quick,
}

impl Resolution {
    /// The overrides it sets.
    pub fn overrides(self) -> Vec<String> {
        let s: &[&str] = match self {
            Resolution::Study => &[
                "numerics.harmonics=64",
                "numerics.bore_hats=64",
                "numerics.face_hats=6",
                "numerics.generator_positions=6",
                "numerics.branch_steps=0",
                "numerics.direction_tolerance=3e-3",
                "numerics.flank_samples=12",
            ],
            Resolution::Quick => &[
                "numerics.harmonics=32",
                "numerics.bore_hats=32",
                "numerics.face_hats=4",
                "numerics.generator_positions=2",
                "numerics.branch_steps=0",
                "numerics.direction_tolerance=3e-3",
            ],
        };
        s.iter().map(|x| x.to_string()).collect()
    }

    /// Output torques of the load curves, N·m.
    pub fn torques(self) -> &'static [&'static str] {
        match self {
            Resolution::Study => &[
                "100.0", "200.0", "400.0", "800.0", "1000.0", "1200.0", "1600.0",
            ],
            Resolution::Quick => &["800.0"],
        }
    }
}

/// A figure: its study, what it shows, and what the paper found.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// `fig2` … `fig8`.
    pub id: &'static str,
    /// Title for the plot and the page.
    pub title: &'static str,
    /// The study.
    pub study: Study,
    /// The efficiency plotted.
    pub metric: Metric,
    /// The x key of the plot.
    pub x_key: &'static str,
    /// What the paper finds (docs/model.md §7).
    pub paper: &'static str,
}

/// The tested drive's effective circular-spline shift: CALIBRATED. `strainwave fit`
/// of drive 1 at 800 N·m (study resolution, the presets' fitted grooves and friction)
/// to the measured η_H = 0.825 and η_mesh = 0.98 with `gears.shift_circular` free in
/// 3.99 … 4.6 gives 4.306 ± 0.004 (η_H 0.784, η_mesh 0.963). The paper's own
/// explanation: the tested drive's interference was smaller than nominal through
/// manufacturing and assembly errors (it lowered it from X_b = 3.95 to 3.99).
pub const EFFECTIVE_SHIFT_CIRCULAR: f64 = 4.306;

/// What [`EFFECTIVE_SHIFT_CIRCULAR`] means as a calibration, for outputs.
pub const EFFECTIVE_SHIFT_WHY: &str = "4.306 ± 0.004, the tested drive's effective circular-spline shift: the bounded fit of drive 1 at 800 N·m (study resolution, grooves 0.51 / 0.51, f_tr 0.02) to the measured eta_H 0.825 and eta_mesh 0.98 gives eta_H 0.784, eta_mesh 0.963; the paper's explanation of a tested interference smaller than nominal (docs/calibration.md). Figure 2 shows it beside the printed X_b; figures 5, 7 and 8 hold the interference it gives";

/// The interference held in figures 5, 7 and 8, m: that of drive 1 at the effective
/// shift [`EFFECTIVE_SHIFT_CIRCULAR`], on the major axis, at the figures' resolution
/// (`res`'s overrides; one unloaded solve).
pub fn held_interference(res: Resolution) -> Result<f64> {
    let mut sets = res.overrides();
    sets.push(format!("gears.shift_circular={EFFECTIVE_SHIFT_CIRCULAR}"));
    let d = presets::find("paper-1")?.load(&sets)?.drive;
    Ok(crate::analysis::unloaded::interference(&d)?.value)
}

/// The seven figures at a resolution.
pub fn paper_figures(res: Resolution) -> Result<Vec<Figure>> {
    let p1 = presets::find("paper-1")?.text.to_string();
    let p2 = presets::find("paper-2")?.text.to_string();
    let fixed = res.overrides();
    let held = held_interference(res)?;
    let effective = format!("{EFFECTIVE_SHIFT_CIRCULAR}");
    let torque = || Vary {
        keys: vec![TORQUE_KEY.to_string()],
        values: res.torques().iter().map(|t| vec![t.to_string()]).collect(),
    };
    let study = |base: &str, vary: Vec<Vary>, hold: bool| Study {
        base: base.to_string(),
        fixed: fixed.clone(),
        vary,
        hold_interference: hold.then_some(held),
    };
    let w0: &[&str] = match res {
        Resolution::Study => &["0.9", "0.95", "1.0", "1.025", "1.05", "1.1", "1.2"],
        Resolution::Quick => &["0.9", "1.1"],
    };
    let xg: &[&[&str]] = match res {
        Resolution::Study => &[
            &["3.8", "163.868"],
            &["3.9", "164.028"],
            &["4.0", "164.188"],
            &["4.07", "164.3"],
            &["4.2", "164.508"],
            &["4.3", "164.668"],
        ],
        Resolution::Quick => &[&["3.9", "164.028"], &["4.2", "164.508"]],
    };
    Ok(vec![
        Figure {
            id: "fig2",
            title: "Figure 2: η_H of drive 1 against load, X_b = 3.99, 3.97, 3.95 (printed) and 4.306 (effective, calibrated)",
            study: study(&p1, vec![Vary::one("gears.shift_circular", &["3.99", "3.97", "3.95", &effective]), torque()], false),
            metric: Metric::EtaGenerator,
            x_key: TORQUE_KEY,
            paper: "η_H rises fast with load, levels off, peaks, then dips a little; the smaller interference (X_b = 3.99) is higher at low load and matches experiment best",
        },
        Figure {
            id: "fig3",
            title: "Figure 3: generator efficiency of drive 2 against load",
            study: study(&p2, vec![torque()], false),
            metric: Metric::EtaGenerator,
            x_key: TORQUE_KEY,
            paper: "the same shape as figure 2; matches experiment",
        },
        Figure {
            id: "fig4",
            title: "Figure 4: cam shape — four-force β = 35°, 30° and cos 2φ (drive 1)",
            study: study(
                &p1,
                vec![
                    Vary::zipped(
                        &["cam.shape", "cam.beta_deg"],
                        &[&["four-force", "35.0"], &["four-force", "30.0"], &["cos2", "30.0"]],
                    ),
                    torque(),
                ],
                false,
            ),
            metric: Metric::EtaGenerator,
            x_key: TORQUE_KEY,
            paper: "at low load cos 2φ is highest and larger β is higher; above 800 N·m larger β is lower; at 800 N·m the shape hardly matters",
        },
        Figure {
            id: "fig5",
            title: "Figure 5: η_H of drive 1, w_0/m = 0.9 … 1.2, the effective interference held (calibrated)",
            study: study(
                &p1,
                vec![Vary::one("cam.deformation_ratio", &["0.9", "1.0", "1.1", "1.2"]), torque()],
                true,
            ),
            metric: Metric::EtaGenerator,
            x_key: TORQUE_KEY,
            paper: "η_H falls as w_0 grows",
        },
        Figure {
            id: "fig6",
            title: "Figure 6: gear ratio U = 69, 99, 129 (the three drives of the text)",
            study: study(&p1, vec![Vary::one(PRESET_KEY, &["ratio-69", "ratio-99", "ratio-129"]), torque()], false),
            metric: Metric::EtaGenerator,
            x_key: TORQUE_KEY,
            paper: "η_H falls as U grows; about 11 % gained from 129 to 69",
        },
        Figure {
            id: "fig7",
            title: "Figure 7: η_mesh of drive 1 against w_0/m, 800 and 1400 N·m, the effective interference held",
            study: study(
                &p1,
                vec![Vary::one(TORQUE_KEY, &["800.0", "1400.0"]), Vary::one("cam.deformation_ratio", w0)],
                true,
            ),
            metric: Metric::EtaMesh,
            x_key: "cam.deformation_ratio",
            paper: "η_mesh peaks near w_0/m ≈ 1.0 (1.025 at 800, 1.05 at 1400 N·m); above ≈ 1.025 more load raises η_mesh, below it lowers it",
        },
        Figure {
            id: "fig8",
            title: "Figure 8: η_mesh of drive 1 against X_g, 800 N·m, the effective interference held",
            study: study(
                &p1,
                vec![
                    Vary::one(TORQUE_KEY, &["800.0"]),
                    Vary::zipped(&["gears.shift_flexspline", "gears.tip_diameter_flexspline_mm"], xg),
                ],
                true,
            ),
            metric: Metric::EtaMesh,
            x_key: "gears.shift_flexspline",
            paper: "η_mesh rises with X_g",
        },
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Figure 2's curve at the printed X_b = 3.95 is drive 1 as it is, and so is
    /// figure 4's four-force cam at β = 30°: their inputs are equal, so a run solves
    /// one of them (`Study::curve_inputs`); the other curves of the two figures differ.
    #[test]
    fn figure_2s_printed_curve_is_figure_4s_thirty_degree_cam() {
        let figures = paper_figures(Resolution::Quick).unwrap();
        let inputs = |id: &str, values: &[&str]| {
            let study = &figures.iter().find(|f| f.id == id).unwrap().study;
            let points = study.points();
            let curve: Vec<_> = study
                .curves()
                .into_iter()
                .map(|c| c.iter().map(|&j| points[j].clone()).collect::<Vec<_>>())
                .find(|c| values.iter().all(|v| c[0].values.iter().any(|x| x == v)))
                .unwrap();
            study.curve_inputs(&curve).unwrap()
        };
        let printed = inputs("fig2", &["3.95"]);
        assert_eq!(printed, inputs("fig4", &["four-force", "30.0"]));
        for (id, values) in [
            ("fig2", &["3.97"][..]),
            ("fig2", &["3.99"]),
            ("fig4", &["four-force", "35.0"]),
            ("fig4", &["cos2", "30.0"]),
        ] {
            assert_ne!(printed, inputs(id, values), "{id} {values:?}");
        }
    }

    #[test]
    fn every_figure_point_is_a_valid_drive_name() {
        // The grids only name keys the drive file knows (checked without solving).
        for f in paper_figures(Resolution::Quick).unwrap() {
            for k in f.study.keys() {
                assert!(
                    k == PRESET_KEY || crate::drive::schema::find(k).is_some(),
                    "{}: {k}",
                    f.id
                );
            }
            assert!(f.study.keys().contains(&f.x_key), "{}", f.id);
        }
    }

    #[test]
    fn the_held_interference_gives_back_the_effective_shift_on_drive_1() {
        // Figure 5's first curve is drive 1 as tested (w_0/m = 0.9): re-choosing X_b for
        // the held interference must return the calibrated 4.306, and that interference
        // is a tenth of the nominal one.
        let f = paper_figures(Resolution::Quick).unwrap().remove(3);
        assert_eq!(f.id, "fig5");
        let held = f.study.hold_interference.unwrap();
        assert!(held > 0.0 && held < 0.05e-3, "{held}");
        let (d, inter) = f.study.drive(&f.study.points()[0]).unwrap();
        assert!((d.gears.shift_circular - EFFECTIVE_SHIFT_CIRCULAR).abs() < 1e-6);
        assert!((inter - held).abs() < 1e-9, "{inter} {held}");
    }

    #[test]
    fn figure_8_moves_the_tip_with_the_shift() {
        // d_a = 164.3 + 2 m ΔX_g with m = 0.8 mm.
        for res in [Resolution::Study, Resolution::Quick] {
            let f = paper_figures(res).unwrap().remove(6);
            for p in f.study.points() {
                let (x, da): (f64, f64) =
                    (p.values[1].parse().unwrap(), p.values[2].parse().unwrap());
                assert!((da - (164.3 + 1.6 * (x - 4.07))).abs() < 1e-9, "{x} {da}");
            }
        }
    }
}
