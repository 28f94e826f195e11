//! The static description of a world for the page (`demo.info()`): the
//! model's bodies, geoms and sites, the simulator's contact points, the state
//! and telemetry names, the views' layouts. Serialized with camelCase names;
//! its TypeScript declaration is `DemoInfo` in `types.rs`.

use crate::model::GeomShape;
use crate::sim::ContactKind;
use crate::world::{World, CONTACT_FIELDS, CONTACT_STRIDE, PLAN_FIELDS, PLAN_HEAD_FIELDS, PLAN_STRIDE, POSE_STRIDE, TELEMETRY_FIELDS};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct BodyInfo<'a> {
    name: &'a str,
    parent: i64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct GeomInfo<'a> {
    name: &'a str,
    body: usize,
    shape: &'static str,
    size: Vec<f64>,
    rgba: [f32; 4],
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct SiteInfo<'a> {
    name: &'a str,
    body: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct ModelInfo<'a> {
    name: &'a str,
    nq: usize,
    nv: usize,
    nu: usize,
    total_mass: f64,
    bodies: Vec<BodyInfo<'a>>,
    geoms: Vec<GeomInfo<'a>>,
    sites: Vec<SiteInfo<'a>>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct ContactPointInfo<'a> {
    name: &'a str,
    body: usize,
    body_name: &'a str,
    sole: bool,
    radius: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct Layout {
    pose_stride: usize,
    contact_stride: usize,
    contact_fields: &'static [&'static str],
    /// `planned()`: the head's values, then `plan_stride` per controller contact point.
    plan_head_fields: &'static [&'static str],
    plan_stride: usize,
    plan_fields: &'static [&'static str],
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct Capabilities {
    controller: bool,
    behaviors: Vec<&'static str>,
    formulations: [&'static str; 2],
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct Info<'a> {
    model: ModelInfo<'a>,
    contact_points: Vec<ContactPointInfo<'a>>,
    state_names: &'static [&'static str],
    telemetry_fields: &'static [&'static str],
    layout: Layout,
    capabilities: Capabilities,
    sim_dt: f64,
    control_dt: f64,
    push_body: &'a str,
    /// The robot has arms (shoulder angles, arm lock); without them those are NaN / refused.
    has_arms: bool,
    limits: Limits,
    version: &'static str,
}

/// Bounds of the options that the page's inputs need (defined once, in the library).
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct Limits {
    /// Largest friction coefficient of `muSlippery`, `muController`.
    max_friction: f64,
    /// Sides of the QP's friction pyramid (inscribed in the cone, eq. 11).
    pyramid_sides: usize,
}

/// The scalar part of `demo.terrain()` (the grids are added as typed arrays).
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct TerrainHeader {
    pub(super) kind: &'static str,
    pub(super) mu_base: f64,
    pub(super) x0: f64,
    pub(super) y0: f64,
    pub(super) dx: f64,
    pub(super) nx: usize,
    pub(super) ny: usize,
}


/// The description of `w`.
pub(super) fn describe(w: &World) -> Info<'_> {
        let m = w.model();
        let geoms = m
            .geoms
            .iter()
            .map(|g| {
                let (shape, size) = match g.shape {
                    GeomShape::Box { half_extents: h } => ("box", vec![h.x, h.y, h.z]),
                    GeomShape::Sphere { radius } => ("sphere", vec![radius]),
                    GeomShape::Capsule { radius, half_length } => ("capsule", vec![radius, half_length]),
                    GeomShape::Cylinder { radius, half_length } => ("cylinder", vec![radius, half_length]),
                    GeomShape::Plane => ("plane", vec![]),
                };
                GeomInfo { name: &g.name, body: g.body, shape, size, rgba: g.rgba }
            })
            .collect();
        let info = Info {
            model: ModelInfo {
                name: &m.name,
                nq: m.nq,
                nv: m.nv,
                nu: m.nu(),
                total_mass: m.total_mass,
                bodies: m
                    .bodies
                    .iter()
                    .map(|b| BodyInfo { name: &b.name, parent: if b.parent == usize::MAX { -1 } else { b.parent as i64 } })
                    .collect(),
                geoms,
                sites: m.sites.iter().map(|s| SiteInfo { name: &s.name, body: s.body }).collect(),
            },
            contact_points: w
                .simulator()
                .contact_points()
                .iter()
                .map(|p| ContactPointInfo {
                    name: &p.name,
                    body: p.body,
                    body_name: &m.bodies[p.body].name,
                    sole: p.kind == ContactKind::Sole,
                    radius: p.radius,
                })
                .collect(),
            state_names: w.state_names(),
            telemetry_fields: &TELEMETRY_FIELDS,
            layout: Layout {
                pose_stride: POSE_STRIDE,
                contact_stride: CONTACT_STRIDE,
                contact_fields: &CONTACT_FIELDS,
                plan_head_fields: &PLAN_HEAD_FIELDS,
                plan_stride: PLAN_STRIDE,
                plan_fields: &PLAN_FIELDS,
            },
            capabilities: Capabilities {
                controller: w.has_controller(),
                behaviors: w.available_behaviors().iter().map(|b| b.name()).collect(),
                formulations: ["conic", "qp"],
            },
            sim_dt: w.sim_timestep(),
            control_dt: w.control_period(),
            push_body: w.trunk_name(),
            has_arms: w.description().arms.is_some(),
            limits: Limits { max_friction: crate::world::MAX_FRICTION, pyramid_sides: w.settings().controller.pyramid_sides },
            version: env!("CARGO_PKG_VERSION"),
        };
        info
}
