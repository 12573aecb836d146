//! Cam shapes (docs/model.md §2 "Cam"): the radial deformation of the flexspline that the
//! wave generator imposes, as a Fourier series in the angle φ from the major axis.
//!
//! Every shape is reduced to the same form, a dimensionless profile f(φ) with
//! f = Σ_{n≥2} (a_n cos nφ + b_n sin nφ) and max f = 1, so that w(φ) = w_0 f(φ).
//! Harmonics 0 and 1 are removed: an inextensible ring cannot change its mean
//! radius (n = 0), and n = 1 is a rigid shift of the section.

use std::f64::consts::{PI, TAU};

use rayon::prelude::*;

use crate::drive::{Cam, CamShape, DriveSpec};
use crate::error::{Error, Result};
use crate::geometry::check::{circular_tip_key, mm};
use crate::geometry::DriveGeometry;
use crate::ring;

/// A normalised cam profile f(φ), max f = 1, as Fourier coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct CamProfile {
    /// a_n, n = 0..=N (a_0 = a_1 = 0).
    pub cos: Vec<f64>,
    /// b_n, n = 0..=N (b_0 = b_1 = 0).
    pub sin: Vec<f64>,
}

/// Samples used to find the maximum of a profile and to transform sampled shapes.
const SAMPLES: usize = 4096;

impl CamProfile {
    /// Builds the normalised profile of a cam.
    ///
    /// `reference_radius` (metres) and `w0` (metres) are needed only by the ellipse,
    /// whose shape depends on w_0/r; `harmonics` is N.
    pub fn new(cam: &Cam, reference_radius: f64, w0: f64, harmonics: usize) -> Result<Self> {
        let n = harmonics.max(2);
        let mut cos = vec![0.0; n + 1];
        let mut sin = vec![0.0; n + 1];
        match cam.shape {
            CamShape::FourForce => {
                let beta = cam.beta_deg.to_radians();
                for (k, c) in cos.iter_mut().enumerate() {
                    *c = ring::four_force_coefficient(k, beta);
                }
            }
            CamShape::Cos2 => cos[2] = 1.0,
            CamShape::Ellipse => {
                let (a, b) = (reference_radius + w0, reference_radius - w0);
                let f = |phi: f64| {
                    let r = a * b / ((b * phi.cos()).powi(2) + (a * phi.sin()).powi(2)).sqrt();
                    (r - reference_radius) / w0
                };
                transform(&f, &mut cos, &mut sin);
            }
            CamShape::Fourier => {
                if cam.fourier.is_empty() {
                    return Err(Error::invalid(
                        "cam.fourier",
                        "[]",
                        "cam.shape = \"fourier\" needs at least one term",
                    ));
                }
                for (i, t) in cam.fourier.iter().enumerate() {
                    let key = format!("cam.fourier[{i}].n");
                    if t.n < 2 {
                        return Err(Error::invalid(&key, t.n, "harmonics 0 and 1 are not deformations of an inextensible ring; use n ≥ 2"));
                    }
                    if t.n as usize > n {
                        return Err(Error::invalid(
                            &key,
                            t.n,
                            format!("above numerics.harmonics = {n}"),
                        ));
                    }
                    if !t.cos.is_finite() || !t.sin.is_finite() {
                        return Err(Error::invalid(
                            &format!("cam.fourier[{i}]"),
                            format!("{{ cos = {}, sin = {} }}", t.cos, t.sin),
                            "coefficients must be finite",
                        ));
                    }
                    cos[t.n as usize] += t.cos;
                    sin[t.n as usize] += t.sin;
                }
            }
            CamShape::Table => {
                let table = table_points(cam)?;
                let f = |phi: f64| interpolate(&table, phi);
                transform(&f, &mut cos, &mut sin);
            }
        }
        for c in [&mut cos, &mut sin] {
            c[0] = 0.0;
            c[1] = 0.0;
        }
        let mut p = CamProfile { cos, sin };
        let max = p.max_value();
        if !(max.is_finite() && max > 1e-12) {
            let key = match cam.shape {
                CamShape::Fourier => "cam.fourier",
                CamShape::Table => "cam.table",
                _ => "cam.shape",
            };
            return Err(Error::invalid(
                key,
                format!("{:?}", cam.shape),
                "the shape has no outward deformation once harmonics 0 and 1 are removed",
            ));
        }
        for c in p.cos.iter_mut().chain(p.sin.iter_mut()) {
            *c /= max;
        }
        Ok(p)
    }

    /// Highest harmonic N.
    pub fn harmonics(&self) -> usize {
        self.cos.len() - 1
    }

    /// f(φ).
    pub fn value(&self, phi: f64) -> f64 {
        self.terms(phi).map(|(_, a, b, c, s)| a * c + b * s).sum()
    }

    /// [`Self::values`] with the angles in chunks on the rayon pool, in order (the
    /// same values).
    pub(crate) fn values_parallel(&self, phis: &[f64]) -> Vec<f64> {
        phis.par_chunks(512)
            .flat_map_iter(|chunk| self.values(chunk))
            .collect()
    }

    /// f at each angle of `phis`: eight angles at a time, each by the same operations
    /// as [`Self::value`] (so the same bits), side by side so that they vectorise.
    pub fn values(&self, phis: &[f64]) -> Vec<f64> {
        const LANES: usize = 8;
        let mut out = Vec::with_capacity(phis.len());
        for chunk in phis.chunks(LANES) {
            let (mut s1, mut c1) = ([0.0; LANES], [0.0; LANES]);
            for (k, phi) in chunk.iter().enumerate() {
                (s1[k], c1[k]) = phi.sin_cos();
            }
            let mut c: [f64; LANES] = std::array::from_fn(|k| c1[k] * c1[k] - s1[k] * s1[k]);
            let mut s: [f64; LANES] = std::array::from_fn(|k| 2.0 * s1[k] * c1[k]);
            let mut sum = [-0.0; LANES];
            for (a, b) in self.cos.iter().zip(&self.sin).skip(2) {
                for k in 0..LANES {
                    sum[k] += a * c[k] + b * s[k];
                    (c[k], s[k]) = (c[k] * c1[k] - s[k] * s1[k], s[k] * c1[k] + c[k] * s1[k]);
                }
            }
            out.extend_from_slice(&sum[..chunk.len()]);
        }
        out
    }

    /// df/dφ.
    pub fn derivative(&self, phi: f64) -> f64 {
        self.terms(phi)
            .map(|(n, a, b, c, s)| n * (b * c - a * s))
            .sum()
    }

    /// g(φ) = −∫ f dφ with zero mean: the tangential displacement of an inextensible
    /// ring per unit w_0 (ε_φ = (v' + w)/r = 0 ⇒ v' = −w).
    pub fn tangential(&self, phi: f64) -> f64 {
        self.terms(phi)
            .map(|(n, a, b, c, s)| (b * c - a * s) / n)
            .sum()
    }

    /// (n, a_n, b_n, cos nφ, sin nφ) for n ≥ 2, the sines and cosines by the
    /// rotation recurrence (one `sin_cos` per evaluation instead of one per term).
    fn terms(&self, phi: f64) -> impl Iterator<Item = (f64, f64, f64, f64, f64)> + '_ {
        let (s1, c1) = phi.sin_cos();
        let (s2, c2) = (2.0 * s1 * c1, c1 * c1 - s1 * s1);
        (2..self.cos.len()).scan((c2, s2), move |cs, n| {
            let (c, s) = *cs;
            *cs = (c * c1 - s * s1, s * c1 + c * s1);
            Some((n as f64, self.cos[n], self.sin[n], c, s))
        })
    }

    /// max f over one turn (sampled, then refined by a parabola through the best
    /// sample and its neighbours).
    pub(crate) fn max_value(&self) -> f64 {
        let h = TAU / SAMPLES as f64;
        let phis: Vec<f64> = (0..SAMPLES).map(|i| i as f64 * h).collect();
        let (mut best_i, mut best) = (0usize, f64::NEG_INFINITY);
        for (i, v) in self.values_parallel(&phis).into_iter().enumerate() {
            if v > best {
                best = v;
                best_i = i;
            }
        }
        let x = best_i as f64 * h;
        let (l, c, r) = (self.value(x - h), best, self.value(x + h));
        let denom = l - 2.0 * c + r;
        if denom < 0.0 {
            let t = 0.5 * (l - r) / denom;
            best.max(self.value(x + t * h))
        } else {
            best
        }
    }
}

/// The checks of a drive that need its cam profile (docs/model.md §2 "Bad input", "Cam").
impl CamProfile {
    /// [`CamProfile::new`] of a drive whose geometry is valid
    /// ([`DriveGeometry::checked`]), refused where the wave cannot work: terms given for
    /// a shape the cam does not have are checked all the same, so that a drive never
    /// carries a NaN (they serve when cam.shape is changed); the flexspline's tips must
    /// clear the circular spline's near the minor axis; the bearing's clearance must be
    /// below w_0 and w_0 below a tenth of the bore radius.
    pub fn checked(drive: &DriveSpec, geometry: &DriveGeometry) -> Result<Self> {
        let w0 = drive.w0_m();
        let harmonics = drive.numerics.harmonics as usize;
        let profile = CamProfile::new(&drive.cam, geometry.mid_radius, w0, harmonics)?;
        for (shape, given) in [
            (CamShape::Fourier, !drive.cam.fourier.is_empty()),
            (CamShape::Table, !drive.cam.table.is_empty()),
        ] {
            if given && drive.cam.shape != shape {
                let cam = Cam {
                    shape,
                    ..drive.cam.clone()
                };
                CamProfile::new(&cam, geometry.mid_radius, w0, harmonics)?;
            }
        }
        let (fs, cs) = (&geometry.flexspline, &geometry.circular);
        let (cs_tip_key, cs_tip_value) = circular_tip_key(drive);
        let w_min = w0 * profile.minimum();
        let fs_tip_minor = fs.tip_radius + w_min;
        if fs_tip_minor >= cs.tip_radius {
            return Err(Error::invalid(cs_tip_key, cs_tip_value, format!(
                "the flexspline tips strike the circular spline's tips near the minor axis: there the flexspline tip circle reaches {} (w = {}), beyond the circular spline's tip circle {}; raise gears.tip_diameter_circular_mm or lower gears.tip_diameter_flexspline_mm",
                mm(fs_tip_minor), mm(w_min), mm(cs.tip_radius))));
        }
        let clearance = drive.bearing.radial_clearance_mm * 1e-3;
        if clearance >= w0 {
            return Err(Error::invalid(
                "bearing.radial_clearance_mm",
                drive.bearing.radial_clearance_mm,
                format!(
                    "not below w_0 = {} (cam.deformation_ratio × m): the clearance would swallow the wave and no ball would carry load",
                    mm(w0)
                ),
            ));
        }
        if w0 >= geometry.bore_radius * 0.1 {
            return Err(Error::invalid(
                "cam.deformation_ratio",
                drive.cam.deformation_ratio,
                "w0 is above a tenth of the bore radius: far outside a thin-shell model",
            ));
        }
        Ok(profile)
    }

    /// Smallest value of the profile over a turn (sampled at 0.1°).
    fn minimum(&self) -> f64 {
        let phis: Vec<f64> = (0..3600)
            .map(|i| f64::from(i).to_radians() / 10.0)
            .collect();
        self.values_parallel(&phis)
            .into_iter()
            .fold(f64::INFINITY, f64::min)
    }
}

/// Fourier coefficients of a sampled periodic function (trapezoid rule, exact for
/// trigonometric polynomials of degree below SAMPLES/2).
fn transform(f: &dyn Fn(f64) -> f64, cos: &mut [f64], sin: &mut [f64]) {
    let h = TAU / SAMPLES as f64;
    let values: Vec<f64> = (0..SAMPLES).map(|i| f(i as f64 * h)).collect();
    for n in 0..cos.len() {
        let (mut a, mut b) = (0.0, 0.0);
        for (i, v) in values.iter().enumerate() {
            let (s, c) = (n as f64 * i as f64 * h).sin_cos();
            a += v * c;
            b += v * s;
        }
        let scale = if n == 0 { 1.0 } else { 2.0 } / SAMPLES as f64;
        cos[n] = a * scale;
        sin[n] = b * scale;
    }
}

/// Checked table points as (angle rad, value), and the period (π or 2π).
fn table_points(cam: &Cam) -> Result<(Vec<(f64, f64)>, f64)> {
    let t = &cam.table;
    if t.len() < 3 {
        return Err(Error::invalid(
            "cam.table",
            format!("{} points", t.len()),
            "cam.shape = \"table\" needs at least 3 points",
        ));
    }
    let mut prev = f64::NEG_INFINITY;
    for (i, p) in t.iter().enumerate() {
        if !p.angle_deg.is_finite() || !(0.0..360.0).contains(&p.angle_deg) {
            return Err(Error::invalid(
                &format!("cam.table[{i}].angle_deg"),
                p.angle_deg,
                "angles must lie in [0, 360)",
            ));
        }
        if p.angle_deg <= prev {
            return Err(Error::invalid(
                &format!("cam.table[{i}].angle_deg"),
                p.angle_deg,
                "angles must increase",
            ));
        }
        if !p.radial.is_finite() {
            return Err(Error::invalid(
                &format!("cam.table[{i}].radial"),
                p.radial,
                "must be finite",
            ));
        }
        prev = p.angle_deg;
    }
    let period = if prev < 180.0 { PI } else { TAU };
    Ok((
        t.iter()
            .map(|p| (p.angle_deg.to_radians(), p.radial))
            .collect(),
        period,
    ))
}

/// Periodic linear interpolation in a table.
fn interpolate((points, period): &(Vec<(f64, f64)>, f64), phi: f64) -> f64 {
    let x = phi.rem_euclid(*period);
    let n = points.len();
    for i in 0..n {
        let (x0, y0) = points[i];
        let (x1, y1) = if i + 1 < n {
            points[i + 1]
        } else {
            (points[0].0 + period, points[0].1)
        };
        let xs = if x < x0 { x + period } else { x };
        if xs >= x0 && xs <= x1 {
            return y0 + (y1 - y0) * (xs - x0) / (x1 - x0);
        }
    }
    points[0].1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drive::{FourierTerm, TablePoint};

    fn cam(shape: CamShape) -> Cam {
        Cam {
            shape,
            ..Cam::default()
        }
    }

    #[test]
    fn cos2_is_exact() {
        let p = CamProfile::new(&cam(CamShape::Cos2), 0.08, 0.7e-3, 32).unwrap();
        for t in [0.0, 0.3, 1.0, 2.0] {
            assert!((p.value(t) - (2.0 * t).cos()).abs() < 1e-12);
            assert!((p.tangential(t) + (2.0 * t).sin() / 2.0).abs() < 1e-12);
            assert!((p.derivative(t) + 2.0 * (2.0 * t).sin()).abs() < 1e-12);
        }
    }

    #[test]
    fn four_force_profile_is_the_closed_form_scaled_to_one() {
        let beta = 30f64.to_radians();
        let p = CamProfile::new(&cam(CamShape::FourForce), 0.08, 0.7e-3, 256).unwrap();
        let scale = ring::four_force_deflection(0.0, beta);
        for i in 0..12 {
            let t = i as f64 * 0.26;
            let want = ring::four_force_deflection(t, beta) / scale;
            assert!(
                (p.value(t) - want).abs() < 1e-6,
                "{t}: {} {want}",
                p.value(t)
            );
        }
        assert!((p.max_value() - 1.0).abs() < 1e-9);
    }

    /// The eight-lane evaluation gives `value`'s bits, also for a last chunk of fewer
    /// than eight angles.
    #[test]
    fn values_side_by_side_are_each_value() {
        for shape in [CamShape::FourForce, CamShape::Ellipse, CamShape::Cos2] {
            let p = CamProfile::new(&cam(shape), 0.08, 0.7e-3, 128).unwrap();
            let phis: Vec<f64> = (0..29).map(|i| -1.0 + 0.37 * i as f64).collect();
            for (v, phi) in p.values(&phis).iter().zip(&phis) {
                assert_eq!(v.to_bits(), p.value(*phi).to_bits(), "{shape:?} at {phi}");
            }
        }
    }

    #[test]
    fn table_of_cos2_reproduces_cos2() {
        let table = (0..180)
            .map(|i| TablePoint {
                angle_deg: i as f64,
                radial: (2.0 * f64::to_radians(i as f64)).cos(),
            })
            .collect();
        let c = Cam {
            shape: CamShape::Table,
            table,
            ..Cam::default()
        };
        let p = CamProfile::new(&c, 0.08, 0.7e-3, 64).unwrap();
        assert!((p.cos[2] - 1.0).abs() < 1e-3);
        assert!(p.cos[4].abs() < 1e-3);
    }

    #[test]
    fn ellipse_is_close_to_cos2_for_small_deformation() {
        let p = CamProfile::new(&cam(CamShape::Ellipse), 0.08, 0.7e-3, 64).unwrap();
        assert!((p.cos[2] - 1.0).abs() < 0.02, "{}", p.cos[2]);
        assert!((p.value(0.0) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn fourier_rejects_rigid_harmonics() {
        let c = Cam {
            shape: CamShape::Fourier,
            fourier: vec![FourierTerm {
                n: 1,
                cos: 1.0,
                sin: 0.0,
            }],
            ..Cam::default()
        };
        let e = CamProfile::new(&c, 0.08, 0.7e-3, 64).unwrap_err();
        assert_eq!(e.key(), Some("cam.fourier[0].n"));
    }

    #[test]
    fn tangential_is_minus_the_integral() {
        let p = CamProfile::new(&cam(CamShape::FourForce), 0.08, 0.7e-3, 128).unwrap();
        let h = 1e-5;
        for t in [0.1, 0.9, 2.5] {
            let dv = (p.tangential(t + h) - p.tangential(t - h)) / (2.0 * h);
            assert!((dv + p.value(t)).abs() < 1e-6);
        }
    }
}
