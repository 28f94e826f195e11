//! `<compiler>` and `<option>`: the settings that change how every later
//! element is read (angle units, Euler sequence, limits, inertia from geoms).

use super::attrs::Elem;
use super::limits::{self, Bound};
use super::schema::{self, check_attributes, element_name};
use super::source::Source;
use crate::error::{clip, ModelError};
use crate::spatial::Vector3;
use roxmltree::Node;

/// MuJoCo's `inertiafromgeom`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum InertiaFromGeom {
    /// Never: a body without `<inertial>` has no mass.
    False,
    /// Always, overriding `<inertial>`.
    True,
    /// Only for bodies without `<inertial>` (MuJoCo's default).
    Auto,
}

/// Compiler settings, with MuJoCo's defaults.
#[derive(Clone, Copy, Debug)]
pub(super) struct Compiler {
    /// Angles in degrees (MuJoCo's default) rather than radians.
    pub degree: bool,
    /// Euler axis sequence: lowercase rotates with the frame, uppercase about the parent's axes.
    pub eulerseq: [u8; 3],
    /// `limited="auto"` means "limited iff a range is given" (default true).
    pub autolimits: bool,
    pub inertia_from_geom: InertiaFromGeom,
    /// Geoms whose group lies in this range contribute to body inertia.
    pub inertia_group_range: (i64, i64),
}

impl Default for Compiler {
    fn default() -> Self {
        Compiler {
            degree: true,
            eulerseq: *b"xyz",
            autolimits: true,
            inertia_from_geom: InertiaFromGeom::Auto,
            inertia_group_range: (0, 5),
        }
    }
}

impl Compiler {
    /// An angle as written in the file, in radians.
    pub fn angle(&self, value: f64) -> f64 {
        if self.degree {
            value / 180.0 * std::f64::consts::PI
        } else {
            value
        }
    }

    /// The range of angles as written in the file, in its unit.
    pub fn angle_bound(&self) -> &'static Bound {
        if self.degree {
            &limits::ANGLE_DEG
        } else {
            &limits::ANGLE_RAD
        }
    }

    /// Applies one `<compiler>` element (MuJoCo merges all of them, in order).
    pub fn read(&mut self, src: &Source<'_, '_>, node: Node<'_, '_>) -> Result<(), ModelError> {
        check_attributes(src, node, &schema::COMPILER, false)?;
        let e = Elem::plain(node);
        if let Some(degree) = e.keyword(src, "angle", &[("degree", true), ("radian", false)])? {
            self.degree = degree;
        }
        if let Some(attr) = e.get("eulerseq") {
            let seq = attr.value.trim().as_bytes();
            match <[u8; 3]>::try_from(seq) {
                Ok(s) if s.iter().all(|c| b"xyzXYZ".contains(c)) => self.eulerseq = s,
                _ => {
                    return Err(e.attr_error(src, attr, "expected 3 characters from x, y, z, X, Y, Z"));
                }
            }
        }
        if let Some(v) = e.boolean(src, "autolimits")? {
            self.autolimits = v;
        }
        let table =
            [("false", InertiaFromGeom::False), ("true", InertiaFromGeom::True), ("auto", InertiaFromGeom::Auto)];
        if let Some(v) = e.keyword(src, "inertiafromgeom", &table)? {
            self.inertia_from_geom = v;
        }
        if let Some([lo, hi]) = e.integers::<2>(src, "inertiagrouprange")? {
            self.inertia_group_range = (lo, hi);
        }
        if e.keyword(src, "coordinate", &[("local", true), ("global", false)])? == Some(false) {
            return Err(e.attr_error_named(
                src,
                "coordinate",
                "global coordinates are not supported (nor by MuJoCo >= 2.3.3)",
            ));
        }
        e.require_zero(src, "boundmass", "a mass lower bound")?;
        e.require_zero(src, "boundinertia", "an inertia lower bound")?;
        if let Some(v) = e.number(src, "settotalmass")? {
            if v > 0.0 {
                return Err(e.attr_error_named(src, "settotalmass", "rescaling the total mass is not supported"));
            }
        }
        for (name, what) in [
            ("balanceinertia", "balancing inertias"),
            ("discardvisual", "discarding visual geoms"),
            ("alignfree", "aligning free joints with the inertia frame"),
        ] {
            if e.boolean(src, name)? == Some(true) {
                return Err(e.attr_error_named(
                    src,
                    name,
                    format!("{what} is not supported; only \"false\" is accepted"),
                ));
            }
        }
        // fusestatic: welding jointless bodies into their parent is what the builder always does.
        e.boolean(src, "fusestatic")?;
        Ok(())
    }
}

/// Simulation options read from `<option>`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Options {
    pub gravity: Vector3<f64>,
    pub timestep: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options { gravity: Vector3::new(0.0, 0.0, -9.81), timestep: 0.002 }
    }
}

impl Options {
    /// Applies one `<option>` element.
    pub fn read(&mut self, src: &Source<'_, '_>, node: Node<'_, '_>) -> Result<(), ModelError> {
        check_attributes(src, node, &schema::OPTION, false)?;
        let e = Elem::plain(node);
        if let Some(g) = e.bounded::<3>(src, "gravity", &limits::GRAVITY)? {
            let g = Vector3::from(g);
            // The components are bounded, so the norm cannot overflow.
            if g.norm() > limits::GRAVITY.hi {
                return Err(e.attr_error_named(
                    src,
                    "gravity",
                    format!("its norm {} m/s² is above {} m/s² (see docs/limits.md)", g.norm(), limits::GRAVITY.hi),
                ));
            }
            self.gravity = g;
        }
        if let Some(dt) = e.number(src, "timestep")? {
            if dt <= 0.0 {
                return Err(e.attr_error_named(src, "timestep", format!("must be positive, got {dt}")));
            }
            e.bounded_number(src, "timestep", &limits::TIMESTEP)?;
            self.timestep = dt;
        }
        e.require_zero(src, "wind", "wind")?;
        e.require_zero(src, "density", "a fluid medium (density)")?;
        e.require_zero(src, "viscosity", "a fluid medium (viscosity)")?;
        for child in node.children().filter(|n| n.is_element()) {
            match element_name(src, child)? {
                "flag" => read_flag(src, child)?,
                _ => return Err(src.node_error(child, "is not supported inside <option>")),
            }
        }
        Ok(())
    }
}

fn read_flag(src: &Source<'_, '_>, node: Node<'_, '_>) -> Result<(), ModelError> {
    let e = Elem::plain(node);
    for attr in node.attributes() {
        let name = attr.name();
        let must_enable = schema::FLAG_MUST_ENABLE.contains(&name);
        if !must_enable && !schema::FLAG_IGNORED.contains(&name) {
            return Err(src.error(attr.range().start, "flag", format!("attribute '{}' is not supported", clip(name))));
        }
        let enabled = e.keyword(src, name, &[("enable", true), ("disable", false)])?;
        if must_enable && enabled == Some(false) {
            return Err(e.attr_error_named(src, name, "disabling this changes the dynamics and is not supported"));
        }
    }
    Ok(())
}
