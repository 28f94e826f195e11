//! The dense kernels as the textbook writes them, one row of U at a time: the
//! reference that `linalg`'s panel kernels reproduce bit for bit (its tests) and
//! the "before" of `scripts/bench-kernels`. Not compiled into the library.

use super::dot4;

/// The textbook loops the blocked kernels must reproduce bit for bit: one row of U
/// at a time, each update skipped when its factor is zero.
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
        u[k * n + k] = r;
        let inv = 1.0 / r;
        for x in &mut u[k * n + k + 1..(k + 1) * n] {
            *x *= inv;
        }
        for i in k + 1..n {
            let f = u[k * n + i];
            if f != 0.0 {
                for j in i..n {
                    u[i * n + j] -= f * u[k * n + j];
                }
            }
        }
    }
    true
}

pub fn solve_one_row_at_a_time(u: &[f64], n: usize, v: &mut [f64]) {
    for k in 0..n {
        let yk = v[k] / u[k * n + k];
        v[k] = yk;
        if yk != 0.0 {
            for j in k + 1..n {
                v[j] -= u[k * n + j] * yk;
            }
        }
    }
    for k in (0..n).rev() {
        let s = dot4(&u[k * n + k + 1..(k + 1) * n], &v[k + 1..n]);
        v[k] = (v[k] - s) / u[k * n + k];
    }
}

