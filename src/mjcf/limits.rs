//! The physical ranges the loader accepts for each kind of number
//! (`docs/limits.md` lists them with their reasons).
//!
//! Every bound is generous: far beyond any published humanoid (MuJoCo
//! Menagerie, dm_control), yet small enough that no sum or product the
//! loader and the dynamics form from in-range values can overflow. A value
//! outside its range is an error naming the attribute, the value and the range.

/// An inclusive range for one kind of number.
#[derive(Clone, Copy, Debug)]
pub(super) struct Bound {
    /// What the number is, for the message ("a position or length").
    pub quantity: &'static str,
    pub unit: &'static str,
    pub lo: f64,
    pub hi: f64,
}

impl Bound {
    pub fn contains(&self, v: f64) -> bool {
        self.lo <= v && v <= self.hi
    }

    /// The message for a value outside the range, `written` as in the file.
    pub fn violation(&self, written: impl std::fmt::Display) -> String {
        format!(
            "{written} is outside [{}, {}]{}, the range of {} (wider values are unphysical and risk overflow; \
             see docs/limits.md)",
            self.lo,
            self.hi,
            if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) },
            self.quantity
        )
    }
}

/// Positions, offsets, `fromto` end points and sizes (m): 10 km.
pub(super) const LENGTH: Bound = Bound { quantity: "a position or length", unit: "m", lo: -1e4, hi: 1e4 };
/// Masses written on a geom or an `<inertial>` (kg).
pub(super) const MASS: Bound = Bound { quantity: "a mass", unit: "kg", lo: 0.0, hi: 1e5 };
/// Geom densities (kg/m³): about four times osmium's.
pub(super) const DENSITY: Bound = Bound { quantity: "a density", unit: "kg/m³", lo: 0.0, hi: 1e5 };
/// Entries of `diaginertia` and `fullinertia` (kg·m²).
pub(super) const INERTIA: Bound = Bound { quantity: "a moment of inertia", unit: "kg·m²", lo: -1e7, hi: 1e7 };
/// Each gravity component (m/s²); the norm has the same bound.
pub(super) const GRAVITY: Bound = Bound { quantity: "gravity", unit: "m/s²", lo: -1e3, hi: 1e3 };
pub(super) const TIMESTEP: Bound = Bound { quantity: "the time step", unit: "s", lo: 1e-6, hi: 1.0 };
pub(super) const DAMPING: Bound = Bound { quantity: "joint damping", unit: "N·m·s/rad", lo: 0.0, hi: 1e6 };
pub(super) const STIFFNESS: Bound = Bound { quantity: "joint stiffness", unit: "N·m/rad", lo: 0.0, hi: 1e6 };
pub(super) const ARMATURE: Bound = Bound { quantity: "joint armature", unit: "kg·m²", lo: 0.0, hi: 1e6 };
pub(super) const GEAR: Bound = Bound { quantity: "a gear ratio", unit: "", lo: -1e6, hi: 1e6 };
/// Servo gains `kp` (N·m/rad) and `kv` (N·m·s/rad), and `dampratio`.
pub(super) const GAIN: Bound = Bound { quantity: "a servo gain", unit: "", lo: 0.0, hi: 1e6 };
pub(super) const CTRL: Bound = Bound { quantity: "a control limit", unit: "", lo: -1e6, hi: 1e6 };
pub(super) const FORCE: Bound = Bound { quantity: "a force limit", unit: "N·m", lo: -1e6, hi: 1e6 };
/// Angles (joint `range` and `ref`, `euler`, the angle of `axisangle`), in radians.
pub(super) const ANGLE_RAD: Bound = Bound { quantity: "an angle", unit: "rad", lo: -1e3, hi: 1e3 };
/// [`ANGLE_RAD`] for files whose angles are in degrees.
pub(super) const ANGLE_DEG: Bound =
    Bound { quantity: "an angle", unit: "degrees (1000 rad)", lo: -57295.77951308232, hi: 57295.77951308232 };
