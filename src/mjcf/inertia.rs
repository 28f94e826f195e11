//! Mass properties: `<inertial>` elements and MuJoCo's inertia of primitive
//! geoms (mjCGeom::GetVolume / SetInertia), all expressed in the body frame.

use super::attrs::Elem;
use super::compiler::Compiler;
use super::geom::GeomKind;
use super::limits;
use super::orientation;
use super::schema::{self, check_attributes, check_exclusive, ORIENTATION};
use super::source::Source;
use crate::error::ModelError;
use crate::spatial::{Inertia, Matrix3, Vector3};
use roxmltree::Node;
use std::f64::consts::PI;

/// MuJoCo's mjEPS, the smallest eigenvalue a full inertia may have.
const EPS: f64 = 1e-14;

/// Volume of a primitive geom from its (half-)sizes.
pub(super) fn geom_volume(kind: GeomKind, size: [f64; 3]) -> f64 {
    let [a, b, c] = size;
    match kind {
        GeomKind::Sphere => 4.0 * PI * a * a * a / 3.0,
        GeomKind::Capsule => PI * (a * a * 2.0 * b + 4.0 * a * a * a / 3.0),
        GeomKind::Cylinder => PI * a * a * 2.0 * b,
        GeomKind::Box => 8.0 * a * b * c,
        GeomKind::Plane => 0.0,
    }
}

/// Principal moments of a primitive geom of mass `m`, about its centre in its own axes.
pub(super) fn geom_principal_inertia(kind: GeomKind, size: [f64; 3], m: f64) -> Vector3<f64> {
    let [a, b, c] = size;
    match kind {
        GeomKind::Sphere => Vector3::repeat(2.0 * m * a * a / 5.0),
        GeomKind::Capsule => {
            // A cylinder plus two hemispheres displaced along z, as MuJoCo computes it.
            let (r, h) = (a, 2.0 * b);
            let sphere_mass = m * 4.0 * r / (4.0 * r + 3.0 * h);
            let cylinder_mass = m - sphere_mass;
            let sphere_inertia = 2.0 * sphere_mass * r * r / 5.0;
            let axial = cylinder_mass * r * r / 2.0 + sphere_inertia;
            let transverse = cylinder_mass * (3.0 * r * r + h * h) / 12.0
                + sphere_inertia
                + sphere_mass * h * (3.0 * r + 2.0 * h) / 8.0;
            Vector3::new(transverse, transverse, axial)
        }
        GeomKind::Cylinder => {
            let h = 2.0 * b;
            let transverse = m * (3.0 * a * a + h * h) / 12.0;
            Vector3::new(transverse, transverse, m * a * a / 2.0)
        }
        GeomKind::Box => Vector3::new(m * (b * b + c * c) / 3.0, m * (a * a + c * c) / 3.0, m * (a * a + b * b) / 3.0),
        GeomKind::Plane => Vector3::zeros(),
    }
}

/// MuJoCo's test of physical principal moments: non-negative, and A + B >= C for every ordering.
pub(super) fn check_principal(mass: f64, moments: &Vector3<f64>) -> Result<(), String> {
    // A relative slack for rounding in computed eigenvalues; MuJoCo's own test is exact,
    // and written values are checked exactly by the caller.
    let slack = 1e-9 * moments.iter().map(|m| m.abs()).sum::<f64>();
    if mass < 0.0 || moments.iter().any(|m| *m < -slack) {
        return Err(format!(
            "mass and inertia must not be negative (mass {mass}, principal moments {:?})",
            moments.as_slice()
        ));
    }
    let [a, b, c] = [moments.x, moments.y, moments.z];
    if a + b < c - slack || a + c < b - slack || b + c < a - slack {
        return Err(format!(
            "principal moments {:?} violate the triangle inequality A + B >= C (no rigid body has them)",
            moments.as_slice()
        ));
    }
    Ok(())
}

/// Eigenvalues of a symmetric matrix; `None` unless every entry is finite (the
/// iteration is bounded too, so no input can make it spin).
pub(super) fn principal_moments(m: &Matrix3<f64>) -> Option<Vector3<f64>> {
    if !m.iter().all(|x| x.is_finite()) {
        return None;
    }
    nalgebra::SymmetricEigen::try_new(*m, f64::EPSILON, 1000).map(|e| e.eigenvalues)
}

/// True if every part of the inertia is finite (huge sizes or offsets can overflow).
pub(super) fn is_finite(i: &Inertia) -> bool {
    i.mass.is_finite() && i.first_moment.iter().all(|x| x.is_finite()) && i.inertia_origin.iter().all(|x| x.is_finite())
}

/// `<inertial>`: mass, centre of mass and inertia in the body frame.
pub(super) fn read_inertial(
    src: &Source<'_, '_>,
    node: Node<'_, '_>,
    compiler: &Compiler,
) -> Result<Inertia, ModelError> {
    check_attributes(src, node, &schema::INERTIAL, false)?;
    let mut group = ORIENTATION.to_vec();
    group.push("fullinertia");
    check_exclusive(src, node, &group)?;
    let e = Elem::plain(node);
    // Both are required by MuJoCo.
    let pos =
        e.bounded::<3>(src, "pos", &limits::LENGTH)?.ok_or_else(|| e.error(src, "attribute 'pos' is required"))?;
    if e.get("mass").is_none() {
        return Err(e.error(src, "attribute 'mass' is required"));
    }
    let mass = e.non_negative(src, "mass", 0.0, &limits::MASS)?;
    let diag = e.numbers::<3>(src, "diaginertia")?;
    let full = e.numbers::<6>(src, "fullinertia")?;
    let inertia_com = match (diag, full) {
        (Some(_), Some(_)) => {
            return Err(e.attr_error_named(src, "fullinertia", "give either 'diaginertia' or 'fullinertia', not both"))
        }
        (Some(d), None) => {
            let d = Vector3::from(d);
            if d.iter().any(|v| *v < 0.0) {
                return Err(e.attr_error_named(
                    src,
                    "diaginertia",
                    format!("must not be negative, got {:?}", d.as_slice()),
                ));
            }
            e.bounded::<3>(src, "diaginertia", &limits::INERTIA)?;
            check_principal(mass, &d).map_err(|m| e.attr_error_named(src, "diaginertia", m))?;
            let r = orientation::rotation(&e, src, compiler)?;
            r * Matrix3::from_diagonal(&d) * r.transpose()
        }
        (None, Some([ixx, iyy, izz, ixy, ixz, iyz])) => {
            e.bounded::<6>(src, "fullinertia", &limits::INERTIA)?;
            let m = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
            let eig = principal_moments(&m)
                .ok_or_else(|| e.attr_error_named(src, "fullinertia", "the eigenvalues could not be computed"))?;
            if eig.iter().any(|v| *v < EPS) {
                return Err(e.attr_error_named(
                    src,
                    "fullinertia",
                    format!("the matrix must be positive definite, its eigenvalues are {:?}", eig.as_slice()),
                ));
            }
            check_principal(mass, &eig).map_err(|msg| e.attr_error_named(src, "fullinertia", msg))?;
            m
        }
        // MuJoCo allows a point mass; whether it may move is decided by the model build.
        (None, None) => Matrix3::zeros(),
    };
    let inertia = Inertia::from_com(mass, Vector3::from(pos), inertia_com);
    if !is_finite(&inertia) {
        return Err(e.error(src, "the mass properties overflow (values too large)"));
    }
    Ok(inertia)
}
