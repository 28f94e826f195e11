//! The library computes its transcendental functions through `ptsc::math`
//! (one implementation, the `libm` crate, on every target), so that the
//! native build and the wasm package give the same bits. This test keeps the
//! std methods (`x.sin()`, whose result is the C library's natively) and
//! nalgebra's rotations that call them out of `src/`.

use std::path::Path;

/// Calls that would take the platform's sine, cosine … (std's f64 methods,
/// and nalgebra's rotation constructors and logarithms built on them).
const FORBIDDEN: &[&str] = &[
    ".sin()", ".cos()", ".tan()", ".sin_cos()", ".asin()", ".acos()", ".atan()", ".atan2(", ".sinh()", ".cosh()", ".tanh()",
    ".exp()", ".exp2()", ".exp_m1()", ".ln()", ".ln_1p()", ".log(", ".log2()", ".log10()", ".powf(", ".cbrt()", ".hypot(",
    "from_axis_angle(", "from_scaled_axis(", ".scaled_axis()", ".axis_angle()", ".angle()", "from_euler_angles(",
    ".euler_angles()", ".slerp(", "UnitQuaternion::from_matrix(", "Rotation3::from_matrix(",
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn the_library_takes_its_transcendentals_from_one_libm() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    assert!(files.len() > 50, "{} files under src/", files.len());
    let mut found = Vec::new();
    for f in &files {
        let rel = f.strip_prefix(&src).unwrap().to_string_lossy().replace('\\', "/");
        // ptsc::math is where they live (its own test compares with nalgebra's).
        if rel == "math.rs" {
            continue;
        }
        for (n, line) in std::fs::read_to_string(f).unwrap().lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for pat in FORBIDDEN {
                // A name must start there (`quat_from_scaled_axis(` is ptsc::math's).
                let starts_name = |i: usize| i == 0 || !code[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_');
                if code.match_indices(pat).any(|(i, _)| pat.starts_with('.') || starts_name(i)) {
                    found.push(format!("src/{rel}:{}: {pat} in `{}`", n + 1, line.trim()));
                }
            }
        }
    }
    assert!(found.is_empty(), "use ptsc::math's functions instead (src/math.rs says why):\n{}", found.join("\n"));
}
