//! What a [`super::World`] can be told: plain data with defaults, checked by
//! [`WorldSettings::validate`].

use crate::behavior::BehaviorSettings;
use crate::control::ControllerSettings;
use crate::error::{Error, InputError};
use crate::sim::{SimSettings, Terrain, TerrainKind};

/// Where the robot starts (at t = 0 and after a reset), at rest.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InitialStance {
    /// The model's neutral configuration (straight legs, arms hanging), moved
    /// vertically onto the ground if its soles are not on z = 0 there: the
    /// controller then crouches into the behaviors' nominal pose in the first
    /// second, with a transient of the feet on the ground.
    Neutral,
    /// The behaviors' nominal pose ([`crate::behavior::nominal_pose`]: knees and
    /// elbows bent, soles on z = 0): standing still from the start.
    Nominal,
}

crate::named_enum!(InitialStance, "initial stance" { Neutral => "neutral", Nominal => "nominal" });

/// Everything a [`super::World`] can be told. Plain data; [`WorldSettings::validate`] checks it.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldSettings {
    /// The simulator (step, contacts, joint limits). Default: [`SimSettings::default`] (Δt = 0.5 ms).
    pub sim: SimSettings,
    /// Terrain preset. Default [`TerrainKind::Flat`].
    pub terrain: TerrainKind,
    /// Seed of the uneven course's random parts. Default 1.
    pub terrain_seed: u64,
    /// Friction coefficient of the slippery patch in the *simulator* (dimensionless,
    /// 0–5). Default 0.4, the paper's. The controller keeps assuming its own μ (`controller.friction_coefficient`).
    pub slippery_friction: f64,
    /// Friction coefficient of the ground outside every patch in the *simulator*
    /// (dimensionless, 0–5). Default [`crate::sim::NOMINAL_FRICTION`] (1.0); set it
    /// to `controller.friction_coefficient` for a run where μ_sim = μ_ctrl.
    pub ground_friction: f64,
    /// The configuration at t = 0 and after a reset. Default [`InitialStance::Neutral`].
    pub initial_stance: InitialStance,
    /// Control rate (Hz). The simulation rate must be a whole multiple of it. Default 1000.
    pub control_hz: f64,
    /// Also solve the other formulation on the same state every control step,
    /// without applying it (Fig. 7's comparison). Default false.
    pub compare: bool,
    /// The behaviors' timings, gains, distances and weights, and whether the
    /// arms are locked (Fig. 9). Default [`BehaviorSettings::default`].
    pub behavior: BehaviorSettings,
    /// The controller: formulation (conic or QP), solver, μ_ctrl, tolerances.
    /// Default [`ControllerSettings::default`]. With `compare` the shadow
    /// controller uses the same settings with the other formulation.
    pub controller: ControllerSettings,
    /// Run the PTSC controller; false leaves the robot passive (zero torques). Default true.
    pub run_controller: bool,
    /// Telemetry rows kept between two [`super::World::take_telemetry`] calls; further rows
    /// are counted in `telemetry_dropped` and lost. Default 8192 (8 s at 1 kHz).
    pub telemetry_capacity: usize,
    /// Live edits of the running controller (gains, weights, γ, task orders), applied from
    /// the next control step without a rebuild ([`super::LiveEdits`]). Default: none.
    pub edits: super::LiveEdits,
}

impl Default for WorldSettings {
    fn default() -> Self {
        WorldSettings {
            sim: SimSettings::default(),
            terrain: TerrainKind::Flat,
            terrain_seed: 1,
            slippery_friction: crate::sim::SLIPPERY_FRICTION,
            ground_friction: crate::sim::NOMINAL_FRICTION,
            initial_stance: InitialStance::Neutral,
            control_hz: 1000.0,
            compare: false,
            behavior: BehaviorSettings::default(),
            controller: ControllerSettings::default(),
            run_controller: true,
            telemetry_capacity: 8192,
            edits: super::LiveEdits::default(),
        }
    }
}

/// The most telemetry rows a world keeps between two takes: 100 s at 1 kHz,
/// 17 MB, so that many worlds fit in wasm's 4 GiB.
pub const MAX_TELEMETRY_CAPACITY: usize = 100_000;

/// The lowest control rate a world accepts (Hz): a quarter of the paper's 200 Hz.
pub const MIN_CONTROL_HZ: f64 = 50.0;

/// The largest friction coefficient a setting accepts (`muSlippery`, `muGround`,
/// `muController`); the page reads it from `demo.info().limits`.
pub const MAX_FRICTION: f64 = 5.0;

pub(super) fn invalid(msg: String) -> Error {
    Error::Input(InputError::Invalid(msg))
}

impl WorldSettings {
    /// Simulation steps per control period, or an error saying which rates are allowed.
    pub fn steps_per_control(&self) -> Result<usize, Error> {
        let dt = self.sim.timestep;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(invalid(format!("simulation timestep must be finite and > 0 s, got {dt}")));
        }
        let hz = self.control_hz;
        let sim_hz = 1.0 / dt;
        if !(hz.is_finite() && hz >= MIN_CONTROL_HZ) {
            return Err(invalid(format!(
                "controlHz must be at least {MIN_CONTROL_HZ} Hz (below it the controller cannot hold the robot up), got {hz:?}"
            )));
        }
        if hz > sim_hz * (1.0 + 1e-9) {
            return Err(invalid(format!(
                "controlHz {hz} is above the simulation rate {sim_hz:.0} Hz (one control step per simulation step at most)"
            )));
        }
        let n = (sim_hz / hz).round();
        if n < 1.0 || ((sim_hz / n) - hz).abs() > 1e-6 * hz {
            // The whole-hertz rates that fit, from the simulation rate down to 50 Hz.
            let fits: Vec<String> = (1..=((sim_hz / 50.0) as usize).max(1))
                .map(|k| sim_hz / k as f64)
                .filter(|r| (r - r.round()).abs() < 1e-6)
                .map(|r| format!("{r:.0}"))
                .collect();
            return Err(invalid(format!(
                "controlHz {hz} does not divide the simulation rate {sim_hz:.0} Hz into whole steps; \
                 rates that do: {} Hz",
                fits.join(", ")
            )));
        }
        Ok(n as usize)
    }

    /// Checks every number; the simulator checks its own settings.
    pub fn validate(&self) -> Result<(), Error> {
        self.steps_per_control()?;
        let mu = self.slippery_friction;
        if !(mu.is_finite() && (0.0..=MAX_FRICTION).contains(&mu)) {
            return Err(invalid(format!("muSlippery (the slippery patch's friction) must be in 0..{MAX_FRICTION}, got {mu}")));
        }
        let mu = self.ground_friction;
        if !(mu.is_finite() && (0.0..=MAX_FRICTION).contains(&mu)) {
            return Err(invalid(format!("muGround (the ground's friction outside the patches) must be in 0..{MAX_FRICTION}, got {mu}")));
        }
        let mu = self.controller.friction_coefficient;
        if !(mu.is_finite() && mu > 0.0 && mu <= MAX_FRICTION) {
            return Err(invalid(format!("muController must be in (0, {MAX_FRICTION}], got {mu}")));
        }
        self.behavior.validate()?;
        self.edits.validate()?;
        if self.telemetry_capacity == 0 || self.telemetry_capacity > MAX_TELEMETRY_CAPACITY {
            return Err(invalid(format!(
                "telemetryCapacity must be 1..{MAX_TELEMETRY_CAPACITY} rows, got {}",
                self.telemetry_capacity
            )));
        }
        Ok(())
    }

    /// The simulator's terrain for these settings.
    pub fn build_terrain(&self) -> Terrain {
        let mut terrain = Terrain::preset(self.terrain, self.terrain_seed);
        terrain.friction = self.ground_friction;
        if self.terrain == TerrainKind::Slippery {
            for p in &mut terrain.friction_patches {
                p.friction = self.slippery_friction;
            }
        }
        terrain
    }
}

