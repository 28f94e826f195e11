//! Dense linear algebra of the dense method and the null-space reduction: dot
//! products, P x from P's upper triangle, the Cholesky factorization of N and its
//! solve, Householder QR and Q v. Each keeps one summation order (the results
//! are part of what the golden check compares).

/// Dot product with four accumulators (lets the compiler use SIMD without reassociating).
#[inline(always)]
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

#[inline(always)]
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[inline(always)]
pub(super) fn norm2(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// y = P x for P given by its upper triangle (CSC).
#[inline(always)]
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

/// Runs a kernel with AVX2 where the CPU has it (x86-64 builds for the baseline
/// target): the same code, vectorized 4 wide instead of 2. No FMA is enabled and
/// no kernel reassociates, so every result is the same bit for bit on either
/// path (the golden outputs do not depend on the CPU). Elsewhere (wasm32 with
/// `simd128`, other targets, or builds for a target that has AVX2) the kernel is
/// compiled for the target as it is.
macro_rules! with_avx2 {
    ($(#[$doc:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)? => $imp:path) => {
        $(#[$doc])*
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2")))]
            {
                #[target_feature(enable = "avx2")]
                unsafe fn avx2($($arg: $ty),*) $(-> $ret)? {
                    $imp($($arg),*)
                }
                if std::arch::is_x86_feature_detected!("avx2") {
                    // SAFETY: the CPU has AVX2 (checked just above).
                    return unsafe { avx2($($arg),*) };
                }
            }
            $imp($($arg),*)
        }
    };
}
pub(crate) use with_avx2;

/// x ← x − f y over the common length.
#[inline(always)]
fn axpy_sub(x: &mut [f64], f: f64, y: &[f64]) {
    for (x, &y) in x.iter_mut().zip(y) {
        *x -= f * y;
    }
}

/// x ← x − f₀y₀ − f₁y₁ − f₂y₂ − f₃y₃, the four updates in this order and each
/// skipped if its factor is zero: the same roundings as four [`axpy_sub`] calls,
/// but x is loaded and stored once when no factor is zero (the common case).
#[inline(always)]
fn axpy4_sub(x: &mut [f64], f: [f64; 4], y: [&[f64]; 4]) {
    if f.iter().any(|&f| f == 0.0) {
        for (&f, y) in f.iter().zip(y) {
            if f != 0.0 {
                axpy_sub(x, f, y);
            }
        }
        return;
    }
    let n = x.len();
    let (y0, y1, y2, y3) = (&y[0][..n], &y[1][..n], &y[2][..n], &y[3][..n]);
    for j in 0..n {
        let mut t = x[j];
        t -= f[0] * y0[j];
        t -= f[1] * y1[j];
        t -= f[2] * y2[j];
        t -= f[3] * y3[j];
        x[j] = t;
    }
}

with_avx2! {
    /// U with UᵀU = upper(N) + diag(rel·N_ii + abs), N's upper triangle row-major (n × n).
    /// False if not positive definite.
    pub(super) fn cholesky_upper(nm: &[f64], u: &mut [f64], n: usize, rel: f64, abs: f64) -> bool => cholesky_upper_impl
}

/// Right-looking, by panels of four rows: each entry of the trailing triangle
/// takes the panel's four updates in one pass (in row order, so with the roundings
/// of one update per row, the textbook order), a quarter of the loads and stores.
#[inline(always)]
fn cholesky_upper_impl(nm: &[f64], u: &mut [f64], n: usize, rel: f64, abs: f64) -> bool {
    for i in 0..n {
        u[i * n..i * n + i].fill(0.0);
        u[i * n + i..(i + 1) * n].copy_from_slice(&nm[i * n + i..(i + 1) * n]);
        u[i * n + i] += rel * u[i * n + i].abs() + abs;
    }
    let mut k0 = 0;
    while k0 < n {
        let kb = (n - k0).min(4);
        // The panel's rows: pivot, scale, and update the panel's later rows.
        for k in k0..k0 + kb {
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
            let (head, tail) = u.split_at_mut((k + 1) * n);
            let rowk = &head[k * n..(k + 1) * n];
            for i in k + 1..k0 + kb {
                let f = rowk[i];
                if f != 0.0 {
                    axpy_sub(&mut tail[(i - k - 1) * n + i..(i - k) * n], f, &rowk[i..]);
                }
            }
        }
        // The trailing rows (a panel of fewer than four rows is the last one).
        let (head, tail) = u.split_at_mut((k0 + kb) * n);
        if kb == 4 {
            let panel = &head[k0 * n..];
            let (r0, r1, r2, r3) = (&panel[..n], &panel[n..2 * n], &panel[2 * n..3 * n], &panel[3 * n..4 * n]);
            for i in k0 + 4..n {
                let rowi = &mut tail[(i - k0 - 4) * n + i..(i - k0 - 3) * n];
                axpy4_sub(rowi, [r0[i], r1[i], r2[i], r3[i]], [&r0[i..], &r1[i..], &r2[i..], &r3[i..]]);
            }
        }
        k0 += kb;
    }
    true
}

with_avx2! {
    /// v ← (UᵀU)⁻¹ v.
    pub(super) fn chol_solve(u: &[f64], n: usize, v: &mut [f64]) => chol_solve_impl
}

#[inline(always)]
fn chol_solve_impl(u: &[f64], n: usize, v: &mut [f64]) {
    // Uᵀ y = v (forward, column-oriented over U's rows), four rows of U per pass
    // over the rest of v (each entry's updates in row order, as one row at a time).
    let mut k0 = 0;
    while k0 < n {
        let kb = (n - k0).min(4);
        for k in k0..k0 + kb {
            let yk = v[k] / u[k * n + k];
            v[k] = yk;
            if yk != 0.0 {
                axpy_sub(&mut v[k + 1..k0 + kb], yk, &u[k * n + k + 1..k * n + k0 + kb]);
            }
        }
        if kb == 4 {
            let (head, rest) = v.split_at_mut(k0 + 4);
            let y = [head[k0], head[k0 + 1], head[k0 + 2], head[k0 + 3]];
            let row = |r: usize| &u[(k0 + r) * n + k0 + 4..(k0 + r + 1) * n];
            axpy4_sub(rest, y, [row(0), row(1), row(2), row(3)]);
        }
        k0 += kb;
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
#[inline(always)]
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
#[inline(always)]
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

    use crate::control::solver::dense::textbook::{cholesky_one_row_at_a_time, solve_one_row_at_a_time};

    /// The panel kernels give the textbook loops' bits, on seeded SPD matrices with
    /// structural zeros (which take the skip paths) and right-hand sides with zeros
    /// and negative zeros, at every size around the panel width and the problems' ~45.
    #[test]
    fn blocked_kernels_are_bit_identical_to_the_textbook_loops() {
        let mut seed = 987u64;
        let mut uniform = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        for n in (1usize..=13).chain([31, 44, 45, 46, 50]) {
            // Rows of B touch one of three column groups or all: N = BBᵀ has zero blocks.
            let b = nalgebra::DMatrix::from_fn(n, n + 2, |i, j| if i % 3 != 0 && i % 3 != j % 3 { 0.0 } else { uniform() });
            let a = &b * b.transpose();
            let mut nm = vec![0.0; n * n];
            for i in 0..n {
                for j in i..n {
                    nm[i * n + j] = a[(i, j)];
                }
            }
            let (mut u, mut u_ref) = (vec![0.0; n * n], vec![0.0; n * n]);
            let ok = cholesky_upper(&nm, &mut u, n, 1e-9, 1e-12);
            assert_eq!(ok, cholesky_one_row_at_a_time(&nm, &mut u_ref, n, 1e-9, 1e-12), "n = {n}");
            assert!(u.iter().zip(&u_ref).all(|(x, y)| x.to_bits() == y.to_bits()), "n = {n}: U differs");
            assert!(ok && (n < 6 || u.iter().any(|&x| x == 0.0)), "n = {n}: the test should factor, with zeros in U");
            let rhs: Vec<f64> = (0..n).map(|i| if i % 4 == 1 { 0.0 } else if i % 7 == 2 { -0.0 } else { uniform() }).collect();
            let (mut x, mut x_ref) = (rhs.clone(), rhs);
            chol_solve(&u, n, &mut x);
            solve_one_row_at_a_time(&u, n, &mut x_ref);
            assert!(x.iter().zip(&x_ref).all(|(x, y)| x.to_bits() == y.to_bits()), "n = {n}: the solve differs");
        }
    }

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
            let rhs: Vec<f64> = (0..n).map(|i| crate::math::sin(i as f64)).collect();
            let mut x = rhs.clone();
            chol_solve(&u, n, &mut x);
            let r = &a * nalgebra::DVector::from_vec(x) - nalgebra::DVector::from_vec(rhs);
            assert!(r.amax() < 1e-9, "n = {n}: residual {}", r.amax());
        }
    }
}
