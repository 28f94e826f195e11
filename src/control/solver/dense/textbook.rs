//! The dense kernels as they were before the panels (git 7f6ff59), one row of U
//! at a time with each update skipped when its factor is zero: the reference
//! that `linalg`'s panel kernels reproduce bit for bit (its tests) and the
//! "before" of `scripts/bench-kernels`. Not compiled into the library.

use super::dot4;

/// U with UᵀU = upper(N) + diag(rel·N_ii + abs), right-looking, one row at a time.
pub fn cholesky_one_row_at_a_time(nm: &[f64], u: &mut [f64], n: usize, rel: f64, abs: f64) -> bool {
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

/// v ← (UᵀU)⁻¹ v, one row of U at a time.
pub fn solve_one_row_at_a_time(u: &[f64], n: usize, v: &mut [f64]) {
    for k in 0..n {
        let yk = v[k] / u[k * n + k];
        v[k] = yk;
        if yk != 0.0 {
            for (x, &ukj) in v[k + 1..n].iter_mut().zip(&u[k * n + k + 1..(k + 1) * n]) {
                *x -= ukj * yk;
            }
        }
    }
    for k in (0..n).rev() {
        let s = dot4(&u[k * n + k + 1..(k + 1) * n], &v[k + 1..n]);
        v[k] = (v[k] - s) / u[k * n + k];
    }
}
