//! `<asset>`: the meshes geoms refer to (their names and files). Textures,
//! materials, height fields and skins only concern rendering or geoms this
//! loader does not support, and are skipped.
//!
//! Mesh files are not read: a mesh geom is kept out of the model's geoms
//! (drawing, contact points) and may not define mass properties. When it
//! would (see [`super::body`]), the error names the file and says whether it
//! exists.

use super::schema::element_name;
use super::source::Source;
use crate::error::clip;
use roxmltree::Node;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Asset elements accepted and skipped.
const SKIPPED: [&str; 4] = ["texture", "material", "hfield", "skin"];

/// One `<mesh>`: its file as written (`None` for a mesh given by vertices in the file).
#[derive(Clone, Debug)]
pub(super) struct Mesh {
    pub file: Option<String>,
}

pub(super) struct Assets {
    meshes: HashMap<String, Mesh>,
    /// Where mesh files are: the model's directory joined with `meshdir` (or `assetdir`).
    mesh_dir: PathBuf,
}

impl Assets {
    pub fn new(model_dir: &Path, meshdir: Option<&str>) -> Self {
        Assets { meshes: HashMap::new(), mesh_dir: model_dir.join(meshdir.unwrap_or("")) }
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
                    if self.meshes.insert(name.clone(), Mesh { file }).is_some() {
                        src.report(src.node_error(node, format!("duplicate mesh name '{}'", clip(&name))));
                    }
                }
                t if SKIPPED.contains(&t) => {}
                _ => src.report(src.node_error(node, "is not supported inside <asset> (mesh, texture, material, hfield, skin)")),
            }
        }
    }
}
