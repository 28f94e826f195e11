//! # ptsc — prioritized task-space control of humanoids with conic optimization
//!
//! A reproduction of Wensing & Orin, "Generation of Dynamic Humanoid Behaviors
//! Through Task-Space Control with Conic Optimization" (ICRA 2013): rigid-body
//! dynamics of a floating-base humanoid loaded from MJCF, a penalty-contact
//! simulator, and a prioritized task-space controller, natively and as WebAssembly.
//!
//! ```
//! let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
//! let mut data = ptsc::model::Data::new(&model);
//! let q = model.neutral();
//! let v = vec![0.0; model.nv];
//! ptsc::dynamics::crba(&model, &mut data, &q);
//! assert_eq!(data.mass_matrix.nrows(), 26);
//! # let _ = v;
//! ```

pub mod behavior;
pub mod control;
pub mod dynamics;
pub mod error;
pub mod geometry;
pub mod math;
pub mod mjcf;
pub mod model;
pub mod names;
pub mod robot;
pub mod scenario;
pub mod settings;
pub mod sim;
pub mod spatial;
#[cfg(target_arch = "wasm32")]
pub mod wasm;
pub mod world;

pub use error::{Error, Result};

/// The paper's 26-DoF humanoid (`models/humanoid26.xml`), embedded.
pub const HUMANOID26_MJCF: &str = include_str!("../models/humanoid26.xml");
