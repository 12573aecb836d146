//! The contact compliance of the loaded drive: balls, bore hats and tooth nodes, for
//! unit forces along each tooth node's gap gradient (docs/model.md §4–5).

use faer::Mat;
use rayon::prelude::*;

use super::{harmonic_loads_with, kappa, Linear, LoadedModel, ToothNode};
use crate::flexspline::series::HarmonicTrig;
use crate::mesh::pose::wrap;

/// Largest difference of two nodes' angles from a whole number of tooth pitches for
/// which their compliance is taken from the lattice's table, rad (their angles come
/// from one pose of the teeth: they differ from the lattice by rounding).
const LATTICE_TOLERANCE: f64 = 1e-12;

/// Columns of the tooth–bore block's product taken as one block of the parallel product.
const PRODUCT_COLUMNS: usize = 128;

/// The working matrices of [`LoadedModel::contact_compliance`]'s tooth–bore block,
/// kept from round to round (resized, never zeroed).
#[derive(Debug)]
pub(super) struct CompliancePad {
    weights: Mat<f64>,
    sums: Mat<f64>,
    block: Mat<f64>,
}

impl Default for CompliancePad {
    fn default() -> Self {
        let empty = || Mat::<f64>::zeros(0, 0);
        CompliancePad {
            weights: empty(),
            sums: empty(),
            block: empty(),
        }
    }
}

impl LoadedModel {
    /// The harmonic loads q^c_{a,k} (cosine, sine; per channel c) of a unit force along
    /// each tooth node's gap gradient ∇g_a, for k = 0 … the generator's harmonics (the
    /// nodes in parallel); zero at the harmonics the model leaves out.
    pub(super) fn node_harmonic_loads(&self, lin: &[Linear]) -> Vec<Vec<[(f64, f64); 2]>> {
        let r = self.geometry.mid_radius;
        let parity = self.parity();
        lin.par_iter()
            .map(|l| {
                let mut trig = HarmonicTrig::new(l.angle);
                (0..=self.generator.harmonics())
                    .map(|k| {
                        let t = trig.at(k);
                        if parity.keeps(k) {
                            harmonic_loads_with(k, r, t, l.grad, self.channels)
                        } else {
                            [(0.0, 0.0); 2]
                        }
                    })
                    .collect()
            })
            .collect()
    }

    /// The compliance matrix of the balls, bore hats and tooth nodes: the generator's
    /// (balls and hats) bordered by the tooth nodes' rows — node–node through the face
    /// responses of each harmonic plus the wall's torsion, node–hat through the band
    /// responses — for unit forces along each node's gap gradient. Every entry is
    /// written, so `reuse` (a finished round's matrix, if any) saves the allocation and
    /// its zeroing; `pad` holds the tooth–bore block's working
    /// matrices from round to round for the same reason.
    pub(super) fn contact_compliance(
        &self,
        base: &Mat<f64>,
        nodes: &[ToothNode],
        lin: &[Linear],
        hat_trig: &[Vec<(f64, f64)>],
        reuse: Option<Mat<f64>>,
        pad: &mut CompliancePad,
    ) -> Mat<f64> {
        let g = &self.generator;
        let bore = (g.balls, g.hat_nodes());
        self.bordered_compliance(base, bore, nodes, lin, hat_trig, reuse, pad)
    }

    /// The half turn's reduced compliance C_ab + C_a,P(b) of a round whose tooth nodes
    /// are paired (each partner's linearisation the node's turned by π), built directly
    /// for a model of the even harmonics: every term of such a model has period π in
    /// the angle, so C_a,P(b) = C_ab and the reduced compliance is twice that of the
    /// canonical nodes — the first half of the balls and of the bore hats, and the
    /// canonical tooth `nodes` with their `lin` — a quarter of the full matrix's
    /// entries and none of its checks ([`crate::analysis::half_turn::HalfTurn::with_reduced_compliance`]).
    /// `canonical_base` is [`Self::canonical_base`] of the round's base problem.
    pub(super) fn reduced_compliance(
        &self,
        canonical_base: &Mat<f64>,
        nodes: &[ToothNode],
        lin: &[Linear],
        hat_trig: &[Vec<(f64, f64)>],
        reuse: Option<Mat<f64>>,
        pad: &mut CompliancePad,
    ) -> Mat<f64> {
        let g = &self.generator;
        let (nb, nh) = (g.balls / 2, g.hat_nodes() / 2);
        let mut c = self.bordered_compliance(
            canonical_base,
            (nb, nh),
            nodes,
            lin,
            &hat_trig[..hat_trig.len() / 2],
            reuse,
            pad,
        );
        c.col_iter_mut().for_each(|col| {
            for x in col.iter_mut() {
                *x *= 2.0;
            }
        });
        c
    }

    /// The base compliance's block of the half turn's canonical balls (0 … N/2 − 1) and
    /// bore nodes (the first H/2 hats, every row), in the base problem's order.
    pub(super) fn canonical_base(&self, base: &Mat<f64>) -> Mat<f64> {
        let g = &self.generator;
        let (nb, head) = (g.balls / 2, g.balls / 2 + g.hat_nodes() / 2);
        let index = |i: usize| if i < nb { i } else { g.balls + i - nb };
        Mat::<f64>::from_fn(head, head, |i, j| base[(index(i), index(j))])
    }

    /// [`Self::contact_compliance`] of the first `bore` = (balls, bore nodes) of the
    /// base problem, whose block is `base`, and the hats of `hat_trig`.
    #[allow(clippy::too_many_arguments)]
    fn bordered_compliance(
        &self,
        base: &Mat<f64>,
        (nb, nh): (usize, usize),
        nodes: &[ToothNode],
        lin: &[Linear],
        hat_trig: &[Vec<(f64, f64)>],
        reuse: Option<Mat<f64>>,
        pad: &mut CompliancePad,
    ) -> Mat<f64> {
        let g = &self.generator;
        let rows = g.rows;
        let nt = nodes.len();
        let n = nb + nh + nt;
        let harmonics = g.harmonics();
        let ch = self.channels;
        let q = self.node_harmonic_loads(lin);
        // A finished round's matrix of another size is resized in place: within its
        // capacity only the added rows and columns are filled, and every entry is
        // written below anyway.
        let mut c = match reuse {
            Some(mut m) => {
                m.resize_with(n, n, |_, _| 0.0);
                m
            }
            None => Mat::<f64>::zeros(n, n),
        };
        c.submatrix_mut(0, 0, nb + nh, nb + nh)
            .copy_from(base.submatrix(0, 0, nb + nh, nb + nh));
        self.node_node_compliance(&mut c, nb + nh, nodes, lin, &q);
        // The tooth–bore block: for tooth node a on face hat m_a and bore node
        // h = k · rows + l (hat k, row l),
        // C_ah = Σ_n (w^c_{a,l,n} cos_{k,n} + w^s_{a,l,n} sin_{k,n}), with
        // w_{a,l,n} = κ_n Σ_c q^c_{a,n} B_n[c](l, m_a) the node's harmonic loads
        // weighted by the band responses of row l on its hat, and (cos, sin)_{k,n} the
        // bore hat's harmonic factors: one matrix product over the stacked index
        // (n, cos/sin), (nk × 2(N+1)) · (2(N+1) × nt·rows), n over the harmonics the
        // model resolves (a model of the even harmonics has no band response at odd n).
        let parity = g.flexspline.parity();
        let kept: Vec<usize> = (0..=harmonics).filter(|&n| parity.keeps(n)).collect();
        let nk = hat_trig.len();
        let width = 2 * kept.len();
        let factors = Mat::<f64>::from_fn(nk, width, |k, col| {
            let t = hat_trig[k][kept[col / 2]];
            if col % 2 == 0 {
                t.0
            } else {
                t.1
            }
        });
        let CompliancePad {
            weights,
            sums,
            block,
        } = pad;
        // Every entry of the three is written below: resized, not zeroed.
        weights.resize_with(width, nt * rows, |_, _| 0.0);
        sums.resize_with(nk, nt * rows, |_, _| 0.0);
        block.resize_with(nh, nt, |_, _| 0.0);
        // Column a · rows + l, the columns in parallel.
        weights
            .col_iter_mut()
            .enumerate()
            .par_bridge()
            .for_each(|(col, mut column)| {
                let (a, l) = (col / rows, col % rows);
                let band = self.band_weights(nodes[a].hat, l);
                for (j, &k) in kept.iter().enumerate() {
                    let b = &band[k * ch..(k + 1) * ch];
                    let w = q[a][k][..ch]
                        .iter()
                        .zip(b)
                        .fold((0.0, 0.0), |acc, (q, &w)| {
                            (acc.0 + q.0 * w, acc.1 + q.1 * w)
                        });
                    column[2 * j] = w.0;
                    column[2 * j + 1] = w.1;
                }
            });
        // In blocks of PRODUCT_COLUMNS columns, whatever the thread count, in parallel.
        let mut blocks = Vec::new();
        let mut rest = sums.as_mut();
        let mut start = 0;
        while rest.ncols() > 0 {
            let take = PRODUCT_COLUMNS.min(rest.ncols());
            let (head, tail) = rest.split_at_col_mut(take);
            blocks.push((head, weights.as_ref().subcols(start, take)));
            rest = tail;
            start += take;
        }
        blocks.into_par_iter().for_each(|(out, w)| {
            faer::linalg::matmul::matmul(
                out,
                faer::Accum::Replace,
                factors.as_ref(),
                w,
                1.0,
                faer::Par::Seq,
            );
        });
        for a in 0..nt {
            let column = block.col_as_slice_mut(a);
            for l in 0..rows {
                for (k, &sum) in sums.col_as_slice(a * rows + l).iter().enumerate() {
                    column[k * rows + l] = sum;
                }
            }
        }
        // The balls touch the teeth only through the bore: no direct term.
        c.submatrix_mut(0, nb + nh, nb, nt).fill(0.0);
        c.submatrix_mut(nb + nh, 0, nt, nb).fill(0.0);
        c.submatrix_mut(nb, nb + nh, nh, nt).copy_from(&*block);
        c.submatrix_mut(nb + nh, nb, nt, nh)
            .copy_from(block.transpose());
        c
    }

    /// The node–node block of the contact compliance, written into `c` from row and
    /// column `offset`: for tooth nodes a, b on face hats m_a, m_b,
    ///
    /// C_ab = Σ_k κ_k Σ_{c,c'} (q^c_{a,k} · q^{c'}_{b,k}) G_k[c,c'](m_a, m_b)
    ///        + c_θ (∂g_a/∂θ)(∂g_b/∂θ),
    ///
    /// q^c_{a,k} the (cosine, sine) harmonic loads of a unit force along ∇g_a in
    /// channel c, G_k the face influence of harmonic k, κ_k = 1/(πR) (2πR at k = 0)
    /// and c_θ the wall's torsion compliance. The harmonic sum depends on the angle
    /// between the two teeth only, so it is ∇g_a · K_d(m_a, m_b) ∇g_b with the
    /// model's table for teeth d pitches apart ([`super::ToothInfluence`]): nine products an
    /// entry instead of a sum over the (N + 1) · 2c² stacked terms. A pair whose
    /// angles are not d pitches apart (a node that kept a gradient from another
    /// windup or generator angle) takes the harmonic sum itself. The matrix is
    /// symmetric by construction: each entry below the diagonal is mirrored.
    pub(super) fn node_node_compliance(
        &self,
        c: &mut Mat<f64>,
        offset: usize,
        nodes: &[ToothNode],
        lin: &[Linear],
        q: &[Vec<[(f64, f64); 2]>],
    ) {
        let table = self.tooth_influence();
        let fs = &self.geometry.flexspline;
        let (z, pitch) = (fs.z as usize, fs.angular_pitch());
        let nz = self.face_nodes.len();
        let ch = self.channels;
        let r = self.geometry.mid_radius;
        let harmonic_sum = |a: usize, b: usize| -> f64 {
            let g_index = nodes[a].hat * nz + nodes[b].hat;
            let mut sum = 0.0;
            for (k, (qa, qb)) in q[a].iter().zip(&q[b]).enumerate() {
                let g = &self.face_influence[k];
                let mut s = 0.0;
                for ca in 0..ch {
                    for cb in 0..ch {
                        let (x, y) = (qa[ca], qb[cb]);
                        s += (x.0 * y.0 + x.1 * y.1) * g[ca * ch + cb][g_index];
                    }
                }
                sum += s * kappa(k, r);
            }
            sum
        };
        // Pitches from tooth kb to tooth ka (both below z), and each node's angle off
        // the lattice of the first node's tooth.
        let apart = |ka: usize, kb: usize| (ka + z - kb) % z;
        let off: Vec<f64> = nodes
            .iter()
            .zip(lin)
            .map(|(nd, l)| {
                let d = apart(nd.tooth, nodes[0].tooth);
                wrap(l.angle - lin[0].angle - d as f64 * pitch)
            })
            .collect();
        for b in 0..nodes.len() {
            for a in b..nodes.len() {
                let d = apart(nodes[a].tooth, nodes[b].tooth);
                let harmonic = if (off[a] - off[b]).abs() <= LATTICE_TOLERANCE {
                    table.between(d, (nodes[a].hat, nodes[b].hat), lin[a].grad, lin[b].grad)
                } else {
                    harmonic_sum(a, b)
                };
                let v = harmonic + self.torsion * lin[a].windup * lin[b].windup;
                c[(offset + a, offset + b)] = v;
                c[(offset + b, offset + a)] = v;
            }
        }
    }
}
