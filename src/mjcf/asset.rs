//! `<asset>`: the meshes geoms refer to (their names and files). Textures,
//! materials, height fields and skins only concern rendering or geoms this
//! loader does not support, and are skipped.
//!
//! A mesh geom is kept out of the model's geoms (drawing, contact points).
//! Its mesh is read only when it defines mass properties ([`Assets::mass`],
//! `mesh.rs`), once per mesh; a missing or unreadable file is an error only then.

use super::attrs::{parse_numbers, Elem};
use super::files::ModelFiles;
use super::mesh::{self, MeshInertia, MeshMass, TriangleMesh};
use super::schema::element_name;
use super::source::Source;
use crate::error::clip;
use roxmltree::Node;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Asset elements accepted and skipped.
const SKIPPED: [&str; 4] = ["texture", "material", "hfield", "skin"];

/// One `<mesh>`: its file as written (`None` for a mesh given by vertices in
/// the file), and what its mass properties need.
#[derive(Clone, Debug)]
pub(super) struct Mesh {
    pub file: Option<String>,
    /// `vertex` and `face` lists of the element (raw text: parsed when needed).
    lists: Option<(String, String)>,
    scale: [f64; 3],
    inertia: MeshInertia,
}

pub(super) struct Assets<'f> {
    /// Where mesh files are read from.
    files: &'f dyn ModelFiles,
    meshes: HashMap<String, Mesh>,
    /// Where mesh files are: the model's directory joined with `meshdir` (or `assetdir`).
    mesh_dir: PathBuf,
    /// Set when a `<default><mesh>` gives `scale` or `inertia`, which this
    /// loader does not apply: mass from a mesh is then refused rather than wrong.
    mesh_defaults: bool,
    /// Mass properties per mesh name, computed at most once.
    masses: RefCell<HashMap<String, Result<MeshMass, String>>>,
}

impl<'f> Assets<'f> {
    pub fn new(files: &'f dyn ModelFiles, model_dir: &Path, meshdir: Option<&str>, mesh_defaults: bool) -> Self {
        Assets {
            files,
            meshes: HashMap::new(),
            mesh_dir: model_dir.join(meshdir.unwrap_or("")),
            mesh_defaults,
            masses: RefCell::new(HashMap::new()),
        }
    }

    /// The mass properties per unit density of the named mesh (reading its
    /// file the first time), or why they cannot be had.
    pub fn mass(&self, name: &str) -> Result<MeshMass, String> {
        if let Some(m) = self.masses.borrow().get(name) {
            return m.clone();
        }
        let result = self.compute_mass(name);
        self.masses.borrow_mut().insert(name.to_string(), result.clone());
        result
    }

    fn compute_mass(&self, name: &str) -> Result<MeshMass, String> {
        let mesh = self.meshes.get(name).ok_or_else(|| format!("unknown mesh '{}'", clip(name)))?;
        if self.mesh_defaults {
            return Err("a <default><mesh> sets 'scale' or 'inertia', which the loader does not apply to meshes: \
                        write them on each <mesh>, or give the body an <inertial>"
                .into());
        }
        let mut triangles = match (&mesh.file, &mesh.lists) {
            (Some(file), _) => mesh::read_file(self.files, &self.mesh_path(file))?,
            (None, Some((vertex, face))) => {
                let v = parse_numbers(vertex).map_err(|e| format!("vertex: {e}"))?;
                let f = parse_numbers(face).map_err(|e| format!("face: {e}"))?;
                TriangleMesh::from_lists(&v, &f)?
            }
            (None, None) => return Err("the mesh has neither a 'file' nor 'vertex' and 'face'".into()),
        };
        triangles.scale(mesh.scale);
        triangles.mass_properties(mesh.inertia)
    }

    pub fn mesh(&self, name: &str) -> Option<&Mesh> {
        self.meshes.get(name)
    }

    /// The path a mesh file is looked up at.
    pub fn mesh_path(&self, file: &str) -> PathBuf {
        self.mesh_dir.join(file)
    }

    /// Reads one `<asset>` section; problems are reported to `src`.
    pub fn read(&mut self, src: &Source<'_, '_>, section: Node<'_, '_>) {
        for node in section.children().filter(|n| n.is_element()) {
            let Some(tag) = src.collect(element_name(src, node)) else { continue };
            match tag {
                "mesh" => {
                    let file = node.attribute("file").map(str::to_string);
                    // MuJoCo names an unnamed mesh after its file, without directory and extension.
                    let name = match (node.attribute("name"), &file) {
                        (Some(n), _) => n.to_string(),
                        (None, Some(f)) => {
                            Path::new(f).file_stem().and_then(|s| s.to_str()).unwrap_or(f).to_string()
                        }
                        (None, None) => {
                            src.report(src.node_error(node, "a mesh needs a 'name' or a 'file'"));
                            continue;
                        }
                    };
                    let Some(mesh) = src.collect(read_mesh(src, node, file)) else { continue };
                    if self.meshes.insert(name.clone(), mesh).is_some() {
                        src.report(src.node_error(node, format!("duplicate mesh name '{}'", clip(&name))));
                    }
                }
                t if SKIPPED.contains(&t) => {}
                _ => src.report(src.node_error(node, "is not supported inside <asset> (mesh, texture, material, hfield, skin)")),
            }
        }
    }
}

/// The attributes of a `<mesh>` that its mass properties depend on (the rest
/// concern drawing and MuJoCo's collisions and are accepted).
fn read_mesh(src: &Source<'_, '_>, node: Node<'_, '_>, file: Option<String>) -> Result<Mesh, crate::error::ModelError> {
    let e = Elem::plain(node);
    for unsupported in ["refpos", "refquat", "builtin", "params"] {
        if e.get(unsupported).is_some() {
            return Err(e.attr_error_named(src, unsupported, "is not supported on <mesh>"));
        }
    }
    let scale = e.bounded::<3>(src, "scale", &super::limits::LENGTH)?.unwrap_or([1.0; 3]);
    let inertia = match e.get("inertia") {
        None => MeshInertia::Legacy,
        Some(attr) => attr.value.trim().parse().map_err(|err: crate::error::InputError| e.attr_error(src, attr, err))?,
    };
    let lists = match (e.text("vertex"), e.text("face")) {
        (Some(v), Some(f)) => Some((v.to_string(), f.to_string())),
        (None, None) => None,
        _ => return Err(e.error(src, "a mesh given in the file needs both 'vertex' and 'face'")),
    };
    if file.is_some() && lists.is_some() {
        return Err(e.error(src, "give either 'file' or 'vertex' and 'face', not both"));
    }
    Ok(Mesh { file, lists, scale, inertia })
}
