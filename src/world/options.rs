//! The world's options as the page and JavaScript users see them: flat
//! camelCase names (`new Demo({ controlHz: 200 })`, `demo.setOption('terrain',
//! 'uneven')`). Each option is one entry of the table below — its name, its
//! TypeScript type, its documentation and how it reads and writes
//! [`WorldSettings`] — and everything else is derived from it: the list of
//! names ([`OPTION_NAMES`]), the `DemoOptions` TypeScript interface of the wasm
//! package ([`DEMO_OPTIONS_TS`]), reading ([`get`]) and writing ([`set`]).
//! Values travel as [`serde_json::Value`] so that this module knows nothing of
//! JavaScript; `wasm.rs` converts.
//!
//! Four entries are not settings: `mjcf`, `robotToml` and `files` (the robot,
//! its side file and the files it includes, constructor only) and
//! `behavior` (the behavior to start); [`set`] refuses them and the wasm
//! layer handles them.

use super::{InitialStance, WorldSettings};
use crate::behavior::Behavior;
use crate::control::{ConicObjective, Formulation, SolverBackend};
use crate::error::{clip, InputError};
use crate::sim::TerrainKind;
use serde_json::Value;
use std::collections::BTreeMap;

/// An option name that is not in the table, a value of the wrong type or out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptionError {
    #[error("unknown option '{name}'; known options: {}", OPTION_NAMES.join(", "))]
    Unknown { name: String },
    #[error("option '{name}': {message}")]
    Invalid { name: &'static str, message: String },
    #[error("option '{name}' is not a world setting ({why})")]
    NotASetting { name: &'static str, why: &'static str },
}

fn parse<T: serde::de::DeserializeOwned>(name: &'static str, value: Value) -> Result<T, OptionError> {
    serde_json::from_value(value).map_err(|e| OptionError::Invalid { name, message: e.to_string() })
}

fn whole_number(name: &'static str, x: f64, max: f64) -> Result<f64, OptionError> {
    if x.is_finite() && x >= 0.0 && x <= max && x.fract() == 0.0 {
        Ok(x)
    } else {
        Err(OptionError::Invalid { name, message: format!("must be a whole number in 0..{max}, got {x}") })
    }
}

/// The largest integer a JavaScript number holds exactly (2⁵³ − 1).
const MAX_SAFE_INTEGER: f64 = 9_007_199_254_740_991.0;

macro_rules! options {
    (@set $js:ident, $s:ident, $value:ident, $ty:ty, $ss:ident, $v:ident, $set:expr) => {{
        let $v: $ty = parse(stringify!($js), $value)?;
        let mut next = $s.clone();
        {
            let $ss = &mut next;
            $set;
        }
        *$s = next;
        Ok(())
    }};
    (@special $js:ident, $why:literal) => {
        Err(OptionError::NotASetting { name: stringify!($js), why: $why })
    };
    ($(
        $(#[doc = $doc:literal])+
        $js:ident: $ts:literal $(, type $ty:ty, get |$gs:ident| $get:expr, set |$ss:ident, $v:ident| $set:expr)? $(, special: $why:literal)?;
    )+) => {
        /// Every option name, in the table's order.
        pub const OPTION_NAMES: &[&str] = &[$(stringify!($js)),+];

        /// The TypeScript declaration of the options object, for the wasm package's `.d.ts`.
        pub const DEMO_OPTIONS_TS: &str = concat!(
            "/** Options of `new Demo(options)` and `demo.setOption(name, value)`; every field is optional. */\n",
            "export interface DemoOptions {\n",
            $("  /**", $($doc, )+ " */\n  ", stringify!($js), "?: ", $ts, ";\n",)+
            "}\n"
        );

        /// The TypeScript type of each option, as in [`DEMO_OPTIONS_TS`].
        pub const OPTION_TS_TYPES: &[(&str, &str)] = &[$((stringify!($js), $ts)),+];

        /// The value of option `name` in `s`, or None for the entries that are
        /// not settings (`mjcf`, `behavior`) and unknown names.
        pub fn get(s: &WorldSettings, name: &str) -> Option<Value> {
            $($(
                if name == stringify!($js) {
                    let $gs = s;
                    let x: $ty = $get;
                    return Some(serde_json::to_value(x).unwrap_or(Value::Null));
                }
            )?)+
            None
        }

        /// Sets option `name` in `s` to `value`; on error `s` is unchanged.
        /// Ranges that involve several settings are checked by
        /// [`WorldSettings::validate`] (the world checks before it applies).
        pub fn set(s: &mut WorldSettings, name: &str, value: Value) -> Result<(), OptionError> {
            match name {
                $(stringify!($js) => {
                    $( options!(@set $js, s, value, $ty, $ss, $v, $set) )?
                    $( { let _ = value; options!(@special $js, $why) } )?
                })+
                _ => Err(OptionError::Unknown { name: clip(name).to_string() }),
            }
        }
    };
}

// One entry per option: doc (the TypeScript comment), name: TS type, then either
// `type` and the Rust type with its getter and setter, or `special` with why it is not a setting.
// A setter may return early with an error (`return Err(...)`) before it writes.
options! {
    /// MJCF text of the robot (constructor only). Default: the embedded models/humanoid26.xml.
    mjcf: "string", special: "the robot is given to the constructor";
    /// The robot's side file (the TOML text of `<model>.robot.toml`, docs/robots.md) for `mjcf` (constructor only). Default: none, everything inferred.
    robotToml: "string", special: "the robot is given to the constructor";
    /// The files `mjcf` `<include>`s (and mesh files it needs), by path relative to it: `{ "talos.xml": text }` (constructor only). Default: none.
    files: "Record<string, string>", special: "the robot is given to the constructor";
    /// Run the PTSC controller (false: a passive robot, zero torques). Default true.
    controller: "boolean", type bool, get |s| s.run_controller, set |s, v| s.run_controller = v;
    /// Terrain preset. Default "flat".
    terrain: "\"flat\" | \"uneven\" | \"slippery\"", type TerrainKind, get |s| s.terrain, set |s, v| s.terrain = v;
    /// Seed of the uneven course (integer ≥ 0). Default 1.
    terrainSeed: "number", type f64, get |s| s.terrain_seed as f64, set |s, v| s.terrain_seed = whole_number("terrainSeed", v, MAX_SAFE_INTEGER)? as u64;
    /// Friction of the slippery patch in the simulator, 0..5 (`MAX_FRICTION`, the page reads it from `info().limits`). Default 0.4. Changing it resets the world only on the slippery terrain.
    muSlippery: "number", type f64, get |s| s.slippery_friction, set |s, v| s.slippery_friction = v;
    /// Friction the controller assumes, (0, 5] (`MAX_FRICTION`). Default 0.6.
    muController: "number", type f64, get |s| s.controller.friction_coefficient, set |s, v| s.controller.friction_coefficient = v;
    /// Control rate (Hz); must divide the simulation rate. Default 1000.
    controlHz: "number", type f64, get |s| s.control_hz, set |s, v| s.control_hz = v;
    /// Simulation step (s), 1e-5..0.001 (at 0.002 s the contact springs of the standing robot already blow up). Default 0.0005.
    simTimestep: "number", type f64, get |s| s.sim.timestep, set |s, v| {
        if !(v.is_finite() && (1e-5..=0.001).contains(&v)) {
            return Err(OptionError::Invalid { name: "simTimestep", message: format!("must be in 1e-5..0.001 s, got {v:?}") });
        }
        s.sim.timestep = v
    };
    /// "conic" (eq. 20) or "qp" (eq. 10). Default "conic".
    formulation: "\"conic\" | \"qp\"", type Formulation, get |s| s.controller.formulation, set |s, v| s.controller.formulation = v;
    /// Solver of the conic levels: "dense" (the crate's dense interior-point method, the default, faster) or "clarabel" (sparse, the reference; it also solves what the dense one does not).
    solver: "\"clarabel\" | \"dense\"", type SolverBackend, get |s| s.controller.solver, set |s, v| s.controller.solver = v;
    /// With solver "dense": solve the QP's levels too (their equality rows reduced to their null space), so that both formulations run on one solver; slightly less accurate than Clarabel on the QP. Default false (the QP on Clarabel).
    denseEqualityRows: "boolean", type bool, get |s| s.controller.dense_equality_rows, set |s, v| s.controller.dense_equality_rows = v;
    /// The conic levels' objective: "epigraph" (Table I: min z with ‖W e‖ ≤ z, the default) or "squared" (min ½‖W e‖²: the same minimizer without the objective cone; about twice as fast on Clarabel, less accurate at exactly achievable levels).
    conicObjective: "\"epigraph\" | \"squared\"", type ConicObjective, get |s| s.controller.conic_objective, set |s, v| s.controller.conic_objective = v;
    /// Also solve the other formulation every control step, without applying it. Default false.
    compare: "boolean", type bool, get |s| s.compare, set |s, v| s.compare = v;
    /// Pin the arms to their nominal pose. Default false.
    armsLocked: "boolean", type bool, get |s| s.behavior.arms_locked, set |s, v| s.behavior.arms_locked = v;
    /// Start (and reset to) standing still in the behaviors' nominal pose, knees bent and soles on the ground, instead of the model's neutral pose, from which the controller first crouches. Default false.
    startStanding: "boolean", type bool, get |s| s.initial_stance == InitialStance::Nominal,
        set |s, v| s.initial_stance = if v { InitialStance::Nominal } else { InitialStance::Neutral };
    /// Live edit: scale of the CoM gains of eq. (26), k_p × s and k_d × √s (the same damping ratio), 0..10, in every state; applied at the next control step without a reset. Default 1.
    comGain: "number", type f64, get |s| s.edits.com_gain, set |s, v| s.edits.com_gain = v;
    /// Live edit: scale of the angular-momentum damping k_d of eq. (27), 0..10, in every state. Default 1.
    angularMomentumGain: "number", type f64, get |s| s.edits.angular_momentum_gain, set |s, v| s.edits.angular_momentum_gain = v;
    /// Live edit: scale of the pose task's weights W (eq. 16) on its non-arm rows, 0..10. Default 1.
    poseWeight: "number", type f64, get |s| s.edits.pose_weight, set |s, v| s.edits.pose_weight = v;
    /// Live edit: scale of the pose task's weights on the arm rows, 0..10. Default 1.
    armWeight: "number", type f64, get |s| s.edits.arm_weight, set |s, v| s.edits.arm_weight = v;
    /// Live edit: the kick's γ in k_G,des = [0, γ I_yy θ̇_d, 0] (Fig. 6), 0..2. Default: the behavior's, 0.8.
    gamma: "number", type f64, get |s| s.edits.gamma.unwrap_or(s.behavior.kick.gamma),
        set |s, v| s.edits.gamma = (v != s.behavior.kick.gamma).then_some(v);
    /// Live edit: a scale of task weights by task name, 0..10 (how a task trades against the others of its level), e.g. {"angular_momentum": 0.5}. Default {}.
    taskWeights: "Record<string, number>", type BTreeMap<String, f64>, get |s| s.edits.task_weights.clone(), set |s, v| s.edits.task_weights = v;
    /// Live edit: a task order for the behaviors' stacks ("balance", "kick", "flight"), levels of task names from the highest, each of the stack's tasks once, e.g. {"balance": [["left_foot", "right_foot"], ["linear_momentum"], ["angular_momentum", "pose"]]}. Default {}.
    stackLevels: "Record<string, string[][]>", type BTreeMap<String, Vec<Vec<String>>>, get |s| s.edits.stack_levels.clone(), set |s, v| s.edits.stack_levels = v;
    /// Behavior to start (constructor) or switch to (setOption). Default "balance".
    behavior: "\"balance\" | \"kick\" | \"jump\"", special: "it starts a behavior";
    /// Telemetry rows kept between two `telemetry()` calls, 1..100000. Default 8192.
    telemetryCapacity: "number", type f64, get |s| s.telemetry_capacity as f64, set |s, v| s.telemetry_capacity = whole_number("telemetryCapacity", v, super::settings::MAX_TELEMETRY_CAPACITY as f64)? as usize;
}

/// The behavior named by a `behavior` option value.
pub fn behavior(value: Value) -> Result<Behavior, OptionError> {
    parse("behavior", value)
}

impl From<OptionError> for crate::error::Error {
    fn from(e: OptionError) -> Self {
        crate::error::Error::Input(InputError::Invalid(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::names::Named;

    #[test]
    fn every_setting_reads_back_what_was_set() {
        let defaults = WorldSettings::default();
        for name in OPTION_NAMES {
            let Some(v) = get(&defaults, name) else {
                assert!(matches!(*name, "mjcf" | "robotToml" | "files" | "behavior"), "{name} has no getter");
                assert!(matches!(set(&mut defaults.clone(), name, Value::Null), Err(OptionError::NotASetting { .. })));
                continue;
            };
            let mut s = defaults.clone();
            set(&mut s, name, v.clone()).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(s, defaults, "{name}: setting the default value changes nothing");
            assert_eq!(get(&s, name), Some(v));
        }
    }

    #[test]
    fn wrong_types_and_ranges_are_errors_naming_the_option() {
        let mut s = WorldSettings::default();
        for (name, bad) in [
            ("controller", Value::from(5)),
            ("terrain", Value::from("lava")),
            ("terrain", Value::from(true)),
            ("terrainSeed", Value::from(1.5)),
            ("terrainSeed", Value::from(-1)),
            ("simTimestep", Value::from(1.0)),
            ("formulation", Value::from("mpc")),
            ("telemetryCapacity", Value::from(2e5)),
            ("armsLocked", Value::from("yes")),
        ] {
            let err = set(&mut s, name, bad.clone()).unwrap_err().to_string();
            assert!(err.contains(name), "{name} = {bad}: {err}");
        }
        assert_eq!(s, WorldSettings::default(), "a refused value changes nothing");
        let err = set(&mut s, "noSuchOption", Value::from(1)).unwrap_err().to_string();
        assert!(err.contains("unknown option 'noSuchOption'") && err.contains("controlHz"), "{err}");
        assert!(set(&mut s, "terrain", Value::from("lava")).unwrap_err().to_string().contains("flat, uneven, slippery"));
    }

    #[test]
    fn start_standing_starts_in_the_nominal_pose() {
        let mut s = WorldSettings::default();
        set(&mut s, "startStanding", Value::from(true)).unwrap();
        assert_eq!(s.initial_stance, InitialStance::Nominal);
        let standing = super::super::World::humanoid(s).unwrap();
        let neutral = super::super::World::humanoid(WorldSettings::default()).unwrap();
        let knee = |w: &super::super::World| {
            let m = w.model();
            w.simulator().q()[m.bodies[m.joint_body("left_knee").unwrap()].joint.idx_q]
        };
        assert!(knee(&standing) > 0.1 && knee(&neutral).abs() < 1e-12, "knees {} and {}", knee(&standing), knee(&neutral));
        assert_eq!(get(standing.settings(), "startStanding"), Some(Value::from(true)));
    }

    /// The TypeScript unions list exactly the names the library parses.
    #[test]
    fn typescript_unions_are_the_enum_names() {
        fn union(names: &[&str]) -> String {
            names.iter().map(|n| format!("\"{n}\"")).collect::<Vec<_>>().join(" | ")
        }
        let ts = |name: &str| OPTION_TS_TYPES.iter().find(|(n, _)| *n == name).unwrap().1;
        assert_eq!(ts("terrain"), union(TerrainKind::NAMES));
        assert_eq!(ts("formulation"), union(Formulation::NAMES));
        assert_eq!(ts("solver"), union(SolverBackend::NAMES));
        assert_eq!(ts("conicObjective"), union(ConicObjective::NAMES));
        assert_eq!(ts("behavior"), union(Behavior::NAMES));
        assert!(DEMO_OPTIONS_TS.contains("  controlHz?: number;\n"));
    }
}
