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
    /// responses — for unit forces along each node's gap gradient. Every entry is
    /// written, so `reuse` (a finished round's matrix of the same size, if any) saves
    /// the allocation and its zeroing.
    pub(super) fn contact_compliance(
        &self,
        base: &Mat<f64>,
        nodes: &[ToothNode],
        lin: &[Linear],
        hat_trig: &[Vec<(f64, f64)>],
        reuse: Option<Mat<f64>>,
    ) -> Mat<f64> {
        let g = &self.generator;
        let (nb, nh, rows) = (g.balls, g.hat_nodes(), g.rows);
        let nt = nodes.len();
        let n = nb + nh + nt;
        let r = self.geometry.mid_radius;
        let harmonics = g.harmonics();
        let ch = self.channels;
        let q = self.node_harmonic_loads(lin);
        let mut c = match reuse {
            Some(m) if m.nrows() == n && m.ncols() == n => m,
            _ => Mat::<f64>::zeros(n, n),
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
        // (n, cos/sin), (nk × 2(N+1)) · (2(N+1) × nt·rows).
        let nk = hat_trig.len();
        let width = 2 * (harmonics + 1);
        let factors = Mat::<f64>::from_fn(nk, width, |k, col| {
            let t = hat_trig[k][col / 2];
            if col % 2 == 0 {
                t.0
            } else {
                t.1
            }
        });
        let mut weights = Mat::<f64>::zeros(width, nt * rows);
        for a in 0..nt {
            let ma = nodes[a].hat;
            for l in 0..rows {
                let column = weights.col_as_slice_mut(a * rows + l);
                for (k, qa) in q[a].iter().enumerate() {
                    let scale = kappa(k, r);
                    let w = qa[..ch].iter().zip(&self.band_on_face[k]).fold(
                        (0.0, 0.0),
                        |acc, (q, bof)| {
                            let w = bof[l][ma] * scale;
                            (acc.0 + q.0 * w, acc.1 + q.1 * w)
                        },
                    );
                    column[2 * k] = w.0;
                    column[2 * k + 1] = w.1;
                }
            }
        }
        let mut sums = Mat::<f64>::zeros(nk, nt * rows);
        faer::linalg::matmul::matmul(
            sums.as_mut(),
            faer::Accum::Replace,
            factors.as_ref(),
            weights.as_ref(),
            1.0,
            faer::Par::Seq,
        );
        let mut block = Mat::<f64>::zeros(nh, nt);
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
        c.submatrix_mut(nb, nb + nh, nh, nt).copy_from(&block);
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
                // Column (k, ca, p) of G P_mb: κ_k Σ_cb G_k[ca, cb](ma, mb) q^cb_{b,k}, a
                // column at a time from the columns (k, cb, p) of P_mb (the matrices
                // are column-major).
                let mut weighted = Mat::<f64>::zeros(gb.len(), width);
                for col in 0..width {
                    let (k, ca, p) = split(col);
                    let g = &self.face_influence[k];
                    let scale = kappa(k, r);
                    // (At most two channels.)
                    let mut coupling = [0.0; 2];
                    let mut sources: [&[f64]; 2] = [&[], &[]];
                    for cb in 0..ch {
                        coupling[cb] = g[ca * ch + cb][ma * nz + mb];
                        sources[cb] = loads[mb].col_as_slice((k * ch + cb) * 2 + p);
                    }
                    let (coupling, sources) = (&coupling[..ch], &sources[..ch]);
                    for (i, w) in weighted.col_as_slice_mut(col).iter_mut().enumerate() {
                        let sum: f64 = coupling.iter().zip(sources).map(|(g, q)| g * q[i]).sum();
                        *w = sum * scale;
                    }
                }
                let mut block = Mat::<f64>::zeros(ga.len(), gb.len());
                matmul(
                    block.as_mut(),
                    Accum::Replace,
                    loads[ma].as_ref(),
                    weighted.transpose(),
                    1.0,
                    Par::Seq,
                );
                // Entry (a, b) and its mirror, written a column at a time (the matrix
                // is column-major), each read down a column of the block or of its
                // transpose. On one hat the block's own two triangles differ by
                // rounding; both entries take its lower one.
                let wa: Vec<f64> = ga.iter().map(|&a| lin[a].windup).collect();
                let wb: Vec<f64> = gb.iter().map(|&b| lin[b].windup).collect();
                let flipped = block.transpose().to_owned();
                // On one hat the block is square, and its own transpose the mirror.
                let same = ma == mb;
                for (j, &b) in gb.iter().enumerate() {
                    let direct = block.col_as_slice(j);
                    let mirror = if same {
                        flipped.col_as_slice(j)
                    } else {
                        direct
                    };
                    let column = c.col_as_slice_mut(offset + b);
                    for (i, &a) in ga.iter().enumerate() {
                        column[offset + a] = if same && i < j {
                            mirror[i] + self.torsion * wa[j] * wb[i]
                        } else {
                            direct[i] + self.torsion * wa[i] * wb[j]
                        };
                    }
                }
                for (i, &a) in ga.iter().enumerate() {
                    let direct = flipped.col_as_slice(i);
                    let mirror = if same { block.col_as_slice(i) } else { direct };
                    let column = c.col_as_slice_mut(offset + a);
                    for (j, &b) in gb.iter().enumerate() {
                        column[offset + b] = if same && i < j {
                            mirror[j] + self.torsion * wa[j] * wb[i]
                        } else {
                            direct[j] + self.torsion * wa[i] * wb[j]
                        };
                    }
                }
            }
        }
    }
}
