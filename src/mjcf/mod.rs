//! MJCF-subset loader: MuJoCo XML into a [`Model`], through [`ModelBuilder`].
//!
//! The subset covers what a rigid humanoid needs: bodies with free, ball and
//! hinge joints, inertials or inertia from primitive geoms, sites, motors,
//! default classes, and the compiler and option settings that change how
//! these read. Semantics follow MuJoCo's compiler: degrees by default, its
//! Euler sequences, `limited="auto"`, `fromto`, geom inertia formulas, body
//! order and so qpos layout. Anything outside the subset is an error naming
//! the file, line, element and attribute, except a documented list of
//! attributes and sections ignored on purpose (rendering, MuJoCo's own
//! contact and solver settings): see `docs/mjcf-subset.md`.
//!
//! ```
//! let xml = r#"<mujoco><worldbody><body name="arm" pos="0 0 1">
//!   <joint name="shoulder" axis="0 1 0"/>
//!   <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.05"/>
//! </body></worldbody></mujoco>"#;
//! let model = ptsc::mjcf::load_str(xml, "arm.xml").unwrap();
//! assert_eq!(model.nq, 1);
//! ```

mod actuator;
mod attrs;
mod body;
mod compiler;
mod defaults;
mod geom;
mod inertia;
mod joint;
mod limits;
mod orientation;
mod schema;
mod source;
pub(crate) mod stats;

use crate::error::{clip_long_runs, ModelError};
use crate::model::{Model, ModelBuilder};
use compiler::{Compiler, Options};
use defaults::Defaults;
use schema::{check_attributes, element_name};
use source::Source;
pub use stats::LoadStats;

/// MuJoCo's name for a model without a `model` attribute.
const DEFAULT_MODEL_NAME: &str = "MuJoCo Model";

/// Top-level sections this loader reads.
const SECTIONS: [&str; 5] = ["compiler", "option", "default", "worldbody", "actuator"];

/// Loads a model from MJCF text; `file_name` is used in error messages only.
pub fn load_str(xml: &str, file_name: &str) -> Result<Model, ModelError> {
    let doc = roxmltree::Document::parse(xml)
        .map_err(|e| ModelError::Xml { file: file_name.to_string(), message: clip_long_runs(&e.to_string()) })?;
    let src = Source { file: file_name, doc: &doc };
    let root = doc.root_element();
    if element_name(&src, root)? != "mujoco" {
        return Err(src.node_error(root, "the root element must be <mujoco>"));
    }
    check_attributes(&src, root, &schema::MUJOCO, false)?;

    let sections: Vec<_> = root.children().filter(|n| n.is_element()).collect();
    for &node in &sections {
        let tag = element_name(&src, node)?;
        if !SECTIONS.contains(&tag) && !schema::IGNORED_SECTIONS.contains(&tag) {
            let hint = if tag == "include" { " (merge the included file into this one)" } else { "" };
            return Err(src.node_error(node, format!("this section is not supported{hint}")));
        }
    }
    let named = |tag: &'static str| sections.iter().copied().filter(move |n| n.tag_name().name() == tag);

    // MuJoCo's reading order: compiler and option first, then defaults, then the tree.
    let mut compiler = Compiler::default();
    for node in named("compiler") {
        compiler.read(&src, node)?;
    }
    let mut options = Options::default();
    for node in named("option") {
        options.read(&src, node)?;
    }
    let mut defaults = Defaults::new();
    for node in named("default") {
        defaults.read(&src, node)?;
    }

    let mut builder = ModelBuilder::new(root.attribute("model").unwrap_or(DEFAULT_MODEL_NAME));
    builder.set_gravity(options.gravity);
    builder.set_timestep(options.timestep);
    let worldbodies: Vec<_> = named("worldbody").collect();
    let names = body::read_world(&src, &worldbodies, &defaults, &compiler, &mut builder)?;
    let mut actuator_names = std::collections::HashMap::new();
    for node in named("actuator") {
        actuator::read_actuators(
            &src,
            node,
            &defaults,
            &compiler,
            &names.joint_kinds,
            &mut actuator_names,
            &mut builder,
        )?;
    }
    builder.build().map_err(|e| match e {
        ModelError::Invalid(message) => ModelError::Invalid(format!("{file_name}: {message}")),
        other => other,
    })
}

/// [`load_str`], with the work it did: for tests that check that the
/// loader's cost grows linearly with the input.
pub fn load_str_with_stats(xml: &str, file_name: &str) -> (Result<Model, ModelError>, LoadStats) {
    stats::take();
    let result = load_str(xml, file_name);
    (result, stats::take())
}

/// Loads a model from an MJCF file (read errors are reported as [`ModelError::Xml`]).
pub fn load_file(path: &std::path::Path) -> Result<Model, ModelError> {
    let file = path.display().to_string();
    let xml = std::fs::read_to_string(path)
        .map_err(|e| ModelError::Xml { file: file.clone(), message: format!("cannot read the file: {e}") })?;
    load_str(&xml, &file)
}
