//! The paper's conclusions 1–8 as checks on the figure studies. Each check states its
//! criterion in its evidence text; a conclusion whose points failed to solve is
//! "not evaluated", which counts as not held.

use super::figures::{Figure, Metric};
use super::{Row, TORQUE_KEY};

/// The outcome of one conclusion.
#[derive(Debug, Clone, PartialEq)]
pub struct Conclusion {
    /// 1–8.
    pub number: usize,
    /// The paper's statement (translated).
    pub statement: &'static str,
    /// What was measured, with the criterion.
    pub evidence: String,
    /// Held, not held, or `None`: could not be evaluated.
    pub held: Option<bool>,
}

/// Results of one figure.
pub struct FigureRows<'a> {
    /// The figure.
    pub figure: &'a Figure,
    /// Its rows, in grid order.
    pub rows: &'a [Row],
}

impl FigureRows<'_> {
    fn key(&self, row: &Row, key: &str) -> Option<String> {
        let i = self.figure.study.keys().iter().position(|k| *k == key)?;
        row.point.values.get(i).cloned()
    }

    fn num(&self, row: &Row, key: &str) -> Option<f64> {
        self.key(row, key)?.parse().ok()
    }

    /// (x, metric) of the rows whose other keys match `filter`, sorted by x; `None` if
    /// a matching row failed.
    fn curve(&self, x: &str, metric: Metric, filter: &[(&str, &str)]) -> Option<Vec<(f64, f64)>> {
        let mut out = Vec::new();
        for r in self.rows {
            if filter
                .iter()
                .all(|(k, v)| self.key(r, k).as_deref() == Some(*v))
            {
                let e = r.result.as_ref().ok()?;
                out.push((self.num(r, x)?, metric.of(e)));
            }
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        (!out.is_empty()).then_some(out)
    }

    /// Distinct values of a key, in grid order.
    fn values(&self, key: &str) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for r in self.rows {
            if let Some(v) = self.key(r, key) {
                if !out.contains(&v) {
                    out.push(v);
                }
            }
        }
        out
    }
}

fn find<'a>(figs: &'a [FigureRows<'a>], id: &str) -> Option<&'a FigureRows<'a>> {
    figs.iter().find(|f| f.figure.id == id)
}

fn fmt_curve(c: &[(f64, f64)]) -> String {
    c.iter()
        .map(|(x, y)| format!("{x}: {y:.3}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Evaluates conclusions 1–8 on the figure results.
pub fn evaluate(figs: &[FigureRows]) -> Vec<Conclusion> {
    vec![
        c1(figs),
        c2(figs),
        c3(figs),
        c4(figs),
        c5(figs),
        c6(figs),
        c7(figs),
        c8(figs),
    ]
}

fn not_evaluated(number: usize, statement: &'static str, why: &str) -> Conclusion {
    Conclusion {
        number,
        statement,
        evidence: format!("not evaluated: {why}"),
        held: None,
    }
}

/// 1. The method: checked by virtual work on every solved point.
fn c1(figs: &[FigureRows]) -> Conclusion {
    let s = "A method for the efficiency of the cam wave generator and of the mesh that accounts for the spatial deformation and interaction of the parts.";
    let mut worst: f64 = 0.0;
    let (mut solved, mut total) = (0, 0);
    for f in figs {
        for r in f.rows {
            total += 1;
            if let Ok(e) = &r.result {
                solved += 1;
                worst = worst.max((e.driving_torque / e.virtual_work_torque - 1.0).abs());
            }
        }
    }
    if solved == 0 {
        return not_evaluated(1, s, "no point solved");
    }
    Conclusion {
        number: 1,
        statement: s,
        evidence: format!(
            "{solved} of {total} study points solved; largest virtual-work error of the mean cam torque |M_d/(M_c/|U|) − 1| = {:.1} % (criterion: every point solved and ≤ 5 % at the study resolution, where the lattice mean of few positions adds its own error)",
            100.0 * worst
        ),
        held: Some(solved == total && worst <= 0.05),
    }
}

/// 2. η_H against load: rises, peaks, dips a little.
fn c2(figs: &[FigureRows]) -> Conclusion {
    let s = "As the load grows, the efficiency of the flexible bearing first rises to a maximum, then decreases slightly.";
    let mut curves = Vec::new();
    if let Some(f) = find(figs, "fig2") {
        for x in f.values("gears.shift_circular") {
            curves.push((
                format!("drive 1, X_b = {x}"),
                f.curve(
                    TORQUE_KEY,
                    Metric::EtaGenerator,
                    &[("gears.shift_circular", &x)],
                ),
            ));
        }
    }
    if let Some(f) = find(figs, "fig3") {
        curves.push((
            "drive 2".to_string(),
            f.curve(TORQUE_KEY, Metric::EtaGenerator, &[]),
        ));
    }
    let mut held = true;
    let mut text = Vec::new();
    for (name, c) in curves {
        let Some(c) = c else {
            return not_evaluated(2, s, &format!("{name}: a point failed"));
        };
        let (imax, max) = c
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |(i, m), (j, p)| {
                if p.1 > m {
                    (j, p.1)
                } else {
                    (i, m)
                }
            });
        let (first, last) = (c[0].1, c[c.len() - 1].1);
        let ok = imax > 0 && imax + 1 < c.len() && max - first > 0.02 && max - last <= 0.05;
        held &= ok;
        text.push(format!(
            "{name}: peak {max:.3} at {} N·m (first {first:.3}, last {last:.3}) — {}",
            c[imax].0,
            if ok { "held" } else { "not held" }
        ));
    }
    Conclusion {
        number: 2,
        statement: s,
        evidence: format!(
            "{} (criterion: the peak lies inside the load range, at least 0.02 above the lightest load and at most 0.05 above the heaviest)",
            text.join("; ")
        ),
        held: Some(held && !text.is_empty()),
    }
}

/// Spread (max − min) of `metric` at 800 N·m over the cam shapes of figure 4.
fn shape_spread(figs: &[FigureRows], metric: Metric) -> Option<(f64, String)> {
    let f = find(figs, "fig4")?;
    let mut vals = Vec::new();
    for r in f.rows {
        if f.num(r, TORQUE_KEY) == Some(800.0) {
            let e = r.result.as_ref().ok()?;
            vals.push((
                format!(
                    "{} β = {}",
                    f.key(r, "cam.shape")?,
                    f.key(r, "cam.beta_deg")?
                ),
                metric.of(e),
            ));
        }
    }
    let lo = vals.iter().map(|v| v.1).fold(f64::INFINITY, f64::min);
    let hi = vals.iter().map(|v| v.1).fold(f64::NEG_INFINITY, f64::max);
    let text = vals
        .iter()
        .map(|(n, v)| format!("{n}: {v:.4}"))
        .collect::<Vec<_>>()
        .join(", ");
    (!vals.is_empty()).then_some((hi - lo, text))
}

/// 3. Cam shape and η_H at nominal load.
fn c3(figs: &[FigureRows]) -> Conclusion {
    let s =
        "At the nominal load the cam shape hardly affects the efficiency of the wave generator.";
    match shape_spread(figs, Metric::EtaGenerator) {
        None => not_evaluated(3, s, "figure 4 at 800 N·m did not solve"),
        Some((spread, text)) => Conclusion {
            number: 3,
            statement: s,
            evidence: format!("η_H at 800 N·m: {text}; spread {spread:.4} (criterion ≤ 0.02)"),
            held: Some(spread <= 0.02),
        },
    }
}

/// True if the values strictly decrease.
fn decreasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] < w[0])
}

/// 4. η_H falls with w_0 and with U.
fn c4(figs: &[FigureRows]) -> Conclusion {
    let s = "The efficiency of the cam wave generator decreases as the initial deformation w_0 and the gear ratio grow.";
    let at800 = |f: &FigureRows, key: &str| -> Option<Vec<(String, f64)>> {
        let mut out = Vec::new();
        for r in f.rows {
            if f.num(r, TORQUE_KEY) == Some(800.0) {
                out.push((f.key(r, key)?, r.result.as_ref().ok()?.eta_generator));
            }
        }
        Some(out)
    };
    let (Some(f5), Some(f6)) = (find(figs, "fig5"), find(figs, "fig6")) else {
        return not_evaluated(4, s, "figures 5 and 6 missing");
    };
    let (Some(w), Some(u)) = (
        at800(f5, "cam.deformation_ratio"),
        at800(f6, super::PRESET_KEY),
    ) else {
        return not_evaluated(4, s, "a point of figure 5 or 6 at 800 N·m failed");
    };
    let wv: Vec<f64> = w.iter().map(|x| x.1).collect();
    let uv: Vec<f64> = u.iter().map(|x| x.1).collect();
    let (ok_w, ok_u) = (decreasing(&wv), decreasing(&uv));
    let gain = match (uv.first(), uv.last()) {
        (Some(a), Some(b)) if *b > 0.0 => 100.0 * (a / b - 1.0),
        _ => f64::NAN,
    };
    let list = |v: &[(String, f64)]| {
        v.iter()
            .map(|(k, x)| format!("{}: {x:.3}", k.trim_matches('"')))
            .collect::<Vec<_>>()
            .join(", ")
    };
    Conclusion {
        number: 4,
        statement: s,
        evidence: format!(
            "η_H at 800 N·m against w_0/m: {} ({}); against U: {} ({}; U = 69 over U = 129: {gain:+.1} %, paper ≈ +11 %) (criterion: strictly decreasing in both)",
            list(&w),
            if ok_w { "decreasing" } else { "not decreasing" },
            list(&u),
            if ok_u { "decreasing" } else { "not decreasing" },
        ),
        held: Some(ok_w && ok_u),
    }
}

/// (w_0/m, η_mesh at 800, η_mesh at 1400) of figure 7.
fn fig7(figs: &[FigureRows]) -> Option<Vec<(f64, f64, f64)>> {
    let f = find(figs, "fig7")?;
    let a = f.curve(
        "cam.deformation_ratio",
        Metric::EtaMesh,
        &[(TORQUE_KEY, "800.0")],
    )?;
    let b = f.curve(
        "cam.deformation_ratio",
        Metric::EtaMesh,
        &[(TORQUE_KEY, "1400.0")],
    )?;
    Some(a.iter().zip(&b).map(|(x, y)| (x.0, x.1, y.1)).collect())
}

/// 5. More load raises η_mesh above w_0/m ≈ 1.025 and lowers it below.
fn c5(figs: &[FigureRows]) -> Conclusion {
    let s = "The mesh efficiency grows with load for w_0/m > 1.025 and falls with load for w_0/m < 1.025.";
    let Some(t) = fig7(figs) else {
        return not_evaluated(5, s, "a point of figure 7 failed");
    };
    let ok = t
        .iter()
        .filter(|(w, _, _)| (*w - 1.025).abs() > 1e-9)
        .all(|(w, a, b)| if *w > 1.025 { b > a } else { b < a });
    let text = t
        .iter()
        .map(|(w, a, b)| format!("{w}: {a:.4} → {b:.4}"))
        .collect::<Vec<_>>()
        .join(", ");
    Conclusion {
        number: 5,
        statement: s,
        evidence: format!("η_mesh at 800 → 1400 N·m by w_0/m: {text} (criterion: higher at 1400 above 1.025, lower below)"),
        held: Some(ok),
    }
}

/// 6. Cam shape and η_mesh.
fn c6(figs: &[FigureRows]) -> Conclusion {
    let s = "The cam shape hardly affects the mesh efficiency.";
    match shape_spread(figs, Metric::EtaMesh) {
        None => not_evaluated(6, s, "figure 4 at 800 N·m did not solve"),
        Some((spread, text)) => Conclusion {
            number: 6,
            statement: s,
            evidence: format!("η_mesh at 800 N·m: {text}; spread {spread:.4} (criterion ≤ 0.01)"),
            held: Some(spread <= 0.01),
        },
    }
}

/// 7. η_mesh is largest at w_0 = (0.95 … 1.05) m.
fn c7(figs: &[FigureRows]) -> Conclusion {
    let s = "For this drive the mesh efficiency is largest at w_0 = (0.95 … 1.05) m.";
    let Some(t) = fig7(figs) else {
        return not_evaluated(7, s, "a point of figure 7 failed");
    };
    let argmax = |pick: &dyn Fn(&(f64, f64, f64)) -> f64| {
        t.iter().fold((f64::NAN, f64::NEG_INFINITY), |(w, m), p| {
            if pick(p) > m {
                (p.0, pick(p))
            } else {
                (w, m)
            }
        })
    };
    let (w8, m8) = argmax(&|p| p.1);
    let (w14, m14) = argmax(&|p| p.2);
    let inside = |w: f64| (0.95 - 1e-9..=1.05 + 1e-9).contains(&w);
    Conclusion {
        number: 7,
        statement: s,
        evidence: format!(
            "largest η_mesh at w_0/m = {w8} ({m8:.4}) for 800 N·m and {w14} ({m14:.4}) for 1400 N·m (paper: 1.025 and 1.05; criterion: both in 0.95 … 1.05)"
        ),
        held: Some(inside(w8) && inside(w14)),
    }
}

/// 8. η_mesh rises with X_g at constant interference.
fn c8(figs: &[FigureRows]) -> Conclusion {
    let s =
        "Raising the flexspline shift X_g at an unchanged interference raises the mesh efficiency.";
    let Some(f) = find(figs, "fig8") else {
        return not_evaluated(8, s, "figure 8 missing");
    };
    let Some(c) = f.curve("gears.shift_flexspline", Metric::EtaMesh, &[]) else {
        return not_evaluated(8, s, "a point of figure 8 failed");
    };
    let ok = c.windows(2).all(|w| w[1].1 > w[0].1);
    Conclusion {
        number: 8,
        statement: s,
        evidence: format!(
            "η_mesh against X_g: {} (criterion: strictly increasing)",
            fmt_curve(&c)
        ),
        held: Some(ok),
    }
}

#[cfg(test)]
mod tests {
    //! The criteria themselves, on synthetic results: each must say "held" for data
    //! shaped like the paper's finding and "not held" for data that contradict it.
    use super::super::figures::{paper_figures, Resolution};
    use super::super::Point;
    use super::*;
    use crate::efficiency::Efficiency;

    fn eff(torque: f64, eta_h: f64, eta_m: f64) -> Efficiency {
        Efficiency {
            torque,
            positions: Vec::new(),
            driving_torque: torque / 98.0,
            virtual_work_torque: torque / 98.0,
            bearing_loss: 0.0,
            mesh_loss: 0.0,
            eta_generator: eta_h,
            eta_mesh: eta_m,
            periods: (0.48, 0.03),
        }
    }

    /// Rows of a figure's grid with efficiencies from `f(point values)`.
    fn rows(fig: &Figure, f: &dyn Fn(&[String]) -> (f64, f64)) -> Vec<Row> {
        fig.study
            .points()
            .into_iter()
            .map(|p: Point| {
                let torque = fig
                    .study
                    .keys()
                    .iter()
                    .position(|k| *k == TORQUE_KEY)
                    .and_then(|i| p.values[i].parse().ok())
                    .unwrap_or(800.0);
                let (h, m) = f(&p.values);
                Row {
                    point: p,
                    shift_circular: 3.95,
                    interference: 0.191e-3,
                    result: Ok(eff(torque, h, m)),
                }
            })
            .collect()
    }

    /// Synthetic (η_H, η_mesh) of a figure's point.
    type Synthetic<'a> = &'a dyn Fn(&str, &[String]) -> (f64, f64);

    fn verdicts(f: Synthetic) -> Vec<Option<bool>> {
        let figs = paper_figures(Resolution::Study).unwrap();
        let all: Vec<Vec<Row>> = figs
            .iter()
            .map(|fig| rows(fig, &|v| f(fig.id, v)))
            .collect();
        let fr: Vec<FigureRows> = figs
            .iter()
            .zip(&all)
            .map(|(figure, rows)| FigureRows { figure, rows })
            .collect();
        evaluate(&fr).into_iter().map(|c| c.held).collect()
    }

    /// Efficiencies shaped like the paper's findings.
    fn paper_like(id: &str, v: &[String]) -> (f64, f64) {
        let num = |i: usize| v[i].trim_matches('"').parse::<f64>().unwrap_or(0.0);
        match id {
            // η_H(M): rises fast, peaks at 1200 N·m, dips a little.
            "fig2" | "fig3" | "fig4" => {
                let m = num(if id == "fig3" {
                    0
                } else if id == "fig4" {
                    2
                } else {
                    1
                });
                let h = 0.85 - 0.25 * (-m / 200.0).exp() - 3e-5 * (m - 1200.0).max(0.0);
                (h, 0.98)
            }
            // Falls with w_0.
            "fig5" => (0.9 - 0.1 * num(0), 0.98),
            // Falls with U.
            "fig6" => {
                let u = match v[0].as_str() {
                    "ratio-69" => 69.0,
                    "ratio-99" => 99.0,
                    _ => 129.0,
                };
                (0.95 - u / 1000.0, 0.98)
            }
            // η_mesh peaks near 1.0–1.05; more load helps above 1.025, hurts below.
            "fig7" => {
                let (m, w) = (num(0), num(1));
                let peak = if m > 1000.0 { 1.05 } else { 1.025 };
                (
                    0.8,
                    0.99 - (w - peak).powi(2) + 0.001 * (m / 1400.0) * (w - 1.025),
                )
            }
            // Rises with X_g.
            "fig8" => (0.8, 0.9 + 0.01 * num(1)),
            _ => (0.8, 0.98),
        }
    }

    #[test]
    fn paper_shaped_results_hold_every_conclusion() {
        let v = verdicts(&paper_like);
        assert_eq!(v, vec![Some(true); 8], "{v:?}");
    }

    #[test]
    fn contradicting_results_are_not_held() {
        // Flip each trend: η_H monotone in load, rising with w_0 and U; η_mesh falling
        // with X_g, its peak at the edge, and a large cam-shape effect.
        let v = verdicts(&|id, vals| {
            let (h, m) = paper_like(id, vals);
            let num = |i: usize| vals[i].trim_matches('"').parse::<f64>().unwrap_or(0.0);
            match id {
                "fig2" | "fig3" => (0.5 + 0.0002 * num(if id == "fig3" { 0 } else { 1 }), m),
                "fig4" => (
                    if vals[0] == "cos2" { h - 0.1 } else { h },
                    if vals[0] == "cos2" { 0.9 } else { 0.98 },
                ),
                "fig5" => (0.5 + 0.1 * num(0), m),
                "fig6" => (1.0 - h, m),
                "fig7" => (h, 0.9 + 0.05 * num(1) - 0.00001 * num(0) * (num(1) - 1.025)),
                "fig8" => (h, 1.0 - 0.01 * num(1)),
                _ => (h, m),
            }
        });
        // Conclusion 1 is about virtual work, untouched here.
        assert_eq!(v[0], Some(true));
        for (i, x) in v.iter().enumerate().skip(1) {
            assert_eq!(
                *x,
                Some(false),
                "conclusion {} held for contradicting data",
                i + 1
            );
        }
    }

    #[test]
    fn a_failed_point_leaves_its_conclusion_unevaluated() {
        let figs = paper_figures(Resolution::Study).unwrap();
        let mut all: Vec<Vec<Row>> = figs
            .iter()
            .map(|fig| rows(fig, &|v| paper_like(fig.id, v)))
            .collect();
        all[6][0].result = Err("did not converge".into());
        let fr: Vec<FigureRows> = figs
            .iter()
            .zip(&all)
            .map(|(figure, rows)| FigureRows { figure, rows })
            .collect();
        let c = evaluate(&fr);
        assert_eq!(c[7].held, None, "{}", c[7].evidence);
        assert_eq!(c[0].held, Some(false), "a failed point fails conclusion 1");
    }
}
