//! The kinematic tree: `<worldbody>` and nested `<body>` elements, walked in
//! document order (MuJoCo's body order, hence its qpos layout) and handed to
//! the [`ModelBuilder`] one body at a time.

use super::attrs::Elem;
use super::compiler::{Compiler, InertiaFromGeom};
use super::defaults::{Defaults, MAIN};
use super::geom::{read_geom, read_site, ParsedGeom};
use super::inertia::{check_principal, is_finite, principal_moments, read_inertial};
use super::joint::{read_freejoint, read_joint};
use super::orientation;
use super::schema::{self, check_attributes, element_name};
use super::source::Source;
use super::stats;
use crate::error::{clip, ModelError};
use crate::model::{BodySpec, JointKind, JointSpec, ModelBuilder, RESERVED_IN_BODY_NAMES, RESERVED_IN_JOINT_NAMES};
use crate::spatial::{Inertia, Transform};
use roxmltree::Node;
use std::collections::HashMap;

/// MuJoCo's mjMINVAL: the least total mass from which a centre of mass is computed.
const MIN_MASS: f64 = 1e-15;

/// Builder handle of the world body.
const WORLD: usize = 0;

/// Where a reserved name "was first used".
const RESERVED: usize = usize::MAX;

/// Names seen so far, per MuJoCo namespace, with the byte offset of their first use.
#[derive(Default)]
pub(super) struct Names<'a> {
    bodies: HashMap<&'a str, usize>,
    joints: HashMap<&'a str, usize>,
    geoms: HashMap<&'a str, usize>,
    sites: HashMap<&'a str, usize>,
    /// Joint kinds by name, for the actuators.
    pub joint_kinds: HashMap<&'a str, JointKind>,
}

/// Registers `name` (if not empty) in `map`, or reports where it was first used.
/// Names of the namespaces the model builder generates names in must avoid
/// the characters of [`reserved_chars`].
fn register<'a>(
    src: &Source<'_, '_>,
    map: &mut HashMap<&'a str, usize>,
    what: &str,
    name: &'a str,
    node: Node<'_, '_>,
) -> Result<(), ModelError> {
    if name.is_empty() {
        return Ok(());
    }
    let pos = node.attribute_node("name").map_or(node.range().start, |a| a.range().start);
    let tag = node.tag_name().name();
    if let Some(c) = reserved_chars(what).iter().find(|c| name.contains(**c)) {
        return Err(src.error(
            pos,
            tag,
            format!(
                "attribute 'name': {what} name '{}' contains '{c}', which is reserved for the names the loader \
                 generates (see docs/mjcf-subset.md, \"Names\")",
                clip(name)
            ),
        ));
    }
    stats::name_probes(1);
    match map.insert(name, pos) {
        None => Ok(()),
        Some(RESERVED) => Err(src.error(pos, tag, format!("attribute 'name': '{}' is reserved", clip(name)))),
        Some(first) => Err(src.error(
            pos,
            tag,
            format!("attribute 'name': duplicate {what} name '{}' (first on line {})", clip(name), src.line(first)),
        )),
    }
}

/// The characters a user name of kind `what` may not contain: those of the
/// names [`ModelBuilder`] generates in that namespace.
fn reserved_chars(what: &str) -> &'static [char] {
    match what {
        "body" => RESERVED_IN_BODY_NAMES,
        "joint" => RESERVED_IN_JOINT_NAMES,
        _ => &[],
    }
}

/// Everything the tree walk reads, shared by all bodies.
struct Walk<'s, 'a, 'input> {
    src: &'s Source<'a, 'input>,
    defaults: &'s Defaults<'a>,
    compiler: &'s Compiler,
    names: Names<'a>,
}

/// Reads every `<worldbody>` into `builder`; returns the names seen (for the actuators).
pub(super) fn read_world<'a, 'input: 'a>(
    src: &Source<'a, 'input>,
    sections: &[Node<'a, 'input>],
    defaults: &Defaults<'a>,
    compiler: &Compiler,
    builder: &mut ModelBuilder,
) -> Result<Names<'a>, ModelError> {
    let mut walk = Walk { src, defaults, compiler, names: Names::default() };
    walk.names.bodies.insert("world", RESERVED);
    // The world's own geoms and sites first, as MuJoCo numbers them, then the bodies.
    let mut top = Vec::new();
    for &section in sections {
        if section.attributes().next().is_some() {
            return Err(src.node_error(section, "the world body cannot have attributes"));
        }
        for child in section.children().filter(|n| n.is_element()) {
            match element_name(src, child)? {
                "body" => top.push(child),
                "geom" => walk.add_geom(builder, WORLD, child, MAIN)?,
                "site" => walk.add_site(builder, WORLD, child, MAIN)?,
                "joint" | "freejoint" | "inertial" => {
                    return Err(src.node_error(child, "is not allowed in the world body"));
                }
                tag if schema::IGNORED_BODY_CHILDREN.contains(&tag) => {}
                _ => return Err(src.node_error(child, "is not supported inside <worldbody>")),
            }
        }
    }
    // Depth-first in document order, with an explicit stack: the nesting depth comes from the file.
    let mut stack: Vec<(Node<'a, 'input>, usize, usize)> = top.into_iter().rev().map(|n| (n, WORLD, MAIN)).collect();
    while let Some((node, parent, class)) = stack.pop() {
        let (handle, childclass, children) = walk.body(builder, node, parent, class)?;
        stack.extend(children.into_iter().rev().map(|n| (n, handle, childclass)));
    }
    Ok(walk.names)
}

impl<'s, 'a, 'input: 'a> Walk<'s, 'a, 'input> {
    fn add_geom(
        &mut self,
        builder: &mut ModelBuilder,
        handle: usize,
        node: Node<'a, 'input>,
        class: usize,
    ) -> Result<(), ModelError> {
        let g = read_geom(self.src, node, self.defaults, class, self.compiler)?;
        self.add_parsed_geom(builder, handle, node, &g)
    }

    fn add_parsed_geom(
        &mut self,
        builder: &mut ModelBuilder,
        handle: usize,
        node: Node<'a, 'input>,
        g: &ParsedGeom<'a>,
    ) -> Result<(), ModelError> {
        register(self.src, &mut self.names.geoms, "geom", g.name, node)?;
        builder.add_geom(handle, g.name, g.body_from_geom, g.shape, g.rgba).map_err(|e| self.src.locate(node, e))
    }

    fn add_site(
        &mut self,
        builder: &mut ModelBuilder,
        handle: usize,
        node: Node<'a, 'input>,
        class: usize,
    ) -> Result<(), ModelError> {
        let (name, pose) = read_site(self.src, node, self.defaults, class, self.compiler)?;
        self.add_parsed_site(builder, handle, node, name, pose)
    }

    fn add_parsed_site(
        &mut self,
        builder: &mut ModelBuilder,
        handle: usize,
        node: Node<'a, 'input>,
        name: &'a str,
        pose: Transform,
    ) -> Result<(), ModelError> {
        register(self.src, &mut self.names.sites, "site", name, node)?;
        builder.add_site(handle, name, pose).map_err(|e| self.src.locate(node, e))
    }

    /// One `<body>` under builder handle `parent`; returns its handle, the class its
    /// children inherit, and its child bodies.
    fn body(
        &mut self,
        builder: &mut ModelBuilder,
        node: Node<'a, 'input>,
        parent: usize,
        inherited_class: usize,
    ) -> Result<(usize, usize, Vec<Node<'a, 'input>>), ModelError> {
        let src = self.src;
        check_attributes(src, node, &schema::BODY, false)?;
        let e = Elem::plain(node);
        if e.boolean(src, "mocap")? == Some(true) {
            return Err(e.attr_error_named(src, "mocap", "mocap bodies are not supported"));
        }
        e.require_zero(src, "gravcomp", "gravity compensation")?;
        let class = match e.get("childclass") {
            None => inherited_class,
            Some(attr) => self
                .defaults
                .find(attr.value)
                .ok_or_else(|| e.attr_error(src, attr, format!("unknown default class '{}'", clip(attr.value))))?,
        };
        // An empty name makes the builder name the body after its MuJoCo body id.
        let name = e.text("name").unwrap_or("");
        register(src, &mut self.names.bodies, "body", name, node)?;
        let name = name.to_string();
        let parent_from_body = orientation::pose(&e, src, self.compiler)?;

        let mut joints: Vec<JointSpec> = Vec::new();
        let mut inertial: Option<Inertia> = None;
        let mut geoms = Vec::new();
        let mut sites = Vec::new();
        let mut children = Vec::new();
        for child in node.children().filter(|n| n.is_element()) {
            match element_name(src, child)? {
                "body" => children.push(child),
                "inertial" => {
                    if inertial.is_some() {
                        return Err(src.node_error(child, "a body may have only one <inertial>"));
                    }
                    inertial = Some(read_inertial(src, child, self.compiler)?);
                }
                tag @ ("joint" | "freejoint") => {
                    let spec = if tag == "joint" {
                        read_joint(src, child, self.defaults, class, self.compiler)?
                    } else {
                        read_freejoint(src, child)?
                    };
                    self.check_joint(child, &spec, &joints, parent)?;
                    joints.push(spec);
                }
                "geom" => geoms.push((child, read_geom(src, child, self.defaults, class, self.compiler)?)),
                "site" => sites.push((child, read_site(src, child, self.defaults, class, self.compiler)?)),
                tag if schema::IGNORED_BODY_CHILDREN.contains(&tag) => {}
                _ => return Err(src.node_error(child, "is not supported inside <body>")),
            }
        }
        let inertia = self.body_inertia(&e, inertial, &geoms)?;
        let spec = BodySpec { name, parent_from_body, joints, inertia };
        let handle = builder.add_body(parent, spec).map_err(|err| src.locate(node, err))?;
        for (child, g) in &geoms {
            self.add_parsed_geom(builder, handle, *child, g)?;
        }
        for (child, (site_name, pose)) in sites {
            self.add_parsed_site(builder, handle, child, site_name, pose)?;
        }
        Ok((handle, class, children))
    }

    /// MuJoCo's per-body joint rules: unique names, a free joint alone in a
    /// top-level body, at most 6 degrees of freedom, nothing rotational after a ball.
    fn check_joint(
        &mut self,
        node: Node<'a, 'input>,
        spec: &JointSpec,
        earlier: &[JointSpec],
        parent: usize,
    ) -> Result<(), ModelError> {
        let src = self.src;
        let name: &'a str = node.attribute("name").unwrap_or("");
        register(src, &mut self.names.joints, "joint", name, node)?;
        if !name.is_empty() {
            stats::name_probes(1);
            self.names.joint_kinds.insert(name, spec.kind);
        }
        let free = spec.kind == JointKind::Free;
        if free && parent != WORLD {
            return Err(
                src.node_error(node, "a free joint is only allowed in a top-level body (a child of <worldbody>)")
            );
        }
        if (free && !earlier.is_empty()) || earlier.iter().any(|j| j.kind == JointKind::Free) {
            return Err(src.node_error(node, "a free joint must be the only joint of its body"));
        }
        if earlier.iter().any(|j| j.kind == JointKind::Ball) {
            return Err(src.node_error(node, "no rotational joint may follow a ball joint in the same body"));
        }
        let dofs: usize = earlier.iter().map(|j| j.kind.nv()).sum::<usize>() + spec.kind.nv();
        if dofs > 6 {
            return Err(src.node_error(node, "a body may have at most 6 degrees of freedom"));
        }
        Ok(())
    }

    /// The body's inertia in its frame, from `<inertial>` or its geoms per `inertiafromgeom`.
    fn body_inertia(
        &self,
        e: &Elem<'_>,
        inertial: Option<Inertia>,
        geoms: &[(Node<'a, 'input>, ParsedGeom<'a>)],
    ) -> Result<Inertia, ModelError> {
        let use_geoms = match self.compiler.inertia_from_geom {
            InertiaFromGeom::True => true,
            InertiaFromGeom::Auto => inertial.is_none(),
            InertiaFromGeom::False => false,
        };
        if !use_geoms {
            return Ok(inertial.unwrap_or(Inertia::ZERO));
        }
        let counted: Vec<Inertia> = geoms.iter().filter_map(|(_, g)| g.inertia).collect();
        let total = counted.iter().fold(Inertia::ZERO, |acc, i| acc + *i);
        if counted.len() > 1 && total.mass < MIN_MASS {
            return Err(e.error(self.src, "the geoms of this body have no mass, so its centre of mass is undefined"));
        }
        let moments = principal_moments(&total.inertia_com())
            .filter(|_| is_finite(&total))
            .ok_or_else(|| e.error(self.src, "the mass properties of the geoms overflow (values too large)"))?;
        check_principal(total.mass, &moments).map_err(|m| e.error(self.src, m))?;
        Ok(total)
    }
}
