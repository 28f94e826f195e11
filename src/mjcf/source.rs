//! The parsed document and its file name: turns byte offsets into the
//! line-numbered errors every other module returns, and collects the
//! problems of one load so that they are reported together. Offsets are kept
//! as they are and mapped to lines only when an error is made, since each
//! mapping scans the file.
//!
//! With `<include>`, the document is the text of several files spliced
//! together ([`super::include`]); [`Segment`]s map an offset back to the file
//! and line it came from.

use super::stats;
use crate::error::{clip, ModelError, MAX_REPORTED_PROBLEMS};
use roxmltree::{Document, Node};
use std::cell::{Cell, RefCell};

/// The message of the error that only says "the problems were reported already".
const REPORTED: &str = "\u{0}reported";

/// An error standing for problems already reported to the [`Source`].
pub(super) fn reported() -> ModelError {
    ModelError::Invalid(REPORTED.to_string())
}

/// True for [`reported`].
pub(super) fn is_reported(e: &ModelError) -> bool {
    matches!(e, ModelError::Invalid(m) if m == REPORTED)
}

/// The longest error message kept whole; longer ones (which can only come from
/// quoting much input) are cut there.
const MAX_MESSAGE: usize = 4096;

/// A stretch of the spliced text copied from one file.
#[derive(Clone, Debug)]
pub(super) struct Segment {
    /// Byte range in the spliced text.
    pub start: usize,
    pub end: usize,
    /// Index into [`Source::files`].
    pub file: usize,
    /// Offset in that file's text of the stretch's first byte.
    pub file_offset: usize,
}

/// One file of the document: its name (for messages) and its text.
#[derive(Clone, Debug)]
pub(super) struct FileText {
    pub name: String,
    pub text: String,
}

/// The document being loaded, kept together with the name used in error messages.
pub(super) struct Source<'a, 'input> {
    pub file: &'a str,
    pub doc: &'a Document<'input>,
    /// Included files: empty for a single file (then every offset is in `file`).
    pub files: &'a [FileText],
    pub segments: &'a [Segment],
    errors: RefCell<Vec<ModelError>>,
    /// Problems beyond [`MAX_REPORTED_PROBLEMS`], counted only.
    more: Cell<usize>,
}

impl<'a, 'input> Source<'a, 'input> {
    pub fn new(file: &'a str, doc: &'a Document<'input>, files: &'a [FileText], segments: &'a [Segment]) -> Self {
        Source { file, doc, files, segments, errors: RefCell::new(Vec::new()), more: Cell::new(0) }
    }

    /// File name and 1-based line of a byte offset.
    fn locate_pos(&self, pos: usize) -> (&str, u32) {
        stats::line_lookup();
        if self.segments.is_empty() {
            return (self.file, self.doc.text_pos_at(pos).row);
        }
        let seg = self.segments.iter().rev().find(|s| s.start <= pos).or(self.segments.first());
        match seg.and_then(|s| self.files.get(s.file).map(|f| (s, f))) {
            Some((s, f)) => {
                let at = (s.file_offset + pos.min(s.end).saturating_sub(s.start)).min(f.text.len());
                let line = f.text.as_bytes()[..at].iter().filter(|b| **b == b'\n').count() + 1;
                (f.name.as_str(), u32::try_from(line).unwrap_or(u32::MAX))
            }
            None => (self.file, self.doc.text_pos_at(pos).row),
        }
    }

    /// 1-based line of a byte offset in its file.
    pub fn line(&self, pos: usize) -> u32 {
        self.locate_pos(pos).1
    }

    /// "line N" or "file.xml line N" when the offset is in another file than `pos_here`.
    pub fn where_is(&self, pos: usize, pos_here: usize) -> String {
        let (file, line) = self.locate_pos(pos);
        if file == self.locate_pos(pos_here).0 {
            format!("line {line}")
        } else {
            format!("{file} line {line}")
        }
    }

    /// True once the cap of listed problems is reached: later errors are only counted.
    fn full(&self) -> bool {
        self.errors.borrow().len() >= MAX_REPORTED_PROBLEMS
    }

    /// An error at byte offset `pos`, reported against element `element`.
    pub fn error(&self, pos: usize, element: &str, message: impl Into<String>) -> ModelError {
        if self.full() {
            // It will only be counted: skip the line lookup (a scan of the file).
            return ModelError::Invalid(String::new());
        }
        let mut message = message.into();
        if message.len() > MAX_MESSAGE {
            let mut end = MAX_MESSAGE;
            while !message.is_char_boundary(end) {
                end -= 1;
            }
            let total = message.len();
            message.truncate(end);
            message.push_str(&format!("… (message cut, {total} bytes)"));
        }
        let (file, line) = self.locate_pos(pos);
        ModelError::Mjcf { file: file.to_string(), line, element: clip(element).to_string(), message }
    }

    /// An error at an element's start tag.
    pub fn node_error(&self, node: Node<'_, '_>, message: impl Into<String>) -> ModelError {
        self.error(node.range().start, node.tag_name().name(), message)
    }

    /// Re-anchors a builder error (which knows no file position) at `node`.
    pub fn locate(&self, node: Node<'_, '_>, err: ModelError) -> ModelError {
        match err {
            ModelError::Invalid(message) => self.node_error(node, message),
            other => other,
        }
    }

    /// Records a problem and goes on (the load fails at the end, listing them all).
    pub fn report(&self, err: ModelError) {
        match err {
            e if is_reported(&e) => {}
            ModelError::Several { errors, more } => {
                errors.into_iter().for_each(|e| self.report(e));
                self.more.set(self.more.get() + more);
            }
            e if self.full() => {
                let _ = e;
                self.more.set(self.more.get() + 1);
            }
            e => self.errors.borrow_mut().push(e),
        }
    }

    /// The value of `result`, or `None` after recording its error.
    pub fn collect<T>(&self, result: Result<T, ModelError>) -> Option<T> {
        match result {
            Ok(v) => Some(v),
            Err(e) => {
                self.report(e);
                None
            }
        }
    }

    pub fn has_errors(&self) -> bool {
        !self.errors.borrow().is_empty() || self.more.get() > 0
    }

    /// Every problem recorded: `None` if there was none, the problem itself if one, else all of them.
    pub fn take_errors(&self) -> Option<ModelError> {
        let mut errors = std::mem::take(&mut *self.errors.borrow_mut());
        let more = self.more.replace(0);
        match (errors.len(), more) {
            (0, 0) => None,
            (1, 0) => errors.pop(),
            _ => Some(ModelError::Several { errors, more }),
        }
    }
}
