//! JavaScript bindings: the `Demo` class the page (www/) drives. The only file
//! that knows about wasm-bindgen; everything here is a thin wrapper over
//! [`World`].
//!
//! * Options in, status and descriptions out go through serde-wasm-bindgen as
//!   plain JS objects (camelCase keys). Unknown options, wrong types and values
//!   out of range are JS exceptions (`Error`) carrying the Rust message.
//! * Per-frame drawing data are `Float64Array` views straight over wasm
//!   memory, so reading them copies nothing. A view is valid until the next
//!   call into the module that may grow its memory (any `step`, `advance`,
//!   `reset`, `setOption`, ...): fetch views again after each such call and do
//!   not keep them across frames.
//! * No input from JS can reach a panic: every value is checked first.

use crate::error::Error;
use crate::world::{
    conic_objective_from_name, conic_objective_name, formulation_from_name, formulation_name, solver_from_name, solver_name, terrain_kind_from_name, terrain_kind_name, Behavior, World, WorldSettings,
    CONTACT_FIELDS, CONTACT_STRIDE, POSE_STRIDE, TELEMETRY_FIELDS,
};
use crate::model::GeomShape;
use crate::sim::ContactKind;
use js_sys::Float64Array;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

fn js_err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// A serde-wasm-bindgen error as a sentence (its Display starts with "Error: ").
fn serde_err(e: serde_wasm_bindgen::Error) -> String {
    let s = e.to_string();
    s.strip_prefix("Error: ").unwrap_or(&s).to_string()
}

/// The keys `DemoOptions` accepts (serde-wasm-bindgen ignores unknown keys, so they are checked by hand).
const OPTION_NAMES: [&str; 16] = [
    "mjcf",
    "controller",
    "terrain",
    "terrainSeed",
    "muSlippery",
    "muController",
    "controlHz",
    "simTimestep",
    "formulation",
    "solver",
    "denseEqualityRows",
    "conicObjective",
    "compare",
    "armsLocked",
    "behavior",
    "telemetryCapacity",
];

fn check_option_names(value: &JsValue, context: &str) -> Result<(), JsError> {
    if !value.is_object() || js_sys::Array::is_array(value) {
        return Err(JsError::new(&format!("{context}: expected an object of options, got {}", describe(value))));
    }
    let object: &js_sys::Object = value.unchecked_ref();
    for key in js_sys::Object::keys(object).iter() {
        let k = key.as_string().unwrap_or_default();
        if !OPTION_NAMES.contains(&k.as_str()) {
            return Err(JsError::new(&format!(
                "{context}: unknown option '{k}'; known options: {}",
                OPTION_NAMES.join(", ")
            )));
        }
    }
    Ok(())
}

fn describe(value: &JsValue) -> String {
    value.js_typeof().as_string().unwrap_or_else(|| "?".to_string())
}

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** Options of `new Demo(options)` and `demo.setOption(name, value)`; every field is optional. */
export interface DemoOptions {
  /** MJCF text of the robot (constructor only). Default: the embedded models/humanoid26.xml. */
  mjcf?: string;
  /** Run the PTSC controller (false: a passive robot, zero torques). Default true. */
  controller?: boolean;
  /** Terrain preset. Default "flat". */
  terrain?: "flat" | "uneven" | "slippery";
  /** Seed of the uneven course (integer ≥ 0). Default 1. */
  terrainSeed?: number;
  /** Friction of the slippery patch in the simulator, 0..5. Default 0.4. */
  muSlippery?: number;
  /** Friction the controller assumes, (0, 5]. Default 0.6. */
  muController?: number;
  /** Control rate (Hz); must divide the simulation rate. Default 1000. */
  controlHz?: number;
  /** Simulation step (s), 1e-5..0.005. Default 0.0005. */
  simTimestep?: number;
  /** "conic" (eq. 20) or "qp" (eq. 10). Default "conic". */
  formulation?: "conic" | "qp";
  /** Solver of the conic levels: "dense" (the crate's dense interior-point method, the default, faster) or "clarabel" (sparse, the reference; it also solves what the dense one does not). */
  solver?: "clarabel" | "dense";
  /** With solver "dense": solve the QP's levels too (their equality rows reduced to their null space), so that both formulations run on one solver; slightly less accurate than Clarabel on the QP. Default false (the QP on Clarabel). */
  denseEqualityRows?: boolean;
  /** The conic levels' objective: "epigraph" (Table I: min z with ‖W e‖ ≤ z, the default) or "squared" (min ½‖W e‖²: the same minimizer without the objective cone; about twice as fast on Clarabel, less accurate at exactly achievable levels). */
  conicObjective?: "epigraph" | "squared";
  /** Also solve the other formulation every control step, without applying it. Default false. */
  compare?: boolean;
  /** Pin the arms to their nominal pose. Default false. */
  armsLocked?: boolean;
  /** Behavior to start (constructor) or switch to (setOption). Default "balance". */
  behavior?: "balance" | "kick" | "jump";
  /** Telemetry rows kept between two `telemetry()` calls. Default 8192. */
  telemetryCapacity?: number;
}

export interface GeomInfo {
  name: string;
  /** Index into `model.bodies`. */
  body: number;
  /** "plane" only on the world body (the floor; the page draws the terrain instead). */
  shape: "box" | "sphere" | "capsule" | "cylinder" | "plane";
  /** box: half-extents [x, y, z]; sphere: [radius]; capsule/cylinder: [radius, halfLength] along the geom's z. */
  size: number[];
  rgba: [number, number, number, number];
}

export interface DemoInfo {
  model: {
    name: string; nq: number; nv: number; nu: number; totalMass: number;
    bodies: { name: string; parent: number }[];
    geoms: GeomInfo[];
    sites: { name: string; body: number }[];
  };
  /** The simulator's contact points, in the order of `contacts()`. `sole`: a foot corner (else touching means a fall). */
  contactPoints: { name: string; body: number; bodyName: string; sole: boolean; radius: number }[];
  /** Names of the state machine's states; telemetry's `state` column indexes this list. */
  stateNames: string[];
  /** Column names of `telemetry()`, one row per control step. */
  telemetryFields: string[];
  layout: { poseStride: number; contactStride: number; contactFields: string[] };
  capabilities: { controller: boolean; behaviors: string[]; formulations: string[] };
  /** Simulation step and control period (s). */
  simDt: number;
  controlDt: number;
  /** The body the page's "push torso" button pushes. */
  pushBody: string;
  version: string;
}

/** The terrain sampled on a grid for drawing: node (i, j) at (x0 + i dx, y0 + j dx), x fastest. */
export interface TerrainGrid {
  kind: string; muBase: number; x0: number; y0: number; dx: number; nx: number; ny: number;
  heights: Float64Array; mu: Float64Array;
}

/** What `benchControl(sequence, formulation, passes)` returns; times in µs, one per timed step. */
export interface BenchControlResult {
  sequence: "kick" | "balance"; formulation: "conic" | "qp" | "conic_squared" | "conic_dense" | "qp_dense";
  steps: number; timedPasses: number; notOk: number; clock: string;
  totalUs: Float64Array; dynamicsUs: Float64Array; operationalUs: Float64Array;
  assemblyUs: Float64Array; solveUs: Float64Array;
}

export interface DemoStatus {
  time: number; state: string; stateTime: number; behavior: string;
  /** A non-sole point (hand, knee, pelvis, head) touched the ground since the last reset. */
  fell: boolean;
  controller: boolean;
  message: string | null;
  com: [number, number, number]; comVelocity: [number, number, number]; comGround: [number, number, number];
  cop: [number, number, number] | null;
  comInSupport: boolean | null; supportMargin: number | null; supportHeight: number;
  pelvisHeight: number;
  footContact: [boolean, boolean];
  contactsActive: number; soleContactsActive: number;
  /** Per priority level: its tasks' errors, and its last solve (iterations; skipped = exact at the previous step, held at zero error by the next level; solver "dense" or "clarabel"). */
  levels: { priority: number; tasks: { name: string; error: number }[]; iterations: number; skipped: boolean; solver: string }[];
  controlHz: number; formulation: string; lastSolveMs: number;
  controlSteps: number; simSteps: number; telemetryDropped: number;
}
"#;

/// The options object (see `DemoOptions` in the TypeScript declarations).
#[derive(Deserialize, Default, Debug)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct DemoOptions {
    mjcf: Option<String>,
    controller: Option<bool>,
    terrain: Option<String>,
    terrain_seed: Option<f64>,
    mu_slippery: Option<f64>,
    mu_controller: Option<f64>,
    control_hz: Option<f64>,
    sim_timestep: Option<f64>,
    formulation: Option<String>,
    solver: Option<String>,
    dense_equality_rows: Option<bool>,
    conic_objective: Option<String>,
    compare: Option<bool>,
    arms_locked: Option<bool>,
    behavior: Option<String>,
    telemetry_capacity: Option<f64>,
}

fn whole_number(what: &str, x: f64, max: f64) -> Result<f64, Error> {
    if x.is_finite() && x >= 0.0 && x <= max && x.fract() == 0.0 {
        Ok(x)
    } else {
        Err(Error::Input(crate::error::InputError::Invalid(format!("{what} must be a whole number in 0..{max}, got {x}"))))
    }
}

impl DemoOptions {
    fn parse(value: JsValue) -> Result<DemoOptions, JsError> {
        if value.is_undefined() || value.is_null() {
            return Ok(DemoOptions::default());
        }
        check_option_names(&value, "Demo options")?;
        serde_wasm_bindgen::from_value(value).map_err(|e| js_err(format!("Demo options: {}", serde_err(e))))
    }

    /// The settings with these options applied over `base`.
    fn apply(&self, base: &WorldSettings) -> Result<WorldSettings, Error> {
        let mut s = base.clone();
        if let Some(b) = self.controller {
            s.controller = b;
        }
        if let Some(t) = &self.terrain {
            s.terrain = terrain_kind_from_name(t)?;
        }
        if let Some(x) = self.terrain_seed {
            s.terrain_seed = whole_number("terrainSeed", x, 9_007_199_254_740_991.0)? as u64;
        }
        if let Some(x) = self.mu_slippery {
            s.slippery_friction = x;
        }
        if let Some(x) = self.mu_controller {
            s.controller_friction = x;
        }
        if let Some(x) = self.control_hz {
            s.control_hz = x;
        }
        if let Some(x) = self.sim_timestep {
            if !(x.is_finite() && (1e-5..=0.005).contains(&x)) {
                return Err(Error::Input(crate::error::InputError::Invalid(format!(
                    "simTimestep must be in 1e-5..0.005 s, got {x}"
                ))));
            }
            s.sim.timestep = x;
        }
        if let Some(f) = &self.formulation {
            s.formulation = formulation_from_name(f)?;
        }
        if let Some(f) = &self.solver {
            s.solver = solver_from_name(f)?;
        }
        if let Some(b) = self.dense_equality_rows {
            s.dense_equality_rows = b;
        }
        if let Some(o) = &self.conic_objective {
            s.conic_objective = conic_objective_from_name(o)?;
        }
        if let Some(b) = self.compare {
            s.compare = b;
        }
        if let Some(b) = self.arms_locked {
            s.arms_locked = b;
        }
        if let Some(x) = self.telemetry_capacity {
            s.telemetry_capacity = whole_number("telemetryCapacity", x, 1e6)? as usize;
        }
        if let Some(b) = &self.behavior {
            Behavior::from_name(b)?;
        }
        Ok(s)
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct BodyInfo<'a> {
    name: &'a str,
    parent: i64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct GeomInfo<'a> {
    name: &'a str,
    body: usize,
    shape: &'static str,
    size: Vec<f64>,
    rgba: [f32; 4],
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct SiteInfo<'a> {
    name: &'a str,
    body: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ModelInfo<'a> {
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
struct ContactPointInfo<'a> {
    name: &'a str,
    body: usize,
    body_name: &'a str,
    sole: bool,
    radius: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Layout {
    pose_stride: usize,
    contact_stride: usize,
    contact_fields: &'static [&'static str],
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Capabilities {
    controller: bool,
    behaviors: Vec<&'static str>,
    formulations: [&'static str; 2],
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Info<'a> {
    model: ModelInfo<'a>,
    contact_points: Vec<ContactPointInfo<'a>>,
    state_names: &'static [&'static str],
    telemetry_fields: &'static [&'static str],
    layout: Layout,
    capabilities: Capabilities,
    sim_dt: f64,
    control_dt: f64,
    push_body: &'static str,
    version: &'static str,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct TerrainHeader {
    kind: &'static str,
    mu_base: f64,
    x0: f64,
    y0: f64,
    dx: f64,
    nx: usize,
    ny: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct OptionsOut {
    controller: bool,
    terrain: &'static str,
    terrain_seed: u64,
    mu_slippery: f64,
    mu_controller: f64,
    control_hz: f64,
    sim_timestep: f64,
    formulation: &'static str,
    solver: &'static str,
    dense_equality_rows: bool,
    conic_objective: &'static str,
    compare: bool,
    arms_locked: bool,
    behavior: &'static str,
    telemetry_capacity: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct TaskOut<'a> {
    name: &'a str,
    error: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct LevelOut<'a> {
    priority: usize,
    tasks: Vec<TaskOut<'a>>,
    iterations: u32,
    skipped: bool,
    solver: &'static str,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct StatusOut<'a> {
    time: f64,
    state: &'static str,
    state_time: f64,
    behavior: &'static str,
    fell: bool,
    controller: bool,
    message: Option<&'a str>,
    com: [f64; 3],
    com_velocity: [f64; 3],
    com_ground: [f64; 3],
    cop: Option<[f64; 3]>,
    com_in_support: Option<bool>,
    support_margin: Option<f64>,
    support_height: f64,
    pelvis_height: f64,
    foot_contact: [bool; 2],
    contacts_active: usize,
    sole_contacts_active: usize,
    levels: Vec<LevelOut<'a>>,
    control_hz: f64,
    formulation: &'static str,
    last_solve_ms: f64,
    control_steps: u64,
    sim_steps: u64,
    telemetry_dropped: u64,
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    // json_compatible: None becomes null, maps become plain objects.
    value.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).map_err(js_err)
}

/// The result of `benchControl`: per-step times (µs) of the timed passes, in step order.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct BenchHeader {
    sequence: &'static str,
    formulation: &'static str,
    /// Steps in one pass over the sequence.
    steps: usize,
    /// Timed passes (the first, untimed pass that builds the solvers is not counted).
    timed_passes: usize,
    /// Steps whose status was not Ok (not every level solved).
    not_ok: usize,
    /// The clock the times come from.
    clock: &'static str,
}

/// Runs the same recorded control sequence as `ptsc bench control` (native)
/// through the controller and returns the controller's own per-step timings,
/// measured inside wasm with `web_time::Instant` (performance.now()):
/// `{ sequence, formulation, steps, timedPasses, notOk, clock, totalUs,
/// dynamicsUs, operationalUs, assemblyUs, solveUs }`, the last five
/// `Float64Array`s (copies) of one number per timed step.
///
/// `sequence`: "kick" or "balance"; `formulation`: a configuration of
/// `ptsc bench control`: "conic" or "qp" (Clarabel on every level), "conic_squared"
/// (Clarabel, `ConicObjective::Squared`) or
/// "conic_dense" / "qp_dense" (the dense interior-point backend; the QP's equality
/// rows by its null-space reduction, `dense_equality_rows`); `passes`: 2..=100 passes
/// over the sequence, the first untimed (as natively: default 6). Settings are
/// `ControllerSettings::default()` but the formulation and the solver backend,
/// as `ptsc bench control` without flags. The sequence (1.2 s at 200 Hz) and the
/// controller are built before the loop; inside it nothing allocates but the
/// preallocated sample buffers' pushes.
#[wasm_bindgen(js_name = benchControl, unchecked_return_type = "BenchControlResult")]
pub fn bench_control(sequence: &str, formulation: &str, passes: u32) -> Result<JsValue, JsError> {
    use crate::control::presets::{apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, SequenceKind};
    use crate::control::{ConicObjective, ControlStatus, ControllerSettings, Formulation, SolverBackend};
    let (sequence, kind) = match sequence {
        "kick" => ("kick", SequenceKind::Kick),
        "balance" => ("balance", SequenceKind::Balance),
        other => return Err(JsError::new(&format!("benchControl: unknown sequence '{other}'; known: kick, balance"))),
    };
    // The configurations of `ptsc bench control`: Clarabel on every level, or the dense interior-point backend.
    let (formulation, form, backend) = match formulation {
        "conic" => ("conic", Formulation::Conic, SolverBackend::Clarabel),
        "qp" => ("qp", Formulation::Qp, SolverBackend::Clarabel),
        "conic_squared" => ("conic_squared", Formulation::Conic, SolverBackend::Clarabel),
        "conic_dense" => ("conic_dense", Formulation::Conic, SolverBackend::Dense),
        "qp_dense" => ("qp_dense", Formulation::Qp, SolverBackend::Dense),
        other => return Err(JsError::new(&format!("benchControl: unknown configuration '{other}'; known: conic, qp, conic_squared, conic_dense, qp_dense"))),
    };
    if !(2..=100).contains(&passes) {
        return Err(JsError::new(&format!("benchControl: passes must be in 2..=100 (the first is untimed), got {passes}")));
    }
    let passes = passes as usize;
    let model = crate::mjcf::load_str(crate::HUMANOID26_MJCF, "models/humanoid26.xml").map_err(js_err)?;
    let seq = reference_sequence(&model, kind, 0.005).map_err(js_err)?;
    let first = seq.first().ok_or_else(|| JsError::new("benchControl: empty reference sequence"))?;
    let gains = HumanoidGains::default();
    let dense_equality_rows = formulation == "qp_dense";
    let conic_objective = if formulation == "conic_squared" { ConicObjective::Squared } else { ConicObjective::Epigraph };
    let settings = ControllerSettings { formulation: form, solver: backend, dense_equality_rows, conic_objective, ..ControllerSettings::default() };
    let (mut ctrl, ids) = humanoid_controller(&model, settings, &first.q, &gains, HumanoidStack::Kick).map_err(js_err)?;
    let mut data = crate::model::Data::new(&model);
    let n = seq.len() * (passes - 1);
    let mut parts: [Vec<f64>; 5] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut not_ok = 0;
    for pass in 0..passes {
        for step in &seq {
            apply_sequence_targets(&model, &mut ctrl, &ids, &gains, step, &mut data).map_err(js_err)?;
            let out = ctrl.step(&model, &step.q, &step.v, step.support).map_err(js_err)?;
            if pass > 0 {
                let t = &out.timing;
                for (part, x) in parts.iter_mut().zip([t.total, t.dynamics, t.operational, t.assembly, t.solve]) {
                    part.push(x * 1e6);
                }
                if out.status != ControlStatus::Ok {
                    not_ok += 1;
                }
            }
        }
    }
    let header = BenchHeader {
        sequence,
        formulation,
        steps: seq.len(),
        timed_passes: passes - 1,
        not_ok,
        clock: "web_time::Instant (performance.now())",
    };
    let obj = to_js(&header)?;
    for (name, part) in ["totalUs", "dynamicsUs", "operationalUs", "assemblyUs", "solveUs"].iter().zip(&parts) {
        js_sys::Reflect::set(&obj, &(*name).into(), &Float64Array::from(part.as_slice()))
            .map_err(|_| JsError::new("benchControl: could not build the result object"))?;
    }
    Ok(obj)
}

/// Bytes of this module's linear memory (`memory.buffer.byteLength`), for
/// memory-growth checks from JS without reaching into the glue's internals.
#[wasm_bindgen(js_name = wasmMemoryBytes)]
pub fn wasm_memory_bytes() -> f64 {
    // 64 KiB pages; f64 since a u32 overflows at 4 GiB.
    core::arch::wasm32::memory_size::<0>() as f64 * 65536.0
}

/// The simulate-control loop of one humanoid, for a web page or Node.
#[wasm_bindgen]
pub struct Demo {
    world: World,
}

#[wasm_bindgen]
impl Demo {
    /// Builds the world from `options` (see `DemoOptions`; `undefined` for the defaults).
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "DemoOptions | undefined")] options: JsValue) -> Result<Demo, JsError> {
        let opts = DemoOptions::parse(options)?;
        let settings = opts.apply(&WorldSettings::default()).map_err(js_err)?;
        let world = match &opts.mjcf {
            None => World::humanoid(settings),
            Some(xml) => crate::mjcf::load_str(xml, "options.mjcf").map_err(Error::from).and_then(|m| World::new(m, settings)),
        }
        .map_err(js_err)?;
        let mut demo = Demo { world };
        if let Some(b) = &opts.behavior {
            if b != "balance" {
                demo.world.trigger_name(b).map_err(js_err)?;
            }
        }
        Ok(demo)
    }

    /// The static description: model geoms, contact points, state names, data layouts.
    #[wasm_bindgen(unchecked_return_type = "DemoInfo")]
    pub fn info(&self) -> Result<JsValue, JsError> {
        let w = &self.world;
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
            layout: Layout { pose_stride: POSE_STRIDE, contact_stride: CONTACT_STRIDE, contact_fields: &CONTACT_FIELDS },
            capabilities: Capabilities {
                controller: w.has_controller(),
                behaviors: w.available_behaviors().iter().map(|b| b.name()).collect(),
                formulations: ["conic", "qp"],
            },
            sim_dt: w.sim_timestep(),
            control_dt: w.control_period(),
            push_body: "pelvis",
            version: env!("CARGO_PKG_VERSION"),
        };
        to_js(&info)
    }

    /// The terrain sampled every 2.5 cm over x ∈ [−1.5, 3], y ∈ [−1.5, 1.5] m (call after a reset or terrain change).
    #[wasm_bindgen(unchecked_return_type = "TerrainGrid")]
    pub fn terrain(&self) -> Result<JsValue, JsError> {
        let g = self.world.terrain_grid(-1.5, 3.0, -1.5, 1.5, 0.025).map_err(js_err)?;
        let header = TerrainHeader { kind: g.kind, mu_base: g.mu_base, x0: g.x0, y0: g.y0, dx: g.dx, nx: g.nx, ny: g.ny };
        let obj = to_js(&header)?;
        js_sys::Reflect::set(&obj, &"heights".into(), &Float64Array::from(g.heights.as_slice()))
            .map_err(|_| JsError::new("terrain: could not build the result object"))?;
        js_sys::Reflect::set(&obj, &"mu".into(), &Float64Array::from(g.mu.as_slice()))
            .map_err(|_| JsError::new("terrain: could not build the result object"))?;
        Ok(obj)
    }

    /// The current options (all fields filled in).
    #[wasm_bindgen(unchecked_return_type = "DemoOptions")]
    pub fn options(&self) -> Result<JsValue, JsError> {
        let s = self.world.settings();
        to_js(&OptionsOut {
            controller: s.controller,
            terrain: terrain_kind_name(s.terrain),
            terrain_seed: s.terrain_seed,
            mu_slippery: s.slippery_friction,
            mu_controller: s.controller_friction,
            control_hz: s.control_hz,
            sim_timestep: s.sim.timestep,
            formulation: formulation_name(s.formulation),
            solver: solver_name(s.solver),
            dense_equality_rows: s.dense_equality_rows,
            conic_objective: conic_objective_name(s.conic_objective),
            compare: s.compare,
            arms_locked: s.arms_locked,
            behavior: self.world.behavior().name(),
            telemetry_capacity: s.telemetry_capacity,
        })
    }

    /// Changes one option (a key of `DemoOptions`). Returns true if the world was
    /// rebuilt and reset (terrain, its seed or friction, the simulation step).
    /// On error (unknown name, bad value) nothing changes.
    #[wasm_bindgen(js_name = setOption)]
    pub fn set_option(&mut self, name: &str, value: JsValue) -> Result<bool, JsError> {
        if name == "mjcf" {
            return Err(JsError::new("setOption: 'mjcf' can only be given to the constructor (make a new Demo)"));
        }
        if !OPTION_NAMES.contains(&name) {
            return Err(JsError::new(&format!("setOption: unknown option '{name}'; known options: {}", OPTION_NAMES.join(", "))));
        }
        if value.is_undefined() || value.is_null() {
            return Err(JsError::new(&format!("setOption('{name}'): a value is needed, got {}", describe(&value))));
        }
        let obj = js_sys::Object::new();
        js_sys::Reflect::set(&obj, &name.into(), &value).map_err(|_| JsError::new("setOption: could not build the options object"))?;
        let opts: DemoOptions =
            serde_wasm_bindgen::from_value(obj.into()).map_err(|e| js_err(format!("setOption('{name}'): {}", serde_err(e))))?;
        if let Some(b) = &opts.behavior {
            self.world.trigger_name(b).map_err(js_err)?;
            return Ok(false);
        }
        let settings = opts.apply(self.world.settings()).map_err(|e| js_err(format!("setOption('{name}'): {e}")))?;
        self.world.set_settings(settings).map_err(|e| js_err(format!("setOption('{name}'): {e}")))
    }

    /// Runs `n` simulation steps (the controller at its own rate in between). Returns `n`.
    pub fn step(&mut self, n: u32) -> Result<u32, JsError> {
        if n > 1_000_000 {
            return Err(JsError::new(&format!("step: at most 1000000 steps per call, got {n}")));
        }
        self.world.step(n as usize).map_err(js_err)?;
        Ok(n)
    }

    /// Runs `seconds` of simulated time (rounded to whole steps). Returns the steps taken.
    pub fn advance(&mut self, seconds: f64) -> Result<u32, JsError> {
        if seconds.is_finite() && seconds > 1000.0 {
            return Err(JsError::new(&format!("advance: at most 1000 s per call, got {seconds}")));
        }
        let n = self.world.advance(seconds).map_err(js_err)?;
        Ok(n as u32)
    }

    /// Starts a behavior: "balance", "kick" or "jump". Throws if it does not exist (yet).
    pub fn trigger(&mut self, name: &str) -> Result<(), JsError> {
        self.world.trigger_name(name).map_err(js_err)
    }

    /// Pushes body `body` (a name from `info().model.bodies`) with `force` [N, world
    /// axes, 3 numbers] for `duration` s, at `point` (world coordinates, 3 numbers;
    /// omitted: the body's centre of mass).
    pub fn push(&mut self, body: &str, force: Vec<f64>, duration: f64, point: Option<Vec<f64>>) -> Result<(), JsError> {
        let three = |what: &str, v: &[f64]| -> Result<[f64; 3], JsError> {
            <[f64; 3]>::try_from(v).map_err(|_| JsError::new(&format!("push: {what} must have 3 numbers, got {}", v.len())))
        };
        let f = three("force", &force)?;
        let p = match point {
            Some(p) => Some(three("point", &p)?),
            None => None,
        };
        self.world.push(body, f, duration, p).map_err(js_err)
    }

    /// Back to the initial stance at t = 0 (keeps the options).
    pub fn reset(&mut self) {
        self.world.reset();
    }

    /// Simulated time (s).
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.world.time()
    }

    /// World pose of every geom of `info().model.geoms`: 12 numbers each, the
    /// rotation column by column (the geom's x, y, z axes in world coordinates),
    /// then the position. A view over wasm memory (see the module notes).
    #[wasm_bindgen(js_name = geomPoses)]
    pub fn geom_poses(&mut self) -> Float64Array {
        let s = self.world.geom_poses();
        // SAFETY: the view aliases wasm memory; it is handed to JS at once and
        // documented as invalid after the next call that may grow memory.
        unsafe { Float64Array::view(s) }
    }

    /// World pose of every body (12 numbers each, as `geomPoses`; body 0 is the world).
    #[wasm_bindgen(js_name = bodyPoses)]
    pub fn body_poses(&mut self) -> Float64Array {
        let s = self.world.body_poses();
        // SAFETY: as in `geom_poses`.
        unsafe { Float64Array::view(s) }
    }

    /// World position of every site of `info().model.sites` (3 numbers each).
    #[wasm_bindgen(js_name = sitePositions)]
    pub fn site_positions(&mut self) -> Float64Array {
        let s = self.world.site_positions();
        // SAFETY: as in `geom_poses`.
        unsafe { Float64Array::view(s) }
    }

    /// Every contact point of the last step, `info().layout.contactStride` numbers
    /// each, named by `info().layout.contactFields` (position, force on the robot,
    /// terrain normal, μ there, active, slipping).
    pub fn contacts(&mut self) -> Float64Array {
        let s = self.world.contact_view();
        // SAFETY: as in `geom_poses`.
        unsafe { Float64Array::view(s) }
    }

    /// The support polygon (convex hull of the sole points in contact), counter-clockwise x, y pairs.
    #[wasm_bindgen(js_name = supportPolygon)]
    pub fn support_polygon(&mut self) -> Float64Array {
        let s = self.world.support_polygon();
        // SAFETY: as in `geom_poses`.
        unsafe { Float64Array::view(s) }
    }

    /// The telemetry rows since the last call (columns: `info().telemetryFields`),
    /// and forgets them. Copy what you need before the next step.
    pub fn telemetry(&mut self) -> Float64Array {
        let s = self.world.take_telemetry();
        // SAFETY: as in `geom_poses`.
        unsafe { Float64Array::view(s) }
    }

    /// A small record for the HUD and the explainer (once per frame).
    #[wasm_bindgen(unchecked_return_type = "DemoStatus")]
    pub fn status(&mut self) -> Result<JsValue, JsError> {
        let s = self.world.status();
        let levels = s
            .levels
            .iter()
            .map(|l| LevelOut {
                priority: l.priority,
                tasks: l.tasks.iter().map(|t| TaskOut { name: &t.name, error: t.error }).collect(),
                iterations: l.iterations,
                skipped: l.skipped,
                solver: l.solver,
            })
            .collect();
        to_js(&StatusOut {
            time: s.time,
            state: s.state,
            state_time: s.state_time,
            behavior: s.behavior,
            fell: s.fell,
            controller: s.controller,
            message: s.message.as_deref(),
            com: s.com,
            com_velocity: s.com_velocity,
            com_ground: s.com_ground,
            cop: s.cop,
            com_in_support: s.com_in_support,
            support_margin: s.support_margin,
            support_height: s.support_height,
            pelvis_height: s.pelvis_height,
            foot_contact: s.foot_contact,
            contacts_active: s.contacts_active,
            sole_contacts_active: s.sole_contacts_active,
            levels,
            control_hz: s.control_hz,
            formulation: s.formulation,
            last_solve_ms: s.last_solve_ms,
            control_steps: s.control_steps,
            sim_steps: s.sim_steps,
            telemetry_dropped: s.telemetry_dropped,
        })
    }
}
