//! The flexspline's displacement field as its Fourier series (docs/model.md §4): per
//! harmonic the amplitude sums of the loads at an axial station, then one harmonic term
//! each at any angle, with sin nφ and cos nφ by the angle-addition recurrence.

use std::sync::{Arc, Mutex, OnceLock, PoisonError};

use super::response::FlexsplineResponse;
use super::revolution::Amplitudes;
use crate::mesh::field::{DisplacementField, MidSurface};

/// The flexspline's displacement field under a given bore load.
#[derive(Debug, Clone)]
pub struct FlexsplineField<'a> {
    pub(crate) response: &'a FlexsplineResponse,
    /// (C_n, S_n) per harmonic and bore row, already divided by πR or 2πR.
    coefficients: Vec<Vec<(f64, f64)>>,
    /// The harmonic sums at each axial station asked for so far (keyed by the bits of
    /// z): the field is evaluated at a few stations but many angles (every tooth of
    /// the interference table), and the sums do not depend on the angle.
    stations: StationMemo,
}

/// The harmonics with a load at one axial station and their amplitude sums there.
pub type StationSums = Arc<[(usize, HarmonicSums)]>;

/// The [`StationSums`] of a field at each axial station asked for so far, keyed by the
/// bits of z, each computed once even where threads ask for it together (the others
/// wait for it).
#[derive(Debug, Default)]
pub struct StationMemo(Mutex<Vec<(u64, Arc<OnceLock<StationSums>>)>>);

impl StationMemo {
    /// The sums at z, from the memo or `compute`d.
    pub fn get(&self, z: f64, compute: impl FnOnce() -> StationSums) -> StationSums {
        let key = z.to_bits();
        let cell = {
            let mut memo = self.0.lock().unwrap_or_else(PoisonError::into_inner);
            match memo.iter().find(|(k, _)| *k == key) {
                Some((_, cell)) => Arc::clone(cell),
                None => {
                    let cell = Arc::new(OnceLock::new());
                    memo.push((key, Arc::clone(&cell)));
                    cell
                }
            }
        };
        Arc::clone(cell.get_or_init(compute))
    }
}

impl Clone for StationMemo {
    /// The same stations' cells, shared: a field's clone has the same loads, so a
    /// station either computes is the other's too.
    fn clone(&self) -> Self {
        let memo = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        StationMemo(Mutex::new(memo.clone()))
    }
}

impl<'a> FlexsplineField<'a> {
    /// The field of bore-row load coefficients `(C_n, S_n)`, [n][l], already divided
    /// by πR or 2πR ([`FlexsplineResponse::field`]).
    pub(super) fn new(
        response: &'a FlexsplineResponse,
        coefficients: Vec<Vec<(f64, f64)>>,
    ) -> Self {
        FlexsplineField {
            response,
            coefficients,
            stations: Default::default(),
        }
    }

    /// Load coefficients per harmonic and bore row.
    pub fn coefficients(&self) -> &[Vec<(f64, f64)>] {
        &self.coefficients
    }

    /// The per-harmonic amplitude sums of the bore loads at z, from the memo or
    /// computed.
    fn sums(&self, z: f64) -> StationSums {
        let fs = self.response;
        self.stations.get(z, || {
            self.coefficients
                .iter()
                .enumerate()
                .filter_map(|(n, row)| {
                    let mut sums = [0.0; 6];
                    for (l, &cs) in row.iter().enumerate() {
                        if cs != (0.0, 0.0) {
                            accumulate(&mut sums, cs, fs.row_amplitudes(n, l, z));
                        }
                    }
                    (sums != [0.0; 6]).then_some((n, sums))
                })
                .collect()
        })
    }
}

/// The amplitude sums of one harmonic, [Σ C W, Σ S W, Σ C V, Σ S V, Σ C U, Σ S U],
/// of loads with cosine-family coefficients C and sine-family coefficients S.
pub type HarmonicSums = [f64; 6];

/// Adds `coef` × a response's amplitudes to the sums of the cosine (`(c, 0)`) and sine
/// (`(0, s)`) families.
pub fn accumulate(sums: &mut HarmonicSums, (c, s): (f64, f64), a: Amplitudes) {
    sums[0] += c * a.w;
    sums[1] += s * a.w;
    sums[2] += c * a.v;
    sums[3] += s * a.v;
    sums[4] += c * a.u;
    sums[5] += s * a.u;
}

/// Accumulates harmonic n of the sums into (w, v, u, ∂w/∂φ): the cosine family
/// w = W cos nφ, v = V sin nφ, u = U cos nφ and the sine family (turned by π/(2n))
/// w = W sin nφ, v = −V cos nφ, u = U sin nφ; n = 0 has w and u. `(sn, cn)` is
/// (sin nφ, cos nφ), e.g. from [`HarmonicTrig`].
pub fn add_harmonic_sums(acc: &mut [f64; 4], n: usize, sums: HarmonicSums, (sn, cn): (f64, f64)) {
    let [cw, sw, cv, sv, cu, su] = sums;
    if n == 0 {
        acc[0] += cw;
        acc[2] += cu;
        return;
    }
    let nf = n as f64;
    acc[0] += cw * cn + sw * sn;
    acc[1] += cv * sn - sv * cn;
    acc[2] += cu * cn + su * sn;
    acc[3] += nf * (sw * cn - cw * sn);
}

/// ∂/∂φ of [`add_harmonic_sums`]: accumulates (∂w/∂φ, ∂v/∂φ, ∂u/∂φ, ∂²w/∂φ²), so that
/// [`mid_surface`] of the sums is the slope of the displacement (n = 0 adds nothing).
pub fn add_harmonic_slope(acc: &mut [f64; 4], n: usize, sums: HarmonicSums, (sn, cn): (f64, f64)) {
    if n == 0 {
        return;
    }
    let [cw, sw, cv, sv, cu, su] = sums;
    let nf = n as f64;
    acc[0] += nf * (sw * cn - cw * sn);
    acc[1] += nf * (cv * cn + sv * sn);
    acc[2] += nf * (su * cn - cu * sn);
    acc[3] -= nf * nf * (cw * cn + sw * sn);
}

/// (sin nφ, cos nφ) for increasing n at one angle φ, by the angle-addition recurrence
/// from (sin φ, cos φ): one `sin_cos` per angle instead of one per harmonic. Every 32
/// steps the pair is recomputed directly, so the rounding of the recurrence (about
/// n·ε) stays below 32 ε.
pub struct HarmonicTrig {
    phi: f64,
    step: (f64, f64),
    n: usize,
    value: (f64, f64),
}

impl HarmonicTrig {
    /// At angle φ (rad), starting from n = 0.
    pub fn new(phi: f64) -> Self {
        HarmonicTrig {
            phi,
            step: phi.sin_cos(),
            n: 0,
            value: (0.0, 1.0),
        }
    }

    /// (sin nφ, cos nφ); n must not decrease between calls.
    pub fn at(&mut self, n: usize) -> (f64, f64) {
        if n < self.n || n - self.n > 4 {
            self.n = n;
            self.value = (n as f64 * self.phi).sin_cos();
        }
        while self.n < n {
            self.n += 1;
            if self.n % 32 == 0 {
                self.value = (self.n as f64 * self.phi).sin_cos();
            } else {
                let ((s, c), (s1, c1)) = (self.value, self.step);
                self.value = (s * c1 + c * s1, c * c1 - s * s1);
            }
        }
        self.value
    }
}

/// The mid-surface displacement from accumulated (w, v, u, ∂w/∂φ): the rotation is
/// γ = (v − ∂w/∂φ)/R.
pub fn mid_surface(acc: [f64; 4], radius: f64) -> MidSurface {
    MidSurface {
        w: acc[0],
        v: acc[1],
        u: acc[2],
        rotation: (acc[1] - acc[3]) / radius,
    }
}

impl DisplacementField for FlexsplineField<'_> {
    fn at(&self, phi: f64, z: f64) -> MidSurface {
        let mut acc = [0.0; 4];
        let mut trig = HarmonicTrig::new(phi);
        for &(n, sums) in self.sums(z).iter() {
            add_harmonic_sums(&mut acc, n, sums, trig.at(n));
        }
        mid_surface(acc, self.response.radius)
    }
}

#[cfg(test)]
mod trig_tests {
    use super::HarmonicTrig;

    /// The angle-addition recurrence gives sin nφ and cos nφ to a few ulps for the
    /// harmonics the model uses, whether the harmonics are taken one by one or with gaps.
    #[test]
    fn harmonic_trig_is_sin_and_cos_of_n_phi() {
        for phi in [0.0, 0.3, -1.7, 2.9, 1e-3] {
            for stride in [1usize, 3, 7] {
                let mut t = HarmonicTrig::new(phi);
                for n in (0..=256).step_by(stride) {
                    let (s, c) = t.at(n);
                    let (se, ce) = (n as f64 * phi).sin_cos();
                    assert!(
                        (s - se).abs() < 1e-13 && (c - ce).abs() < 1e-13,
                        "n = {n}, φ = {phi}"
                    );
                }
            }
        }
    }
}
