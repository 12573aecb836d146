//! Parameter studies: a base drive, keys varied over lists or ranges, optionally the
//! circular-spline shift re-chosen at each point for a fixed interference, and the
//! efficiency at every point of the grid (the paper's figures 2–8 are such studies).
//!
//! The library evaluates one load curve at a time and holds no threads. A load curve
//! is the set of grid points that differ only in the output torque: its drive, the
//! interference calibration and the elastic model are built once, and the torques are
//! solved in ascending order, each warm-started from the previous one (the loading
//! path; with the wedged teeth of the paper's interference the contact problem can
//! have more than one solution, and the continuation picks the one the load leads
//! to). Callers run the curves in any order or in parallel: a curve depends on its
//! own inputs only, so the results do not depend on the order or the thread count.

pub mod conclusions;
pub mod figures;

pub use conclusions::{Conclusion, FigureRows};
pub use figures::{paper_figures, Figure, Metric, Resolution, EFFECTIVE_SHIFT_WHY};

use crate::analysis::loaded::LoadedModel;
use crate::analysis::unloaded::Unloaded;
use crate::drive::{self, DriveSpec};
use crate::efficiency::{self, Efficiency};
use crate::error::{Error, Result};

/// The key that holds the output torque.
pub const TORQUE_KEY: &str = "load.output_torque_nm";

/// The columns of a sweep's table after the varied keys (`sweep.csv`, the Python
/// package's `sweep`): X_b, the interference, η_H, η_mesh with their ripple, η, M_d
/// against virtual work, the two losses, and the point's status.
pub const OUTPUT_COLUMNS: &[&str] = &[
    "shift_circular",
    "interference_mm",
    "eta_generator",
    "eta_generator_min",
    "eta_generator_max",
    "eta_mesh",
    "eta_mesh_min",
    "eta_mesh_max",
    "eta_total",
    "driving_torque_nm",
    "driving_torque_virtual_work_nm",
    "loss_bearing_nm",
    "loss_mesh_nm",
    "status",
];

/// A pseudo-key whose values are built-in drive names: the point's base drive.
pub const PRESET_KEY: &str = "preset";

/// Varied keys and their values: one key over a list, or several keys varied together
/// (each value a tuple, one entry per key).
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// Dotted keys.
    pub keys: Vec<String>,
    /// Values as TOML text: one tuple per step, one entry per key.
    pub values: Vec<Vec<String>>,
}

impl Vary {
    /// One key over values given as TOML text.
    pub fn one(key: &str, values: &[&str]) -> Vary {
        Vary {
            keys: vec![key.to_string()],
            values: values.iter().map(|v| vec![v.to_string()]).collect(),
        }
    }

    /// Several keys varied together.
    pub(crate) fn zipped(keys: &[&str], values: &[&[&str]]) -> Vary {
        Vary {
            keys: keys.iter().map(|k| k.to_string()).collect(),
            values: values
                .iter()
                .map(|t| t.iter().map(|v| v.to_string()).collect())
                .collect(),
        }
    }

    /// Parses `key=a:b:step` (inclusive range) or `key=v1,v2,...`.
    pub fn parse(spec: &str) -> Result<Vary> {
        let bad = |why: &str| Error::invalid("--vary", spec, why.to_string());
        let (key, rest) = spec
            .split_once('=')
            .ok_or_else(|| bad("expected KEY=LIST or KEY=START:END:STEP"))?;
        let key = key.trim().to_string();
        if key.is_empty() {
            return Err(bad("the key is empty"));
        }
        let rest = rest.trim();
        let values: Vec<String> = if rest.contains(':') && !rest.contains(',') {
            let parts: Vec<&str> = rest.split(':').collect();
            let nums: Vec<f64> = parts
                .iter()
                .map(|p| p.trim().parse::<f64>())
                .collect::<std::result::Result<_, _>>()
                .map_err(|_| bad("a range is START:END:STEP with three numbers"))?;
            let [a, b, step] = nums[..] else {
                return Err(bad("a range is START:END:STEP with three numbers"));
            };
            if !(a.is_finite() && b.is_finite() && step.is_finite() && step > 0.0 && b >= a) {
                return Err(bad("a range needs finite START ≤ END and STEP > 0"));
            }
            let n = ((b - a) / step + 1e-9).floor() as usize + 1;
            if n > 10_000 {
                return Err(bad("more than 10000 values"));
            }
            // Round to the step's decimals so 0.1 steps print as 0.3, not 0.30000000000000004.
            (0..n)
                .map(|i| {
                    let x = a + step * i as f64;
                    format!("{:?}", (x * 1e9).round() / 1e9)
                })
                .collect()
        } else {
            rest.split(',')
                .map(|v| v.trim().to_string())
                .filter(|v| !v.is_empty())
                .collect()
        };
        if values.is_empty() {
            return Err(bad("no values"));
        }
        Ok(Vary {
            keys: vec![key],
            values: values.into_iter().map(|v| vec![v]).collect(),
        })
    }
}

/// A study: base drive text, varied keys, fixed overrides, held interference.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// Base drive as TOML text.
    pub base: String,
    /// Overrides applied to every point before the varied keys.
    pub fixed: Vec<String>,
    /// Varied keys; the grid is their Cartesian product, the first varying slowest.
    pub vary: Vec<Vary>,
    /// Re-choose `gears.shift_circular` at each point for this interference, m.
    pub hold_interference: Option<f64>,
}

/// One grid point: the value of each varied key.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Point {
    /// Values, in the order of [`Study::keys`].
    pub values: Vec<String>,
}

/// The result at a point. It serialises (serde) with every number exact, so that a
/// caller can keep finished points and resume an interrupted study.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Row {
    /// The point.
    pub point: Point,
    /// The circular-spline shift used (re-chosen or as given).
    pub shift_circular: f64,
    /// Interference of the unloaded drive, m.
    pub interference: f64,
    /// The efficiencies, or why the point failed.
    pub result: std::result::Result<Efficiency, String>,
}

/// The inputs of a load curve ([`Study::curve_inputs`]).
#[derive(Debug, Clone, PartialEq)]
pub struct CurveInputs {
    drives: Vec<DriveSpec>,
    hold_interference: Option<f64>,
}

impl Row {
    /// The same row for another point (a load curve whose inputs are another's,
    /// [`Study::curve_inputs`]).
    pub fn renamed(&self, point: &Point) -> Row {
        Row {
            point: point.clone(),
            ..self.clone()
        }
    }
}

impl Study {
    /// All varied keys, in column order.
    pub fn keys(&self) -> Vec<&str> {
        self.vary
            .iter()
            .flat_map(|v| v.keys.iter().map(String::as_str))
            .collect()
    }

    /// Every point of the grid.
    pub fn points(&self) -> Vec<Point> {
        let mut out = vec![Point { values: Vec::new() }];
        for v in &self.vary {
            out = out
                .into_iter()
                .flat_map(|p| {
                    v.values.iter().map(move |x| {
                        let mut values = p.values.clone();
                        values.extend(x.iter().cloned());
                        Point { values }
                    })
                })
                .collect();
        }
        out
    }

    /// The base drive text and the overrides of a point.
    fn overrides(&self, point: &Point) -> Result<(&str, Vec<String>)> {
        let mut sets = self.fixed.clone();
        let mut base = self.base.as_str();
        for (key, x) in self.keys().into_iter().zip(&point.values) {
            if key == PRESET_KEY {
                base = crate::presets::find(x)?.text;
            } else {
                sets.push(format!("{key}={x}"));
            }
        }
        Ok((base, sets))
    }

    /// The validated drive of a point (with the interference held if asked).
    pub fn drive(&self, point: &Point) -> Result<(DriveSpec, f64)> {
        let (base, sets) = self.overrides(point)?;
        let mut d = drive::load(base, &sets)?.drive;
        let mut unloaded = Unloaded::solve(&d, 0.0)?;
        if let Some(target) = self.hold_interference {
            let x = d.gears.shift_circular;
            d.gears.shift_circular =
                unloaded.calibrate_circular_shift(&d, target, x - 1.5, x + 1.5)?;
            d.validate()?;
            // The unloaded state keeps the geometry it was solved with.
            unloaded = Unloaded::solve(&d, 0.0)?;
        }
        let inter = unloaded.interference(&d)?.value;
        Ok((d, inter))
    }

    /// The grid's load curves: indices into [`Self::points`] of the points that differ
    /// only in the output torque, each curve in grid order. Without a varied torque
    /// every point is its own curve.
    pub fn curves(&self) -> Vec<Vec<usize>> {
        let torque = self.keys().iter().position(|k| *k == TORQUE_KEY);
        let mut curves: Vec<(Vec<String>, Vec<usize>)> = Vec::new();
        for (i, p) in self.points().into_iter().enumerate() {
            let mut rest = p.values;
            if let Some(t) = torque {
                rest.remove(t);
            }
            match curves.iter_mut().find(|(k, _)| *k == rest) {
                Some((_, idx)) if torque.is_some() => idx.push(i),
                _ => curves.push((rest, vec![i])),
            }
        }
        curves.into_iter().map(|(_, idx)| idx).collect()
    }

    /// What the rows of the load curve `points` ([`Self::curves`]) are computed from:
    /// the drive each point's text resolves to and the interference held. Two curves
    /// with equal inputs have equal rows but for their points' names (the evaluation
    /// is deterministic, whatever the threads), so a caller may solve one and copy
    /// its rows to the other ([`Row::renamed`]): in the paper's figures, drive 1 at
    /// the printed X_b = 3.95 (figure 2) is the four-force cam at β = 30° (figure 4).
    /// `None` if a point's drive does not resolve (its row says why).
    pub fn curve_inputs(&self, points: &[Point]) -> Option<CurveInputs> {
        let drives = points
            .iter()
            .map(|p| {
                let (base, sets) = self.overrides(p).ok()?;
                drive::load(base, &sets).ok().map(|d| d.drive)
            })
            .collect::<Option<Vec<DriveSpec>>>()?;
        Some(CurveInputs {
            drives,
            hold_interference: self.hold_interference,
        })
    }

    /// Evaluates one point on its own (a load curve of one point).
    pub fn evaluate(&self, point: &Point) -> Row {
        self.evaluate_curve(std::slice::from_ref(point), |_| {})
            .pop()
            .expect("one row per point")
    }

    /// Evaluates a load curve — points that differ only in the output torque, as
    /// grouped by [`Self::curves`] — and returns its rows in the given order. The
    /// drive, the interference calibration and the elastic model come from the first
    /// point and serve every torque. The torques are taken in ascending order: each
    /// torque's first generator position is solved warm from the previous torque's
    /// first position ([`efficiency::first_position`]), and the rest of each torque's
    /// positions ([`efficiency::evaluate_from`]) run in parallel with the next torques
    /// (rayon), so the rows are the same whatever the number of threads. A point that
    /// cannot be evaluated (bad drive, no convergence) carries the error text; the
    /// next torque starts from the last torque whose first position converged. `done`
    /// is called after each point, in the order they finish.
    pub fn evaluate_curve(&self, points: &[Point], done: impl Fn(&Row) + Sync) -> Vec<Row> {
        let failed = |point: &Point, why: String| Row {
            point: point.clone(),
            shift_circular: f64::NAN,
            interference: f64::NAN,
            result: Err(why),
        };
        let Some(first) = points.first() else {
            return Vec::new();
        };
        let built = self
            .drive(first)
            .and_then(|(d, inter)| Ok((LoadedModel::new(&d)?, inter)));
        let (model, interference) = match built {
            Ok(b) => b,
            Err(e) => {
                let rows: Vec<Row> = points.iter().map(|p| failed(p, e.to_string())).collect();
                rows.iter().for_each(&done);
                return rows;
            }
        };
        // Each point's own torque, read from its drive text (the rest of the drive is
        // the first point's, calibration included).
        let torque = |p: &Point| -> Result<f64> {
            let (base, sets) = self.overrides(p)?;
            Ok(drive::load(base, &sets)?.drive.load.output_torque_nm)
        };
        let torques: Vec<Result<f64>> = points.iter().map(torque).collect();
        let mut order: Vec<usize> = (0..points.len()).collect();
        let key = |i: &usize| torques[*i].as_ref().map_or(f64::INFINITY, |t| *t);
        order.sort_by(|a, b| key(a).total_cmp(&key(b)));
        let row = |i: usize, result: std::result::Result<Efficiency, String>| {
            let row = Row {
                point: points[i].clone(),
                shift_circular: model.drive.gears.shift_circular,
                interference,
                result,
            };
            done(&row);
            row
        };
        let mut rows: Vec<Option<Row>> = vec![None; points.len()];
        let (model, row) = (&model, &row);
        // On a thread of the pool, as in `efficiency::evaluate_from`: the first
        // positions' solves run their own parallel loops there.
        rayon::scope(|scope| {
            let mut start: Option<crate::analysis::loaded::LoadedState> = None;
            let mut slots: Vec<Option<&mut Option<Row>>> = rows.iter_mut().map(Some).collect();
            for i in order {
                let slot = slots[i].take().expect("each point once");
                let t = match &torques[i] {
                    Err(e) => {
                        *slot = Some(row(i, Err(e.to_string())));
                        continue;
                    }
                    Ok(t) => *t,
                };
                match efficiency::first_position(model, t, start.as_ref()) {
                    Err(e) => *slot = Some(row(i, Err(e.to_string()))),
                    Ok(s0) => {
                        start = Some(s0.clone());
                        scope.spawn(move |_| {
                            let result = efficiency::evaluate_from(model, t, &s0, |_| {});
                            *slot = Some(row(i, result.map_err(|e| e.to_string())));
                        });
                    }
                }
            }
        });
        rows.into_iter().flatten().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists_parse() {
        let flat = |v: Vary| v.values.into_iter().flatten().collect::<Vec<_>>();
        let v = Vary::parse("load.output_torque_nm=0:1600:400").unwrap();
        assert_eq!(v.keys, [TORQUE_KEY]);
        assert_eq!(flat(v), ["0.0", "400.0", "800.0", "1200.0", "1600.0"]);
        let v = Vary::parse("cam.deformation_ratio=0.9:1.2:0.1").unwrap();
        assert_eq!(flat(v), ["0.9", "1.0", "1.1", "1.2"]);
        let v = Vary::parse("gears.shift_circular=3.95, 3.97,3.99").unwrap();
        assert_eq!(flat(v), ["3.95", "3.97", "3.99"]);
        let v = Vary::parse("cam.shape=cos2,four-force").unwrap();
        assert_eq!(flat(v), ["cos2", "four-force"]);
        for bad in [
            "nokey", "=1,2", "k=1:2", "k=2:1:1", "k=0:1:0", "k=a:b:c", "k=",
        ] {
            assert!(Vary::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn grid_is_the_cartesian_product_first_key_slowest() {
        let s = Study {
            base: String::new(),
            fixed: vec![],
            vary: vec![
                Vary::parse("a=1,2").unwrap(),
                Vary::zipped(&["b", "c"], &[&["x", "u"], &["y", "v"]]),
            ],
            hold_interference: None,
        };
        assert_eq!(s.keys(), ["a", "b", "c"]);
        let p: Vec<String> = s.points().iter().map(|p| p.values.join("")).collect();
        assert_eq!(p, ["1xu", "1yv", "2xu", "2yv"]);
    }

    #[test]
    fn load_curves_group_the_points_that_differ_only_in_torque() {
        let study = |vary: Vec<Vary>| Study {
            base: String::new(),
            fixed: vec![],
            vary,
            hold_interference: None,
        };
        // Torque varied second: curves are the runs of the first key.
        let s = study(vec![
            Vary::parse("a=1,2").unwrap(),
            Vary::parse("load.output_torque_nm=100,800,400").unwrap(),
        ]);
        assert_eq!(s.curves(), [vec![0, 1, 2], vec![3, 4, 5]]);
        // Torque varied first: the same curves, interleaved in grid order.
        let s = study(vec![
            Vary::parse("load.output_torque_nm=100,800").unwrap(),
            Vary::parse("a=1,2,3").unwrap(),
        ]);
        assert_eq!(s.curves(), [vec![0, 3], vec![1, 4], vec![2, 5]]);
        // No torque: every point alone, even if two points repeat.
        let s = study(vec![Vary::parse("a=1,1,2").unwrap()]);
        assert_eq!(s.curves(), [vec![0], vec![1], vec![2]]);
    }
}
