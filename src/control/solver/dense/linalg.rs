//! Dense linear algebra of the dense method and the null-space reduction: dot
//! products, P x from P's upper triangle, the Cholesky factorization of N and its
//! solve, Householder QR and Q v. Each keeps one summation order (the results
//! are part of what the golden check compares).

/// Dot product with four accumulators (lets the compiler use SIMD without reassociating).
#[inline]
pub(crate) fn dot4(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; 4];
    let chunks = n / 4;
    for k in 0..chunks {
        let i = 4 * k;
        acc[0] += a[i] * b[i];
        acc[1] += a[i + 1] * b[i + 1];
        acc[2] += a[i + 2] * b[i + 2];
        acc[3] += a[i + 3] * b[i + 3];
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for i in 4 * chunks..n {
        s += a[i] * b[i];
    }
    s
}

#[inline]
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[inline]
pub(super) fn norm2(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// y = P x for P given by its upper triangle (CSC).
pub(super) fn sym_upper_mul(colptr: &[usize], rowval: &[usize], nz: &[f64], x: &[f64], y: &mut [f64]) {
    y.fill(0.0);
    for c in 0..x.len() {
        for k in colptr[c]..colptr[c + 1] {
            let r = rowval[k];
            y[r] += nz[k] * x[c];
            if r != c {
                y[c] += nz[k] * x[r];
            }
        }
    }
}

/// U with UᵀU = upper(N) + diag(rel·N_ii + abs), N's upper triangle row-major (n × n).
/// False if not positive definite.
pub(super) fn cholesky_upper(nm: &[f64], u: &mut [f64], n: usize, rel: f64, abs: f64) -> bool {
    for i in 0..n {
        u[i * n..i * n + i].fill(0.0);
        u[i * n + i..(i + 1) * n].copy_from_slice(&nm[i * n + i..(i + 1) * n]);
        u[i * n + i] += rel * u[i * n + i].abs() + abs;
    }
    for k in 0..n {
        let d = u[k * n + k];
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        let r = d.sqrt();
        let inv = 1.0 / r;
        u[k * n + k] = r;
        for x in &mut u[k * n + k + 1..(k + 1) * n] {
            *x *= inv;
        }
        // Right-looking update of the trailing upper triangle, one contiguous row at a time.
        let (head, tail) = u.split_at_mut((k + 1) * n);
        let rowk = &head[k * n..(k + 1) * n];
        for i in k + 1..n {
            let f = rowk[i];
            if f == 0.0 {
                continue;
            }
            let rowi = &mut tail[(i - k - 1) * n + i..(i - k) * n];
            for (x, &y) in rowi.iter_mut().zip(&rowk[i..]) {
                *x -= f * y;
            }
        }
    }
    true
}

/// v ← (UᵀU)⁻¹ v.
pub(super) fn chol_solve(u: &[f64], n: usize, v: &mut [f64]) {
    // Uᵀ y = v (forward, column-oriented over U's rows).
    for k in 0..n {
        let yk = v[k] / u[k * n + k];
        v[k] = yk;
        if yk != 0.0 {
            for (x, &ukj) in v[k + 1..n].iter_mut().zip(&u[k * n + k + 1..(k + 1) * n]) {
                *x -= ukj * yk;
            }
        }
    }
    // U x = y (backward).
    for k in (0..n).rev() {
        let s = dot4(&u[k * n + k + 1..(k + 1) * n], &v[k + 1..n]);
        v[k] = (v[k] - s) / u[k * n + k];
    }
}

/// Householder QR of `qr` (n × me, column-major) in place: the vectors below (and on)
/// the diagonal, R above it and its diagonal in `r_diag`; false if rank deficient
/// (an |R_jj| not above `rank_tolerance` · max |R_ii|).
pub(super) fn householder_qr(qr: &mut [f64], beta: &mut [f64], r_diag: &mut [f64], n: usize, me: usize, rank_tolerance: f64) -> bool {
    for j in 0..me {
        let (done, rest) = qr.split_at_mut((j + 1) * n);
        let col = &mut done[j * n..];
        let norm = dot4(&col[j..], &col[j..]).sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return false;
        }
        let alpha = if col[j] > 0.0 { -norm } else { norm };
        // v = x − αe₁ (stored in place), β = 2/(vᵀv) = 1/(‖x‖ (‖x‖ + |x₀|)).
        col[j] -= alpha;
        let b = 1.0 / (norm * (norm + (col[j] + alpha).abs()));
        beta[j] = b;
        r_diag[j] = alpha;
        for k in 0..me - j - 1 {
            let other = &mut rest[k * n..(k + 1) * n];
            let w = b * dot4(&col[j..], &other[j..]);
            for (o, &h) in other[j..].iter_mut().zip(&col[j..]) {
                *o -= w * h;
            }
        }
    }
    let largest = r_diag.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    r_diag.iter().all(|v| v.abs() > rank_tolerance * largest)
}

/// v ← Q v = H₀ H₁ … H_{me−1} v (each H_j = I − β_j h_j h_jᵀ acts on entries j..n).
pub(super) fn apply_q(qr: &[f64], beta: &[f64], n: usize, me: usize, v: &mut [f64]) {
    for j in (0..me).rev() {
        let h = &qr[j * n + j..(j + 1) * n];
        let w = beta[j] * dot4(h, &v[j..]);
        for (o, &hi) in v[j..].iter_mut().zip(h) {
            *o -= w * hi;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{chol_solve, cholesky_upper};

    /// The factorization against nalgebra's Cholesky, on seeded SPD matrices of several
    /// sizes (with zero entries, which take the skip path).
    #[test]
    fn cholesky_upper_matches_nalgebra() {
        let mut seed = 12345u64;
        let mut uniform = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        for n in [1usize, 2, 3, 4, 5, 7, 8, 9, 33, 45, 46] {
            let b = nalgebra::DMatrix::from_fn(n, n + 3, |i, j| if (i + j) % 5 == 0 { 0.0 } else { uniform() });
            let a = &b * b.transpose() + nalgebra::DMatrix::identity(n, n) * 1e-3;
            // Upper triangle, row-major.
            let mut nm = vec![0.0; n * n];
            for i in 0..n {
                for j in i..n {
                    nm[i * n + j] = a[(i, j)];
                }
            }
            let mut u = vec![0.0; n * n];
            assert!(cholesky_upper(&nm, &mut u, n, 0.0, 0.0), "n = {n}");
            let l = a.clone().cholesky().expect("SPD").l();
            for i in 0..n {
                for j in i..n {
                    let d = (u[i * n + j] - l[(j, i)]).abs();
                    assert!(d < 1e-12 * (1.0 + l[(j, i)].abs()), "n = {n}: U[{i},{j}] = {} vs {}", u[i * n + j], l[(j, i)]);
                }
            }
            let rhs: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
            let mut x = rhs.clone();
            chol_solve(&u, n, &mut x);
            let r = &a * nalgebra::DVector::from_vec(x) - nalgebra::DVector::from_vec(rhs);
            assert!(r.amax() < 1e-9, "n = {n}: residual {}", r.amax());
        }
    }
}
