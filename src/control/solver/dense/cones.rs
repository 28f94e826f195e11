//! Cone algebra of the dense method, per block of K: the Nesterov-Todd scaling W
//! and its inverse and square, the Jordan product and division, the largest step
//! into a cone, and the moves into the cones' interior of the starting points.
//! With J = diag(1, −1, …, −1), an SOC's scaling point w̄ has w̄ᵀJw̄ = 1 and
//! W² = η²(2w̄w̄ᵀ − J).

use super::linalg::{dot, norm2};
use super::pattern::{Block, Kind};

/// v ← W² v: nonneg w²v, SOC η²(2w̄(w̄ᵀv) − Jv).
#[inline(always)]
pub(super) fn apply_w2(blocks: &[Block], w: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        match blk.kind {
            Kind::Nonneg => v[r.clone()].iter_mut().zip(&w[r]).for_each(|(x, wi)| *x *= wi * wi),
            Kind::Soc => {
                let (w, v) = (&w[r.clone()], &mut v[r]);
                let e2 = blk.eta * blk.eta;
                let wv = dot(w, v);
                v[0] = e2 * (2.0 * w[0] * wv - v[0]);
                for i in 1..v.len() {
                    v[i] = e2 * (2.0 * w[i] * wv + v[i]);
                }
            }
        }
    }
}

/// ‖v‖_J = sqrt(v₀² − ‖v₁‖²), computed as sqrt((v₀ − ‖v₁‖)(v₀ + ‖v₁‖)); NaN outside the cone.
#[inline(always)]
pub(super) fn soc_jnorm(v: &[f64]) -> f64 {
    let t = norm2(&v[1..]);
    let d = (v[0] - t) * (v[0] + t);
    if v[0] - t > 0.0 {
        d.sqrt()
    } else {
        f64::NAN
    }
}

/// W v for an SOC, W = η [a bᵀ; b I + bbᵀ/(1+a)] with w̄ = (a, b) (so W² = η²(2w̄w̄ᵀ − J)).
#[inline(always)]
pub(super) fn soc_scale(eta: f64, w: &[f64], v: &mut [f64]) {
    let a = w[0];
    let bv = dot(&w[1..], &v[1..]);
    let v0 = v[0];
    let c = v0 + bv / (1.0 + a);
    v[0] = eta * (a * v0 + bv);
    for i in 1..v.len() {
        v[i] = eta * (v[i] + c * w[i]);
    }
}

/// W⁻¹ v for an SOC: W⁻¹ = η⁻¹ [a −bᵀ; −b I + bbᵀ/(1+a)].
#[inline(always)]
pub(super) fn soc_scale_inv(eta: f64, w: &[f64], v: &mut [f64]) {
    let a = w[0];
    let bv = dot(&w[1..], &v[1..]);
    let v0 = v[0];
    let c = -v0 + bv / (1.0 + a);
    v[0] = (a * v0 - bv) / eta;
    for i in 1..v.len() {
        v[i] = (v[i] + c * w[i]) / eta;
    }
}

#[inline(always)]
pub(super) fn scale(blocks: &[Block], w: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        match blk.kind {
            Kind::Nonneg => v[r.clone()].iter_mut().zip(&w[r]).for_each(|(x, wi)| *x *= wi),
            Kind::Soc => soc_scale(blk.eta, &w[r.clone()], &mut v[r]),
        }
    }
}

#[inline(always)]
pub(super) fn scale_inv(blocks: &[Block], w: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        match blk.kind {
            Kind::Nonneg => v[r.clone()].iter_mut().zip(&w[r]).for_each(|(x, wi)| *x /= wi),
            Kind::Soc => soc_scale_inv(blk.eta, &w[r.clone()], &mut v[r]),
        }
    }
}

/// v ← W⁻² v: nonneg v/w², SOC η⁻²(2u(uᵀv) − Jv) with u = Jw̄.
#[inline(always)]
pub(super) fn apply_winv2(blocks: &[Block], w: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        match blk.kind {
            Kind::Nonneg => v[r.clone()].iter_mut().zip(&w[r]).for_each(|(x, wi)| *x /= wi * wi),
            Kind::Soc => {
                let (w, v) = (&w[r.clone()], &mut v[r]);
                let inv = 1.0 / (blk.eta * blk.eta);
                let uv = w[0] * v[0] - dot(&w[1..], &v[1..]);
                v[0] = inv * (2.0 * w[0] * uv - v[0]);
                for i in 1..v.len() {
                    v[i] = inv * (v[i] - 2.0 * w[i] * uv);
                }
            }
        }
    }
}

/// out = u ∘ v (Jordan product per cone).
#[inline(always)]
pub(super) fn jordan_product(blocks: &[Block], u: &[f64], v: &[f64], out: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        let (u, v, o) = (&u[r.clone()], &v[r.clone()], &mut out[r]);
        match blk.kind {
            Kind::Nonneg => {
                for i in 0..o.len() {
                    o[i] = u[i] * v[i];
                }
            }
            Kind::Soc => {
                o[0] = dot(u, v);
                for i in 1..o.len() {
                    o[i] = u[0] * v[i] + v[0] * u[i];
                }
            }
        }
    }
}

#[inline(always)]
pub(super) fn jordan_square(blocks: &[Block], u: &[f64], out: &mut [f64]) {
    jordan_product(blocks, u, u, out);
}

/// v ← λ ⋄\ v, the x with λ∘x = v.
#[inline(always)]
pub(super) fn jordan_div(blocks: &[Block], l: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        let (l, v) = (&l[r.clone()], &mut v[r]);
        match blk.kind {
            Kind::Nonneg => v.iter_mut().zip(l).for_each(|(x, li)| *x /= li),
            Kind::Soc => {
                let t = norm2(&l[1..]);
                let det = (l[0] - t) * (l[0] + t);
                let x0 = (l[0] * v[0] - dot(&l[1..], &v[1..])) / det;
                v[0] = x0;
                for i in 1..v.len() {
                    v[i] = (v[i] - x0 * l[i]) / l[0];
                }
            }
        }
    }
}

/// Largest α ≥ 0 (possibly ∞) with v + αd ∈ K, for v in the interior of K.
#[inline(always)]
pub(super) fn max_step(blocks: &[Block], v: &[f64], d: &[f64]) -> f64 {
    let mut alpha = f64::INFINITY;
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        let (v, d) = (&v[r.clone()], &d[r]);
        match blk.kind {
            Kind::Nonneg => {
                for i in 0..v.len() {
                    if d[i] < 0.0 {
                        alpha = alpha.min(-v[i] / d[i]);
                    }
                }
            }
            Kind::Soc => {
                // Smallest positive root of f(α) = qa α² + 2 qb α + qc, f = ‖v + αd‖_J².
                let t = norm2(&v[1..]);
                let qc = (v[0] - t) * (v[0] + t);
                let qa = d[0] * d[0] - dot(&d[1..], &d[1..]);
                let qb = v[0] * d[0] - dot(&v[1..], &d[1..]);
                let root = if qc <= 0.0 {
                    0.0
                } else if qa == 0.0 {
                    if qb < 0.0 {
                        -qc / (2.0 * qb)
                    } else {
                        f64::INFINITY
                    }
                } else {
                    let disc = qb * qb - qa * qc;
                    if disc < 0.0 {
                        f64::INFINITY
                    } else {
                        let sq = disc.sqrt();
                        let h = -(qb + if qb >= 0.0 { sq } else { -sq });
                        let (r1, r2) = (h / qa, if h != 0.0 { qc / h } else { f64::INFINITY });
                        let mut best = f64::INFINITY;
                        for rt in [r1, r2] {
                            if rt > 0.0 && rt < best {
                                best = rt;
                            }
                        }
                        best
                    }
                };
                // Also the first entry must stay positive (the path cannot jump to −K without a root,
                // but guard against rounding).
                let lin = if d[0] < 0.0 { -v[0] / d[0] } else { f64::INFINITY };
                alpha = alpha.min(root).min(lin);
            }
        }
    }
    if alpha.is_nan() {
        0.0
    } else {
        alpha
    }
}

/// Per cone, v moved off the boundary to at least κ × the cone's size: a nonnegative
/// block's rows to κ·max|v|, an SOC's first entry to ‖v₁‖ + κ·max(‖v‖, mean ‖v‖ of the
/// SOCs of its dimension) (sizes floored at 1e-6). The mean is for the contact points'
/// friction cones, alike in scale: an unloaded point's cone sits at its apex (zero
/// force), where its own size would leave it, and every step that loads it is blocked.
/// `sizes` is scratch of one number per block.
#[inline(always)]
pub(super) fn push_into_cone(blocks: &[Block], v: &mut [f64], kappa: f64, sizes: &mut [f64]) {
    // Each SOC's size first (sizes[i] for block i), then the moves.
    for (size, blk) in sizes.iter_mut().zip(blocks) {
        *size = norm2(&v[blk.start..blk.start + blk.dim]);
    }
    for (i, blk) in blocks.iter().enumerate() {
        let v = &mut v[blk.start..blk.start + blk.dim];
        match blk.kind {
            Kind::Nonneg => {
                let t = kappa * v.iter().fold(1e-6f64, |m, x| m.max(x.abs()));
                v.iter_mut().for_each(|x| *x = x.max(t));
            }
            Kind::Soc => {
                let (mut sum, mut count) = (0.0, 0usize);
                for (other, &size) in blocks.iter().zip(sizes.iter()) {
                    if other.kind == Kind::Soc && other.dim == blk.dim {
                        sum += size;
                        count += 1;
                    }
                }
                let t = kappa * sizes[i].max(sum / count as f64).max(1e-6);
                let r = norm2(&v[1..]);
                if v[0] < r + t {
                    v[0] = r + t;
                }
            }
        }
    }
}

/// v ← v + (1 + t)e if v is not safely interior, t = −(smallest "eigenvalue" of v over all cones).
#[inline(always)]
pub(super) fn shift_into_cone(blocks: &[Block], v: &mut [f64]) {
    let mut t = f64::NEG_INFINITY;
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        let v = &v[r];
        match blk.kind {
            Kind::Nonneg => v.iter().for_each(|&x| t = t.max(-x)),
            Kind::Soc => t = t.max(norm2(&v[1..]) - v[0]),
        }
    }
    let nrm = norm2(v);
    if t >= -1e-8 * nrm.max(1.0) {
        let shift = 1.0 + t;
        for blk in blocks {
            match blk.kind {
                Kind::Nonneg => v[blk.start..blk.start + blk.dim].iter_mut().for_each(|x| *x += shift),
                Kind::Soc => v[blk.start] += shift,
            }
        }
    }
}
