//! Where a model's other files come from: the MJCF files it `<include>`s and
//! the mesh files whose mass properties it needs. Natively that is the file
//! system ([`FileSystem`]); in the browser, or for a model kept in memory, a
//! map from file names to contents that the caller supplies ([`FileMap`]), so
//! that a robot split over several files (Menagerie's Talos: `talos_motor.xml`
//! includes `talos.xml`) loads without a file system.

use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

/// Why a file could not be had.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ReadFailure {
    /// No such file.
    NotFound,
    /// A directory, a device, a pipe…: refused before reading (a device may never end).
    NotRegular,
    /// Larger than the limit the caller gave.
    TooLarge,
    /// Any other error of the source, as it phrased it.
    Other(String),
}

impl std::fmt::Display for ReadFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReadFailure::NotFound => f.write_str("no such file"),
            ReadFailure::NotRegular => f.write_str("not a regular file"),
            ReadFailure::TooLarge => f.write_str("too large"),
            ReadFailure::Other(why) => f.write_str(why),
        }
    }
}

/// A source of the files a model refers to. Paths are the model's
/// directory joined with the file attribute, as MuJoCo resolves them.
pub trait ModelFiles {
    /// The bytes of `path`, refused ([`ReadFailure::TooLarge`]) above `limit`.
    fn read(&self, path: &Path, limit: u64) -> Result<Vec<u8>, ReadFailure>;
    /// The identity of a file, to tell that an include chain returns to it.
    fn identity(&self, path: &Path) -> PathBuf;
}

/// The machine's file system.
pub struct FileSystem;

impl ModelFiles for FileSystem {
    fn read(&self, path: &Path, limit: u64) -> Result<Vec<u8>, ReadFailure> {
        use std::io::Read;
        let meta = std::fs::metadata(path).map_err(io_failure)?;
        if !meta.is_file() {
            return Err(ReadFailure::NotRegular);
        }
        if meta.len() > limit {
            return Err(ReadFailure::TooLarge);
        }
        let mut bytes = Vec::new();
        std::fs::File::open(path).and_then(|f| f.take(limit + 1).read_to_end(&mut bytes)).map_err(io_failure)?;
        if bytes.len() as u64 > limit {
            return Err(ReadFailure::TooLarge);
        }
        Ok(bytes)
    }

    fn identity(&self, path: &Path) -> PathBuf {
        path.canonicalize().unwrap_or_else(|_| normalize(path))
    }
}

fn io_failure(e: std::io::Error) -> ReadFailure {
    match e.kind() {
        std::io::ErrorKind::NotFound => ReadFailure::NotFound,
        _ => ReadFailure::Other(e.to_string()),
    }
}

/// Files held in memory, by path relative to the main model file's
/// directory (`"talos.xml"`, `"assets/foot.stl"`); `./` and `a/../` are
/// resolved, so `"./talos.xml"` names the same entry.
#[derive(Debug, Clone, Default)]
pub struct FileMap {
    files: BTreeMap<PathBuf, Vec<u8>>,
}

impl FileMap {
    pub fn new() -> Self {
        FileMap::default()
    }

    /// Adds (or replaces) a file.
    pub fn insert(&mut self, name: &str, contents: impl Into<Vec<u8>>) {
        self.files.insert(normalize(Path::new(name)), contents.into());
    }

    /// The names held, normalized.
    pub fn names(&self) -> impl Iterator<Item = &Path> {
        self.files.keys().map(PathBuf::as_path)
    }
}

impl ModelFiles for FileMap {
    fn read(&self, path: &Path, limit: u64) -> Result<Vec<u8>, ReadFailure> {
        let bytes = self.files.get(&normalize(path)).ok_or(ReadFailure::NotFound)?;
        if bytes.len() as u64 > limit {
            return Err(ReadFailure::TooLarge);
        }
        Ok(bytes.clone())
    }

    fn identity(&self, path: &Path) -> PathBuf {
        normalize(path)
    }
}

/// `path` with `.` dropped and `x/..` folded, without touching a file
/// system; a `..` that would leave the root is kept.
fn normalize(path: &Path) -> PathBuf {
    let mut out: Vec<Component<'_>> = Vec::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => match out.last() {
                Some(Component::Normal(_)) => {
                    out.pop();
                }
                _ => out.push(c),
            },
            other => out.push(other),
        }
    }
    out.iter().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_map_resolves_dot_segments_and_enforces_the_limit() {
        let mut files = FileMap::new();
        files.insert("./sub/../talos.xml", "<mujoco/>");
        assert_eq!(files.read(Path::new("talos.xml"), 100).unwrap(), b"<mujoco/>");
        assert_eq!(files.read(Path::new("a/../talos.xml"), 100).unwrap(), b"<mujoco/>");
        assert_eq!(files.read(Path::new("talos.xml"), 3), Err(ReadFailure::TooLarge));
        assert_eq!(files.read(Path::new("other.xml"), 100), Err(ReadFailure::NotFound));
        assert_eq!(normalize(Path::new("../x")), PathBuf::from("../x"));
    }
}
