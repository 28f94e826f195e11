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
use crate::world::{options, Behavior, World, WorldSettings, CONTACT_FIELDS, CONTACT_STRIDE, DEMO_OPTIONS_TS, OPTION_NAMES, POSE_STRIDE, TELEMETRY_FIELDS};
use crate::model::GeomShape;
use crate::sim::ContactKind;
use js_sys::Float64Array;
use serde::Serialize;
use wasm_bindgen::prelude::*;

fn js_err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// A serde-wasm-bindgen error as a sentence (its Display starts with "Error: ").
fn serde_err(e: serde_wasm_bindgen::Error) -> String {
    let s = e.to_string();
    s.strip_prefix("Error: ").unwrap_or(&s).to_string()
}

/// A JS options object as (name, value) pairs, after checking that it is a
/// plain object (not an array, a Map or a class instance, whose entries would
/// be silently ignored) and that every key is an option. `undefined` and
/// `null` values count as absent.
fn option_entries(value: &JsValue, context: &str) -> Result<Vec<(String, serde_json::Value)>, JsError> {
    let plain = value.is_object() && {
        let proto = js_sys::Object::get_prototype_of(value);
        proto.is_null() || proto == js_sys::Object::get_prototype_of(&js_sys::Object::new())
    };
    if !plain {
        return Err(JsError::new(&format!("{context}: expected a plain object of options, got {}", describe(value))));
    }
    let object: &js_sys::Object = value.unchecked_ref();
    let mut entries = Vec::new();
    for pair in js_sys::Object::entries(object).iter() {
        let pair: js_sys::Array = pair.unchecked_into();
        let key = pair.get(0).as_string().unwrap_or_default();
        if !OPTION_NAMES.contains(&key.as_str()) {
            return Err(js_err(format!("{context}: {}", crate::world::OptionError::Unknown { name: crate::error::clip(&key).to_string() })));
        }
        let v = pair.get(1);
        if v.is_undefined() || v.is_null() {
            continue;
        }
        let v: serde_json::Value = serde_wasm_bindgen::from_value(v).map_err(|e| js_err(format!("{context}: option '{key}': {}", serde_err(e))))?;
        entries.push((key, v));
    }
    Ok(entries)
}

/// A string parameter of a method: anything else is refused with a TypeError-like message.
fn string_param(value: &JsValue, what: &str) -> Result<String, JsError> {
    value.as_string().ok_or_else(|| JsError::new(&format!("{what} must be a string, got {}", describe(value))))
}

fn describe(value: &JsValue) -> String {
    value.js_typeof().as_string().unwrap_or_else(|| "?".to_string())
}

// The options interface comes from the options table (crate::world::options).
#[wasm_bindgen(typescript_custom_section)]
const TS_OPTIONS: &'static str = DEMO_OPTIONS_TS;

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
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

/// The options of `new Demo(options)`: the settings over the defaults, the MJCF text and the behavior to start.
struct DemoOptions {
    settings: WorldSettings,
    mjcf: Option<String>,
    behavior: Option<Behavior>,
}

impl DemoOptions {
    fn parse(value: &JsValue) -> Result<DemoOptions, JsError> {
        let mut out = DemoOptions { settings: WorldSettings::default(), mjcf: None, behavior: None };
        if value.is_undefined() || value.is_null() {
            return Ok(out);
        }
        for (name, v) in option_entries(value, "Demo options")? {
            match name.as_str() {
                "mjcf" => match v {
                    serde_json::Value::String(s) => out.mjcf = Some(s),
                    other => return Err(JsError::new(&format!("Demo options: option 'mjcf' must be a string of MJCF, got {}", json_kind(&other)))),
                },
                "behavior" => out.behavior = Some(options::behavior(v).map_err(|e| js_err(format!("Demo options: {e}")))?),
                _ => options::set(&mut out.settings, &name, v).map_err(|e| js_err(format!("Demo options: {e}")))?,
            }
        }
        Ok(out)
    }
}

fn json_kind(v: &serde_json::Value) -> &'static str {
    match v {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "a string",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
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
pub fn bench_control(
    #[wasm_bindgen(unchecked_param_type = "\"kick\" | \"balance\"")] sequence: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string")] formulation: JsValue,
    passes: u32,
) -> Result<JsValue, JsError> {
    let (sequence, formulation) = (string_param(&sequence, "benchControl: the sequence")?, string_param(&formulation, "benchControl: the configuration")?);
    let (sequence, formulation) = (sequence.as_str(), formulation.as_str());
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
        let opts = DemoOptions::parse(&options)?;
        let settings = opts.settings;
        let world = match &opts.mjcf {
            None => World::humanoid(settings),
            Some(xml) => crate::mjcf::load_str(xml, "options.mjcf").map_err(Error::from).and_then(|m| World::new(m, settings)),
        }
        .map_err(js_err)?;
        let mut demo = Demo { world };
        if let Some(b) = opts.behavior {
            if b != Behavior::Balance {
                demo.world.trigger(b).map_err(js_err)?;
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

    /// The current options (all fields filled in but `mjcf`).
    #[wasm_bindgen(unchecked_return_type = "DemoOptions")]
    pub fn options(&self) -> Result<JsValue, JsError> {
        let s = self.world.settings();
        let obj = js_sys::Object::new();
        for name in OPTION_NAMES {
            let value = match *name {
                "behavior" => serde_json::Value::from(self.world.behavior().name()),
                _ => match options::get(s, name) {
                    Some(v) => v,
                    None => continue,
                },
            };
            js_sys::Reflect::set(&obj, &(*name).into(), &to_js(&value)?).map_err(|_| JsError::new("options: could not build the result object"))?;
        }
        Ok(obj.into())
    }

    /// Changes one option (a key of `DemoOptions`). Returns true if the world was
    /// rebuilt and reset (terrain, its seed or friction, the simulation step).
    /// On error (unknown name, bad value) nothing changes.
    #[wasm_bindgen(js_name = setOption)]
    pub fn set_option(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "keyof DemoOptions")] name: JsValue,
        value: JsValue,
    ) -> Result<bool, JsError> {
        let name = string_param(&name, "setOption: the option name")?;
        if name == "mjcf" {
            return Err(JsError::new("setOption: 'mjcf' can only be given to the constructor (make a new Demo)"));
        }
        if !OPTION_NAMES.contains(&name.as_str()) {
            return Err(js_err(format!("setOption: {}", crate::world::OptionError::Unknown { name: crate::error::clip(&name).to_string() })));
        }
        if value.is_undefined() || value.is_null() {
            return Err(JsError::new(&format!("setOption('{name}'): a value is needed, got {}", describe(&value))));
        }
        let value: serde_json::Value =
            serde_wasm_bindgen::from_value(value).map_err(|e| js_err(format!("setOption('{name}'): {}", serde_err(e))))?;
        if name == "behavior" {
            let b = options::behavior(value).map_err(|e| js_err(format!("setOption: {e}")))?;
            self.world.trigger(b).map_err(js_err)?;
            return Ok(false);
        }
        let mut settings = self.world.settings().clone();
        options::set(&mut settings, &name, value).map_err(|e| js_err(format!("setOption: {e}")))?;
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
    pub fn trigger(&mut self, #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue) -> Result<(), JsError> {
        let name = string_param(&name, "trigger: the behavior")?;
        self.world.trigger_name(&name).map_err(js_err)
    }

    /// Pushes body `body` (a name from `info().model.bodies`) with `force` [N, world
    /// axes, 3 numbers] for `duration` s, at `point` (world coordinates, 3 numbers;
    /// omitted: the body's centre of mass).
    pub fn push(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] body: JsValue,
        force: Vec<f64>,
        duration: f64,
        point: Option<Vec<f64>>,
    ) -> Result<(), JsError> {
        let body = string_param(&body, "push: the body")?;
        let three = |what: &str, v: &[f64]| -> Result<[f64; 3], JsError> {
            <[f64; 3]>::try_from(v).map_err(|_| JsError::new(&format!("push: {what} must have 3 numbers, got {}", v.len())))
        };
        let f = three("force", &force)?;
        let p = match point {
            Some(p) => Some(three("point", &p)?),
            None => None,
        };
        self.world.push(&body, f, duration, p).map_err(js_err)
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

    /// A small record for the HUD and the explainer (once per frame): the
    /// world's status ([`crate::world::WorldStatus`]) with camelCase names.
    #[wasm_bindgen(unchecked_return_type = "DemoStatus")]
    pub fn status(&mut self) -> Result<JsValue, JsError> {
        to_js(&self.world.status())
    }
}
