//! The parsed document and its file name: turns byte offsets into the
//! line-numbered errors every other module returns. Offsets are kept as they
//! are and mapped to lines only when an error is made, since each mapping
//! scans the file.

use super::stats;
use crate::error::{clip, ModelError};
use roxmltree::{Document, Node};

/// The longest error message kept whole; longer ones (which can only come from
/// quoting much input) are cut there.
const MAX_MESSAGE: usize = 4096;

/// The document being loaded, kept together with the name used in error messages.
pub(super) struct Source<'a, 'input> {
    pub file: &'a str,
    pub doc: &'a Document<'input>,
}

impl<'a, 'input> Source<'a, 'input> {
    /// 1-based line of a byte offset in the file.
    pub fn line(&self, pos: usize) -> u32 {
        stats::line_lookup();
        self.doc.text_pos_at(pos).row
    }

    /// An error at byte offset `pos`, reported against element `element`.
    pub fn error(&self, pos: usize, element: &str, message: impl Into<String>) -> ModelError {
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
        ModelError::Mjcf {
            file: self.file.to_string(),
            line: self.line(pos),
            element: clip(element).to_string(),
            message,
        }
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
}
