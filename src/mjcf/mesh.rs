//! Mesh files and MuJoCo's mass properties of a mesh (`<mesh inertia=…>`).
//!
//! A mesh is read only when it defines mass properties (its geom counts for
//! a body without `<inertial>`; see `geom.rs`): binary or ASCII STL
//! (`stl_io`), Wavefront OBJ (`tobj`, polygons fanned into triangles), or the
//! `vertex`/`face` lists of the `<mesh>` element. Vertices are single
//! precision, as MuJoCo reads them, then scaled by `scale` (in double precision, as MuJoCo).
//!
//! The mass properties follow MuJoCo's `mjCMesh` for each `inertia` mode:
//! - `legacy` (the default): the centre c₀ is the area-weighted mean of the
//!   triangle centroids; each triangle spans a tetrahedron with c₀, and the
//!   absolute volumes give the centre of mass c; volume and inertia are then
//!   taken the same way about c (the mesh recentred at c). For a mesh that is
//!   star-shaped about c₀ and c this is the exact solid; otherwise it
//!   overcounts, as MuJoCo's does.
//! - `exact`: the signed tetrahedra of a closed, outward-oriented mesh (a
//!   non-positive volume is an error).
//! - `shell`: mass on the surface, by area.
//! - `convex`: the convex hull's solid. The hull is not computed, so this
//!   mode is accepted for a mesh that is its own hull (convex) and is an
//!   error otherwise.

use super::files::{ModelFiles, ReadFailure};
use crate::spatial::{Matrix3, Vector3};
use std::io::{BufReader, Cursor};
use std::path::Path;

/// The largest mesh file read (as for `<include>`).
pub(super) const MAX_MESH_BYTES: u64 = 64 << 20;
/// The most triangles a mesh may have (far above any robot link's mesh).
pub(super) const MAX_TRIANGLES: usize = 4_000_000;

/// The most vertex-plane tests of the convexity check (`inertia="convex"`):
/// about a 10 000-triangle mesh, so that no file makes the check run long.
pub(super) const MAX_CONVEXITY_WORK: f64 = 5e7;

/// MuJoCo's `<mesh inertia>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum MeshInertia {
    Legacy,
    Exact,
    Convex,
    Shell,
}

crate::named_enum!(MeshInertia, "mesh inertia" { Legacy => "legacy", Exact => "exact", Convex => "convex", Shell => "shell" });

/// Mass properties per unit density: `measure` is the volume (the area for
/// `shell`), `com` the centre of mass and `inertia` the inertia about it, in
/// the mesh's coordinates (after `scale`).
#[derive(Clone, Copy, Debug)]
pub(super) struct MeshMass {
    pub measure: f64,
    pub com: Vector3<f64>,
    pub inertia: Matrix3<f64>,
}

/// Triangles of a mesh.
pub(super) struct TriangleMesh {
    pub vertices: Vec<Vector3<f64>>,
    pub triangles: Vec<[usize; 3]>,
}

/// Reads a mesh file from `source` by its extension (`.stl`, `.obj`, any case).
pub(super) fn read_file(source: &dyn ModelFiles, path: &Path) -> Result<TriangleMesh, String> {
    let bytes = source.read(path, MAX_MESH_BYTES).map_err(|e| match e {
        ReadFailure::NotFound => format!("its file '{}' is not found", path.display()),
        ReadFailure::NotRegular | ReadFailure::TooLarge => {
            format!("its file '{}' is not a regular file of at most {} MiB", path.display(), MAX_MESH_BYTES >> 20)
        }
        ReadFailure::Other(e) => format!("its file '{}' cannot be read ({e})", path.display()),
    })?;
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    let mesh = match ext.as_deref() {
        Some("stl") => read_stl(&bytes),
        Some("obj") => read_obj(&bytes),
        _ => Err("not an STL or OBJ file, the formats read for mass properties".to_string()),
    };
    mesh.map_err(|e| format!("its file '{}' is {e}", path.display()))
}

fn read_stl(bytes: &[u8]) -> Result<TriangleMesh, String> {
    let mesh = stl_io::read_stl(&mut Cursor::new(bytes)).map_err(|e| format!("not a valid STL file ({e})"))?;
    if mesh.faces.len() > MAX_TRIANGLES {
        return Err(format!("more than {MAX_TRIANGLES} triangles"));
    }
    let vertices = mesh.vertices.iter().map(|v| Vector3::new(v.0[0] as f64, v.0[1] as f64, v.0[2] as f64)).collect();
    let triangles = mesh.faces.iter().map(|f| f.vertices).collect();
    Ok(TriangleMesh { vertices, triangles })
}

fn read_obj(bytes: &[u8]) -> Result<TriangleMesh, String> {
    let options = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    // Materials concern drawing only: an OBJ's `mtllib` is not opened.
    let (models, _) = tobj::load_obj_buf(&mut BufReader::new(bytes), &options, |_| Ok(Default::default()))
        .map_err(|e| format!("not a valid OBJ file ({e})"))?;
    let mut mesh = TriangleMesh { vertices: Vec::new(), triangles: Vec::new() };
    for model in &models {
        let m = &model.mesh;
        let base = mesh.vertices.len();
        mesh.vertices.extend(m.positions.chunks_exact(3).map(|p| Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)));
        for t in m.indices.chunks_exact(3) {
            mesh.triangles.push([base + t[0] as usize, base + t[1] as usize, base + t[2] as usize]);
        }
        if mesh.triangles.len() > MAX_TRIANGLES {
            return Err(format!("made of more than {MAX_TRIANGLES} triangles"));
        }
    }
    Ok(mesh)
}

impl TriangleMesh {
    /// A mesh from a `<mesh>` element's `vertex` (x y z …) and `face` (i j k …) lists.
    pub fn from_lists(vertex: &[f64], face: &[f64]) -> Result<TriangleMesh, String> {
        if vertex.len() % 3 != 0 || face.len() % 3 != 0 {
            return Err("'vertex' and 'face' need multiples of 3 numbers".into());
        }
        // Single precision, as MuJoCo stores vertices.
        let vertices: Vec<_> =
            vertex.chunks_exact(3).map(|p| Vector3::new(p[0] as f32 as f64, p[1] as f32 as f64, p[2] as f32 as f64)).collect();
        let mut triangles = Vec::with_capacity(face.len() / 3);
        for t in face.chunks_exact(3) {
            let mut tri = [0usize; 3];
            for (k, &i) in t.iter().enumerate() {
                if !(i >= 0.0 && i.fract() == 0.0 && (i as usize) < vertices.len()) {
                    return Err(format!("face index {i} is not a vertex index (0..{})", vertices.len()));
                }
                tri[k] = i as usize;
            }
            triangles.push(tri);
        }
        Ok(TriangleMesh { vertices, triangles })
    }

    /// Scales the vertices (MuJoCo's `scale`, in double precision on the single-precision values).
    pub fn scale(&mut self, scale: [f64; 3]) {
        for v in &mut self.vertices {
            *v = Vector3::new(v.x * scale[0], v.y * scale[1], v.z * scale[2]);
        }
    }

    /// The mass properties per unit density in mode `mode`.
    pub fn mass_properties(&self, mode: MeshInertia) -> Result<MeshMass, String> {
        if self.triangles.is_empty() {
            return Err("the mesh has no triangles".into());
        }
        for (k, t) in self.triangles.iter().enumerate() {
            if let Some(&i) = t.iter().find(|&&i| i >= self.vertices.len()) {
                return Err(format!("triangle {k} names vertex {i}, but there are {}", self.vertices.len()));
            }
        }
        if let Some(v) = self.vertices.iter().find(|v| !v.iter().all(|x| x.is_finite())) {
            return Err(format!("a vertex is not finite ({:?})", v.as_slice()));
        }
        let mass = match mode {
            MeshInertia::Shell => self.shell(),
            MeshInertia::Legacy => self.solid(true),
            MeshInertia::Exact => self.solid(false),
            MeshInertia::Convex => {
                // The convexity test compares every vertex with every triangle's plane.
                if (self.triangles.len() as f64) * (self.vertices.len() as f64) > MAX_CONVEXITY_WORK {
                    return Err(format!(
                        "inertia=\"convex\": checking that a mesh of {} triangles is convex is too much work (at most {MAX_CONVEXITY_WORK:e} vertex-plane tests); use inertia=\"exact\" or \"legacy\"",
                        self.triangles.len()
                    ));
                }
                if !self.is_convex() {
                    return Err("inertia=\"convex\" needs the convex hull of this non-convex mesh, which ptsc does not \
                                compute: use inertia=\"exact\" (a closed mesh) or \"legacy\", or give the body an <inertial>"
                        .into());
                }
                self.solid(false)
            }
        };
        let ok = mass.measure.is_finite() && mass.measure > 0.0 && mass.com.iter().chain(mass.inertia.iter()).all(|x| x.is_finite());
        if !ok {
            let what = if mode == MeshInertia::Shell { "area" } else { "volume" };
            return Err(format!(
                "the mesh's {what} is {} (a closed mesh with outward-facing triangles has a positive volume)",
                mass.measure
            ));
        }
        Ok(mass)
    }

    fn corners(&self, t: &[usize; 3]) -> [Vector3<f64>; 3] {
        [self.vertices[t[0]], self.vertices[t[1]], self.vertices[t[2]]]
    }

    fn area_centre(&self) -> Vector3<f64> {
        let (mut sum, mut area) = (Vector3::zeros(), 0.0);
        for t in &self.triangles {
            let [a, b, c] = self.corners(t);
            let s = 0.5 * (b - a).cross(&(c - a)).norm();
            sum += s * (a + b + c) / 3.0;
            area += s;
        }
        if area > 0.0 {
            sum / area
        } else {
            Vector3::zeros()
        }
    }

    /// Volume, centre and inertia of the tetrahedra from `o` to each triangle
    /// (absolute volumes when `absolute`), the inertia about `o`.
    fn tetrahedra(&self, o: Vector3<f64>, absolute: bool) -> (f64, Vector3<f64>, Matrix3<f64>) {
        let (mut volume, mut first, mut second) = (0.0, Vector3::zeros(), Matrix3::zeros());
        for t in &self.triangles {
            let [a, b, c] = self.corners(t).map(|p| p - o);
            let mut v = a.cross(&b).dot(&c) / 6.0;
            if absolute {
                v = v.abs();
            }
            let s = a + b + c;
            volume += v;
            first += v * s / 4.0;
            // ∫ r rᵀ dV over a tetrahedron with a corner at the origin.
            second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
        }
        let inertia = Matrix3::identity() * second.trace() - second;
        (volume, if volume != 0.0 { o + first / volume } else { o }, inertia)
    }

    fn solid(&self, legacy: bool) -> MeshMass {
        let (com, volume, inertia) = if legacy {
            // Two passes, as MuJoCo: the centre from tetrahedra about the area centre,
            // then volume and inertia from tetrahedra about that centre.
            let (_, com, _) = self.tetrahedra(self.area_centre(), true);
            let (volume, _, inertia) = self.tetrahedra(com, true);
            (com, volume, inertia)
        } else {
            let (volume, com, _) = self.tetrahedra(Vector3::zeros(), false);
            let (_, _, inertia) = self.tetrahedra(com, false);
            (com, volume, inertia)
        };
        MeshMass { measure: volume, com, inertia }
    }

    fn shell(&self) -> MeshMass {
        let (mut area, mut first) = (0.0, Vector3::zeros());
        for t in &self.triangles {
            let [a, b, c] = self.corners(t);
            let s = 0.5 * (b - a).cross(&(c - a)).norm();
            area += s;
            first += s * (a + b + c) / 3.0;
        }
        let com = if area > 0.0 { first / area } else { Vector3::zeros() };
        let mut second = Matrix3::zeros();
        for t in &self.triangles {
            let [a, b, c] = self.corners(t).map(|p| p - com);
            let s = 0.5 * (b - a).cross(&(c - a)).norm();
            let sum = a + b + c;
            // ∫ r rᵀ dA over a triangle.
            second += s / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
        }
        MeshMass { measure: area, com, inertia: Matrix3::identity() * second.trace() - second }
    }

    /// Every vertex on the inner side of every triangle's plane (within rounding).
    fn is_convex(&self) -> bool {
        let extent = self.vertices.iter().fold(0.0f64, |m, v| m.max(v.amax()));
        let slack = 1e-9 * extent.max(f64::MIN_POSITIVE);
        self.triangles.iter().all(|t| {
            let [a, b, c] = self.corners(t);
            let n = (b - a).cross(&(c - a));
            let norm = n.norm();
            norm == 0.0 || self.vertices.iter().all(|v| n.dot(&(v - a)) / norm <= slack)
        })
    }
}
