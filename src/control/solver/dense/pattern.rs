//! A, stored by cone blocks for the dense method: nonnegative rows by rows
//! (CSR), each SOC block as a dense d × c matrix over the c columns its rows
//! touch; the products y = Ax and y += αAᵀv block by block.

use super::linalg::dot4;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Kind {
    Nonneg,
    Soc,
}

/// One cone of K: rows `start..start + dim`.
#[derive(Clone, Debug)]
pub(super) struct Block {
    pub(super) kind: Kind,
    pub(super) start: usize,
    pub(super) dim: usize,
    /// SOC: its columns are `soc_cols[cols]`, its dense rows `soc_a[a_off..a_off + dim·ncols]`
    /// (row-major), its J-Gram `soc_g[g_off..g_off + ncols²]` (upper triangle used).
    pub(super) cols_start: usize,
    pub(super) ncols: usize,
    pub(super) a_off: usize,
    pub(super) g_off: usize,
    /// NT scaling factor η of this SOC (1 for nonneg blocks).
    pub(super) eta: f64,
}

/// A by cone block: nonnegative rows by rows (CSR), SOC blocks as dense d × c local matrices.
#[derive(Clone, Debug)]
pub(super) struct Pattern {
    pub(super) blocks: Vec<Block>,
    pub(super) row_ptr: Vec<usize>,
    pub(super) row_col: Vec<usize>,
    /// A's values in row order (refilled per solve; used for nonnegative rows).
    pub(super) row_val: Vec<f64>,
    /// Per row: its columns are one contiguous range (a dense row; slices, not indices).
    pub(super) row_contiguous: Vec<bool>,
    pub(super) soc_cols: Vec<usize>,
    pub(super) soc_a: Vec<f64>,
}

impl Pattern {
    /// The first column of rows `r..r + 4` if they are all below `end`, dense and over
    /// the same columns (the rows of a dense A, as the null-space reduction's), else None.
    #[inline(always)]
    pub(super) fn dense_quad(&self, r: usize, end: usize) -> Option<usize> {
        if r + 4 > end || !self.row_contiguous[r..r + 4].iter().all(|&c| c) {
            return None;
        }
        let (c0, len) = (self.row_col[self.row_ptr[r]], self.row_ptr[r + 1] - self.row_ptr[r]);
        (1..4).all(|t| self.row_col[self.row_ptr[r + t]] == c0 && self.row_ptr[r + t + 1] - self.row_ptr[r + t] == len).then_some(c0)
    }

    /// y = A x, block by block (dense rows for the SOCs: contiguous dot products).
    #[inline(always)]
    pub(super) fn a_mul(&self, x: &[f64], y: &mut [f64], loc: &mut [f64]) {
        for blk in &self.blocks {
            match blk.kind {
                Kind::Nonneg => {
                    for r in blk.start..blk.start + blk.dim {
                        let (lo, hi) = (self.row_ptr[r], self.row_ptr[r + 1]);
                        if self.row_contiguous[r] {
                            let c0 = self.row_col[lo];
                            y[r] = dot4(&self.row_val[lo..hi], &x[c0..c0 + hi - lo]);
                            continue;
                        }
                        let mut acc = 0.0;
                        for e in lo..hi {
                            acc += self.row_val[e] * x[self.row_col[e]];
                        }
                        y[r] = acc;
                    }
                }
                Kind::Soc => {
                    let c = blk.ncols;
                    let cols = &self.soc_cols[blk.cols_start..blk.cols_start + c];
                    let xl = &mut loc[..c];
                    for (v, &j) in xl.iter_mut().zip(cols) {
                        *v = x[j];
                    }
                    for r in 0..blk.dim {
                        y[blk.start + r] = dot4(&self.soc_a[blk.a_off + r * c..blk.a_off + (r + 1) * c], xl);
                    }
                }
            }
        }
    }

    /// y += α Aᵀ v, block by block.
    #[inline(always)]
    pub(super) fn a_t_mul_add(&self, v: &[f64], alpha: f64, y: &mut [f64], loc: &mut [f64]) {
        for blk in &self.blocks {
            match blk.kind {
                Kind::Nonneg => {
                    for r in blk.start..blk.start + blk.dim {
                        let vr = alpha * v[r];
                        if vr == 0.0 {
                            continue;
                        }
                        let (lo, hi) = (self.row_ptr[r], self.row_ptr[r + 1]);
                        if self.row_contiguous[r] {
                            let c0 = self.row_col[lo];
                            for (o, &a) in y[c0..c0 + hi - lo].iter_mut().zip(&self.row_val[lo..hi]) {
                                *o += a * vr;
                            }
                            continue;
                        }
                        for e in lo..hi {
                            y[self.row_col[e]] += self.row_val[e] * vr;
                        }
                    }
                }
                Kind::Soc => {
                    let c = blk.ncols;
                    let yl = &mut loc[..c];
                    yl.fill(0.0);
                    for r in 0..blk.dim {
                        let vr = v[blk.start + r];
                        if vr == 0.0 {
                            continue;
                        }
                        for (t, &aj) in yl.iter_mut().zip(&self.soc_a[blk.a_off + r * c..blk.a_off + (r + 1) * c]) {
                            *t += vr * aj;
                        }
                    }
                    for (&j, &t) in self.soc_cols[blk.cols_start..blk.cols_start + c].iter().zip(yl.iter()) {
                        y[j] += alpha * t;
                    }
                }
            }
        }
    }
}
