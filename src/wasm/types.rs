//! The TypeScript declarations of the package's plain-object types
//! (`DemoOptions` comes from the options table in `crate::world::options`;
//! `tests/behavior/names.rs` checks `DemoStatus` against the serialized
//! `WorldStatus`).

use crate::world::DEMO_OPTIONS_TS;
use wasm_bindgen::prelude::*;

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
  /** planned(): planHeadFields (desired CoM, feet targets or NaN), then planStride values (planFields) per controller contact point. */
  layout: { poseStride: number; contactStride: number; contactFields: string[]; planHeadFields: string[]; planStride: number; planFields: string[] };
  capabilities: { controller: boolean; behaviors: string[]; formulations: string[] };
  /** Simulation step and control period (s). */
  simDt: number;
  controlDt: number;
  /** The body the page's "push torso" button pushes. */
  pushBody: string;
  /** Whether the robot has arms: without them the shoulder angles are NaN and there is nothing to lock. */
  hasArms: boolean;
  /** Option bounds defined by the library: the largest friction coefficient (muSlippery, muController), the QP pyramid's sides. */
  limits: { maxFriction: number; pyramidSides: number };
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

/** `demo.inspect()`: the last control step taken apart (see src/world/inspect.rs). */
export interface StepInspection {
  time: number; state: string; formulation: "conic" | "qp"; status: string;
  /** The controller's μ and the QP pyramids' sides. */
  mu: number; pyramidSides: number;
  levels: {
    priority: number;
    tasks: { name: string; rows: number; weights: number[]; kp: number[]; kd: number[]; eStar: number[]; error: number[] }[];
    taskRows: number; variables: number; constraints: number;
    /** [name, count] in order: q̈, τ, F_sp (f), e, z. */
    variableBlocks: [string, number][];
    /** Rows start..end of the level's A; role: dynamics, support, errors, hold, torque, own, friction, pyramid; index: the held level or the support point (1-based). */
    rowBlocks: { start: number; end: number; cone: "zero" | "nonneg" | "soc"; role: string; index: number | null; meaning: string }[];
    zStar: number; holdEpsilon: number; status: string; iterations: number; solver: string; solveMs: number; skipped: boolean;
  }[];
  torques: { name: string; tau: number; lower: number | null; upper: number | null; atLimit: boolean }[];
  /** The controller's contact points; coneMargin = μ f_z − ‖f_t‖ (N), pyramidMargin (QP) for its pyramid. */
  contacts: { name: string; inSupport: boolean; force: [number, number, number]; coneMargin: number; pyramidMargin: number | null }[];
}

/** `demo.stacks()`: the behaviors' stacks as run (levels of task names) and as defined, and the one in use. */
export interface StackOrders {
  active: "balance" | "kick" | "flight";
  stacks: Record<"balance" | "kick" | "flight", string[][]>;
  presets: Record<"balance" | "kick" | "flight", string[][]>;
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

