//! A closed-form wire-stress table for tests, benchmarks and examples (not a substitute for
//! the table `section-tool` computes from the layers).
//!
//! Each tensile armour layer follows the textbook stick/slip picture (e.g. Féret & Bournazel
//! 1987; Kraincanic & Kebadze 2001): in stick the bending-induced axial stress is
//! σ = E·cos²α·R·κ·cos ψ; friction limits it to σ_f(ψ) = σ_f0·(1 − 2ψ/π) for ψ ≤ 90°
//! (antisymmetric beyond), so each ψ slips at κ_s(ψ) = σ_f(ψ)/(E·cos²α·R·|cos ψ|): first at
//! the neutral axis (κ_cr = 2σ_f0/(π·E·cos²α·R)), last at ψ = 0 (κ_full = σ_f0/(E·cos²α·R)).
//! σ_f0 grows linearly with the effective tension (contact pressure). The curvature grid
//! holds every row's slip curvature, so each row is exactly its elastic–perfectly-plastic
//! curve. Local bending: n(ψ) = ½E·t·cos ψ·cos²α and t(ψ) = ½E·w·cos ψ·sin α·cos α per unit
//! pipe curvature (illustrative magnitudes).

use riser_shared::wire_stress_table::{
    ArmourKind, LayerStress, WireLayer, WireStressCase, WireStressTable, FORMAT,
};

/// Parameters of one synthetic tensile armour layer.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntheticLayer {
    pub name: String,
    pub lay_angle_deg: f64,
    pub mean_radius_m: f64,
    pub wire_width_m: f64,
    pub wire_thickness_m: f64,
    pub young_modulus_pa: f64,
    /// Full-slip friction stress at ψ = 0 with no tension, Pa.
    pub friction_stress_at_zero_tension_pa: f64,
    /// Increase of that friction stress per newton of effective tension, Pa/N.
    pub friction_stress_per_tension_pa_per_n: f64,
    /// Axisymmetric wire stress per newton of effective tension, Pa/N.
    pub mean_stress_per_tension_pa_per_n: f64,
}

impl SyntheticLayer {
    /// A 7-inch-riser-like tensile armour layer (E = 207 GPa, 12 × 5 mm wires).
    pub fn tensile(name: &str, lay_angle_deg: f64, mean_radius_m: f64) -> Self {
        SyntheticLayer {
            name: name.to_string(),
            lay_angle_deg,
            mean_radius_m,
            wire_width_m: 0.012,
            wire_thickness_m: 0.005,
            young_modulus_pa: 207.0e9,
            friction_stress_at_zero_tension_pa: 20.0e6,
            friction_stress_per_tension_pa_per_n: 40.0,
            mean_stress_per_tension_pa_per_n: 150.0,
        }
    }

    /// Stick stress per unit curvature at ψ = 0, E·cos²α·R, Pa·m.
    pub fn stick_slope_pa_m(&self) -> f64 {
        let c = self.lay_angle_deg.to_radians().cos();
        self.young_modulus_pa * c * c * self.mean_radius_m
    }

    /// Full-slip friction stress at ψ = 0 at effective tension `tension_n`, Pa.
    pub fn friction_limit_pa(&self, tension_n: f64) -> f64 {
        self.friction_stress_at_zero_tension_pa
            + self.friction_stress_per_tension_pa_per_n * tension_n.max(0.0)
    }

    /// Friction stress limit at ψ (degrees, 0–180), signed: σ_f0·(1 − 2ψ/π) … −σ_f0 at 180°.
    pub fn friction_limit_at(&self, tension_n: f64, psi_deg: f64) -> f64 {
        self.friction_limit_pa(tension_n) * (1.0 - psi_deg / 90.0)
    }

    /// The backbone σ_ψ(κ), κ ≥ 0, exactly: min(stick, friction) in magnitude.
    pub fn backbone_at(&self, tension_n: f64, psi_deg: f64, kappa: f64) -> f64 {
        let stick = self.stick_slope_pa_m() * kappa * psi_deg.to_radians().cos();
        let lim = self.friction_limit_at(tension_n, psi_deg);
        if stick.abs() <= lim.abs() {
            stick
        } else {
            lim
        }
    }

    fn case(&self, tension_n: f64, psi: &[f64]) -> LayerStress {
        let s = self.stick_slope_pa_m();
        let full = self.friction_limit_pa(tension_n) / s;
        let mut grid: Vec<f64> = psi
            .iter()
            .filter_map(|&p| {
                let c = p.to_radians().cos().abs();
                let lim = self.friction_limit_at(tension_n, p).abs();
                (c > 1e-12 && lim > 0.0).then(|| lim / (s * c))
            })
            .collect();
        grid.extend([0.0, 2.0 * full, 4.0 * full]);
        grid.sort_by(f64::total_cmp);
        grid.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs().max(1e-30));
        let (ca, sa) = {
            let a = self.lay_angle_deg.to_radians();
            (a.cos(), a.sin())
        };
        LayerStress {
            layer: self.name.clone(),
            mean_stress_pa: self.mean_stress_per_tension_pa_per_n * tension_n,
            critical_curvature_per_m: 2.0 * self.friction_limit_pa(tension_n)
                / (std::f64::consts::PI * s),
            stick_stress_per_curvature_pa_m: s,
            friction_stress_limit_pa: self.friction_limit_pa(tension_n),
            bending_stress_pa: psi
                .iter()
                .map(|&p| {
                    grid.iter()
                        .map(|&k| self.backbone_at(tension_n, p, k))
                        .collect()
                })
                .collect(),
            curvature_per_m: grid,
            normal_bending_stress_per_curvature_pa_m: psi
                .iter()
                .map(|p| {
                    0.5 * self.young_modulus_pa
                        * self.wire_thickness_m
                        * p.to_radians().cos()
                        * ca
                        * ca
                })
                .collect(),
            transverse_bending_stress_per_curvature_pa_m: psi
                .iter()
                .map(|p| {
                    0.5 * self.young_modulus_pa * self.wire_width_m * p.to_radians().cos() * sa * ca
                })
                .collect(),
        }
    }
}

/// A table with `layers` at the given effective tensions (zero pressures) and a ψ grid of
/// `psi_points` equal steps from 0 to 180°.
pub fn table(layers: &[SyntheticLayer], tensions_n: &[f64], psi_points: usize) -> WireStressTable {
    let n = psi_points.max(2);
    let psi: Vec<f64> = (0..n).map(|i| 180.0 * i as f64 / (n - 1) as f64).collect();
    WireStressTable {
        format: FORMAT.to_string(),
        pipe: "synthetic".to_string(),
        generated_by: "riser-fatigue synthetic table".to_string(),
        kinematics: "illustrative".to_string(),
        notes: Some("closed-form stick/slip, for tests and benchmarks".to_string()),
        layers: layers
            .iter()
            .map(|l| WireLayer {
                name: l.name.clone(),
                kind: ArmourKind::TensileArmour,
                lay_angle_deg: l.lay_angle_deg,
                mean_radius_m: l.mean_radius_m,
                wire_width_m: l.wire_width_m,
                wire_thickness_m: l.wire_thickness_m,
                young_modulus_pa: l.young_modulus_pa,
                yield_stress_pa: Some(1.2e9),
            })
            .collect(),
        cases: tensions_n
            .iter()
            .map(|&t| WireStressCase {
                effective_tension_n: t,
                internal_pressure_pa: 0.0,
                external_pressure_pa: 0.0,
                layers: layers.iter().map(|l| l.case(t, &psi)).collect(),
            })
            .collect(),
        psi_deg: psi,
    }
}

/// Two tensile armour layers (±35°, R = 0.10 and 0.106 m), cases at 0, 0.5 and 1 MN.
pub fn two_layer_table() -> WireStressTable {
    table(
        &[
            SyntheticLayer::tensile("inner_tensile", 35.0, 0.100),
            SyntheticLayer::tensile("outer_tensile", -35.0, 0.106),
        ],
        &[0.0, 0.5e6, 1.0e6],
        19,
    )
}

/// A fixed 64-bit linear congruential generator (Knuth's MMIX constants) for reproducible
/// synthetic histories in the benchmark and the tests: the state is the seed.
#[derive(Debug, Clone, Copy)]
pub struct Lcg(pub u64);

impl Lcg {
    /// The next state's top 53 bits as a uniform number in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A record of `steps` steps (dt = 0.1 s) at `nodes` nodes 1 m apart, like the tension and
/// curvature of an irregular sea: 30 cosines (periods 6–16 s) with phases fixed
/// by a small LCG, amplitude varying along the line, tension 0.3–0.7 MN, curvature mostly in
/// plane 1 with an out-of-plane part.
pub fn irregular_record(steps: usize, nodes: usize) -> crate::record::FatigueRecord {
    let mut lcg = Lcg(42);
    let mut rnd = || lcg.uniform();
    let comps: Vec<(f64, f64, f64)> = (0..30)
        .map(|_| {
            (
                2.0 * std::f64::consts::PI / (6.0 + 10.0 * rnd()),
                2.0 * std::f64::consts::PI * rnd(),
                rnd(),
            )
        })
        .collect();
    let arc: Vec<f64> = (0..nodes).map(|i| i as f64).collect();
    let mut rec = crate::record::FatigueRecord::new(arc);
    let (mut t, mut k1, mut k2) = (vec![0.0; nodes], vec![0.0; nodes], vec![0.0; nodes]);
    for s in 0..steps {
        let time = 0.1 * s as f64;
        let base: f64 = comps
            .iter()
            .map(|(w, p, _)| (w * time + p).cos())
            .sum::<f64>()
            / 30f64.sqrt();
        let side: f64 = comps
            .iter()
            .map(|(w, p, q)| q * (w * time + 2.0 * p).sin())
            .sum::<f64>()
            / 30f64.sqrt();
        for i in 0..nodes {
            let shape = 1.0 + 2.0 * (-((i as f64 - 20.0) / 10.0).powi(2)).exp();
            t[i] = 0.5e6 + 0.1e6 * base;
            k1[i] = 0.001 + 0.0015 * shape * base;
            k2[i] = 0.0005 * shape * side;
        }
        rec.push_step(time, &t, &k1, &k2);
    }
    rec
}

/// The fatigue analysis of the bench and the example on [`two_layer_table`]: both tensile
/// layers, DNV-RP-C203 D in seawater with cathodic protection, Goodman (UTS 1.4 GPa), no SCF,
/// 16 points, 25 years with a safety factor of 10, one irregular case all year.
pub fn two_layer_analysis(
    table: &WireStressTable,
) -> Result<crate::input::FatigueAnalysis, crate::wire_stress::WireStressError> {
    use crate::dnv_c203::{DnvCurve, DnvEnvironment};
    use crate::input::{CaseSpec, FatigueAnalysis, LayerAnalysis};
    use crate::miner::{DamageRule, Occurrence};
    use crate::sn_curve::{MeanStressCorrection, SnCurve};
    use crate::wire_stress::LayerStressFamily;
    let layers = ["inner_tensile", "outer_tensile"]
        .iter()
        .map(|name| {
            Ok(LayerAnalysis {
                family: LayerStressFamily::from_table(table, name, 0.0, 0.0)?,
                rule: DamageRule {
                    curve: SnCurve::dnv(
                        DnvCurve::D,
                        DnvEnvironment::SeawaterCathodicProtection,
                        None,
                    ),
                    mean_stress_correction: MeanStressCorrection::Goodman,
                    ultimate_tensile_strength_pa: 1.4e9,
                    stress_concentration_factor: 1.0,
                },
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(FatigueAnalysis {
        table_path: std::path::PathBuf::from("synthetic"),
        arc_length_ranges_m: None,
        points_around_circumference: 16,
        layers,
        design_life_years: 25.0,
        safety_factor: 10.0,
        cases: vec![CaseSpec {
            name: "irregular".into(),
            model: std::path::PathBuf::from("-"),
            occurrence: Occurrence::HoursPerYear(8766.0),
            run_dir: None,
        }],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synthetic_table_passes_the_format_rules() {
        let t = two_layer_table();
        let mut v = riser_shared::input::Violations::new();
        t.validate_into(&mut v);
        assert!(v.is_empty(), "{:?}", v.as_slice());
    }
}
