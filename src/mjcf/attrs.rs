//! Attribute values with MuJoCo's default-class inheritance, and their parsing
//! into numbers, keywords and flags, each failure naming attribute and line.

use super::limits::Bound;
use super::source::Source;
use super::stats;
use crate::error::{clip, ModelError};
use roxmltree::Node;

/// One attribute as written in the file, on the element itself or on a `<default>` child.
#[derive(Clone, Copy, Debug)]
pub(super) struct Attr<'a> {
    pub name: &'a str,
    pub value: &'a str,
    /// Byte offset in the file, for the line number.
    pub pos: usize,
    /// The default class it comes from; `None` when written on the element itself.
    pub class: Option<&'a str>,
}

impl<'a> Attr<'a> {
    /// The attributes written on `node`, tagged with the default class they define (if any).
    pub fn of_node<'input: 'a>(node: Node<'a, 'input>, class: Option<&'a str>) -> impl Iterator<Item = Attr<'a>> {
        node.attributes().map(move |a| Attr { name: a.name(), value: a.value(), pos: a.range().start, class })
    }
}

/// MuJoCo's three-valued `limited` flags.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Limited {
    False,
    True,
    Auto,
}

pub(super) const LIMITED_KEYWORDS: [(&str, Limited); 3] =
    [("false", Limited::False), ("true", Limited::True), ("auto", Limited::Auto)];

/// A multi-value attribute (`size`, `gear`) as a default class chain leaves
/// it: each class writes its values over the leading entries of its parent's,
/// so the entries set form a prefix. The first bad value in the chain is kept
/// and reported when an element uses the class.
#[derive(Clone, Debug)]
pub(super) struct Overlay<'a> {
    pub name: &'static str,
    pub values: [f64; MAX_OVERLAY],
    /// How many leading entries of `values` some class set.
    pub len: usize,
    pub error: Option<(Attr<'a>, String)>,
}

/// The most entries an overlaid attribute has (`gear`).
pub(super) const MAX_OVERLAY: usize = 6;

impl<'a> Overlay<'a> {
    pub fn new(name: &'static str) -> Self {
        Overlay { name, values: [0.0; MAX_OVERLAY], len: 0, error: None }
    }

    /// Writes `attr` (1 to `n` numbers, each within `bound`) over the entries so far.
    pub fn apply(&mut self, attr: &Attr<'a>, n: usize, bound: &Bound) {
        if self.error.is_some() {
            return;
        }
        match overlay_values(attr.value, n, bound) {
            Ok(values) => {
                self.values.iter_mut().zip(&values).for_each(|(b, v)| *b = *v);
                self.len = self.len.max(values.len());
            }
            Err(message) => self.error = Some((*attr, message)),
        }
    }
}

/// The numbers of one overlay attribute: 1 to `n` of them, each within `bound`.
fn overlay_values(text: &str, n: usize, bound: &Bound) -> Result<Vec<f64>, String> {
    let values = parse_numbers(text)?;
    if values.is_empty() || values.len() > n {
        return Err(format!("expected 1 to {n} numbers, got {}", values.len()));
    }
    check_bound(text, &values, bound)?;
    Ok(values)
}

/// The first of `values` (parsed from `text`) outside `bound`, as an error message.
fn check_bound(text: &str, values: &[f64], bound: &Bound) -> Result<(), String> {
    match values.iter().position(|v| !bound.contains(*v)) {
        None => Ok(()),
        Some(i) => Err(bound.violation(format_args!("'{}'", clip(text.split_whitespace().nth(i).unwrap_or(""))))),
    }
}

/// What an element inherits from its default class: the effective value of
/// each attribute the class chain sets (one per name, in the order they were
/// written) and the chain's overlay attribute, if the element kind has one.
#[derive(Clone, Copy)]
pub(super) struct Inherited<'d, 'a> {
    pub arena: &'d [Attr<'a>],
    /// Indices into `arena`, ascending.
    pub indices: &'d [u32],
    pub overlay: Option<&'d Overlay<'a>>,
}

/// An element with the attributes it sees: those inherited from its default
/// class (in the order written), then its own, so the last one of a name wins.
pub(super) struct Elem<'a> {
    pub tag: &'a str,
    pub pos: usize,
    attrs: Vec<Attr<'a>>,
    overlay: Option<Overlay<'a>>,
}

impl<'a> Elem<'a> {
    /// An element that takes no defaults.
    pub fn plain<'input: 'a>(node: Node<'a, 'input>) -> Self {
        let attrs: Vec<Attr<'a>> = Attr::of_node(node, None).collect();
        stats::attr_copies(attrs.len());
        Elem { tag: node.tag_name().name(), pos: node.range().start, attrs, overlay: None }
    }

    /// An element with the values of its default class.
    pub fn new<'input: 'a>(node: Node<'a, 'input>, inherited: Inherited<'_, 'a>) -> Self {
        let mut attrs: Vec<Attr<'a>> = Vec::with_capacity(inherited.indices.len() + node.attributes().len());
        attrs.extend(inherited.indices.iter().filter_map(|&i| inherited.arena.get(i as usize).copied()));
        attrs.extend(Attr::of_node(node, None));
        stats::attr_copies(attrs.len());
        Elem { tag: node.tag_name().name(), pos: node.range().start, attrs, overlay: inherited.overlay.cloned() }
    }

    /// The effective attribute `name`: the element's own, else its class's.
    pub fn get(&self, name: &str) -> Option<&Attr<'a>> {
        self.attrs.iter().rev().find(|a| a.name == name)
    }

    /// The attribute `name` only if written on the element itself.
    pub fn own(&self, name: &str) -> Option<&Attr<'a>> {
        self.attrs.iter().rev().find(|a| a.name == name && a.class.is_none())
    }

    /// The effective attribute among `names` (an exclusive group such as the orientations).
    pub fn last_of(&self, names: &[&str]) -> Option<&Attr<'a>> {
        self.attrs.iter().rev().find(|a| names.contains(&a.name))
    }

    pub fn text(&self, name: &str) -> Option<&'a str> {
        self.get(name).map(|a| a.value)
    }

    pub fn error(&self, src: &Source<'_, '_>, message: impl Into<String>) -> ModelError {
        src.error(self.pos, self.tag, message)
    }

    pub fn attr_error(&self, src: &Source<'_, '_>, attr: &Attr<'_>, message: impl std::fmt::Display) -> ModelError {
        let from = match attr.class {
            Some(class) => format!(" (from default class '{}')", clip(class)),
            None => String::new(),
        };
        src.error(attr.pos, self.tag, format!("attribute '{}'{from}: {message}", clip(attr.name)))
    }

    /// A single number.
    pub fn number(&self, src: &Source<'_, '_>, name: &str) -> Result<Option<f64>, ModelError> {
        Ok(self.numbers::<1>(src, name)?.map(|[x]| x))
    }

    /// Exactly `N` numbers.
    pub fn numbers<const N: usize>(&self, src: &Source<'_, '_>, name: &str) -> Result<Option<[f64; N]>, ModelError> {
        let Some(attr) = self.get(name) else { return Ok(None) };
        let values = parse_numbers(attr.value).map_err(|m| self.attr_error(src, attr, m))?;
        let out: [f64; N] = values.as_slice().try_into().map_err(|_| {
            self.attr_error(src, attr, format!("expected {N} number{}, got {}", plural(N), values.len()))
        })?;
        Ok(Some(out))
    }

    /// Exactly `N` numbers, each within `bound`.
    pub fn bounded<const N: usize>(
        &self,
        src: &Source<'_, '_>,
        name: &str,
        bound: &Bound,
    ) -> Result<Option<[f64; N]>, ModelError> {
        let values = self.numbers::<N>(src, name)?;
        if let (Some(v), Some(attr)) = (&values, self.get(name)) {
            check_bound(attr.value, v, bound).map_err(|m| self.attr_error(src, attr, m))?;
        }
        Ok(values)
    }

    /// A single number within `bound`.
    pub fn bounded_number(&self, src: &Source<'_, '_>, name: &str, bound: &Bound) -> Result<Option<f64>, ModelError> {
        Ok(self.bounded::<1>(src, name, bound)?.map(|[x]| x))
    }

    /// Between 1 and `N` numbers, each within `bound`, written over the leading
    /// entries of `base` at every level of the class chain, then by the element
    /// itself: MuJoCo's reading of `size` and `gear`.
    pub fn overlay<const N: usize>(
        &self,
        src: &Source<'_, '_>,
        name: &str,
        mut base: [f64; N],
        bound: &Bound,
    ) -> Result<[f64; N], ModelError> {
        if let Some(inherited) = self.overlay.as_ref().filter(|o| o.name == name) {
            if let Some((attr, message)) = &inherited.error {
                return Err(self.attr_error(src, attr, message));
            }
            base.iter_mut().zip(&inherited.values[..inherited.len.min(N)]).for_each(|(b, v)| *b = *v);
        }
        if let Some(attr) = self.own(name) {
            let values = overlay_values(attr.value, N, bound).map_err(|m| self.attr_error(src, attr, m))?;
            base.iter_mut().zip(values).for_each(|(b, v)| *b = v);
        }
        Ok(base)
    }

    /// Exactly `N` integers.
    pub fn integers<const N: usize>(&self, src: &Source<'_, '_>, name: &str) -> Result<Option<[i64; N]>, ModelError> {
        let Some(attr) = self.get(name) else { return Ok(None) };
        let mut values = Vec::with_capacity(N);
        for word in attr.value.split_whitespace() {
            let v = word
                .parse::<i64>()
                .map_err(|_| self.attr_error(src, attr, format!("'{}' is not an integer", clip(word))))?;
            values.push(v);
        }
        let out: [i64; N] = values.as_slice().try_into().map_err(|_| {
            self.attr_error(src, attr, format!("expected {N} integer{}, got {}", plural(N), values.len()))
        })?;
        Ok(Some(out))
    }

    /// One keyword of `table` (case-sensitive, as MuJoCo).
    pub fn keyword<T: Copy>(
        &self,
        src: &Source<'_, '_>,
        name: &str,
        table: &[(&str, T)],
    ) -> Result<Option<T>, ModelError> {
        let Some(attr) = self.get(name) else { return Ok(None) };
        let word = attr.value.trim();
        match table.iter().find(|(k, _)| *k == word) {
            Some((_, v)) => Ok(Some(*v)),
            None => {
                let choices: Vec<String> = table.iter().map(|(k, _)| format!("'{k}'")).collect();
                Err(self.attr_error(src, attr, format!("'{}' is not one of {}", clip(word), choices.join(", "))))
            }
        }
    }

    pub fn boolean(&self, src: &Source<'_, '_>, name: &str) -> Result<Option<bool>, ModelError> {
        self.keyword(src, name, &[("false", false), ("true", true)])
    }

    pub fn limited(&self, src: &Source<'_, '_>, name: &str) -> Result<Limited, ModelError> {
        Ok(self.keyword(src, name, &LIMITED_KEYWORDS)?.unwrap_or(Limited::Auto))
    }

    /// A non-negative number within `bound` (masses, densities, damping), `default` if absent.
    pub fn non_negative(
        &self,
        src: &Source<'_, '_>,
        name: &str,
        default: f64,
        bound: &Bound,
    ) -> Result<f64, ModelError> {
        match self.number(src, name)? {
            None => Ok(default),
            Some(v) if v < 0.0 => Err(self.attr_error_named(src, name, format!("must not be negative, got {v}"))),
            Some(_) => Ok(self.bounded_number(src, name, bound)?.unwrap_or(default)),
        }
    }

    /// Rejects an attribute unless its numbers are all zero (features this crate does not model).
    pub fn require_zero(&self, src: &Source<'_, '_>, name: &str, what: &str) -> Result<(), ModelError> {
        let Some(attr) = self.get(name) else { return Ok(()) };
        let values = parse_numbers(attr.value).map_err(|m| self.attr_error(src, attr, m))?;
        if values.iter().any(|v| *v != 0.0) {
            return Err(self.attr_error(src, attr, format!("{what} is not supported; only 0 is accepted")));
        }
        Ok(())
    }

    /// An error about the effective attribute `name` (at the element if it is absent).
    pub fn attr_error_named(&self, src: &Source<'_, '_>, name: &str, message: impl std::fmt::Display) -> ModelError {
        match self.get(name) {
            Some(attr) => self.attr_error(src, attr, message),
            None => self.error(src, format!("attribute '{name}': {message}")),
        }
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// Whitespace-separated finite numbers.
pub(super) fn parse_numbers(text: &str) -> Result<Vec<f64>, String> {
    let mut out = Vec::new();
    for word in text.split_whitespace() {
        let v: f64 = word.parse().map_err(|_| format!("'{}' is not a number (in \"{}\")", clip(word), clip(text)))?;
        if !v.is_finite() {
            return Err(format!("'{}' is not a finite number", clip(word)));
        }
        out.push(v);
    }
    Ok(out)
}
