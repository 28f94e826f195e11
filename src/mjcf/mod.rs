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
mod asset;
mod attrs;
mod body;
mod compiler;
mod defaults;
mod equality;
mod geom;
mod files;
mod include;
mod inertia;
mod joint;
mod keyframe;
mod limits;
mod mesh;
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
pub use files::{FileMap, FileSystem, ModelFiles, ReadFailure};
pub use stats::LoadStats;
use std::path::Path;

/// MuJoCo's name for a model without a `model` attribute.
const DEFAULT_MODEL_NAME: &str = "MuJoCo Model";

/// Top-level sections this loader reads.
const SECTIONS: [&str; 9] = ["compiler", "option", "default", "asset", "worldbody", "actuator", "equality", "tendon", "keyframe"];

/// Loads a model from MJCF text; `file_name` is used in error messages, and
/// its directory is where `<include file>` paths and mesh files are looked up.
///
/// Every problem found is reported: one is a [`ModelError::Mjcf`] (or `Xml`,
/// `Invalid`), several a [`ModelError::Several`] listing up to
/// [`crate::error::MAX_REPORTED_PROBLEMS`] of them.
pub fn load_str(xml: &str, file_name: &str) -> Result<Model, ModelError> {
    load_str_with_files(xml, file_name, &FileSystem)
}

/// [`load_str`], with the `<include>`d and mesh files read from `files`
/// instead of the file system (a [`FileMap`] in the browser): paths are
/// `file_name`'s directory joined with the file attributes, as MuJoCo has them.
///
/// ```
/// use ptsc::mjcf::{load_str_with_files, FileMap};
/// let mut files = FileMap::new();
/// files.insert("robot/legs.xml", r#"<mujoco><worldbody><body name="leg"><joint/><geom size="0.1"/></body></worldbody></mujoco>"#);
/// let model = load_str_with_files(r#"<mujoco><include file="legs.xml"/></mujoco>"#, "robot/main.xml", &files).unwrap();
/// assert_eq!(model.nv, 1);
/// ```
pub fn load_str_with_files(xml: &str, file_name: &str, files: &dyn ModelFiles) -> Result<Model, ModelError> {
    let dir = Path::new(file_name).parent().unwrap_or(Path::new(""));
    let expanded = if include::has_include(xml) { Some(include::expand(xml, file_name, dir, files)?) } else { None };
    let text = expanded.as_ref().map_or(xml, |e| e.text.as_str());
    let doc = roxmltree::Document::parse(text)
        .map_err(|e| ModelError::Xml { file: file_name.to_string(), message: clip_long_runs(&e.to_string()) })?;
    let (texts, segments) = match &expanded {
        Some(e) => (e.files.as_slice(), e.segments.as_slice()),
        None => (&[][..], &[][..]),
    };
    let src = Source::new(file_name, &doc, texts, segments);
    let result = read_model(&src, dir, files);
    if let (Ok(_), false) = (&result, src.has_errors()) {
        return result;
    }
    if let Err(e) = result {
        src.report(e);
    }
    match src.take_errors() {
        None => Err(ModelError::Invalid(format!("{file_name}: the model could not be read"))),
        Some(errors) => Err(errors),
    }
}

/// Reads the document; problems go to `src` (the caller reports them), and
/// the model is only built if there were none.
fn read_model(src: &Source<'_, '_>, dir: &Path, files: &dyn ModelFiles) -> Result<Model, ModelError> {
    let doc = src.doc;
    let root = doc.root_element();
    if element_name(src, root)? != "mujoco" {
        return Err(src.node_error(root, "the root element must be <mujoco>"));
    }
    src.collect(check_attributes(src, root, &schema::MUJOCO, false));

    let mut sections = Vec::new();
    for node in root.children().filter(|n| n.is_element()) {
        let Some(tag) = src.collect(element_name(src, node)) else { continue };
        if !SECTIONS.contains(&tag) && !schema::IGNORED_SECTIONS.contains(&tag) {
            src.report(src.node_error(node, "this section is not supported (see docs/mjcf-subset.md)"));
            continue;
        }
        sections.push(node);
    }
    let named = |tag: &'static str| sections.iter().copied().filter(move |n| n.tag_name().name() == tag);

    // MuJoCo's reading order: compiler and option first, then defaults, assets, then the tree.
    let mut compiler = Compiler::default();
    for node in named("compiler") {
        src.collect(compiler.read(src, node));
    }
    let mut options = Options::default();
    for node in named("option") {
        src.collect(options.read(src, node));
    }
    let mut defaults = Defaults::new();
    for node in named("default") {
        src.collect(defaults.read(src, node));
    }
    // MuJoCo: meshdir, else assetdir, relative to the model's directory.
    let compiler_attr = |name: &str| named("compiler").filter_map(|n| n.attribute(name)).last();
    // Mesh defaults are not applied (see asset.rs): note whether one would change a mesh's mass.
    let mesh_defaults = named("default").flat_map(|d| d.descendants()).any(|n| {
        n.tag_name().name() == "mesh" && (n.attribute("scale").is_some() || n.attribute("inertia").is_some())
    });
    let mut assets = asset::Assets::new(files, dir, compiler_attr("meshdir").or(compiler_attr("assetdir")), mesh_defaults);
    for node in named("asset") {
        assets.read(src, node);
    }

    let mut builder = ModelBuilder::new(root.attribute("model").unwrap_or(DEFAULT_MODEL_NAME));
    builder.set_gravity(options.gravity);
    builder.set_timestep(options.timestep);
    let worldbodies: Vec<_> = named("worldbody").collect();
    let names = body::read_world(src, &worldbodies, &defaults, &compiler, &assets, &mut builder)?;
    let mut actuator_names = std::collections::HashMap::new();
    let mut damp_ratios = Vec::new();
    for node in named("actuator") {
        actuator::read_actuators(src, node, &defaults, &compiler, &names, &mut actuator_names, &mut damp_ratios, &mut builder);
    }
    for node in named("equality") {
        equality::read_equalities(src, node, &defaults, &names, &mut builder);
    }
    for node in named("tendon") {
        equality::read_tendons(src, node, &compiler, &names, &mut builder);
    }
    for node in named("keyframe") {
        keyframe::read_keyframes(src, node, &mut builder);
    }
    if src.has_errors() {
        return Err(source::reported());
    }
    let file_name = src.file;
    let in_file = |e| match e {
        ModelError::Invalid(message) => ModelError::Invalid(format!("{file_name}: {message}")),
        other => other,
    };
    let mut model = builder.build().map_err(in_file)?;
    actuator::resolve_damp_ratios(&mut model, &damp_ratios).map_err(in_file)?;
    Ok(model)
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
