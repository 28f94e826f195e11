//! `cargo run --release --manifest-path scripts/bench-kernels/Cargo.toml`: the
//! dense solver's Cholesky of N and its two triangular solves as they were before
//! the panels (one row of U at a time, `dense/textbook.rs`), as the panel
//! kernels of `src/control/solver/dense/linalg.rs` (AVX2 where the CPU has it) and
//! as faer's (`llt` in place, lower and upper triangular solves, sequential), on
//! seeded SPD matrices of the level problems' sizes. Median ns per call.

#[path = "../../../src/control/solver/dense/linalg.rs"]
#[allow(dead_code, unused_imports)]
mod linalg;
#[path = "../../../src/control/solver/dense/textbook.rs"]
#[allow(dead_code)]
mod textbook;
use linalg::dot4;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{cholesky_in_place, cholesky_in_place_scratch, LltRegularization};
use faer::{Mat, Par};
use std::hint::black_box;
use std::time::Instant;

fn median_ns(mut f: impl FnMut()) -> f64 {
    let mut s: Vec<f64> = (0..101)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..200 {
                f();
            }
            t.elapsed().as_secs_f64() * 1e9 / 200.0
        })
        .collect();
    s.sort_by(|a, b| a.total_cmp(b));
    s[50]
}

fn main() {
    let mut seed = 5u64;
    let mut uniform = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    println!("cpu: {}", std::fs::read_to_string("/proc/cpuinfo").unwrap().lines().find(|l| l.starts_with("model name")).unwrap_or(""));
    println!("n chol_before chol_panel chol_faer solve_before solve_panel solve_faer (ns per call, median of 101 batches of 200)");
    for n in [30usize, 45, 50] {
        let b: Vec<f64> = (0..n * (n + 5)).map(|_| uniform()).collect();
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                let mut s = 0.0;
                for k in 0..n + 5 {
                    s += b[i * (n + 5) + k] * b[j * (n + 5) + k];
                }
                a[i * n + j] = s;
            }
        }
        let mut nm = vec![0.0; n * n];
        for i in 0..n {
            for j in i..n {
                nm[i * n + j] = a[i * n + j];
            }
        }
        let mut u = vec![0.0; n * n];
        let t_old = median_ns(|| {
            black_box(textbook::cholesky_one_row_at_a_time(black_box(&nm), &mut u, n, 1e-9, 0.0));
        });
        let t_new = median_ns(|| {
            black_box(linalg::cholesky_upper(black_box(&nm), &mut u, n, 1e-9, 0.0));
        });
        let am = Mat::<f64>::from_fn(n, n, |i, j| a[i * n + j]);
        let mut l = am.clone();
        let mut buf = MemBuffer::new(cholesky_in_place_scratch::<f64>(n, Par::Seq, Default::default()));
        let t_faer = median_ns(|| {
            l.copy_from(&am);
            let stack = MemStack::new(&mut buf);
            black_box(cholesky_in_place(l.as_mut(), LltRegularization::default(), Par::Seq, stack, Default::default()).is_ok());
        });
        let rhs: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let mut v = rhs.clone();
        let s_old = median_ns(|| {
            v.copy_from_slice(&rhs);
            textbook::solve_one_row_at_a_time(black_box(&u), n, &mut v);
        });
        let s_new = median_ns(|| {
            v.copy_from_slice(&rhs);
            linalg::chol_solve(black_box(&u), n, &mut v);
        });
        let rm = Mat::<f64>::from_fn(n, 1, |i, _| rhs[i]);
        let mut x = rm.clone();
        let s_faer = median_ns(|| {
            x.copy_from(&rm);
            faer::linalg::triangular_solve::solve_lower_triangular_in_place(l.as_ref(), x.as_mut(), Par::Seq);
            faer::linalg::triangular_solve::solve_upper_triangular_in_place(l.as_ref().transpose(), x.as_mut(), Par::Seq);
            black_box(&x);
        });
        println!("{n} {t_old:.0} {t_new:.0} {t_faer:.0}  {s_old:.0} {s_new:.0} {s_faer:.0}");
    }
}
