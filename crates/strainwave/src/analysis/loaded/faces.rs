//! The face hats of the teeth and, per harmonic, the flexspline's responses to their
//! loads: the face influences, the bore rows' band responses on the hats, and the
//! tooth–tooth table built from them (docs/model.md §4–5), once per model.

use rayon::prelude::*;

use super::gaps::hat_quadrature;
use super::influence::ToothInfluence;
use super::LoadedModel;
use crate::analysis::generator::GeneratorModel;
use crate::drive::DriveSpec;
use crate::error::Result;
use crate::flexspline::hermite::AxialLoad;
use crate::flexspline::response::{FlexsplineResponse, Response};
use crate::flexspline::revolution::{Amplitudes, Channel};
use crate::geometry::DriveGeometry;

/// The displacement conjugate to channel c: W (normal) or V (circumferential).
fn conjugate(a: Amplitudes, c: usize) -> f64 {
    if c == 0 {
        a.w
    } else {
        a.v
    }
}

/// The flexspline's load channels, in the order of [`LoadedModel`]'s tables.
const CHANNELS: [Channel; 2] = [Channel::Normal, Channel::Circumferential];

/// What [`LoadedModel::face_responses`] builds: the model's fields of those names.
pub(super) struct FaceResponses {
    pub(super) nodes: Vec<f64>,
    pub(super) weights: Vec<f64>,
    /// The face nodes, then the hats' quadrature points not among them, each once.
    pub(super) stations: Vec<f64>,
    pub(super) channels: usize,
    pub(super) responses: Vec<Vec<Vec<Response>>>,
    pub(super) influence: Vec<Vec<Vec<f64>>>,
    /// B_n[c](l, m) ([`LoadedModel`]'s `band_weights` without κ_n): [n][c][l][m].
    pub(super) band: Vec<Vec<Vec<Vec<f64>>>>,
    pub(super) teeth: ToothInfluence,
}

/// The face hats along the width and the points of their quadrature.
struct FaceHats {
    /// The hats' peaks, m.
    nodes: Vec<f64>,
    /// ∫N_m dz of each hat, m.
    weights: Vec<f64>,
    /// The hats' quadrature points, each once (neighbouring hats share a face
    /// interval's), m.
    zs: Vec<f64>,
    /// Per hat its (point in `zs`, weight) pairs in quadrature order.
    points: Vec<Vec<(usize, f64)>>,
}

impl FaceHats {
    /// `numerics.face_hats` hats N_m(z) evenly spaced over the face width (at least
    /// two), with their quadrature points.
    fn new(drive: &DriveSpec) -> Self {
        let b = drive.flexspline.face_width_mm * 1e-3;
        let nz = drive.numerics.face_hats.max(2) as usize;
        let dz = b / (nz - 1) as f64;
        let nodes: Vec<f64> = (0..nz).map(|m| m as f64 * dz).collect();
        let weights: Vec<f64> = (0..nz)
            .map(|m| if m == 0 || m + 1 == nz { dz / 2.0 } else { dz })
            .collect();
        let mut zs: Vec<f64> = Vec::new();
        let points: Vec<Vec<(usize, f64)>> = (0..nz)
            .map(|m| {
                hat_quadrature(&nodes, m)
                    .into_iter()
                    .map(|(z, w)| {
                        let p = zs.iter().position(|q| q.to_bits() == z.to_bits());
                        (
                            p.unwrap_or_else(|| {
                                zs.push(z);
                                zs.len() - 1
                            }),
                            w,
                        )
                    })
                    .collect()
            })
            .collect();
        FaceHats {
            nodes,
            weights,
            zs,
            points,
        }
    }

    /// Number of hats.
    fn len(&self) -> usize {
        self.nodes.len()
    }

    /// The unit load on hat m: N_m(z)/∫N_m.
    fn load(&self, m: usize) -> AxialLoad {
        let nz = self.len();
        AxialLoad::Hat {
            left: self.nodes[m.saturating_sub(1)],
            peak: self.nodes[m],
            right: self.nodes[(m + 1).min(nz - 1)],
            intensity: 1.0 / self.weights[m],
        }
    }

    /// Hat-weighted mean over hat m of values at the points [`Self::zs`].
    fn mean(&self, m: usize, values: &[f64]) -> f64 {
        self.points[m]
            .iter()
            .map(|&(p, w)| w * values[p])
            .sum::<f64>()
            / self.weights[m]
    }

    /// Channel c's amplitude (W, V) of a response at each point.
    fn sampled(&self, amplitudes: &dyn Fn(f64) -> Amplitudes) -> [Vec<f64>; 2] {
        let a: Vec<Amplitudes> = self.zs.iter().map(|&z| amplitudes(z)).collect();
        [0, 1].map(|c| a.iter().map(|&x| conjugate(x, c)).collect())
    }

    /// The face stations: the hats' peaks, then the quadrature points not among them,
    /// each once.
    fn stations(&self) -> Vec<f64> {
        let mut stations = self.nodes.clone();
        for &z in &self.zs {
            if !stations.iter().any(|x| x.to_bits() == z.to_bits()) {
                stations.push(z);
            }
        }
        stations
    }
}

/// Harmonic n's responses to the unit hat loads on each channel, the face influence
/// and the bore rows' band responses on the hats.
type PerHarmonic = (Vec<Vec<Response>>, Vec<Vec<f64>>, Vec<Vec<Vec<f64>>>);

/// Harmonic n's part of [`LoadedModel::face_responses`] from its `solved` responses to
/// the unit hat loads (channel by channel, hat by hat): the influence of the hats'
/// loads on their hat-weighted mean displacements as one matrix over (channel, hat),
/// symmetrised (Maxwell–Betti holds to the quadrature's rounding), and the bore rows'
/// unit responses' hat-weighted means (docs/model.md §4, "Flexspline"; §5, "Unknowns
/// and the Galerkin system"). A harmonic that the flexspline's parity leaves out
/// answers nothing.
fn harmonic_on_face(
    fs: &FlexsplineResponse,
    hats: &FaceHats,
    channels: usize,
    (n, solved): (usize, Vec<Response>),
) -> Result<PerHarmonic> {
    let nz = hats.len();
    let radius = fs.radius;
    let mut solved = solved.into_iter();
    let resp: Vec<Vec<Response>> = (0..channels)
        .map(|_| solved.by_ref().take(nz).collect())
        .collect();
    if !fs.parity().keeps(n) {
        let g = vec![vec![0.0; nz * nz]; channels * channels];
        let band = vec![vec![vec![0.0; nz]; fs.rows.len()]; channels];
        return Ok((resp, g, band));
    }
    let size = channels * nz;
    let mut x = vec![0.0; size * size];
    for (b, rb) in resp.iter().enumerate() {
        for (mp, r) in rb.iter().enumerate() {
            let values = hats.sampled(&|z| r.amplitudes(n, z, fs.length, radius));
            for (a, v) in values.iter().enumerate().take(channels) {
                for m in 0..nz {
                    x[(a * nz + m) * size + b * nz + mp] = hats.mean(m, v);
                }
            }
        }
    }
    for i in 0..size {
        for j in i + 1..size {
            let avg = 0.5 * (x[i * size + j] + x[j * size + i]);
            x[i * size + j] = avg;
            x[j * size + i] = avg;
        }
    }
    let g: Vec<Vec<f64>> = (0..channels * channels)
        .map(|ab| {
            let (a, b) = (ab / channels, ab % channels);
            (0..nz * nz)
                .map(|mm| x[(a * nz + mm / nz) * size + b * nz + mm % nz])
                .collect()
        })
        .collect();
    let rows: Vec<[Vec<f64>; 2]> = (0..fs.rows.len())
        .map(|l| hats.sampled(&|z| fs.row_amplitudes(n, l, z)))
        .collect();
    let band = (0..channels)
        .map(|c| {
            rows.iter()
                .map(|values| (0..nz).map(|m| hats.mean(m, &values[c])).collect())
                .collect()
        })
        .collect();
    Ok((resp, g, band))
}

impl LoadedModel {
    /// The face hats and, per harmonic, the responses to their loads, their influences
    /// on one another and the bore rows' on them, and the tooth influence built from
    /// those ([`LoadedModel`]'s fields of the same names; docs/model.md §4,
    /// "Flexspline" and "Teeth").
    pub(super) fn face_responses(
        drive: &DriveSpec,
        geometry: &DriveGeometry,
        generator: &GeneratorModel,
    ) -> Result<FaceResponses> {
        let hats = FaceHats::new(drive);
        let nz = hats.len();
        let fs = &generator.flexspline;
        let harmonics = generator.harmonics();
        let channels = if fs.folds_tangential() { 1 } else { 2 };
        // Each harmonic's face responses (solved together, the load vectors shared
        // where they can be), then its influences and band responses on the face hats,
        // computed in parallel (rayon), in order.
        let loads_on: Vec<AxialLoad> = (0..nz).map(|m| hats.load(m)).collect();
        let loads: Vec<(&AxialLoad, Channel)> = CHANNELS[..channels]
            .iter()
            .flat_map(|&c| loads_on.iter().map(move |h| (h, c)))
            .collect();
        let solved_all: Vec<(usize, Vec<Response>)> = fs
            .solve_channels_all(&loads)?
            .into_iter()
            .enumerate()
            .collect();
        let all: Vec<PerHarmonic> = solved_all
            .into_par_iter()
            .map(|solved| harmonic_on_face(fs, &hats, channels, solved))
            .collect::<Result<_>>()?;
        let mut responses = Vec::with_capacity(harmonics + 1);
        let mut influence = Vec::with_capacity(harmonics + 1);
        let mut band = Vec::with_capacity(harmonics + 1);
        for (resp, g, on_face) in all {
            responses.push(resp);
            influence.push(g);
            band.push(on_face);
        }
        let teeth = ToothInfluence::new(geometry, nz, channels, &influence, fs.parity());
        let stations = hats.stations();
        Ok(FaceResponses {
            nodes: hats.nodes,
            weights: hats.weights,
            stations,
            channels,
            responses,
            influence,
            band,
            teeth,
        })
    }
}
