//! Counters of the loader's work, so that tests can check that its cost grows
//! linearly with the input rather than timing it.
//!
//! The counters are per thread (a load runs on one thread) and cost one
//! thread-local add per counted step.

use std::cell::Cell;

/// Work done by one load, from [`super::load_str_with_stats`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LoadStats {
    /// Attribute values copied: into default classes and into the attribute
    /// view of each element (its own values and those it inherits).
    pub attr_copies: u64,
    /// Name look-ups and comparisons: default classes, duplicate-name checks,
    /// the joints of motors, in the loader and in the model builder.
    pub name_probes: u64,
    /// Byte offsets turned into line numbers; each costs a scan of the file
    /// up to the offset, so they are made only for the error reported.
    pub line_lookups: u64,
}

thread_local! {
    static STATS: Cell<LoadStats> = const { Cell::new(LoadStats { attr_copies: 0, name_probes: 0, line_lookups: 0 }) };
}

fn add(f: impl FnOnce(&mut LoadStats)) {
    STATS.with(|cell| {
        let mut stats = cell.get();
        f(&mut stats);
        cell.set(stats);
    });
}

pub(crate) fn attr_copies(n: usize) {
    add(|s| s.attr_copies += n as u64);
}

pub(crate) fn name_probes(n: usize) {
    add(|s| s.name_probes += n as u64);
}

pub(crate) fn line_lookup() {
    add(|s| s.line_lookups += 1);
}

/// The counters since the last call, reset to zero.
pub(crate) fn take() -> LoadStats {
    STATS.with(|cell| cell.replace(LoadStats::default()))
}
