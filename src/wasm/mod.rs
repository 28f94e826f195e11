//! JavaScript bindings: the `Demo` class the page (www/) drives. The only
//! module that knows about wasm-bindgen (`js.rs`: conversions and parameter
//! checks; `info.rs`: the static description; `bench.rs`: benchmarks in wasm;
//! `types.rs`: the TypeScript declarations); everything here is a thin wrapper
//! over [`World`].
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

mod bench;
mod info;
mod js;
mod types;

pub use bench::{bench_control, wasm_memory_bytes};

use crate::error::Error;
use crate::world::{options, Behavior, World, WorldSettings, MAX_STEPS_PER_CALL, OPTION_NAMES};
use info::TerrainHeader;
use js::{count_param, describe, js_err, json_kind, number_param, option_entries, serde_err, string_param, to_js};
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

/// The options of `new Demo(options)`: the robot (MJCF text and side file), the
/// behavior to start, and the settings, applied over the robot's defaults (its
/// side file's `[behavior]`, as `ptsc run --model` applies them).
struct DemoOptions {
    settings: Vec<(String, serde_json::Value)>,
    mjcf: Option<String>,
    /// The side file's TOML text (`<model>.robot.toml`) for `mjcf`.
    robot_toml: Option<String>,
    /// The files `mjcf` includes, by path relative to it.
    files: crate::mjcf::FileMap,
    behavior: Option<Behavior>,
}

impl DemoOptions {
    fn parse(value: &JsValue) -> Result<DemoOptions, JsError> {
        let mut out = DemoOptions { settings: Vec::new(), mjcf: None, robot_toml: None, files: crate::mjcf::FileMap::new(), behavior: None };
        if value.is_undefined() || value.is_null() {
            return Ok(out);
        }
        for (name, v) in option_entries(value, "Demo options")? {
            match name.as_str() {
                "mjcf" => match v {
                    serde_json::Value::String(s) => out.mjcf = Some(s),
                    other => return Err(JsError::new(&format!("Demo options: option 'mjcf' must be a string of MJCF, got {}", json_kind(&other)))),
                },
                "robotToml" => match v {
                    serde_json::Value::String(s) => out.robot_toml = Some(s),
                    other => {
                        return Err(JsError::new(&format!(
                            "Demo options: option 'robotToml' must be a string of TOML (a robot side file), got {}",
                            json_kind(&other)
                        )))
                    }
                },
                "files" => out.files = file_map(v)?,
                "behavior" => out.behavior = Some(options::behavior(v).map_err(|e| js_err(format!("Demo options: {e}")))?),
                _ => out.settings.push((name, v)),
            }
        }
        Ok(out)
    }

    /// The settings: `base` (the robot's defaults) with the options over them.
    fn settings(&self, mut base: WorldSettings) -> Result<WorldSettings, JsError> {
        for (name, v) in &self.settings {
            options::set(&mut base, name, v.clone()).map_err(|e| js_err(format!("Demo options: {e}")))?;
        }
        Ok(base)
    }
}

/// The `files` option: an object whose every value is a file's text.
fn file_map(v: serde_json::Value) -> Result<crate::mjcf::FileMap, JsError> {
    let serde_json::Value::Object(entries) = v else {
        return Err(JsError::new(&format!(
            "Demo options: option 'files' must be an object of file texts by name ({{ \"talos.xml\": text }}), got {}",
            json_kind(&v)
        )));
    };
    let mut files = crate::mjcf::FileMap::new();
    for (name, text) in entries {
        match text {
            serde_json::Value::String(t) => files.insert(&name, t),
            other => {
                return Err(JsError::new(&format!(
                    "Demo options: files['{}'] must be the file's text (a string), got {}",
                    crate::error::clip(&name),
                    json_kind(&other)
                )))
            }
        }
    }
    Ok(files)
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
        if opts.robot_toml.is_some() && opts.mjcf.is_none() {
            return Err(JsError::new("Demo options: 'robotToml' describes the robot of 'mjcf'; give both"));
        }
        if opts.files.names().next().is_some() && opts.mjcf.is_none() {
            return Err(JsError::new("Demo options: 'files' are the files the 'mjcf' model includes; give both"));
        }
        let world = match &opts.mjcf {
            None => World::humanoid(opts.settings(WorldSettings::default())?),
            Some(xml) => {
                let robot = (|| -> Result<crate::robot::Robot, Error> {
                    let model = crate::mjcf::load_str_with_files(xml, "options.mjcf", &opts.files)?;
                    let side = opts.robot_toml.as_deref().map(|t| crate::robot::SideFile::parse(t, "options.robotToml")).transpose()?;
                    Ok(crate::robot::Robot::new(model, side.as_ref())?)
                })()
                .map_err(js_err)?;
                let base = WorldSettings { behavior: robot.behavior_defaults().map_err(|e| js_err(Error::from(e)))?, ..WorldSettings::default() };
                World::for_robot(robot, opts.settings(base)?)
            }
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
        to_js(&info::describe(&self.world))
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
        if name == "mjcf" || name == "robotToml" || name == "files" {
            return Err(JsError::new(&format!("setOption: '{name}' can only be given to the constructor (make a new Demo)")));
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

    /// Runs `n` simulation steps (the controller at its own rate in between),
    /// a whole number up to `MAX_STEPS_PER_CALL` (20000). Returns `n`.
    pub fn step(&mut self, #[wasm_bindgen(unchecked_param_type = "number")] n: JsValue) -> Result<u32, JsError> {
        let n = count_param(&n, "step: the number of steps", MAX_STEPS_PER_CALL)?;
        self.world.step(n).map_err(js_err)?;
        Ok(n as u32)
    }

    /// Runs `seconds` of simulated time (rounded to whole steps, at most
    /// `MAX_STEPS_PER_CALL` of them). Returns the steps taken.
    pub fn advance(&mut self, #[wasm_bindgen(unchecked_param_type = "number")] seconds: JsValue) -> Result<u32, JsError> {
        let seconds = number_param(&seconds, "advance: the simulated time")?;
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

    /// What the controller planned at its last step: `info().layout.planHeadFields`
    /// (the desired CoM, the feet's desired positions or NaN), then per controller
    /// contact point `planStride` values (`planFields`: position, planned force,
    /// in support). Empty without a controller. A view over wasm memory.
    pub fn planned(&mut self) -> Float64Array {
        let s = self.world.plan_view();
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

    /// The last control step taken apart, for the page's "Inspect this step"
    /// drawer ([`crate::world::StepInspection`]; null without a controller or
    /// before the first step). Allocates: call it when paused, not per frame.
    #[wasm_bindgen(unchecked_return_type = "StepInspection | null")]
    pub fn inspect(&self) -> Result<JsValue, JsError> {
        to_js(&self.world.inspect())
    }

    /// The last control step's level problems, one JSON text per level, the
    /// same as `ptsc control --dump` writes to `level_k.json` (empty without a controller).
    #[wasm_bindgen(js_name = levelProblems)]
    pub fn level_problems(&self) -> Result<Vec<String>, JsError> {
        self.world.level_problems_json().map_err(js_err)
    }

    /// The behaviors' priority stacks ("balance", "kick", "flight") as the controller
    /// runs them (the live edit `stackLevels` applied) and as defined, and the one in
    /// use ([`crate::world::StackOrders`]); null without a controller.
    #[wasm_bindgen(unchecked_return_type = "StackOrders | null")]
    pub fn stacks(&self) -> Result<JsValue, JsError> {
        to_js(&self.world.stack_orders())
    }

    /// A small record for the HUD and the explainer (once per frame): the
    /// world's status ([`crate::world::WorldStatus`]) with camelCase names.
    #[wasm_bindgen(unchecked_return_type = "DemoStatus")]
    pub fn status(&mut self) -> Result<JsValue, JsError> {
        to_js(&self.world.status())
    }
}
