//! Terrain: a height field z = h(x, y) with surface normals and per-region friction.
//!
//! The surface is composed in two layers, so that it is continuous everywhere
//! and its normal is defined almost everywhere (from the gradient of h):
//!
//! 1. the ground: a [`Plane`] (flat or inclined) plus any [`HeightField`]s
//!    added to it (seeded bumps; zero on their border, so no seams);
//! 2. [`Block`]s (steps, platforms and tilted patches): a top plane and four
//!    steep side planes; the terrain height is the maximum of the ground and
//!    every block.
//!
//! Contacts ask [`Terrain::penetration`], which treats the ground as locally
//! planar at the point (exact for planes; the bump fields are gentle, slopes
//! below 60°) and each block as a convex solid whose nearest face pushes the
//! point out: a foot that hits a step from the side is pushed back sideways,
//! not lifted through the top.
//!
//! Friction is [`Terrain::friction`] everywhere except inside
//! [`FrictionPatch`]es (the last patch containing a point wins).
//!
//! The simulator is the only part of the crate that knows the terrain: the
//! controller sees only the robot's state, as in the paper.

use crate::error::SimError;
use crate::spatial::Vector3;
use rand::{Rng, SeedableRng};
// Xoshiro256++ on every target: rand's SmallRng is Xoshiro128++ on 32-bit
// ones (wasm32), which would give the page another course than the CLI.
use rand_xoshiro::Xoshiro256PlusPlus;

/// Default friction coefficient of the presets (dry rubber soles on a floor).
/// The controller assumes μ = 0.6, so only the slippery patch violates its assumption.
pub const NOMINAL_FRICTION: f64 = 1.0;
/// Friction of the slippery patch (the paper's slippery-landing demonstration).
pub const SLIPPERY_FRICTION: f64 = 0.4;

/// An axis-aligned rectangle in the x-y plane (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub center: [f64; 2],
    /// Half-extents along x and y (m), positive.
    pub half_size: [f64; 2],
}

impl Rect {
    /// The rectangle `[x0, x1] × [y0, y1]`.
    pub fn from_bounds(x0: f64, x1: f64, y0: f64, y1: f64) -> Rect {
        Rect {
            center: [0.5 * (x0 + x1), 0.5 * (y0 + y1)],
            half_size: [0.5 * (x1 - x0).abs(), 0.5 * (y1 - y0).abs()],
        }
    }

    #[inline]
    pub fn contains(&self, x: f64, y: f64) -> bool {
        (x - self.center[0]).abs() <= self.half_size[0] && (y - self.center[1]).abs() <= self.half_size[1]
    }

    fn check(&self, what: &str) -> Result<(), SimError> {
        let ok = self.center.iter().all(|c| c.is_finite()) && self.half_size.iter().all(|h| h.is_finite() && *h > 0.0);
        if ok {
            Ok(())
        } else {
            Err(SimError::Terrain(format!(
                "{what}: footprint needs a finite centre and positive half-sizes, got {self:?}"
            )))
        }
    }
}

/// The plane z = height + s_x·x + s_y·y, with `slope = [s_x, s_y]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// Height at x = y = 0 (m).
    pub height: f64,
    /// Gradient (dz/dx, dz/dy), dimensionless.
    pub slope: [f64; 2],
}

impl Plane {
    pub const FLAT: Plane = Plane {
        height: 0.0,
        slope: [0.0, 0.0],
    };
}

/// A raised block: a flat or tilted top over `footprint`, with four side planes
/// that fall at `side_slope` (dz per m of horizontal distance outside the footprint).
/// With a zero `slope` it is a step or platform; with a non-zero one, a tilted patch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Block {
    pub footprint: Rect,
    /// Height of the top at the footprint's centre (m, world z).
    pub height: f64,
    /// Gradient of the top (dz/dx, dz/dy).
    pub slope: [f64; 2],
    /// Steepness of the sides (dimensionless, > 0); 20 is a wall at 87°.
    pub side_slope: f64,
}

/// Heights on a regular grid of `nx × ny` nodes spanning `footprint`, added to
/// the ground, interpolated with smoothstep weights (C¹ inside cells). The
/// border nodes must be zero so that the field meets the ground without a seam.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    pub footprint: Rect,
    /// Nodes along x and y (≥ 2 each).
    pub nx: usize,
    pub ny: usize,
    /// Row-major heights (m), x fastest: `heights[iy * nx + ix]`.
    pub heights: Vec<f64>,
}

/// A region with its own friction coefficient.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionPatch {
    pub footprint: Rect,
    /// Coulomb friction coefficient (dimensionless, ≥ 0).
    pub friction: f64,
}

/// The ready-made terrains of the command line and the web page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TerrainKind {
    /// Level ground, μ = [`NOMINAL_FRICTION`].
    Flat,
    /// The course of [`Terrain::uneven`].
    Uneven,
    /// Level ground with the μ = [`SLIPPERY_FRICTION`] patch of [`Terrain::slippery`].
    Slippery,
}

crate::named_enum!(TerrainKind, "terrain" { Flat => "flat", Uneven => "uneven", Slippery => "slippery" });

/// The terrain: ground plane plus height fields, raised blocks, and friction regions.
#[derive(Clone, Debug, PartialEq)]
pub struct Terrain {
    pub ground: Plane,
    pub height_fields: Vec<HeightField>,
    pub blocks: Vec<Block>,
    /// Friction coefficient outside every patch (dimensionless).
    pub friction: f64,
    pub friction_patches: Vec<FrictionPatch>,
}

impl Default for Terrain {
    fn default() -> Self {
        Terrain::flat()
    }
}

/// Where the presets put their features: the region 0.3–0.8 m in front of the
/// standing robot (soles span x ∈ [−0.05, 0.22] m at the origin), where a
/// forward jump lands.
pub const LANDING_ZONE: Rect = Rect {
    center: [0.55, 0.0],
    half_size: [0.25, 0.35],
};

#[inline]
fn smoothstep(u: f64) -> (f64, f64) {
    (u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u))
}

#[inline]
fn normal_from_gradient(gx: f64, gy: f64) -> Vector3<f64> {
    let inv = 1.0 / (1.0 + gx * gx + gy * gy).sqrt();
    Vector3::new(-gx * inv, -gy * inv, inv)
}

impl HeightField {
    /// Height (m) and gradient at (x, y); zero outside the footprint.
    #[inline]
    fn eval(&self, x: f64, y: f64) -> (f64, f64, f64) {
        let r = &self.footprint;
        // The size check keeps an unvalidated field (public fields) from indexing out of bounds.
        if !r.contains(x, y) || self.nx < 2 || self.ny < 2 || self.heights.len() != self.nx * self.ny {
            return (0.0, 0.0, 0.0);
        }
        let cx = 2.0 * r.half_size[0] / (self.nx - 1) as f64;
        let cy = 2.0 * r.half_size[1] / (self.ny - 1) as f64;
        let fx = ((x - (r.center[0] - r.half_size[0])) / cx).max(0.0);
        let fy = ((y - (r.center[1] - r.half_size[1])) / cy).max(0.0);
        let ix = (fx as usize).min(self.nx - 2);
        let iy = (fy as usize).min(self.ny - 2);
        let (sx, dsx) = smoothstep((fx - ix as f64).min(1.0));
        let (sy, dsy) = smoothstep((fy - iy as f64).min(1.0));
        let h = |i: usize, j: usize| self.heights[j * self.nx + i];
        let (h00, h10, h01, h11) = (h(ix, iy), h(ix + 1, iy), h(ix, iy + 1), h(ix + 1, iy + 1));
        let lo = h00 + sx * (h10 - h00);
        let hi = h01 + sx * (h11 - h01);
        let z = lo + sy * (hi - lo);
        let gx = dsx / cx * ((1.0 - sy) * (h10 - h00) + sy * (h11 - h01));
        let gy = dsy / cy * ((1.0 - sx) * (h01 - h00) + sx * (h11 - h10));
        (z, gx, gy)
    }

    fn check(&self, k: usize) -> Result<(), SimError> {
        let what = format!("height field {k}");
        self.footprint.check(&what)?;
        if self.nx < 2 || self.ny < 2 || self.heights.len() != self.nx * self.ny {
            return Err(SimError::Terrain(format!(
                "{what}: needs nx, ny ≥ 2 and nx·ny heights, got {}×{} with {} heights",
                self.nx,
                self.ny,
                self.heights.len()
            )));
        }
        if let Some(i) = self.heights.iter().position(|h| !h.is_finite()) {
            return Err(SimError::Terrain(format!("{what}: height {i} is not finite")));
        }
        for j in 0..self.ny {
            for i in 0..self.nx {
                let border = i == 0 || j == 0 || i + 1 == self.nx || j + 1 == self.ny;
                if border && self.heights[j * self.nx + i] != 0.0 {
                    return Err(SimError::Terrain(format!(
                        "{what}: border node ({i}, {j}) must be 0 so the field meets the ground without a step"
                    )));
                }
            }
        }
        Ok(())
    }
}

impl Block {
    /// Height of the top plane at (x, y) (m).
    #[inline]
    fn top(&self, rx: f64, ry: f64) -> f64 {
        self.height + self.slope[0] * rx + self.slope[1] * ry
    }

    /// Height (m) and gradient at (x, y): the lowest of the top plane and the
    /// four side planes, top − s·max(0, |rx| − hx, |ry| − hy).
    #[inline]
    fn eval(&self, x: f64, y: f64) -> (f64, f64, f64) {
        let rx = x - self.footprint.center[0];
        let ry = y - self.footprint.center[1];
        let top = self.top(rx, ry);
        let ox = rx.abs() - self.footprint.half_size[0];
        let oy = ry.abs() - self.footprint.half_size[1];
        let s = self.side_slope;
        if ox <= 0.0 && oy <= 0.0 {
            (top, self.slope[0], self.slope[1])
        } else if ox >= oy {
            (top - s * ox, self.slope[0] - s.copysign(rx), self.slope[1])
        } else {
            (top - s * oy, self.slope[0], self.slope[1] - s.copysign(ry))
        }
    }

    /// Depth of a sphere (centre `c`, radius `r`) inside the block, as the smallest
    /// depth below its five planes, with that plane's normal; ≤ 0 outside.
    /// Taking the nearest face (not the one above the point) pushes a point that
    /// entered through a side back out of that side instead of up through the top.
    #[inline]
    fn penetration(&self, c: &Vector3<f64>, r: f64) -> (f64, f64, f64) {
        let rx = c.x - self.footprint.center[0];
        let ry = c.y - self.footprint.center[1];
        let (hx, hy, s) = (
            self.footprint.half_size[0],
            self.footprint.half_size[1],
            self.side_slope,
        );
        let (gx, gy) = (self.slope[0], self.slope[1]);
        // Quick reject: a side plane at horizontal distance δ outside the footprint is
        // below max_height − s·δ, and a plane's normal factor is at most 1 + |g| + s.
        let reach = (self.max_height() - c.z + r * (1.0 + gx.abs() + gy.abs() + s)) / s;
        if (rx.abs() - hx).max(ry.abs() - hy) > reach {
            return (f64::NEG_INFINITY, 0.0, 0.0);
        }
        let top = self.top(rx, ry);
        // (height of the plane at (x, y), its gradient) for the top and the four sides.
        let planes = [
            (top, gx, gy),
            (top - s * (rx - hx), gx - s, gy),
            (top - s * (-rx - hx), gx + s, gy),
            (top - s * (ry - hy), gx, gy - s),
            (top - s * (-ry - hy), gx, gy + s),
        ];
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for (h, px, py) in planes {
            let d = (h - c.z) / (1.0 + px * px + py * py).sqrt() + r;
            if d < best.0 {
                best = (d, px, py);
            }
        }
        best
    }

    /// Highest point of the top (m).
    fn max_height(&self) -> f64 {
        self.height
            + self.slope[0].abs() * self.footprint.half_size[0]
            + self.slope[1].abs() * self.footprint.half_size[1]
    }
}

impl Terrain {
    /// Level ground at z = 0 with μ = [`NOMINAL_FRICTION`].
    pub fn flat() -> Terrain {
        Terrain {
            ground: Plane::FLAT,
            height_fields: Vec::new(),
            blocks: Vec::new(),
            friction: NOMINAL_FRICTION,
            friction_patches: Vec::new(),
        }
    }

    /// A plane through the origin inclined by `angle` (rad) about the y axis,
    /// going down towards +x, with friction `friction` everywhere.
    pub fn inclined(angle: f64, friction: f64) -> Terrain {
        Terrain {
            ground: Plane {
                height: 0.0,
                slope: [-crate::math::tan(angle), 0.0],
            },
            friction,
            ..Terrain::flat()
        }
    }

    /// Level ground with a μ = 0.4 patch covering the landing zone,
    /// x ∈ [0.25, 0.95] m, y ∈ [−0.5, 0.5] m; μ = 1.0 elsewhere.
    pub fn slippery() -> Terrain {
        Terrain {
            friction_patches: vec![FrictionPatch {
                footprint: Rect::from_bounds(0.25, 0.95, -0.5, 0.5),
                friction: SLIPPERY_FRICTION,
            }],
            ..Terrain::flat()
        }
    }

    /// The default uneven course, in front of a robot standing at the origin facing +x
    /// (soles over x ∈ [−0.05, 0.22] m), where the broad jump lands (rear heel
    /// 0.27–0.40 m ahead). `seed` changes the random parts (marked "seeded"):
    ///
    /// * bumps: a height field over x ∈ [0.30, 1.14] m, y ∈ [−0.42, 0.42] m with
    ///   nodes every 12 cm; interior nodes are ±(0.5…2) cm (seeded magnitude and sign),
    ///   so its slopes stay under 27° (1.5 × 4 cm / 12 cm at worst);
    /// * a step under the left foot's landing spot: a flat block over
    ///   x ∈ [e, 0.80], y ∈ [0.02, 0.30], 2…4 cm high, its front edge e ∈ [0.30, 0.42]
    ///   (both seeded): the heel lands on it, or just behind its edge;
    /// * a ramp under the right foot's landing spot: a tilted block over
    ///   x ∈ [0.30, 0.80], y ∈ [−0.30, −0.02], 5…10° steep, rising away from the
    ///   robot in a direction within ±45° of +x (seeded), its lowest corner 3 mm up;
    /// * a platform further on: x ∈ [1.15, 1.65], y ∈ [−0.6, 0.6], 8 cm high.
    ///
    /// Nothing is closer than 8 cm to the standing robot's toes, so a perturbed
    /// stance does not start on the course and a foot swinging up does not trip
    /// on an edge. Block sides fall at 20:1 (87°). Friction μ = 1.0 everywhere.
    ///
    /// (An earlier course had ±3–4.5 cm bumps every 8 cm, slopes up to 59°, and
    /// 5–8 cm block edges 0.40–0.45 m ahead, under the middle of the landing
    /// feet: no controller that assumes flat ground can stand there with μ = 1.)
    pub fn uneven(seed: u64) -> Terrain {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x7465_7272_6169_6e00);
        let (nx, ny) = (8, 8);
        let mut heights = vec![0.0; nx * ny];
        for j in 1..ny - 1 {
            for i in 1..nx - 1 {
                let magnitude: f64 = rng.random_range(0.005..0.02);
                let sign = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
                heights[j * nx + i] = sign * magnitude;
            }
        }
        let bumps = HeightField {
            footprint: Rect::from_bounds(0.30, 1.14, -0.42, 0.42),
            nx,
            ny,
            heights,
        };
        let edge: f64 = rng.random_range(0.30..0.42);
        let step = Block {
            footprint: Rect::from_bounds(edge, 0.80, 0.02, 0.30),
            height: rng.random_range(0.02..0.04),
            slope: [0.0, 0.0],
            side_slope: 20.0,
        };
        let tilt: f64 = rng.random_range(5.0f64..10.0).to_radians();
        let direction: f64 = rng.random_range(-45.0f64..45.0).to_radians();
        let slope = [crate::math::tan(tilt) * crate::math::cos(direction), crate::math::tan(tilt) * crate::math::sin(direction)];
        let footprint = Rect::from_bounds(0.30, 0.80, -0.30, -0.02);
        let ramp = Block {
            footprint,
            // The centre's height that puts the lowest corner 3 mm above the ground.
            height: slope[0].abs() * footprint.half_size[0] + slope[1].abs() * footprint.half_size[1] + 0.003,
            slope,
            side_slope: 20.0,
        };
        let platform = Block {
            footprint: Rect::from_bounds(1.15, 1.65, -0.6, 0.6),
            height: 0.08,
            slope: [0.0, 0.0],
            side_slope: 20.0,
        };
        Terrain {
            height_fields: vec![bumps],
            blocks: vec![step, ramp, platform],
            ..Terrain::flat()
        }
    }

    /// One of the presets; `seed` only matters for [`TerrainKind::Uneven`].
    pub fn preset(kind: TerrainKind, seed: u64) -> Terrain {
        match kind {
            TerrainKind::Flat => Terrain::flat(),
            TerrainKind::Uneven => Terrain::uneven(seed),
            TerrainKind::Slippery => Terrain::slippery(),
        }
    }

    /// Checks every number once, so that queries never see NaN or empty grids.
    pub fn validate(&self) -> Result<(), SimError> {
        let g = &self.ground;
        if !(g.height.is_finite() && g.slope.iter().all(|s| s.is_finite())) {
            return Err(SimError::Terrain(format!("ground plane must be finite, got {g:?}")));
        }
        for (k, f) in self.height_fields.iter().enumerate() {
            f.check(k)?;
        }
        for (k, b) in self.blocks.iter().enumerate() {
            let what = format!("block {k}");
            b.footprint.check(&what)?;
            if !(b.height.is_finite()
                && b.slope.iter().all(|s| s.is_finite())
                && b.side_slope.is_finite()
                && b.side_slope > 0.0)
            {
                return Err(SimError::Terrain(format!(
                    "{what}: height and slopes must be finite, side_slope > 0, got {b:?}"
                )));
            }
        }
        let bad_mu = |mu: f64| !(mu.is_finite() && mu >= 0.0);
        if bad_mu(self.friction) {
            return Err(SimError::Terrain(format!(
                "friction must be finite and ≥ 0, got {}",
                self.friction
            )));
        }
        for (k, p) in self.friction_patches.iter().enumerate() {
            let what = format!("friction patch {k}");
            p.footprint.check(&what)?;
            if bad_mu(p.friction) {
                return Err(SimError::Terrain(format!(
                    "{what}: friction must be finite and ≥ 0, got {}",
                    p.friction
                )));
            }
        }
        Ok(())
    }

    /// Height h(x, y) of the surface (m) and its unit upward normal.
    #[inline]
    pub fn height_and_normal(&self, x: f64, y: f64) -> (f64, Vector3<f64>) {
        let (h, gx, gy) = self.height_and_gradient(x, y);
        (h, normal_from_gradient(gx, gy))
    }

    /// Height h(x, y) of the surface (m).
    pub fn height(&self, x: f64, y: f64) -> f64 {
        self.height_and_gradient(x, y).0
    }

    /// Height and gradient (∂h/∂x, ∂h/∂y).
    #[inline]
    pub fn height_and_gradient(&self, x: f64, y: f64) -> (f64, f64, f64) {
        let g = &self.ground;
        let (mut h, mut gx, mut gy) = (g.height + g.slope[0] * x + g.slope[1] * y, g.slope[0], g.slope[1]);
        for f in &self.height_fields {
            let (dh, dx, dy) = f.eval(x, y);
            h += dh;
            gx += dx;
            gy += dy;
        }
        for b in &self.blocks {
            let (bh, bx, by) = b.eval(x, y);
            if bh > h {
                (h, gx, gy) = (bh, bx, by);
            }
        }
        (h, gx, gy)
    }

    /// Penetration of a sphere (centre `c`, radius `r` ≥ 0; r = 0 for a point) into
    /// the terrain: the depth along the contact normal (m, > 0 when in contact)
    /// and the unit normal pointing out of the terrain. The deepest of the ground
    /// (plane through (x, y, h) with the local normal) and every block (nearest face).
    #[inline]
    pub fn penetration(&self, c: &Vector3<f64>, r: f64) -> (f64, Vector3<f64>) {
        let g = &self.ground;
        let (mut h, mut gx, mut gy) = (g.height + g.slope[0] * c.x + g.slope[1] * c.y, g.slope[0], g.slope[1]);
        for f in &self.height_fields {
            let (dh, dx, dy) = f.eval(c.x, c.y);
            h += dh;
            gx += dx;
            gy += dy;
        }
        let mut best = ((h - c.z) / (1.0 + gx * gx + gy * gy).sqrt() + r, gx, gy);
        for b in &self.blocks {
            if c.z - r >= b.max_height() {
                continue;
            }
            let d = b.penetration(c, r);
            if d.0 > best.0 {
                best = d;
            }
        }
        (best.0, normal_from_gradient(best.1, best.2))
    }

    /// Friction coefficient at (x, y).
    #[inline]
    pub fn friction(&self, x: f64, y: f64) -> f64 {
        self.friction_patches
            .iter()
            .rev()
            .find(|p| p.footprint.contains(x, y))
            .map_or(self.friction, |p| p.friction)
    }

    /// An upper bound on the height anywhere within horizontal distance `radius` of (x, y),
    /// for skipping bodies that are clearly in the air.
    pub fn max_height_near(&self, x: f64, y: f64, radius: f64) -> f64 {
        self.height_bound().max_height_near(x, y, radius)
    }

    /// The parts of [`Terrain::max_height_near`] that do not depend on (x, y).
    pub(crate) fn height_bound(&self) -> HeightBound {
        let g = &self.ground;
        HeightBound {
            ground: *g,
            slope_norm: (g.slope[0] * g.slope[0] + g.slope[1] * g.slope[1]).sqrt(),
            fields_max: self
                .height_fields
                .iter()
                .map(|f| f.heights.iter().fold(0.0f64, |m, h| m.max(*h)))
                .sum(),
            blocks_max: self.blocks.iter().fold(f64::NEG_INFINITY, |m, b| m.max(b.max_height())),
        }
    }
}

/// Precomputed terms of the terrain's height bound (see [`Terrain::max_height_near`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct HeightBound {
    ground: Plane,
    slope_norm: f64,
    fields_max: f64,
    blocks_max: f64,
}

impl HeightBound {
    #[inline]
    pub(crate) fn max_height_near(&self, x: f64, y: f64, radius: f64) -> f64 {
        let g = &self.ground;
        let ground = g.height + g.slope[0] * x + g.slope[1] * y + self.slope_norm * radius + self.fields_max;
        ground.max(self.blocks_max)
    }
}

#[cfg(all(test, target_pointer_width = "64"))]
mod generator_tests {
    use rand::{Rng, SeedableRng};

    /// The course's generator is the one rand's SmallRng is on 64-bit targets
    /// (so native courses are those of before), now on wasm32 as well.
    #[test]
    fn the_course_generator_is_small_rng_of_64_bit_targets() {
        let mut a = rand::rngs::SmallRng::seed_from_u64(0x7465_7272_6169_6e01);
        let mut b = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(0x7465_7272_6169_6e01);
        for _ in 0..64 {
            assert_eq!(a.random_range(0.005..0.02f64).to_bits(), b.random_range(0.005..0.02f64).to_bits());
            assert_eq!(a.random_bool(0.5), b.random_bool(0.5));
        }
    }
}
