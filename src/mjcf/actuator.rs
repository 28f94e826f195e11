//! `<actuator>`: motors on hinge and ball joints.

use super::attrs::Elem;
use super::compiler::Compiler;
use super::defaults::{Defaults, Kind, MAIN};
use super::joint::resolve_limited;
use super::limits;
use super::schema::{self, check_attributes, element_name};
use super::source::Source;
use super::stats;
use crate::error::{clip, ModelError};
use crate::model::{JointKind, ModelBuilder};
use roxmltree::Node;
use std::collections::HashMap;

/// Transmissions other than a joint.
const OTHER_TRANSMISSIONS: [&str; 6] = ["jointinparent", "tendon", "site", "refsite", "cranksite", "slidersite"];

/// Reads one `<actuator>` section. `joints` maps joint names to their kinds.
pub(super) fn read_actuators<'a, 'input: 'a>(
    src: &Source<'_, '_>,
    section: Node<'a, 'input>,
    defaults: &Defaults<'a>,
    compiler: &Compiler,
    joints: &HashMap<&'a str, JointKind>,
    names: &mut HashMap<&'a str, usize>,
    builder: &mut ModelBuilder,
) -> Result<(), ModelError> {
    check_attributes(src, section, &schema::Rules { supported: &[], ignored: &[], not_in_default: &[] }, false)?;
    for node in section.children().filter(|n| n.is_element()) {
        match element_name(src, node)? {
            "motor" => read_motor(src, node, defaults, compiler, joints, names, builder)?,
            _ => return Err(src.node_error(node, "actuators other than <motor> are not supported")),
        }
    }
    Ok(())
}

fn read_motor<'a, 'input: 'a>(
    src: &Source<'_, '_>,
    node: Node<'a, 'input>,
    defaults: &Defaults<'a>,
    compiler: &Compiler,
    joints: &HashMap<&'a str, JointKind>,
    names: &mut HashMap<&'a str, usize>,
    builder: &mut ModelBuilder,
) -> Result<(), ModelError> {
    for name in OTHER_TRANSMISSIONS {
        if let Some(attr) = node.attribute_node(name) {
            return Err(src.error(
                attr.range().start,
                "motor",
                format!("attribute '{name}': only joint transmissions are supported"),
            ));
        }
    }
    check_attributes(src, node, &schema::MOTOR, false)?;
    let class = defaults.class_of(src, node, MAIN)?;
    let e = Elem::new(node, defaults.inherited(class, Kind::Motor));
    let name = e.text("name").unwrap_or("");
    if !name.is_empty() {
        stats::name_probes(1);
        if let Some(first) = names.insert(name, e.pos) {
            return Err(e.attr_error_named(
                src,
                "name",
                format!("duplicate actuator name '{}' (first on line {})", clip(name), src.line(first)),
            ));
        }
    }
    let joint = e.text("joint").ok_or_else(|| e.error(src, "attribute 'joint' is required (the transmission)"))?;
    stats::name_probes(1);
    let kind = joints
        .get(joint)
        .copied()
        .ok_or_else(|| e.attr_error_named(src, "joint", format!("unknown joint '{}'", clip(joint))))?;
    let gear = e.overlay::<6>(src, "gear", [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], &limits::GEAR)?;
    // MuJoCo reads gear[0] for a hinge and gear[0..3] (the torque axis) for a ball;
    // a nonzero entry it would skip is a mistake worth reporting.
    let used = match kind {
        JointKind::Hinge { .. } => 1,
        JointKind::Ball => 3,
        JointKind::Free => {
            return Err(e.attr_error_named(
                src,
                "joint",
                format!("motors on free joint '{}' are not supported", clip(joint)),
            ));
        }
    };
    if gear.iter().skip(used).any(|g| *g != 0.0) {
        return Err(e.attr_error_named(
            src,
            "gear",
            format!("a motor on a {} joint uses only the first {used} gear value(s), got {gear:?}", kind_name(kind)),
        ));
    }
    let ctrl_range = resolve_limited(
        &e,
        src,
        compiler,
        "ctrllimited",
        "ctrlrange",
        e.bounded::<2>(src, "ctrlrange", &limits::CTRL)?,
    )?;
    let force_range = resolve_limited(
        &e,
        src,
        compiler,
        "forcelimited",
        "forcerange",
        e.bounded::<2>(src, "forcerange", &limits::FORCE)?,
    )?;
    builder
        .add_motor(name, joint, [gear[0], gear[1], gear[2]], ctrl_range, force_range)
        .map_err(|err| src.locate(node, err))
}

fn kind_name(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Free => "free",
        JointKind::Ball => "ball",
        JointKind::Hinge { .. } => "hinge",
    }
}
