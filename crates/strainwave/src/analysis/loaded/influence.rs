//! The tooth–tooth influence of the flexspline on the lattice of its teeth (docs/model.md
//! §4–5): the node–node block of the contact compliance, built once per model.
//!
//! The shell is one of revolution, so the work of the harmonic loads of one tooth
//! force on the response to another's depends on the angle between the two teeth
//! only: each harmonic load is α e(φ) + β e⊥(φ) with e = (cos nφ, sin nφ),
//! e⊥ = (sin nφ, −cos nφ) and α, β independent of φ ([`harmonic_loads`]), and
//! e(φ_a)·e(φ_b) = e⊥(φ_a)·e⊥(φ_b) = cos n(φ_a − φ_b), e⊥(φ_a)·e(φ_b) = −e(φ_a)·e⊥(φ_b)
//! = sin n(φ_a − φ_b). The teeth of one state sit d pitches apart, so the
//! compliance of every pair of nodes is ∇g_a · K_d(m_a, m_b) ∇g_b with z · n_z² small
//! matrices K, whatever the load, the generator angle or the windup.

use faer::Mat;
use rayon::prelude::*;

use super::{harmonic_loads, kappa};
use crate::flexspline::parity::Parity;
use crate::geometry::DriveGeometry;

/// The node–node influence matrices K_d(m_a, m_b), for d = 0 … z − 1 pitches between
/// the teeth and each ordered pair of face hats.
///
/// A model of the even harmonics ([`Parity::Even`], an even z) has K_{d + z/2} = K_d:
/// cos n(φ + π) = cos nφ for even n. Its table then holds d = 0 … z/2 − 1, from the
/// even harmonics alone, a quarter of the product.
#[derive(Debug, Clone)]
pub(super) struct ToothInfluence {
    /// Column m_a · n_z + m_b; rows d · 9 + 3i + j hold K_d(m_a, m_b)_ij.
    table: Mat<f64>,
    /// Face hats n_z.
    hats: usize,
    /// The period of K_d in d: z, or z/2 for the even harmonics.
    period: usize,
}

impl ToothInfluence {
    /// K_d(m_a, m_b)_ij = Σ_n κ_n Σ_{c,c'} G_n[c,c'](m_a, m_b) (q^c_n(d·2π/z; e_i) ·
    /// q^{c'}_n(0; e_j)), with q^c_n(φ; f) the (cosine, sine) harmonic loads of channel
    /// c of a unit generalised force f = e_i at angle φ ([`harmonic_loads`]), G_n the
    /// face influence and κ_n = 1/(πR) (2πR at n = 0), as in
    /// [`super::LoadedModel::node_node_compliance`]. Summed as one matrix product over
    /// the stacked index (n, c, c′): (9z × (N+1)c²) · ((N+1)c² × n_z²). `hats` face
    /// hats, `ch` channels, `face_influence` the model's G_n, `parity` the harmonics
    /// it resolves (the sums run over those).
    pub(super) fn new(
        geometry: &DriveGeometry,
        hats: usize,
        ch: usize,
        face_influence: &[Vec<Vec<f64>>],
        parity: Parity,
    ) -> Self {
        let z = geometry.flexspline.z as usize;
        let pitch = geometry.flexspline.angular_pitch();
        let r = geometry.mid_radius;
        let harmonics = face_influence.len().saturating_sub(1);
        let period = if parity == Parity::Even && z % 2 == 0 {
            z / 2
        } else {
            z
        };
        let kept: Vec<usize> = (0..=harmonics).filter(|&n| parity.keeps(n)).collect();
        let unit = |i: usize| {
            let mut e = [0.0; 3];
            e[i] = 1.0;
            e
        };
        let loads =
            |n: usize, angle: f64| [0, 1, 2].map(|i| harmonic_loads(n, r, angle, unit(i), ch));
        let stacked = kept.len() * ch * ch;
        let rows = 9 * period;
        // Harmonic n's c² columns of the stacked products, the harmonics in parallel.
        let columns: Vec<Vec<f64>> = kept
            .par_iter()
            .map(|&n| {
                let qb = loads(n, 0.0);
                let mut part = vec![0.0; ch * ch * rows];
                let scale = kappa(n, r);
                for d in 0..period {
                    let qa = loads(n, d as f64 * pitch);
                    for ca in 0..ch {
                        for cb in 0..ch {
                            let column = &mut part[(ca * ch + cb) * rows..][..rows];
                            for (i, x) in qa.iter().enumerate() {
                                for (j, y) in qb.iter().enumerate() {
                                    let (x, y) = (x[ca], y[cb]);
                                    column[9 * d + 3 * i + j] = scale * (x.0 * y.0 + x.1 * y.1);
                                }
                            }
                        }
                    }
                }
                part
            })
            .collect();
        let products = Mat::<f64>::from_fn(rows, stacked, |row, col| {
            columns[col / (ch * ch)][(col % (ch * ch)) * rows + row]
        });
        let influence = Mat::<f64>::from_fn(stacked, hats * hats, |row, pair| {
            face_influence[kept[row / (ch * ch)]][row % (ch * ch)][pair]
        });
        // One product per first hat m_a (its n_z columns), in parallel: the split is
        // fixed, so the table is the same whatever the thread count.
        let parts: Vec<Mat<f64>> = (0..hats)
            .into_par_iter()
            .map(|ma| {
                let mut part = Mat::<f64>::zeros(rows, hats);
                faer::linalg::matmul::matmul(
                    part.as_mut(),
                    faer::Accum::Replace,
                    products.as_ref(),
                    influence.as_ref().subcols(ma * hats, hats),
                    1.0,
                    faer::Par::Seq,
                );
                part
            })
            .collect();
        let table = Mat::<f64>::from_fn(rows, hats * hats, |row, col| {
            parts[col / hats][(row, col % hats)]
        });
        ToothInfluence {
            table,
            hats,
            period,
        }
    }

    /// ∇g_a · K_d(m_a, m_b) ∇g_b for nodes on face hats `ma`, `mb` whose teeth are `d`
    /// pitches apart (k_a − k_b mod z), with force directions `fa`, `fb`.
    pub(super) fn between(
        &self,
        d: usize,
        (ma, mb): (usize, usize),
        fa: [f64; 3],
        fb: [f64; 3],
    ) -> f64 {
        let d = d % self.period;
        let k = &self.table.col_as_slice(ma * self.hats + mb)[9 * d..9 * d + 9];
        fa.iter()
            .zip(k.chunks_exact(3))
            .map(|(a, row)| a * (row[0] * fb[0] + row[1] * fb[1] + row[2] * fb[2]))
            .sum()
    }
}
