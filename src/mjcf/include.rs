//! `<include file="..."/>`: MuJoCo's textual inclusion. The element is
//! replaced by the children of the included file's `<mujoco>` root; paths are
//! relative to the directory of the including file. The result is one text,
//! with [`Segment`]s mapping every byte back to its file so that errors name
//! the included file and its line.
//!
//! Bounds: at most [`MAX_DEPTH`] nested includes, no file included inside
//! itself (a cycle is an error naming the chain), every included file a
//! regular file of at most [`MAX_FILE_BYTES`], and at most [`MAX_TOTAL_BYTES`]
//! of text in all (so that including one file many times cannot blow up).

use super::files::{ModelFiles, ReadFailure};
use super::source::{FileText, Segment};
use crate::error::{clip, clip_long_runs, ModelError};
use std::path::{Path, PathBuf};

/// Deepest nesting of includes.
pub const MAX_DEPTH: usize = 16;
/// Largest included file.
pub const MAX_FILE_BYTES: u64 = 64 << 20;
/// Largest spliced text.
pub const MAX_TOTAL_BYTES: usize = 256 << 20;

/// The spliced text of a model and where each part came from.
pub(super) struct Expanded {
    pub text: String,
    pub files: Vec<FileText>,
    pub segments: Vec<Segment>,
}

/// Does the text contain an include element at all (cheap pre-check)?
pub(super) fn has_include(xml: &str) -> bool {
    xml.contains("<include")
}

/// Expands every `<include>` of `xml` (the text of `file_name`, whose includes
/// are looked up relative to `dir` in `source`). Problems are returned all together.
pub(super) fn expand(xml: &str, file_name: &str, dir: &Path, source: &dyn ModelFiles) -> Result<Expanded, ModelError> {
    let mut ex = Expanded { text: String::with_capacity(xml.len()), files: Vec::new(), segments: Vec::new() };
    let mut errors = Vec::new();
    let mut chain = vec![source.identity(&dir.join(file_name_only(file_name)))];
    ex.files.push(FileText { name: file_name.to_string(), text: xml.to_string() });
    splice(&mut ex, 0, None, dir, source, &mut chain, &mut errors);
    match errors.len() {
        0 => Ok(ex),
        1 => Err(errors.remove(0)),
        _ => Err(ModelError::Several { errors, more: 0 }),
    }
}

fn file_name_only(name: &str) -> &str {
    Path::new(name).file_name().and_then(|n| n.to_str()).unwrap_or(name)
}

/// A 1-based line of `pos` in `text`.
fn line_of(text: &str, pos: usize) -> u32 {
    let pos = pos.min(text.len());
    u32::try_from(text.as_bytes()[..pos].iter().filter(|b| **b == b'\n').count() + 1).unwrap_or(u32::MAX)
}

/// Copies file `index` (whole for the main file, `inner = None`; else the
/// content of its root element) into `ex.text`, replacing its includes.
fn splice(
    ex: &mut Expanded,
    index: usize,
    inner: Option<()>,
    dir: &Path,
    source: &dyn ModelFiles,
    chain: &mut Vec<PathBuf>,
    errors: &mut Vec<ModelError>,
) {
    let text = ex.files[index].text.clone();
    let name = ex.files[index].name.clone();
    let doc = match roxmltree::Document::parse(&text) {
        Ok(doc) => doc,
        Err(e) => {
            errors.push(ModelError::Xml { file: name, message: clip_long_runs(&e.to_string()) });
            return;
        }
    };
    let root = doc.root_element();
    let (mut cursor, end) = match inner {
        None => (0, text.len()),
        Some(()) => {
            if root.tag_name().name() != "mujoco" {
                errors.push(ModelError::Mjcf {
                    file: name,
                    line: line_of(&text, root.range().start),
                    element: clip(root.tag_name().name()).to_string(),
                    message: "an included file's root element must be <mujoco>".into(),
                });
                return;
            }
            inner_range(&text, root.range())
        }
    };
    let includes: Vec<_> = root.descendants().filter(|n| n.is_element() && n.tag_name().name() == "include").collect();
    for node in includes {
        let range = node.range();
        if range.start < cursor || range.end > end {
            continue;
        }
        push_segment(ex, index, &text, cursor, range.start);
        cursor = range.end;
        let at = |message: String| ModelError::Mjcf {
            file: name.clone(),
            line: line_of(&text, range.start),
            element: "include".into(),
            message,
        };
        if let Some(bad) = node.attributes().find(|a| a.name() != "file") {
            errors.push(at(format!("attribute '{}' is not supported (only 'file')", clip(bad.name()))));
            continue;
        }
        if node.children().any(|c| c.is_element()) {
            errors.push(at("an <include> element cannot have children".into()));
            continue;
        }
        let Some(file) = node.attribute("file") else {
            errors.push(at("attribute 'file' is required".into()));
            continue;
        };
        if chain.len() > MAX_DEPTH {
            errors.push(at(format!("includes are nested more than {MAX_DEPTH} deep")));
            continue;
        }
        let path = dir.join(file);
        let key = source.identity(&path);
        if chain.contains(&key) {
            let names: Vec<String> = chain.iter().chain(std::iter::once(&key)).map(|p| p.display().to_string()).collect();
            errors.push(at(format!("include cycle: {}", clip_long_runs(&names.join(" -> ")))));
            continue;
        }
        let included = match read_limited(source, &path) {
            Ok(t) => t,
            Err(why) => {
                errors.push(at(format!("cannot include '{}': {why}", clip(&path.display().to_string()))));
                continue;
            }
        };
        if ex.text.len() + included.len() > MAX_TOTAL_BYTES {
            errors.push(at(format!("the included files exceed {MAX_TOTAL_BYTES} bytes in all")));
            continue;
        }
        ex.files.push(FileText { name: path.display().to_string(), text: included });
        let child = ex.files.len() - 1;
        let child_dir = path.parent().map(Path::to_path_buf).unwrap_or_else(|| dir.to_path_buf());
        chain.push(key);
        splice(ex, child, Some(()), &child_dir, source, chain, errors);
        chain.pop();
    }
    push_segment(ex, index, &text, cursor, end);
}

fn push_segment(ex: &mut Expanded, file: usize, text: &str, from: usize, to: usize) {
    if from >= to {
        return;
    }
    let start = ex.text.len();
    ex.text.push_str(&text[from..to]);
    ex.segments.push(Segment { start, end: ex.text.len(), file, file_offset: from });
}

/// The byte range between an element's start tag and its end tag (empty for `<x/>`).
fn inner_range(text: &str, range: std::ops::Range<usize>) -> (usize, usize) {
    let bytes = text.as_bytes();
    let mut quote = None;
    let mut i = range.start;
    while i < range.end {
        let c = bytes[i];
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == b'"' || c == b'\'' => quote = Some(c),
            None if c == b'>' => break,
            None => {}
        }
        i += 1;
    }
    if i >= range.end || (i > 0 && bytes[i - 1] == b'/') {
        return (range.end, range.end);
    }
    let open_end = i + 1;
    let close = text[open_end..range.end].rfind("</").map_or(range.end, |k| open_end + k);
    (open_end, close)
}

/// A regular file's text, refused above [`MAX_FILE_BYTES`].
fn read_limited(source: &dyn ModelFiles, path: &Path) -> Result<String, String> {
    let bytes = source.read(path, MAX_FILE_BYTES).map_err(|e| match e {
        ReadFailure::TooLarge => format!("larger than {MAX_FILE_BYTES} bytes"),
        other => other.to_string(),
    })?;
    String::from_utf8(bytes).map_err(|_| "not UTF-8 text".to_string())
}
