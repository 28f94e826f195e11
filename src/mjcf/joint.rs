//! `<joint>` and `<freejoint>` into [`JointSpec`]s.

use super::attrs::{Elem, Limited};
use super::compiler::Compiler;
use super::defaults::{Defaults, Kind};
use super::limits;
use super::schema::{self, check_attributes};
use super::source::Source;
use crate::error::ModelError;
use crate::model::{JointKind, JointSpec};
use crate::spatial::Vector3;
use roxmltree::Node;

/// How far a hinge axis norm may stray from 1 before it is an error rather than
/// rounding (house rule; MuJoCo would normalize any nonzero axis silently).
const AXIS_TOLERANCE: f64 = 1e-3;

#[derive(Clone, Copy, PartialEq, Eq)]
enum Type {
    Free,
    Ball,
    Hinge,
    Slide,
}

const TYPES: [(&str, Type); 4] =
    [("free", Type::Free), ("ball", Type::Ball), ("hinge", Type::Hinge), ("slide", Type::Slide)];

/// MuJoCo's resolution of a `limited` flag against its range (checklimited).
pub(super) fn resolve_limited(
    e: &Elem<'_>,
    src: &Source<'_, '_>,
    compiler: &Compiler,
    flag: &str,
    range: &str,
    values: Option<[f64; 2]>,
) -> Result<Option<(f64, f64)>, ModelError> {
    // MuJoCo's "no range" is the default "0 0".
    let range_given = values.filter(|r| *r != [0.0, 0.0]);
    let limited = match e.limited(src, flag)? {
        Limited::True => true,
        Limited::False => false,
        Limited::Auto if !compiler.autolimits && range_given.is_some() => {
            return Err(e.attr_error_named(
                src,
                range,
                format!("'{range}' is given without '{flag}'; set {flag}=\"true\" or \"false\", or compiler autolimits=\"true\""),
            ));
        }
        Limited::Auto => range_given.is_some(),
    };
    if !limited {
        return Ok(None);
    }
    let [lo, hi] = values.unwrap_or([0.0, 0.0]);
    if lo >= hi {
        return Err(e.attr_error_named(src, range, format!("lower limit must be below upper limit, got [{lo}, {hi}]")));
    }
    Ok(Some((lo, hi)))
}

/// The hinge axis, normalized; zero or clearly non-unit axes are rejected with the fix.
fn hinge_axis(e: &Elem<'_>, src: &Source<'_, '_>) -> Result<Vector3<f64>, ModelError> {
    let axis = Vector3::from(e.numbers::<3>(src, "axis")?.unwrap_or([0.0, 0.0, 1.0]));
    let norm = axis.norm();
    if norm < 1e-12 {
        return Err(e.attr_error_named(src, "axis", "the axis is zero"));
    }
    if (norm - 1.0).abs() > AXIS_TOLERANCE {
        // Scaled by the largest component first, so that a huge axis still gives its direction.
        let scaled = axis / axis.amax();
        let u = scaled / scaled.norm();
        return Err(e.attr_error_named(
            src,
            "axis",
            format!(
                "must be a unit vector, its norm is {norm}; did you mean axis=\"{} {} {}\"?",
                round(u.x),
                round(u.y),
                round(u.z)
            ),
        ));
    }
    Ok(axis / norm)
}

/// Up to 6 significant digits, without trailing noise, for a suggestion the user can paste.
fn round(x: f64) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    let scale = 10f64.powi(5 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

/// A `<joint>` in a body whose default class (childclass or main) is `class`.
pub(super) fn read_joint<'a, 'input: 'a>(
    src: &Source<'_, '_>,
    node: Node<'a, 'input>,
    defaults: &Defaults<'a>,
    class: usize,
    compiler: &Compiler,
) -> Result<JointSpec, ModelError> {
    check_attributes(src, node, &schema::JOINT, false)?;
    let class = defaults.class_of(src, node, class)?;
    let e = Elem::new(node, defaults.inherited(class, Kind::Joint));
    let ty = e.keyword(src, "type", &TYPES)?.unwrap_or(Type::Hinge);
    let kind = match ty {
        Type::Slide => return Err(e.attr_error_named(src, "type", "slide joints are not supported")),
        Type::Free => JointKind::Free,
        Type::Ball => JointKind::Ball,
        Type::Hinge => JointKind::Hinge { axis: hinge_axis(&e, src)? },
    };
    e.require_zero(src, "stiffness", "joint stiffness")?;
    e.require_zero(src, "frictionloss", "joint friction loss")?;
    let mut spec = JointSpec::new(e.text("name").unwrap_or(""), kind);
    spec.damping = e.non_negative(src, "damping", 0.0, &limits::DAMPING)?;
    spec.armature = e.non_negative(src, "armature", 0.0, &limits::ARMATURE)?;
    let range = e.bounded::<2>(src, "range", compiler.angle_bound())?;
    match ty {
        Type::Free => {
            // MuJoCo puts a free joint at the body origin and never limits it.
            if let Some(pos) = e.own("pos") {
                return Err(e.attr_error(src, pos, "a free joint has no position (it moves the body frame)"));
            }
        }
        Type::Ball => {
            spec.anchor = Vector3::from(e.bounded::<3>(src, "pos", &limits::LENGTH)?.unwrap_or([0.0; 3]));
            // A ball limit bounds the rotation angle (range = "0 max"); it is checked as MuJoCo
            // does, but not kept: JointSpec limits are hinge limits.
            let limits = resolve_limited(&e, src, compiler, "limited", "range", range)?;
            if limits.is_some_and(|(lo, _)| lo != 0.0) {
                return Err(e.attr_error_named(src, "range", "the lower limit of a ball joint must be 0"));
            }
        }
        Type::Hinge => {
            spec.anchor = Vector3::from(e.bounded::<3>(src, "pos", &limits::LENGTH)?.unwrap_or([0.0; 3]));
            let limits = resolve_limited(&e, src, compiler, "limited", "range", range)?;
            spec.range = limits.map(|(lo, hi)| (compiler.angle(lo), compiler.angle(hi)));
            spec.reference = compiler.angle(e.bounded_number(src, "ref", compiler.angle_bound())?.unwrap_or(0.0));
        }
        Type::Slide => {}
    }
    Ok(spec)
}

/// A `<freejoint>`: MuJoCo applies no defaults to it.
pub(super) fn read_freejoint(src: &Source<'_, '_>, node: Node<'_, '_>) -> Result<JointSpec, ModelError> {
    check_attributes(src, node, &schema::FREEJOINT, false)?;
    let e = Elem::plain(node);
    if e.keyword(src, "align", &[("false", false), ("auto", false), ("true", true)])? == Some(true) {
        return Err(e.attr_error_named(
            src,
            "align",
            "aligning the free joint with the inertia frame is not supported",
        ));
    }
    Ok(JointSpec::new(e.text("name").unwrap_or(""), JointKind::Free))
}
