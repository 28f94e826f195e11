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

/// The hinge axis, normalized as MuJoCo does (any nonzero length); a zero axis is an error.
fn hinge_axis(e: &Elem<'_>, src: &Source<'_, '_>) -> Result<Vector3<f64>, ModelError> {
    let axis = Vector3::from(e.numbers::<3>(src, "axis")?.unwrap_or([0.0, 0.0, 1.0]));
    let n2 = axis.norm_squared();
    if n2.is_finite() {
        if n2 < 1e-14 {
            return Err(e.attr_error_named(src, "axis", "the axis is zero"));
        }
        return Ok(axis / n2.sqrt());
    }
    // |axis|² overflows: scale by the largest component first (only the direction counts).
    let scaled = axis / axis.amax();
    Ok(scaled / scaled.norm())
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
    if e.boolean(src, "actuatorgravcomp")? == Some(true) {
        return Err(e.attr_error_named(src, "actuatorgravcomp", "gravity compensation is not supported"));
    }
    let mut spec = JointSpec::new(e.text("name").unwrap_or(""), kind);
    spec.damping = e.non_negative(src, "damping", 0.0, &limits::DAMPING)?;
    spec.armature = e.non_negative(src, "armature", 0.0, &limits::ARMATURE)?;
    spec.frictionloss = e.non_negative(src, "frictionloss", 0.0, &limits::FORCE)?;
    spec.stiffness = e.non_negative(src, "stiffness", 0.0, &limits::STIFFNESS)?;
    if spec.stiffness != 0.0 && ty != Type::Hinge {
        return Err(e.attr_error_named(src, "stiffness", "joint springs are supported on hinge joints only"));
    }
    if ty != Type::Free {
        let range = e.bounded::<2>(src, "actuatorfrcrange", &limits::FORCE)?;
        spec.actuator_force_range =
            resolve_limited(&e, src, compiler, "actuatorfrclimited", "actuatorfrcrange", range)?;
    } else if let Some(attr) = e.own("actuatorfrcrange") {
        return Err(e.attr_error(src, attr, "a free joint cannot be actuated"));
    }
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
            // MuJoCo's springref is a joint position, in the compiler's angle unit for hinges.
            spec.springref =
                compiler.angle(e.bounded_number(src, "springref", compiler.angle_bound())?.unwrap_or(0.0));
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
