//! Seabed geometry: where the surface is and which way is "out of the soil".
//!
//! Contact is measured by the **clearance** of a point: its signed distance from the seabed
//! surface along the surface normal (positive above the seabed, negative when penetrating),
//! together with the gradient of that distance (the unit upward normal) and the derivative of
//! the normal. For the flat and plane seabeds the clearance is exactly linear in position and
//! the normal is constant; a profile seabed (added later) implements the same trait with a
//! varying normal, and [`Clearance::d_normal_d_x`] then carries its curvature.

use nalgebra::{Matrix3, Vector3};

/// Clearance of one point from the seabed surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clearance {
    /// Signed distance normal to the surface, m: > 0 above the seabed, < 0 penetrating.
    pub gap_m: f64,
    /// Unit upward surface normal; also ∂gap/∂x.
    pub normal: Vector3<f64>,
    /// ∂normal/∂x (zero for planes).
    pub d_normal_d_x: Matrix3<f64>,
}

impl Clearance {
    /// Penetration δ = max(−gap, 0), m.
    pub fn penetration_m(&self) -> f64 {
        (-self.gap_m).max(0.0)
    }
}

/// A seabed surface z = h(x, y) with an upward unit normal.
pub trait SeabedSurface {
    /// Height z of the surface at the horizontal position (x, y), m.
    fn height_at(&self, x: f64, y: f64) -> f64;
    /// Unit upward normal of the surface at (x, y).
    fn normal_at(&self, x: f64, y: f64) -> Vector3<f64>;
    /// Clearance of the point `p` measured normal to the surface (see [`Clearance`]).
    fn clearance(&self, p: &Vector3<f64>) -> Clearance;
    /// The surface is a plane (clearance exactly linear in position): lets the contact skip
    /// elements that are clear by more than their bow. Default: not known to be a plane.
    fn is_plane(&self) -> bool {
        false
    }
}

/// The seabed shapes the solver knows.
#[derive(Debug, Clone, PartialEq)]
pub enum Seabed {
    /// Horizontal seabed at z = `z_m` (normally −water depth).
    Flat { z_m: f64 },
    /// Inclined plane through `point_m` with unit upward normal `normal` (normal.z > 0).
    Plane {
        point_m: Vector3<f64>,
        normal: Vector3<f64>,
    },
    /// A profile: depth tabulated along a horizontal direction, uniform across it.
    Profile(std::sync::Arc<Profile>),
    /// A grid: depth tabulated over x and y, bilinear in each cell.
    Grid(std::sync::Arc<Grid>),
}

/// A seabed whose height is tabulated on a rectangular grid of horizontal points and
/// interpolated bilinearly in each cell (C⁰ across cell edges):
///
///   h(x, y) = h₀₀(1−ξ)(1−η) + h₁₀ξ(1−η) + h₀₁(1−ξ)η + h₁₁ξη,
///   ξ = (x − x_i)/Δx, η = (y − y_j)/Δy,
///
/// with the gradient h_x = ((h₁₀ − h₀₀)(1−η) + (h₁₁ − h₀₁)η)/Δx, h_y likewise, and the twist
/// h_xy = (h₁₁ − h₁₀ − h₀₁ + h₀₀)/(ΔxΔy). As for the profile, the clearance is measured
/// normal to the tangent plane of the surface under the point: n = (−h_x, −h_y, 1)/s,
/// s = √(1 + h_x² + h_y²), gap = n·(x − (x, y, h)) = (z − h)/s; ∂n/∂x = (I − nnᵀ)·∂v/∂x/s with
/// v = (−h_x, −h_y, 1) (only the twist: ∂h_x/∂y = ∂h_y/∂x = h_xy). A plane encoded on a grid
/// is the plane exactly; a grid constant in y is the profile along x. Outside the grid the
/// height is that of the nearest point of its edge (constant extension, slope zero across
/// the edge): the profile's rule beyond its first and last points.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// x of the grid columns, m, strictly increasing (≥ 2).
    pub x_m: Vec<f64>,
    /// y of the grid rows, m, strictly increasing (≥ 2).
    pub y_m: Vec<f64>,
    /// Heights z (−depth), m: `height_m[j][i]` at (`x_m[i]`, `y_m[j]`).
    pub height_m: Vec<Vec<f64>>,
}

/// The cell of a sorted axis holding `v`, the local coordinate in it, and whether `v` is
/// outside the axis (clamped to its end).
fn cell(axis: &[f64], v: f64) -> (usize, f64, bool) {
    let n = axis.len();
    if v <= axis[0] {
        return (0, 0.0, v < axis[0]);
    }
    if v >= axis[n - 1] {
        return (n - 2, 1.0, v > axis[n - 1]);
    }
    let i = axis.partition_point(|&a| a <= v) - 1;
    (i, (v - axis[i]) / (axis[i + 1] - axis[i]), false)
}

impl Grid {
    /// The grid over `x_m` × `y_m` with water depths `depth_m[j][i]` at (x_i, y_j).
    pub fn new(x_m: &[f64], y_m: &[f64], depth_m: &[Vec<f64>]) -> Self {
        Grid {
            x_m: x_m.to_vec(),
            y_m: y_m.to_vec(),
            height_m: depth_m
                .iter()
                .map(|row| row.iter().map(|d| -d).collect())
                .collect(),
        }
    }

    /// Height h, gradient (h_x, h_y) and twist h_xy at (x, y) (see the type's documentation).
    fn height_and_gradient(&self, x: f64, y: f64) -> (f64, f64, f64, f64) {
        let (i, u, x_out) = cell(&self.x_m, x);
        let (j, w, y_out) = cell(&self.y_m, y);
        let (dx, dy) = (self.x_m[i + 1] - self.x_m[i], self.y_m[j + 1] - self.y_m[j]);
        let h = &self.height_m;
        let (h00, h10, h01, h11) = (h[j][i], h[j][i + 1], h[j + 1][i], h[j + 1][i + 1]);
        let height = (1.0 - w) * ((1.0 - u) * h00 + u * h10) + w * ((1.0 - u) * h01 + u * h11);
        let hx = ((h10 - h00) * (1.0 - w) + (h11 - h01) * w) / dx;
        let hy = ((h01 - h00) * (1.0 - u) + (h11 - h10) * u) / dy;
        let hxy = (h11 - h10 - h01 + h00) / (dx * dy);
        match (x_out, y_out) {
            (false, false) => (height, hx, hy, hxy),
            (true, false) => (height, 0.0, hy, 0.0),
            (false, true) => (height, hx, 0.0, 0.0),
            (true, true) => (height, 0.0, 0.0, 0.0),
        }
    }

    /// The clearance of `p` (see the type's documentation).
    fn clearance(&self, p: &Vector3<f64>) -> Clearance {
        let (h, hx, hy, hxy) = self.height_and_gradient(p.x, p.y);
        let v = Vector3::new(-hx, -hy, 1.0);
        let s = v.norm();
        let n = v / s;
        let mut dv = Matrix3::zeros();
        dv[(0, 1)] = -hxy;
        dv[(1, 0)] = -hxy;
        Clearance {
            gap_m: (p.z - h) / s,
            normal: n,
            d_normal_d_x: (Matrix3::identity() - n * n.transpose()) * dv / s,
        }
    }
}

/// A seabed whose height varies along the horizontal unit direction `direction` (azimuth φ
/// from +x towards +y): z = h(s) with s = x cos φ + y sin φ the distance along it, h
/// piecewise linear through the tabulated points (constant beyond the first and the last).
/// Each segment is a plane, so the clearance is measured normal to the segment under the
/// point: gap = (z − h(s))/√(1 + h′²), normal (−h′ cos φ, −h′ sin φ, 1)/√(1 + h′²) — the
/// inclined plane's formulas with the local slope, and exactly the plane for a constant
/// slope. The normal jumps at the tabulated points (∂n/∂x = 0 inside a segment).
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Unit horizontal direction of the profile.
    pub direction: Vector3<f64>,
    /// Distances s along the direction, m, strictly increasing.
    pub distance_m: Vec<f64>,
    /// Heights z of the seabed at those distances, m (−depth).
    pub height_m: Vec<f64>,
}

impl Profile {
    /// The profile along azimuth `direction_deg` through (distance, depth) points.
    pub fn new(direction_deg: f64, points: &[[f64; 2]]) -> Self {
        let (sp, cp) = direction_deg.to_radians().sin_cos();
        Profile {
            direction: Vector3::new(cp, sp, 0.0),
            distance_m: points.iter().map(|p| p[0]).collect(),
            height_m: points.iter().map(|p| -p[1]).collect(),
        }
    }

    /// Height h(s) and slope h′(s) at the distance `s` (slope 0 beyond the ends).
    fn height_and_slope(&self, s: f64) -> (f64, f64) {
        let (d, h) = (&self.distance_m, &self.height_m);
        let n = d.len();
        if n < 2 || s <= d[0] {
            return (h[0], 0.0);
        }
        if s >= d[n - 1] {
            return (h[n - 1], 0.0);
        }
        let i = d.partition_point(|&x| x <= s) - 1;
        let m = (h[i + 1] - h[i]) / (d[i + 1] - d[i]);
        (h[i] + m * (s - d[i]), m)
    }

    fn normal(&self, slope: f64) -> Vector3<f64> {
        Vector3::new(-slope * self.direction.x, -slope * self.direction.y, 1.0)
            / (1.0 + slope * slope).sqrt()
    }
}

impl Seabed {
    /// A flat seabed at depth `water_depth_m` below the mean water level (z = −depth).
    pub fn flat(water_depth_m: f64) -> Self {
        Seabed::Flat {
            z_m: -water_depth_m,
        }
    }

    /// An inclined plane seabed. `depth_m` is the water depth at the horizontal point
    /// (`x_m`, `y_m`); the surface rises at `slope_angle_deg` (negative: falls) in the
    /// horizontal direction `slope_direction_deg`, an azimuth measured from global +x towards
    /// +y. Height: z(x, y) = −depth + tan θ·((x − x₀) cos φ + (y − y₀) sin φ); upward normal
    /// (−sin θ cos φ, −sin θ sin φ, cos θ).
    pub fn plane(
        x_m: f64,
        y_m: f64,
        depth_m: f64,
        slope_direction_deg: f64,
        slope_angle_deg: f64,
    ) -> Self {
        let (st, ct) = slope_angle_deg.to_radians().sin_cos();
        let (sp, cp) = slope_direction_deg.to_radians().sin_cos();
        Seabed::Plane {
            point_m: Vector3::new(x_m, y_m, -depth_m),
            normal: Vector3::new(-st * cp, -st * sp, ct),
        }
    }

    /// The plane through `point_m` and `normal` describing this seabed under the horizontal
    /// position (x, y) (flat, inclined, or the profile's segment there).
    fn point_and_normal(&self, x: f64, y: f64) -> (Vector3<f64>, Vector3<f64>) {
        match self {
            Seabed::Flat { z_m } => (Vector3::new(0.0, 0.0, *z_m), Vector3::z()),
            Seabed::Plane { point_m, normal } => (*point_m, *normal),
            Seabed::Profile(p) => {
                let (h, m) = p.height_and_slope(x * p.direction.x + y * p.direction.y);
                (Vector3::new(x, y, h), p.normal(m))
            }
            Seabed::Grid(g) => {
                let (h, hx, hy, _) = g.height_and_gradient(x, y);
                (
                    Vector3::new(x, y, h),
                    Vector3::new(-hx, -hy, 1.0).normalize(),
                )
            }
        }
    }
}

impl SeabedSurface for Seabed {
    fn height_at(&self, x: f64, y: f64) -> f64 {
        let (p, n) = self.point_and_normal(x, y);
        p.z - (n.x * (x - p.x) + n.y * (y - p.y)) / n.z
    }

    fn normal_at(&self, x: f64, y: f64) -> Vector3<f64> {
        self.point_and_normal(x, y).1
    }

    fn is_plane(&self) -> bool {
        !matches!(self, Seabed::Profile(_) | Seabed::Grid(_))
    }

    fn clearance(&self, x: &Vector3<f64>) -> Clearance {
        match self {
            Seabed::Grid(g) => return g.clearance(x),
            // n = e_z, p = (0, 0, z_m): n·(x − p) is exactly z − z_m.
            Seabed::Flat { z_m } => {
                return Clearance {
                    gap_m: x.z - z_m,
                    normal: Vector3::z(),
                    d_normal_d_x: Matrix3::zeros(),
                }
            }
            _ => {}
        }
        let (p, n) = self.point_and_normal(x.x, x.y);
        Clearance {
            gap_m: n.dot(&(x - p)),
            normal: n,
            d_normal_d_x: Matrix3::zeros(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_normal_derivative_and_gradient_match_finite_differences() {
        // A twisted cell surface; ∂n/∂x against central differences, the normal against
        // the numerical gradient of the height.
        let g = Grid::new(
            &[0.0, 10.0, 25.0],
            &[-5.0, 5.0],
            &[vec![100.0, 101.5, 99.0], vec![98.0, 100.5, 102.0]],
        );
        let s = Seabed::Grid(std::sync::Arc::new(g));
        let p = Vector3::new(13.0, 1.0, -100.2);
        let c = s.clearance(&p);
        let h = 1e-6;
        for j in 0..3 {
            let mut e = Vector3::zeros();
            e[j] = h;
            let dn = (s.clearance(&(p + e)).normal - s.clearance(&(p - e)).normal) / (2.0 * h);
            assert!(
                (dn - c.d_normal_d_x.column(j)).norm() < 1e-8,
                "{dn} {}",
                c.d_normal_d_x
            );
        }
        let hx = (s.height_at(p.x + h, p.y) - s.height_at(p.x - h, p.y)) / (2.0 * h);
        let hy = (s.height_at(p.x, p.y + h) - s.height_at(p.x, p.y - h)) / (2.0 * h);
        let n = Vector3::new(-hx, -hy, 1.0).normalize();
        assert!((n - c.normal).norm() < 1e-8);
        // Outside: the nearest edge point's height.
        assert!((s.height_at(-20.0, 30.0) + 98.0).abs() < 1e-12);
        assert!((s.height_at(40.0, 0.0) + 100.5).abs() < 1e-12);
    }

    #[test]
    fn plane_height_and_clearance_agree() {
        let s = Seabed::plane(10.0, -5.0, 100.0, 30.0, 5.0);
        let (x, y) = (40.0, 20.0);
        let z = s.height_at(x, y);
        // A point on the surface has zero clearance; 1 m above along the normal has 1 m.
        let on = Vector3::new(x, y, z);
        assert!(s.clearance(&on).gap_m.abs() < 1e-12);
        let n = s.normal_at(x, y);
        assert!((n.norm() - 1.0).abs() < 1e-15);
        assert!((s.clearance(&(on + n)).gap_m - 1.0).abs() < 1e-12);
        // Rise along the slope direction is tan(5°) per metre.
        let dir = Vector3::new(30f64.to_radians().cos(), 30f64.to_radians().sin(), 0.0);
        let z2 = s.height_at(x + dir.x, y + dir.y);
        assert!((z2 - z - 5f64.to_radians().tan()).abs() < 1e-12);
        assert!((s.height_at(10.0, -5.0) + 100.0).abs() < 1e-12);
    }

    #[test]
    fn constant_slope_profile_is_the_plane() {
        let plane = Seabed::plane(0.0, 0.0, 100.0, 30.0, 4.0);
        let t = 4f64.to_radians().tan();
        let profile = Seabed::Profile(std::sync::Arc::new(Profile::new(
            30.0,
            &[
                [-500.0, 100.0 + 500.0 * t],
                [0.0, 100.0],
                [700.0, 100.0 - 700.0 * t],
            ],
        )));
        for p in [
            Vector3::new(3.0, 4.0, -99.0),
            Vector3::new(-120.0, 40.0, -95.0),
            Vector3::new(300.0, -10.0, -90.0),
        ] {
            let (a, b) = (plane.clearance(&p), profile.clearance(&p));
            assert!((a.gap_m - b.gap_m).abs() < 1e-9, "{a:?} {b:?}");
            assert!((a.normal - b.normal).norm() < 1e-12);
        }
    }

    #[test]
    fn grid_constant_across_is_the_profile() {
        let pts = [[-50.0, 301.0], [20.0, 300.0], [45.0, 303.0], [200.0, 297.0]];
        let profile = Seabed::Profile(std::sync::Arc::new(Profile::new(0.0, &pts)));
        let xs: Vec<f64> = pts.iter().map(|p| p[0]).collect();
        let row: Vec<f64> = pts.iter().map(|p| p[1]).collect();
        let grid = Seabed::Grid(std::sync::Arc::new(Grid::new(
            &xs,
            &[-40.0, 5.0, 70.0],
            &[row.clone(), row.clone(), row],
        )));
        for p in [
            Vector3::new(3.0, 4.0, -299.0),
            Vector3::new(-120.0, 40.0, -305.0),
            Vector3::new(44.0, -10.0, -302.5),
            Vector3::new(300.0, 90.0, -290.0),
        ] {
            let (a, b) = (profile.clearance(&p), grid.clearance(&p));
            assert!((a.gap_m - b.gap_m).abs() < 1e-12, "{a:?} {b:?}");
            assert!((a.normal - b.normal).norm() < 1e-15);
            assert!(b.d_normal_d_x.norm() == 0.0);
        }
    }

    #[test]
    fn flat_is_at_minus_depth() {
        let s = Seabed::flat(250.0);
        assert_eq!(s.height_at(3.0, 4.0), -250.0);
        let c = s.clearance(&Vector3::new(1.0, 2.0, -250.5));
        assert!((c.gap_m + 0.5).abs() < 1e-12);
        assert!((c.penetration_m() - 0.5).abs() < 1e-12);
    }
}
