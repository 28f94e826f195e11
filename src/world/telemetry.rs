//! The telemetry: one row per control period, the time series the page plots
//! and the CLI writes as CSV. The columns are defined once, below, as the
//! fields of [`TelemetryRow`]; [`TELEMETRY_FIELDS`] (their names, the CSV
//! header and the page's `telemetryFields`) and the flat `f64` layout of
//! [`super::World::take_telemetry`] follow from them.
//!
//! Angles follow Fig. 6: in the sagittal (x-z) plane, in degrees. The torso
//! angle is the pitch of the pelvis/torso body relative to the world
//! (positive: leaning forward); a shoulder angle is the upper arm's direction
//! relative to the torso (0: hanging, positive: swung forward). Solve times are
//! in ms (NaN when that formulation did not run). Forces are the vertical
//! contact forces in N, summed per foot; `other_fz` sums every non-sole point.

use crate::behavior::State;
use crate::names::Named;

macro_rules! telemetry_row {
    ($($(#[doc = $doc:literal])* $field:ident,)+) => {
        /// One telemetry row.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct TelemetryRow {
            $($(#[doc = $doc])* pub $field: f64,)+
        }

        /// Names of the telemetry columns, in order.
        pub const TELEMETRY_FIELDS: [&str; [$(stringify!($field)),+].len()] = [$(stringify!($field)),+];

        impl TelemetryRow {
            /// The row stored in `r` (`TELEMETRY_STRIDE` values).
            pub fn read(r: &[f64]) -> TelemetryRow {
                let mut it = r.iter().copied();
                TelemetryRow { $($field: it.next().unwrap_or(f64::NAN),)+ }
            }

            /// Stores the row into `out` (`TELEMETRY_STRIDE` values).
            pub fn write(&self, out: &mut [f64]) {
                let values = [$(self.$field),+];
                out[..values.len()].copy_from_slice(&values);
            }
        }
    };
}

telemetry_row! {
    /// Simulated time (s).
    time,
    /// The state machine's state, an index into `STATE_NAMES`.
    state,
    /// Solve time of the control step (ms).
    solve_ms,
    /// Of the conic formulation, and of the QP (ms; NaN when it did not run).
    conic_ms,
    qp_ms,
    /// Interior-point iterations of the step, all levels.
    iterations,
    torso_pitch_deg,
    left_shoulder_deg,
    right_shoulder_deg,
    /// Vertical contact force (N) on the left foot, the right foot, every other point.
    left_foot_fz,
    right_foot_fz,
    other_fz,
    /// Centre of mass (m) and its velocity (m/s), world frame.
    com_x,
    com_y,
    com_z,
    com_vx,
    com_vy,
    com_vz,
    /// Height of the torso body's origin (m).
    pelvis_z,
    /// Centre of pressure of the sole forces (m; NaN without vertical force).
    cop_x,
    cop_y,
}

/// Values per telemetry row.
pub const TELEMETRY_STRIDE: usize = TELEMETRY_FIELDS.len();

impl TelemetryRow {
    /// The state column as a state (None for a passive world's rows).
    pub fn state(&self) -> Option<State> {
        let i = self.state as usize;
        (self.state >= 0.0 && i as f64 == self.state).then(|| State::ALL.get(i).copied()).flatten()
    }
}

/// Writes telemetry rows as CSV: the column names, then `state_name`.
pub fn write_csv(out: &mut impl std::io::Write, rows: &[f64]) -> std::io::Result<()> {
    writeln!(out, "{},state_name", TELEMETRY_FIELDS.join(","))?;
    for r in rows.chunks_exact(TELEMETRY_STRIDE) {
        let vals: Vec<String> = r.iter().map(|x| format!("{x}")).collect();
        let name = TelemetryRow::read(r).state().map_or("?", State::name);
        writeln!(out, "{},{name}", vals.join(","))?;
    }
    out.flush()
}
