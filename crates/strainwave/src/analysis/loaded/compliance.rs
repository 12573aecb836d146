//! The contact compliance of the loaded drive: balls, bore hats and tooth nodes, for
//! unit forces along each tooth node's gap gradient (MODEL.md §4–5).

use faer::Mat;

use super::{harmonic_loads, kappa, Linear, LoadedModel, ToothNode};

impl LoadedModel {
    /// The harmonic loads q^c_{a,k} (cosine, sine; per channel c) of a unit force along
    /// each tooth node's gap gradient ∇g_a, for k = 0 … the generator's harmonics.
    pub(super) fn node_harmonic_loads(&self, lin: &[Linear]) -> Vec<Vec<[(f64, f64); 2]>> {
        let r = self.geometry.mid_radius;
        lin.iter()
            .map(|l| {
                (0..=self.generator.harmonics())
                    .map(|k| harmonic_loads(k, r, l.angle, l.grad, self.channels))
                    .collect()
            })
            .collect()
    }

    /// The compliance matrix of the balls, bore hats and tooth nodes: the generator's
    /// (balls and hats) bordered by the tooth nodes' rows — node–node through the face
    /// responses of each harmonic plus the wall's torsion, node–hat through the band
    /// responses — for unit forces along each node's gap gradient.
    pub(super) fn contact_compliance(
        &self,
        base: &Mat<f64>,
        nodes: &[ToothNode],
        lin: &[Linear],
        hat_trig: &[Vec<(f64, f64)>],
    ) -> Mat<f64> {
        let g = &self.generator;
        let (nb, nh, rows) = (g.balls, g.hat_nodes(), g.rows);
        let nt = nodes.len();
        let n = nb + nh + nt;
        let r = self.geometry.mid_radius;
        let harmonics = g.harmonics();
        let ch = self.channels;
        let q = self.node_harmonic_loads(lin);
        let mut c = Mat::<f64>::zeros(n, n);
        for i in 0..nb + nh {
            for j in 0..nb + nh {
                c[(i, j)] = base[(i, j)];
            }
        }
        self.node_node_compliance(&mut c, nb + nh, nodes, lin, &q);
        // The bore hats' (cos, sin) factors by harmonic with the hats contiguous, so
        // that the sums over the harmonics below run for all hats of a row at once
        // (each still adding its terms in the order of the harmonics).
        let nk = hat_trig.len();
        let (tc, ts): (Vec<f64>, Vec<f64>) = (0..=harmonics)
            .flat_map(|k| hat_trig.iter().map(move |t| t[k]))
            .unzip();
        let mut sums = vec![0.0; nk];
        for a in 0..nt {
            let ma = nodes[a].hat;
            // Tooth node a's weights per bore row and harmonic, then their sums with
            // each bore node's harmonic factors.
            let wa: Vec<Vec<(f64, f64)>> = (0..rows)
                .map(|l| {
                    q[a].iter()
                        .enumerate()
                        .map(|(k, qa)| {
                            let scale = kappa(k, r);
                            qa[..ch].iter().zip(&self.band_on_face[k]).fold(
                                (0.0, 0.0),
                                |acc, (q, bof)| {
                                    let w = bof[l][ma] * scale;
                                    (acc.0 + q.0 * w, acc.1 + q.1 * w)
                                },
                            )
                        })
                        .collect()
                })
                .collect();
            // Bore node h = k · rows + l: hat k, row l.
            for (l, wl) in wa.iter().enumerate() {
                sums.fill(-0.0);
                for ((w, cos), sin) in wl.iter().zip(tc.chunks(nk)).zip(ts.chunks(nk)) {
                    for ((acc, cs), sn) in sums.iter_mut().zip(cos).zip(sin) {
                        *acc += w.0 * cs + w.1 * sn;
                    }
                }
                for (k, &sum) in sums.iter().enumerate() {
                    let h = k * rows + l;
                    c[(nb + nh + a, nb + h)] = sum;
                    c[(nb + h, nb + nh + a)] = sum;
                }
            }
        }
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
    /// and c_θ the wall's torsion compliance. Grouped by face hat, each pair of hats is
    /// one matrix product P_ma (G P_mb)ᵀ over the stacked index (k, c, cos/sin), so the
    /// O(n² K) sum runs as a GEMM (at the papers' interference some 800 nodes are in
    /// contact and the pairwise loop took most of an analysis).
    pub(super) fn node_node_compliance(
        &self,
        c: &mut Mat<f64>,
        offset: usize,
        nodes: &[ToothNode],
        lin: &[Linear],
        q: &[Vec<[(f64, f64); 2]>],
    ) {
        use faer::linalg::matmul::matmul;
        use faer::{Accum, Par};
        let nz = self.face_nodes.len();
        let ch = self.channels;
        let r = self.geometry.mid_radius;
        let width = q.first().map_or(0, |qa| qa.len()) * ch * 2;
        // Column (k, c, p) of the stacked index: p = 0 the cosine, 1 the sine part.
        let split = |col: usize| (col / (2 * ch), (col / 2) % ch, col % 2);
        let part = |v: (f64, f64), p: usize| if p == 0 { v.0 } else { v.1 };
        let groups: Vec<Vec<usize>> = (0..nz)
            .map(|m| (0..nodes.len()).filter(|&a| nodes[a].hat == m).collect())
            .collect();
        let loads: Vec<Mat<f64>> = groups
            .iter()
            .map(|g| {
                Mat::from_fn(g.len(), width, |i, col| {
                    let (k, cc, p) = split(col);
                    part(q[g[i]][k][cc], p)
                })
            })
            .collect();
        for ma in 0..nz {
            for mb in ma..nz {
                let (ga, gb) = (&groups[ma], &groups[mb]);
                if ga.is_empty() || gb.is_empty() {
                    continue;
                }
                let weighted = Mat::from_fn(gb.len(), width, |j, col| {
                    let (k, ca, p) = split(col);
                    let g = &self.face_influence[k];
                    let sum: f64 = (0..ch)
                        .map(|cb| g[ca * ch + cb][ma * nz + mb] * part(q[gb[j]][k][cb], p))
                        .sum();
                    sum * kappa(k, r)
                });
                let mut block = Mat::<f64>::zeros(ga.len(), gb.len());
                matmul(
                    block.as_mut(),
                    Accum::Replace,
                    loads[ma].as_ref(),
                    weighted.transpose(),
                    1.0,
                    Par::Seq,
                );
                for (i, &a) in ga.iter().enumerate() {
                    for (j, &b) in gb.iter().enumerate() {
                        let v = block[(i, j)] + self.torsion * lin[a].windup * lin[b].windup;
                        c[(offset + a, offset + b)] = v;
                        c[(offset + b, offset + a)] = v;
                    }
                }
            }
        }
    }
}
