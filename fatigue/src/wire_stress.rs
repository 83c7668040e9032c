//! Armour wire stress histories at a point of the pipe's cross-section, from the histories of
//! effective tension T(t) and curvature vector (κ₁(t), κ₂(t)) in the pipe's section axes,
//! through a `riser-wire-stress-table/1` ([`riser_shared::wire_stress_table`]).
//!
//! # Model
//! A point is a wire at angle φ around the pipe from section axis 1 (the point stretched by
//! κ₁ > 0), in one armour layer. Its stress at each corner (±½ thickness, ±½ width) of the wire
//! section is, per the table's conventions,
//!
//! σ = σ_mean(T) + σ_friction + s_n·(n(φ)·κ₁ + n(φ − 90°)·κ₂) + s_t·(t(φ)·κ₁ + t(φ − 90°)·κ₂),
//!
//! with s_n, s_t = ±1 the corner, n and t the table's local bending stresses per curvature
//! (elastic and linear, so the curvature components superpose exactly; n(−ψ) = n(ψ)).
//!
//! **Friction stress.** Each point follows its own Masing path ([`crate::masing_path`]) driven
//! by the curvature component in the plane through the point, κ_φ = κ₁·cos φ + κ₂·sin φ.
//! Its backbone, as a function of κ_φ, is the table's backbone at the point's angle ψ* from
//! the plane in which the pipe bends, g(κ_φ) = σ_ψ*(κ_φ / cos ψ*) (interpolated between the
//! table's ψ rows, cosine-weighted: [`PsiRows`]). This is exact for bending in a fixed
//! plane (the plane's curvature κ gives κ_φ = κ·cos ψ*, hence σ = σ_ψ*(κ)), and exact in the
//! stick state for any curvature path (every row starts with slope E·cos²α·R·cos ψ, so
//! g'(0) = E·cos²α·R whatever ψ*), except for points on the neutral axis of that plane, where
//! the table's friction limit vanishes. For curvature vectors that rotate, the bending plane
//! is taken as the **dominant plane of the record** at that location: the principal direction
//! of the time average of κκᵀ ([`dominant_bending_plane_deg`]); the slip of points is then
//! approximate for the part of the motion out of that plane.
//!
//! **Near the neutral axis** (cos ψ* → 0) the scaling κ_φ/cos ψ* degenerates; |cos ψ*| is
//! bounded below by [`MIN_COS_PSI`] (ψ* within 0.06° of 90°), which keeps the stick slope
//! exact and the slip stress the table's σ_ψ* there (small: friction stress vanishes at the
//! neutral axis). For ψ* > 90° the row's negative stress at positive κ is used with the sign
//! of cos ψ*, so g stays positive for κ_φ > 0.
//!
//! **Tension and pressures.** The cases of the table with the analysis' pressures (the
//! nearest pressure pair, exact match preferred) form a tension family; σ_mean, n, t and the
//! friction stress are interpolated linearly in T between its cases (clamped outside), the
//! friction stress over a kinematic state ([`crate::masing_path`] explains why this agrees
//! with the bending law).

use crate::masing_path::{advance_lanes, BracketRun, Lane, MasingPath, PointBackbone, LANES};
use riser_shared::hysteresis::TensionBracket;
use riser_shared::wire_stress_table::{ArmourKind, LayerStress, WireStressTable};

/// Lower bound on |cos ψ*| of a point's backbone scaling (see the module doc).
pub const MIN_COS_PSI: f64 = 1.0e-3;

/// Why a layer's stress model could not be built from a table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WireStressError {
    #[error("the wire-stress table has no layer named \"{0}\"")]
    UnknownLayer(String),
    #[error("the wire-stress table has two cases of effective tension {tension_n} N at the same pressures")]
    RepeatedTension { tension_n: f64 },
    #[error("the wire-stress table has no load case")]
    NoCases,
}

/// One armour layer's stress functions at the analysis' pressures: a tension family of the
/// table's cases, sorted by effective tension.
#[derive(Debug, Clone, PartialEq)]
pub struct LayerStressFamily {
    pub name: String,
    pub kind: ArmourKind,
    /// Effective tension of each case, N, increasing.
    pub tensions_n: Vec<f64>,
    /// The table's ψ grid, degrees (0 to 180).
    pub psi_deg: Vec<f64>,
    /// Internal and external pressure of the family chosen, Pa.
    pub pressures_pa: (f64, f64),
    cases: Vec<LayerStress>,
}

impl LayerStressFamily {
    /// The family of layer `layer` for the pressures (`internal_pa`, `external_pa`): the
    /// cases whose pressure pair is nearest (sum of absolute differences; exact match first).
    pub fn from_table(
        table: &WireStressTable,
        layer: &str,
        internal_pa: f64,
        external_pa: f64,
    ) -> Result<Self, WireStressError> {
        let li = table
            .layers
            .iter()
            .position(|l| l.name == layer)
            .ok_or_else(|| WireStressError::UnknownLayer(layer.to_string()))?;
        let distance = |c: &riser_shared::wire_stress_table::WireStressCase| {
            (c.internal_pressure_pa - internal_pa).abs()
                + (c.external_pressure_pa - external_pa).abs()
        };
        let best = table
            .cases
            .iter()
            .min_by(|a, b| distance(a).total_cmp(&distance(b)))
            .ok_or(WireStressError::NoCases)?;
        let pressures = (best.internal_pressure_pa, best.external_pressure_pa);
        let mut members: Vec<_> = table
            .cases
            .iter()
            .filter(|c| (c.internal_pressure_pa, c.external_pressure_pa) == pressures)
            .collect();
        members.sort_by(|a, b| a.effective_tension_n.total_cmp(&b.effective_tension_n));
        if let Some(w) = members
            .windows(2)
            .find(|w| w[0].effective_tension_n == w[1].effective_tension_n)
        {
            return Err(WireStressError::RepeatedTension {
                tension_n: w[0].effective_tension_n,
            });
        }
        Ok(LayerStressFamily {
            name: layer.to_string(),
            kind: table.layers[li].kind,
            tensions_n: members.iter().map(|c| c.effective_tension_n).collect(),
            psi_deg: table.psi_deg.clone(),
            pressures_pa: pressures,
            cases: members.iter().map(|c| c.layers[li].clone()).collect(),
        })
    }

    /// The tabulated case data, in tension order.
    pub fn cases(&self) -> &[LayerStress] {
        &self.cases
    }

    /// A per-ψ column (e.g. local bending stress per curvature) at any angle, using the
    /// symmetry ψ ↔ −ψ and linear interpolation.
    fn column_at(&self, column: &[f64], psi_deg: f64) -> f64 {
        let b = TensionBracket::locate(&self.psi_deg, fold_deg(psi_deg));
        b.mix(column[b.lo], column[b.hi])
    }
}

/// The backbone g(κ_φ) = sign·σ_ψ*(κ_φ/|cos ψ*|) of a point at ψ* (folded, degrees) from the
/// bending plane, for one tabulated case (see the module doc).
///
/// σ_ψ* between the table's rows ψ_a ≤ ψ* ≤ ψ_b is interpolated *cosine-weighted*:
/// σ_ψ* = cos ψ*·[(1 − w)·σ_a + w·σ_b] / [(1 − w)·cos ψ_a + w·cos ψ_b], which reproduces the
/// stick rows σ = E·cos²α·R·κ·cos ψ exactly at any ψ* (plain linear interpolation of cos ψ
/// would be 0.4 % off between 10° rows) and is plain linear interpolation at grid angles.
/// Where the denominator changes sign or vanishes (rows straddling the neutral axis without
/// a 90° row) the plain weights are used.
///
/// This holds what depends on ψ* and the ψ grid alone (the same for every case: the rows
/// ψ_a ≤ ψ* ≤ ψ_b and their weight, the cosine factor, the sign and the abscissa scale);
/// [`PsiRows::backbone`] is the backbone of one case.
struct PsiRows {
    ra: usize,
    rb: usize,
    w: f64,
    factor: f64,
    sign: f64,
    scale: f64,
}

impl PsiRows {
    fn at(psi_grid: &[f64], psi_star: f64) -> Self {
        let b = TensionBracket::locate(psi_grid, psi_star);
        let (ra, rb, w) = (b.lo, b.hi, b.w);
        let cos_star = psi_star.to_radians().cos();
        let denom =
            (1.0 - w) * psi_grid[ra].to_radians().cos() + w * psi_grid[rb].to_radians().cos();
        let factor = if denom * cos_star > 0.0 && denom.abs() > 1e-9 {
            (cos_star / denom).min(2.0)
        } else {
            1.0
        };
        let sign = if psi_star <= 90.0 { 1.0 } else { -1.0 };
        let scale = cos_star.abs().max(MIN_COS_PSI);
        PsiRows {
            ra,
            rb,
            w,
            factor,
            sign,
            scale,
        }
    }

    /// The backbone of tabulated case `case` at these rows.
    fn backbone(&self, case: &LayerStress) -> PointBackbone {
        let PsiRows {
            ra,
            rb,
            w,
            factor,
            sign,
            scale,
        } = *self;
        // PointBackbone::new(x, g) of x = κ·scale and g = sign·factor·((1 − w)·σ_a + w·σ_b),
        // without collecting them.
        let x = case.curvature_per_m.iter().map(|k| k * scale);
        let g = case.bending_stress_pa[ra]
            .iter()
            .zip(&case.bending_stress_pa[rb])
            .map(|(a, b)| sign * factor * ((1.0 - w) * a + w * b));
        PointBackbone::from_samples(case.curvature_per_m.last().map(|k| k * scale), x.zip(g))
    }
}

/// An angle folded into [0, 180] by ψ ↔ −ψ symmetry (and 360° periodicity).
pub fn fold_deg(psi_deg: f64) -> f64 {
    let w = psi_deg.rem_euclid(360.0);
    if w > 180.0 {
        360.0 - w
    } else {
        w
    }
}

/// The dominant bending plane of a curvature-vector record, degrees from section axis 1:
/// the principal direction θ of the time average of κκᵀ, tan 2θ = 2⟨κ₁κ₂⟩/(⟨κ₁²⟩ − ⟨κ₂²⟩)
/// (0 for a record with no curvature).
pub fn dominant_bending_plane_deg(curvature_1: &[f32], curvature_2: &[f32]) -> f64 {
    let (mut s11, mut s22, mut s12) = (0.0f64, 0.0f64, 0.0f64);
    for (&a, &b) in curvature_1.iter().zip(curvature_2) {
        let (a, b) = (a as f64, b as f64);
        s11 += a * a;
        s22 += b * b;
        s12 += a * b;
    }
    if s11 == 0.0 && s22 == 0.0 {
        return 0.0;
    }
    0.5 * (2.0 * s12).atan2(s11 - s22).to_degrees()
}

/// The stress at the four corners (s_n, s_t) = (+,+), (+,−), (−,+), (−,−) of a wire from the
/// mean + friction stress `base` and the local bending stresses `ln` (normal), `lt`
/// (transverse), Pa.
#[inline(always)]
pub fn corner_stresses(base: f64, ln: f64, lt: f64) -> [f64; 4] {
    [
        base + ln + lt,
        base + ln - lt,
        base - ln + lt,
        base - ln - lt,
    ]
}

/// The stress model of one point (layer, angle φ) for a given bending plane.
#[derive(Debug, Clone, PartialEq)]
pub struct PointStressModel {
    /// Angle of the point from section axis 1, degrees.
    pub phi_deg: f64,
    /// The point's angle ψ* from the bending plane, folded to [0, 180], degrees.
    pub psi_from_plane_deg: f64,
    cos_phi: f64,
    sin_phi: f64,
    tensions_n: Vec<f64>,
    backbones: Vec<PointBackbone>,
    mean_stress_pa: Vec<f64>,
    /// Per case: normal local bending per κ₁ and per κ₂, transverse per κ₁ and per κ₂, Pa·m.
    local: Vec<[f64; 4]>,
}

impl PointStressModel {
    /// The model of the point at `phi_deg` from section axis 1 of layer `family`, for bending
    /// in the plane at `plane_deg` from axis 1.
    pub fn new(family: &LayerStressFamily, phi_deg: f64, plane_deg: f64) -> Self {
        let psi_star = fold_deg(phi_deg - plane_deg);
        // The backbone of each case, the ψ rows found once.
        let rows = PsiRows::at(&family.psi_deg, psi_star);
        let backbones = family.cases.iter().map(|c| rows.backbone(c)).collect();
        let local = family
            .cases
            .iter()
            .map(|c| {
                let n = &c.normal_bending_stress_per_curvature_pa_m;
                let t = &c.transverse_bending_stress_per_curvature_pa_m;
                [
                    family.column_at(n, phi_deg),
                    family.column_at(n, phi_deg - 90.0),
                    family.column_at(t, phi_deg),
                    family.column_at(t, phi_deg - 90.0),
                ]
            })
            .collect();
        let phi = phi_deg.to_radians();
        PointStressModel {
            phi_deg,
            psi_from_plane_deg: psi_star,
            cos_phi: phi.cos(),
            sin_phi: phi.sin(),
            tensions_n: family.tensions_n.clone(),
            backbones,
            mean_stress_pa: family.cases.iter().map(|c| c.mean_stress_pa).collect(),
            local,
        }
    }

    /// Number of tabulated tension cases.
    pub fn cases(&self) -> usize {
        self.backbones.len()
    }

    /// A virgin Masing memory for this point.
    pub fn virgin_path(&self) -> MasingPath {
        MasingPath::new(self.backbones.len())
    }

    /// The driving curvature κ_φ = κ₁·cos φ + κ₂·sin φ, 1/m.
    #[inline]
    pub fn driving_curvature(&self, curvature: [f64; 2]) -> f64 {
        curvature[0] * self.cos_phi + curvature[1] * self.sin_phi
    }

    /// Where `tension_n` falls among this point's tabulated tensions (the same for every
    /// point of a layer: locate once per time step and pass it to [`Self::step_in_bracket`]).
    #[inline]
    pub fn bracket(&self, tension_n: f64) -> TensionBracket {
        TensionBracket::locate(&self.tensions_n, tension_n)
    }

    /// Advance the point's path to the state (T, κ₁, κ₂) and return the stress at its four
    /// corners, Pa, in the order (s_n, s_t) = (+,+), (+,−), (−,+), (−,−).
    #[inline]
    pub fn step(&self, path: &mut MasingPath, tension_n: f64, curvature: [f64; 2]) -> [f64; 4] {
        self.step_in_bracket(path, &self.bracket(tension_n), curvature)
    }

    /// [`Self::step`] with the tension already located ([`Self::bracket`]).
    #[inline(always)]
    pub fn step_in_bracket(
        &self,
        path: &mut MasingPath,
        t: &TensionBracket,
        curvature: [f64; 2],
    ) -> [f64; 4] {
        let friction = self.friction(path, t, curvature);
        self.corners(t, curvature, friction)
    }

    /// Advance the point's Masing path and return its friction stress, Pa.
    #[inline(always)]
    pub fn friction(&self, path: &mut MasingPath, t: &TensionBracket, curvature: [f64; 2]) -> f64 {
        path.advance(&self.backbones, self.driving_curvature(curvature), t)
    }

    /// [`Self::friction`] of up to [`LANES`] points over a block of steps, their Masing paths
    /// advanced in lock-step ([`advance_lanes`]): `points[l]` (`None`: an idle lane) with its
    /// path the next of `paths` (one per point, in order), at the brackets `ts`, whose runs of
    /// one bracket are `runs`, and curvatures `k1`, `k2`; point l's friction stresses into
    /// `out[l]`, bit for bit those of [`Self::friction`] step by step. `driving` is scratch
    /// space, lane by lane: the driving curvatures ([`Self::driving_curvature`]; 0 in an
    /// idle lane), then the friction stresses.
    #[inline(always)]
    pub(crate) fn friction_lanes(
        points: [Option<&PointStressModel>; LANES],
        paths: &mut [MasingPath],
        (ts, runs): (&[TensionBracket], &[BracketRun]),
        (k1, k2): (&[f64], &[f64]),
        driving: &mut Vec<[f64; LANES]>,
        out: &mut [Vec<f64>; LANES],
    ) {
        let (cos_phi, sin_phi) = (
            points.map(|m| m.map_or(0.0, |m| m.cos_phi)),
            points.map(|m| m.map_or(0.0, |m| m.sin_phi)),
        );
        driving.clear();
        driving.extend(k1.iter().zip(k2).map(|(&a1, &a2)| {
            let mut x = [0.0; LANES];
            for l in 0..LANES {
                // driving_curvature's expression, lane by lane.
                x[l] = a1 * cos_phi[l] + a2 * sin_phi[l];
            }
            x
        }));
        let mut paths = paths.iter_mut();
        let mut lanes = points.map(|m| {
            m.and_then(|m| {
                paths.next().map(|path| Lane {
                    path,
                    backbones: &m.backbones,
                })
            })
        });
        advance_lanes(&mut lanes, driving, ts, runs);
        for (l, out) in out
            .iter_mut()
            .enumerate()
            .filter(|(l, _)| points[*l].is_some())
        {
            out.clear();
            out.extend(driving.iter().map(|s| s[l]));
        }
    }

    /// The four corner stresses from the friction stress: + mean stress ± local bending.
    #[inline(always)]
    pub fn corners(&self, t: &TensionBracket, curvature: [f64; 2], friction: f64) -> [f64; 4] {
        let (ln, lt) = self.local_bending(t, curvature);
        corner_stresses(self.mean_stress(t) + friction, ln, lt)
    }

    /// The mean (tension and pressure) stress at the tension bracket `t`, Pa (the same for
    /// every point of a layer).
    #[inline(always)]
    pub fn mean_stress(&self, t: &TensionBracket) -> f64 {
        t.mix(self.mean_stress_pa[t.lo], self.mean_stress_pa[t.hi])
    }

    /// The mean stresses of the layer's cases `lo` and `hi`, Pa (what [`Self::mean_stress`]
    /// mixes at a bracket of those cases).
    #[inline(always)]
    pub(crate) fn case_mean_stresses(&self, lo: usize, hi: usize) -> (f64, f64) {
        (self.mean_stress_pa[lo], self.mean_stress_pa[hi])
    }

    /// The local bending stresses (normal, transverse) of the wire at the point for the
    /// curvature vector, Pa: n(φ)·κ₁ + n(φ − 90°)·κ₂ and t(φ)·κ₁ + t(φ − 90°)·κ₂.
    #[inline(always)]
    pub fn local_bending(&self, t: &TensionBracket, curvature: [f64; 2]) -> (f64, f64) {
        let (a, b) = (&self.local[t.lo], &self.local[t.hi]);
        let ln = t.mix(a[0], b[0]) * curvature[0] + t.mix(a[1], b[1]) * curvature[1];
        let lt = t.mix(a[2], b[2]) * curvature[0] + t.mix(a[3], b[3]) * curvature[1];
        (ln, lt)
    }

    /// The local bending coefficients of tabulated case `case`: normal per κ₁ and per κ₂,
    /// transverse per κ₁ and per κ₂, Pa·m (what [`Self::local_bending`] mixes in tension).
    #[inline(always)]
    pub(crate) fn local_per_curvature(&self, case: usize) -> [f64; 4] {
        self.local[case]
    }

    /// Whether `other` is this point's mirror image through the pipe axis (φ + 180°) with the
    /// same backbones (to 1e-12 relative; true when the table is antisymmetric,
    /// σ_{180°−ψ} = −σ_ψ, as a pipe symmetric about its neutral plane gives). Its driving
    /// curvature is then −κ_φ, and since Masing's rules are odd its friction stress is the
    /// negative of this point's: one path serves both.
    pub fn is_mirror_of(&self, other: &PointStressModel) -> bool {
        (self.cos_phi + other.cos_phi).abs() <= 1e-12
            && (self.sin_phi + other.sin_phi).abs() <= 1e-12
            && self.tensions_n == other.tensions_n
            && self.backbones.len() == other.backbones.len()
            && self
                .backbones
                .iter()
                .zip(&other.backbones)
                .all(|(a, b)| a.approx_eq(b, 1e-12))
    }

    /// The whole corner-stress history of this point (fresh virgin path), Pa.
    pub fn history(&self, tension_n: &[f64], curvature: &[[f64; 2]]) -> Vec<[f64; 4]> {
        let mut path = self.virgin_path();
        tension_n
            .iter()
            .zip(curvature)
            .map(|(&t, &k)| self.step(&mut path, t, k))
            .collect()
    }
}

#[cfg(test)]
#[path = "wire_stress_tests.rs"]
mod tests;
