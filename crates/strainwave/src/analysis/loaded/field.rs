//! The flexspline's displacement field under the bore and tooth loads of a loaded
//! state: the per-harmonic responses summed once per face station, then evaluated at
//! any angle (docs/model.md §3, the Fourier series of the shell).

use std::sync::{Mutex, PoisonError};

use rayon::prelude::*;
use rustc_hash::FxHashMap as HashMap;

use super::LoadedModel;
use crate::flexspline::response::Response;
use crate::flexspline::revolution::RevolutionDeflection;
pub(super) use crate::flexspline::series::StationSums;
use crate::flexspline::series::{
    accumulate, add_harmonic_slope, add_harmonic_sums, mid_surface, FlexsplineField, HarmonicSums,
    HarmonicTrig, StationMemo,
};
use crate::mesh::field::{DisplacementField, MidSurface};
use crate::mesh::gap::{Flank, GapSearch};

/// A displacement field that remembers the points it was asked for: within one
/// linearisation round the same tooth sections are evaluated many times (both flanks,
/// the finite differences, the quadrature of neighbouring hats), and the field checked
/// after a solve is the reference of the next round. It also remembers the contact
/// gap searches and gap linearisations of tooth sections in it (the hats of
/// neighbouring face nodes share their quadrature points, and the next round
/// linearises where the check of the last solve searched: its probe reuses the
/// search); those depend on the mesh setup as
/// well, which is the same wherever one field is used (the setup follows from the
/// field's rim windup). The slopes along φ are remembered like the displacements
/// (the two flanks of a tooth section linearise with the same one).
///
/// Threads may share it: each memo is a lock held only to look up or insert, and
/// each value is a function of its key alone, so a value two threads compute at once
/// is the same either way.
pub(super) struct Cached<'a> {
    inner: LoadedField<'a>,
    memo: Memo<(u64, u64), MidSurface>,
    slopes: Memo<(u64, u64), MidSurface>,
    searches: Memo<Section, GapSearch<'a>>,
    points: Memo<Section, [f64; 5]>,
}

/// A memo that threads share.
type Memo<K, V> = Mutex<HashMap<K, V>>;

/// The value of `memo` at `key`, or `compute`d and kept.
fn remembered<K: std::hash::Hash + Eq, V: Copy>(
    memo: &Memo<K, V>,
    key: K,
    compute: impl FnOnce() -> V,
) -> V {
    let lock = || memo.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some(&v) = lock().get(&key) {
        return v;
    }
    let v = compute();
    lock().insert(key, v);
    v
}

/// A tooth section: tooth, flank and the bits of the face station z.
type Section = (usize, Flank, u64);

impl<'a> Cached<'a> {
    pub(super) fn new(inner: LoadedField<'a>) -> Self {
        Cached {
            inner,
            memo: Default::default(),
            slopes: Default::default(),
            searches: Default::default(),
            points: Default::default(),
        }
    }

    /// The contact gap search of tooth `tooth`'s `flank` at station z, from the memo
    /// or `compute`.
    pub(super) fn search(
        &self,
        (tooth, flank, z): (usize, Flank, f64),
        compute: impl FnOnce() -> GapSearch<'a>,
    ) -> GapSearch<'a> {
        remembered(&self.searches, (tooth, flank, z.to_bits()), compute)
    }

    /// z/2 where the field has the half turn's period π: tooth k + z/2's gaps and
    /// their linearisations are tooth k's ([`LoadedField::half`]).
    pub(super) fn half(&self) -> Option<usize> {
        self.inner.half()
    }

    /// Computes the field's harmonic sums at `stations` (in parallel), so that no
    /// later evaluation there computes them on its own thread while others wait.
    pub(super) fn warm(self, stations: &[f64]) -> Self {
        stations.par_iter().for_each(|&z| {
            self.inner.sums(z);
        });
        self
    }

    /// The per-harmonic amplitude sums of the field at face station z (see
    /// [`LoadedField::sums`]).
    pub(super) fn station_sums(&self, z: f64) -> StationSums {
        self.inner.sums(z)
    }

    /// The gap linearisation [g, ∂g/∂w, ∂g/∂v, ∂g/∂γ, ∂g/∂θ] of a tooth section, from
    /// the memo or `compute`.
    pub(super) fn point(
        &self,
        (tooth, flank, z): (usize, Flank, f64),
        compute: impl FnOnce() -> [f64; 5],
    ) -> [f64; 5] {
        remembered(&self.points, (tooth, flank, z.to_bits()), compute)
    }
}

impl DisplacementField for Cached<'_> {
    fn slope(&self, phi: f64, z: f64) -> MidSurface {
        let key = (phi.to_bits(), z.to_bits());
        remembered(&self.slopes, key, || self.inner.slope(phi, z))
    }

    fn at(&self, phi: f64, z: f64) -> MidSurface {
        let key = (phi.to_bits(), z.to_bits());
        remembered(&self.memo, key, || self.inner.at(phi, z))
    }
}

/// The flexspline's displacement field under bore and tooth loads.
pub struct LoadedField<'a> {
    model: &'a LoadedModel,
    bore: FlexsplineField<'a>,
    /// Tooth load coefficients per harmonic, channel and face hat, already scaled by
    /// 1/(πR).
    teeth: Vec<Vec<Vec<(f64, f64)>>>,
    /// Per harmonic, when all its responses are shell-of-revolution deflections on one
    /// meridian: the cosine- and sine-family deflections of all loads summed, so that
    /// the field costs one evaluation per family and harmonic.
    combined: Vec<Option<[RevolutionDeflection; 2]>>,
    /// The harmonic sums at each face station asked for so far (keyed by the bits of
    /// z): a field is evaluated at a few stations (the face nodes and their hat
    /// quadrature) but at hundreds of angles, and the sums do not depend on the angle.
    stations: StationMemo,
    /// z/2 where the loads are carried onto themselves by the half turn (the field has
    /// period π, and tooth k + z/2's gaps are tooth k's; see
    /// [`LoadedModel::paired_loads`]).
    half: Option<usize>,
}

/// The [`LoadedField::combined`] deflections of bore and tooth loads (the harmonics in
/// parallel).
fn combine(
    model: &LoadedModel,
    bore: &FlexsplineField,
    teeth: &[Vec<Vec<(f64, f64)>>],
) -> Vec<Option<[RevolutionDeflection; 2]>> {
    let fs = &model.generator.flexspline;
    teeth
        .par_iter()
        .enumerate()
        .map(|(n, rows)| {
            let mut parts: Vec<((f64, f64), &RevolutionDeflection)> = Vec::new();
            for (l, &cs) in bore.coefficients()[n].iter().enumerate() {
                let Response::Revolution(unit) = fs.row_response(n, l) else {
                    return None;
                };
                parts.push((cs, unit));
            }
            for (row, resp) in rows.iter().zip(&model.face_responses[n]) {
                for (&cs, r) in row.iter().zip(resp) {
                    let Response::Revolution(d) = r else {
                        return None;
                    };
                    if cs != (0.0, 0.0) {
                        parts.push((cs, d));
                    }
                }
            }
            Some([
                RevolutionDeflection::combination(parts.iter().map(|((c, _), d)| (*c, *d))),
                RevolutionDeflection::combination(parts.iter().map(|((_, s), d)| (*s, *d))),
            ])
        })
        .collect()
}

impl<'a> LoadedField<'a> {
    /// The field of bore loads `bore` and tooth load coefficients `teeth` (per
    /// harmonic, channel and face hat, scaled by 1/(πR)).
    pub(super) fn new(
        model: &'a LoadedModel,
        bore: FlexsplineField<'a>,
        teeth: Vec<Vec<Vec<(f64, f64)>>>,
        half: Option<usize>,
    ) -> Self {
        LoadedField {
            combined: combine(model, &bore, &teeth),
            model,
            bore,
            teeth,
            stations: StationMemo::default(),
            half,
        }
    }

    /// z/2 where the field has the half turn's period π (see [`LoadedField::half`]).
    pub(super) fn half(&self) -> Option<usize> {
        self.half
    }

    /// The per-harmonic amplitude sums at face station z, from the memo or computed.
    fn sums(&self, z: f64) -> StationSums {
        self.stations.get(z, || self.sums_at(z).collect())
    }

    /// The per-harmonic amplitude sums ([`HarmonicSums`]) of bore and tooth loads at
    /// z, for each harmonic with a load.
    fn sums_at(&self, z: f64) -> impl Iterator<Item = (usize, HarmonicSums)> + '_ {
        let fs = &self.model.generator.flexspline;
        self.teeth.iter().enumerate().filter_map(move |(n, rows)| {
            if let Some([c, s]) = &self.combined[n] {
                let (a, b) = (c.at(z), s.at(z));
                let sums = [a.w, b.w, a.v, b.v, a.u, b.u];
                return (sums != [0.0; 6]).then_some((n, sums));
            }
            let mut sums = [0.0; 6];
            for (l, &bc) in self.bore.coefficients()[n].iter().enumerate() {
                if bc != (0.0, 0.0) {
                    accumulate(&mut sums, bc, fs.row_amplitudes(n, l, z));
                }
            }
            for (row, resp) in rows.iter().zip(&self.model.face_responses[n]) {
                for (&cs, r) in row.iter().zip(resp) {
                    if cs != (0.0, 0.0) {
                        accumulate(&mut sums, cs, r.amplitudes(n, z, fs.length, fs.radius));
                    }
                }
            }
            (sums != [0.0; 6]).then_some((n, sums))
        })
    }

    /// The Fourier series at (φ, z) from the station's harmonic sums, each harmonic
    /// added by `add` (its value or its slope along φ).
    fn series(
        &self,
        phi: f64,
        z: f64,
        add: impl Fn(&mut [f64; 4], usize, HarmonicSums, (f64, f64)),
    ) -> MidSurface {
        let mut acc = [0.0; 4];
        let mut trig = HarmonicTrig::new(phi);
        for &(n, sums) in self.sums(z).iter() {
            add(&mut acc, n, sums, trig.at(n));
        }
        mid_surface(acc, self.model.geometry.mid_radius)
    }
}

impl DisplacementField for LoadedField<'_> {
    /// Bore and tooth loads summed per harmonic, then one harmonic term each.
    fn at(&self, phi: f64, z: f64) -> MidSurface {
        self.series(phi, z, add_harmonic_sums)
    }

    /// In closed form, harmonic by harmonic.
    fn slope(&self, phi: f64, z: f64) -> MidSurface {
        self.series(phi, z, add_harmonic_slope)
    }
}
