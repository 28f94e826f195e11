//! Articulated-body inertias stored as their three 3×3 blocks.

use super::{skew, Force, Inertia, Matrix3, Matrix6, Motion, Transform};

/// A symmetric 6×6 spatial (articulated) inertia in blocks:
///
/// ```text
/// Iᴬ = [ A   B ]      A = Aᵀ (angular–angular), C = Cᵀ (linear–linear),
///      [ Bᵀ  C ]      f = [A ω + B v;  Bᵀ ω + C v]
/// ```
///
/// Moving one to the parent frame costs three 3×3 rotations and a few skew
/// products instead of two 6×6 products (RBDA §2.8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArticulatedInertia {
    pub a: Matrix3<f64>,
    pub b: Matrix3<f64>,
    pub c: Matrix3<f64>,
}

impl ArticulatedInertia {
    pub const ZERO: ArticulatedInertia = ArticulatedInertia {
        a: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        b: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        c: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// The rigid-body inertia `i` (about the body origin) as blocks.
    #[inline]
    pub fn from_rigid(i: &Inertia) -> ArticulatedInertia {
        ArticulatedInertia { a: i.inertia_origin, b: skew(&i.first_moment), c: Matrix3::identity() * i.mass }
    }

    /// Iᴬ m.
    #[inline]
    pub fn mul_motion(&self, m: &Motion) -> Force {
        Force::new(self.a * m.angular + self.b * m.linear, self.b.tr_mul(&m.angular) + self.c * m.linear)
    }

    /// The same inertia in the parent frame, X* Iᴬ X⁻¹ for `parent_from_body` = (R, t).
    #[inline]
    pub fn in_parent(&self, x: &Transform) -> ArticulatedInertia {
        let r = &x.rotation;
        let a = r * self.a * r.transpose();
        let b = r * self.b * r.transpose();
        let c = r * self.c * r.transpose();
        let t = skew(&x.translation);
        let tc = t * c;
        let bt = b * t;
        // A' − B'T + T B'ᵀ − T C' T, with T B'ᵀ = −(B'T)ᵀ.
        ArticulatedInertia { a: a - bt - bt.transpose() - tc * t, b: b + tc, c }
    }

    /// The full 6×6 matrix.
    pub fn to_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.a);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&self.b);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&self.b.transpose());
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.c);
        m
    }
}

impl std::ops::AddAssign for ArticulatedInertia {
    #[inline]
    fn add_assign(&mut self, o: ArticulatedInertia) {
        self.a += o.a;
        self.b += o.b;
        self.c += o.c;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::Vector3;

    #[test]
    fn block_transform_matches_six_by_six() {
        let i = Inertia::from_com(
            2.0,
            Vector3::new(0.1, -0.2, 0.3),
            Matrix3::new(0.3, 0.01, 0.02, 0.01, 0.2, 0.03, 0.02, 0.03, 0.25),
        );
        let blocks = ArticulatedInertia::from_rigid(&i);
        assert!((blocks.to_matrix() - i.to_matrix()).abs().max() < 1e-15);
        let r = crate::math::quat_from_scaled_axis(&Vector3::new(0.3, -0.5, 0.9)).to_rotation_matrix().into_inner();
        let x = Transform::new(r, Vector3::new(0.4, 0.1, -0.7));
        let n = x.inverse().motion_matrix();
        let want = n.transpose() * blocks.to_matrix() * n;
        let got = blocks.in_parent(&x).to_matrix();
        assert!((want - got).abs().max() < 1e-12, "{}", (want - got).abs().max());
        assert!((i.transformed(&x).to_matrix() - got).abs().max() < 1e-12);
    }
}
