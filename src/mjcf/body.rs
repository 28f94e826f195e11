//! The kinematic tree: `<worldbody>` and nested `<body>` elements, walked in
//! document order (MuJoCo's body order, hence its qpos layout) and handed to
//! the [`ModelBuilder`] one body at a time.

use super::attrs::Elem;
use super::asset::Assets;
use super::compiler::{Compiler, InertiaFromGeom};
use super::defaults::{Defaults, MAIN};
use super::geom::{read_geom, read_site, ParsedGeom};
use super::inertia::{check_principal, is_finite, principal_moments, read_inertial};
use super::joint::{read_freejoint, read_joint};
use super::orientation;
use super::schema::{self, check_attributes, element_name};
use super::source::{reported, Source};
use super::stats;
use crate::error::{clip, ModelError};
use crate::model::{BodySpec, JointKind, JointSpec, ModelBuilder, RESERVED_IN_BODY_NAMES, RESERVED_IN_JOINT_NAMES};
use crate::spatial::{Inertia, Transform};
use roxmltree::Node;
use std::collections::{HashMap, HashSet};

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
    /// Joints of elements that had a problem (already reported): later
    /// references to them are not reported again as unknown.
    pub failed_joints: HashSet<&'a str>,
}

impl Names<'_> {
    /// True if `joint` is unknown only because its element had a reported problem.
    pub fn joint_failed(&self, joint: &str) -> bool {
        self.failed_joints.contains(joint)
    }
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
    assets: &'s Assets<'s>,
    names: Names<'a>,
    /// Mesh geoms seen (not kept in the model).
    mesh_geoms: usize,
}

/// A body or geom/site/joint element to read, with the pose of the `<frame>`s
/// around it (`None`: no frame) and the class its defaults come from.
#[derive(Clone, Copy)]
struct Item<'a, 'input> {
    node: Node<'a, 'input>,
    prefix: Option<Transform>,
    class: usize,
}

/// `prefix · pose`, or `pose` itself without a frame (so that files without
/// frames give the same bits as before frames were read).
fn compose(prefix: Option<Transform>, pose: Transform) -> Transform {
    match prefix {
        Some(p) => p * pose,
        None => pose,
    }
}

/// The children of a body (or the world), with `<frame>`s flattened: each
/// frame's children are listed in its place, with the frame's pose and
/// childclass. Frame problems are reported and the frame skipped.
fn flatten<'a, 'input: 'a>(
    src: &Source<'_, '_>,
    defaults: &Defaults<'a>,
    compiler: &Compiler,
    node: Node<'a, 'input>,
    class: usize,
) -> Vec<Item<'a, 'input>> {
    let mut out = Vec::new();
    let mut stack: Vec<Item<'a, 'input>> =
        node.children().filter(|n| n.is_element()).rev().map(|n| Item { node: n, prefix: None, class }).collect();
    while let Some(item) = stack.pop() {
        if item.node.tag_name().name() != "frame" || item.node.tag_name().namespace().is_some() {
            out.push(item);
            continue;
        }
        let frame = item.node;
        if src.collect(check_attributes(src, frame, &schema::FRAME, false)).is_none() {
            continue;
        }
        let e = Elem::plain(frame);
        let Some(pose) = src.collect(orientation::pose(&e, src, compiler)) else { continue };
        let class = match e.get("childclass") {
            None => item.class,
            Some(attr) => match defaults.find(attr.value) {
                Some(c) => c,
                None => {
                    src.report(e.attr_error(src, attr, format!("unknown default class '{}'", clip(attr.value))));
                    continue;
                }
            },
        };
        let prefix = Some(compose(item.prefix, pose));
        stack.extend(frame.children().filter(|n| n.is_element()).rev().map(|n| Item { node: n, prefix, class }));
    }
    out
}

/// Reads every `<worldbody>` into `builder`; returns the names seen (for the
/// actuators). Problems are reported to `src`; a body with a problem is
/// skipped with its subtree.
pub(super) fn read_world<'a, 'input: 'a>(
    src: &Source<'a, 'input>,
    sections: &[Node<'a, 'input>],
    defaults: &Defaults<'a>,
    compiler: &Compiler,
    assets: &Assets,
    builder: &mut ModelBuilder,
) -> Result<Names<'a>, ModelError> {
    let mut walk = Walk { src, defaults, compiler, assets, names: Names::default(), mesh_geoms: 0 };
    walk.names.bodies.insert("world", RESERVED);
    // The world's own geoms and sites first, as MuJoCo numbers them, then the bodies.
    let mut top = Vec::new();
    for &section in sections {
        if section.attributes().next().is_some() {
            src.report(src.node_error(section, "the world body cannot have attributes"));
        }
        for item in flatten(src, defaults, compiler, section, MAIN) {
            let child = item.node;
            let Some(tag) = src.collect(element_name(src, child)) else { continue };
            let result = match tag {
                "body" => {
                    top.push(item);
                    Ok(())
                }
                "geom" => walk.add_geom(builder, WORLD, item),
                "site" => walk.add_site(builder, WORLD, item),
                "joint" | "freejoint" | "inertial" => Err(src.node_error(child, "is not allowed in the world body")),
                tag if schema::IGNORED_BODY_CHILDREN.contains(&tag) => Ok(()),
                _ => Err(src.node_error(child, "is not supported inside <worldbody>")),
            };
            src.collect(result);
        }
    }
    // Depth-first in document order, with an explicit stack: the nesting depth comes from the file.
    let mut stack: Vec<(Item<'a, 'input>, usize)> = top.into_iter().rev().map(|n| (n, WORLD)).collect();
    while let Some((item, parent)) = stack.pop() {
        match walk.body(builder, item, parent) {
            Ok((handle, children)) => stack.extend(children.into_iter().rev().map(|n| (n, handle))),
            Err(err) => {
                src.report(err);
                walk.fail_subtree(item.node);
            }
        }
    }
    if walk.mesh_geoms > 0 {
        builder.add_warning(format!(
            "{} mesh geom(s) are read but not kept: they are not drawn and give no contact points \
             (a mesh file is read only for the mass of a body without <inertial>)",
            walk.mesh_geoms
        ));
    }
    Ok(walk.names)
}

impl<'s, 'a, 'input: 'a> Walk<'s, 'a, 'input> {
    /// Marks every joint in the subtree of a body that was skipped, so that
    /// actuators on them are not reported again.
    fn fail_subtree(&mut self, node: Node<'a, 'input>) {
        for joint in node.descendants().filter(|n| matches!(n.tag_name().name(), "joint" | "freejoint")) {
            if let Some(name) = joint.attribute("name") {
                self.names.failed_joints.insert(name);
            }
        }
    }

    fn add_geom(&mut self, builder: &mut ModelBuilder, handle: usize, item: Item<'a, 'input>) -> Result<(), ModelError> {
        let g = read_geom(self.src, item.node, self.defaults, item.class, self.compiler, self.assets)?;
        let g = if let Some(p) = &item.prefix { g.moved(p) } else { g };
        self.add_parsed_geom(builder, handle, item.node, &g)
    }

    fn add_parsed_geom(
        &mut self,
        builder: &mut ModelBuilder,
        handle: usize,
        node: Node<'a, 'input>,
        g: &ParsedGeom<'a>,
    ) -> Result<(), ModelError> {
        register(self.src, &mut self.names.geoms, "geom", g.name, node)?;
        match g.shape {
            Some(shape) => {
                builder.add_geom(handle, g.name, g.body_from_geom, shape, g.rgba).map_err(|e| self.src.locate(node, e))
            }
            // A mesh geom: its shape is in a file this loader does not read.
            None => {
                self.mesh_geoms += 1;
                Ok(())
            }
        }
    }

    fn add_site(&mut self, builder: &mut ModelBuilder, handle: usize, item: Item<'a, 'input>) -> Result<(), ModelError> {
        let (name, pose) = read_site(self.src, item.node, self.defaults, item.class, self.compiler)?;
        self.add_parsed_site(builder, handle, item.node, name, compose(item.prefix, pose))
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

    /// One `<body>` under builder handle `parent`; returns its handle and its
    /// child bodies (with the class they inherit). A problem in one of its
    /// geoms, sites, joints or its inertial is reported and that element
    /// skipped; the body itself is then not added (an error is returned), so
    /// that its subtree is skipped too.
    fn body(
        &mut self,
        builder: &mut ModelBuilder,
        item: Item<'a, 'input>,
        parent: usize,
    ) -> Result<(usize, Vec<Item<'a, 'input>>), ModelError> {
        let src = self.src;
        let node = item.node;
        check_attributes(src, node, &schema::BODY, false)?;
        let e = Elem::plain(node);
        if e.boolean(src, "mocap")? == Some(true) {
            return Err(e.attr_error_named(src, "mocap", "mocap bodies are not supported"));
        }
        e.require_zero(src, "gravcomp", "gravity compensation")?;
        let class = match e.get("childclass") {
            None => item.class,
            Some(attr) => self
                .defaults
                .find(attr.value)
                .ok_or_else(|| e.attr_error(src, attr, format!("unknown default class '{}'", clip(attr.value))))?,
        };
        // An empty name makes the builder name the body after its MuJoCo body id.
        let name = e.text("name").unwrap_or("");
        register(src, &mut self.names.bodies, "body", name, node)?;
        let name = name.to_string();
        let parent_from_body = compose(item.prefix, orientation::pose(&e, src, self.compiler)?);

        let mut joints: Vec<JointSpec> = Vec::new();
        let mut inertial: Option<Inertia> = None;
        let mut inertial_seen = false;
        let mut geoms = Vec::new();
        let mut sites = Vec::new();
        let mut children = Vec::new();
        let mut failed = false;
        for child_item in flatten(src, self.defaults, self.compiler, node, class) {
            let child = child_item.node;
            let in_frame = child_item.prefix.is_some();
            let result: Result<(), ModelError> = (|| {
                match element_name(src, child)? {
                    "body" => children.push(child_item),
                    "inertial" => {
                        if in_frame {
                            return Err(src.node_error(child, "an <inertial> cannot be inside a <frame>"));
                        }
                        if std::mem::replace(&mut inertial_seen, true) {
                            return Err(src.node_error(child, "a body may have only one <inertial>"));
                        }
                        inertial = Some(read_inertial(src, child, self.compiler)?);
                    }
                    tag @ ("joint" | "freejoint") => {
                        if in_frame {
                            return Err(src.node_error(child, "joints inside a <frame> are not supported"));
                        }
                        let spec = if tag == "joint" {
                            read_joint(src, child, self.defaults, child_item.class, self.compiler)
                        } else {
                            read_freejoint(src, child)
                        };
                        let spec = spec.inspect_err(|_| {
                            if let Some(n) = child.attribute("name") {
                                self.names.failed_joints.insert(n);
                            }
                        })?;
                        self.check_joint(child, &spec, &joints, parent)?;
                        joints.push(spec);
                    }
                    "geom" => {
                        let g = read_geom(src, child, self.defaults, child_item.class, self.compiler, self.assets)?;
                        let g = if let Some(p) = &child_item.prefix { g.moved(p) } else { g };
                        geoms.push((child, g));
                    }
                    "site" => {
                        let (site_name, pose) = read_site(src, child, self.defaults, child_item.class, self.compiler)?;
                        sites.push((child, (site_name, compose(child_item.prefix, pose))));
                    }
                    tag if schema::IGNORED_BODY_CHILDREN.contains(&tag) => {}
                    _ => return Err(src.node_error(child, "is not supported inside <body>")),
                }
                Ok(())
            })();
            if let Err(err) = result {
                src.report(err);
                failed = true;
            }
        }
        if failed {
            // Its joints stay registered (no "unknown joint" later); the body and its subtree are skipped.
            return Err(reported());
        }
        let inertia = self.body_inertia(&e, inertial, &geoms)?;
        let spec = BodySpec { name, parent_from_body, joints, inertia };
        let handle = builder.add_body(parent, spec).map_err(|err| src.locate(node, err))?;
        for (child, g) in &geoms {
            src.collect(self.add_parsed_geom(builder, handle, *child, g));
        }
        for (child, (site_name, pose)) in sites {
            src.collect(self.add_parsed_site(builder, handle, child, site_name, pose));
        }
        Ok((handle, children))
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
        // A mesh geom's mass properties come from its mesh, read now (once per mesh).
        let mut problems = Vec::new();
        let mut counted: Vec<Inertia> = Vec::with_capacity(geoms.len());
        for (node, g) in geoms {
            match g.mesh_inertia(self.assets) {
                None => counted.extend(g.inertia),
                Some(Ok(inertia)) => counted.push(inertia),
                Some(Err(why)) => {
                    let mesh = g.mesh_mass.as_ref().map_or("", |m| m.mesh.as_str());
                    problems.push(self.src.node_error(
                        *node,
                        format!(
                            "the mass properties of mesh '{}' count for this body, but {why} (give the body an \
                             <inertial>, the geom mass=\"0\" or density=\"0\", or a group outside inertiagrouprange)",
                            clip(mesh)
                        ),
                    ));
                }
            }
        }
        if !problems.is_empty() {
            problems.into_iter().for_each(|p| self.src.report(p));
            return Err(reported());
        }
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
