//! Palmgren–Miner damage: the sum of n_i/N_i over the counted cycles of a history, weighted
//! by the occurrence of each history to an annual damage, and the fatigue life.

use crate::rainflow::Cycle;
use crate::sn_curve::{MeanStressCorrection, SnCurve};
use serde::{Deserialize, Serialize};

/// Seconds in a (Julian) year, 365.25 days.
pub const SECONDS_PER_YEAR: f64 = 365.25 * 86_400.0;

/// How to turn a counted history into damage: the S–N curve and the corrections applied to
/// each cycle before it.
#[derive(Debug, Clone, PartialEq)]
pub struct DamageRule {
    pub curve: SnCurve,
    pub mean_stress_correction: MeanStressCorrection,
    /// Ultimate tensile strength of the wire, Pa (for Goodman/Gerber; ignored with none).
    pub ultimate_tensile_strength_pa: f64,
    /// Stress concentration factor multiplying each cycle's range (not its mean).
    pub stress_concentration_factor: f64,
}

impl DamageRule {
    /// The range that enters the S–N curve for a cycle: SCF·Δσ, then corrected for the
    /// cycle's (nominal) mean.
    #[inline(always)]
    pub fn effective_range(&self, cycle: &Cycle) -> f64 {
        self.mean_stress_correction.equivalent_range(
            self.stress_concentration_factor * cycle.range,
            cycle.mean,
            self.ultimate_tensile_strength_pa,
        )
    }

    /// Damage of one counted cycle (or half cycle).
    #[inline(always)]
    pub fn cycle_damage(&self, cycle: &Cycle) -> f64 {
        self.curve.damage(self.effective_range(cycle), cycle.count)
    }

    /// Miner sum Σ n_i/N_i over `cycles`.
    pub fn damage(&self, cycles: &[Cycle]) -> f64 {
        cycles.iter().map(|c| self.cycle_damage(c)).sum()
    }
}

/// How often a simulated history occurs in the pipe's service.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Occurrence {
    /// Hours per year in this sea state.
    HoursPerYear(f64),
    /// Probability (fraction of the year, 0–1) of this sea state.
    Probability(f64),
}

impl Occurrence {
    /// The seconds per year the case represents.
    pub fn seconds_per_year(self) -> f64 {
        match self {
            Occurrence::HoursPerYear(h) => h * 3600.0,
            Occurrence::Probability(p) => p * SECONDS_PER_YEAR,
        }
    }

    /// Annual damage from the damage `history_damage` of a simulated record of
    /// `duration_s` seconds: D·(seconds per year)/duration.
    pub fn annual_damage(self, history_damage: f64, duration_s: f64) -> f64 {
        history_damage * self.seconds_per_year() / duration_s
    }
}

/// Fatigue life in years from the annual damage: 1/D_year (+∞ for no damage).
pub fn life_years(damage_per_year: f64) -> f64 {
    if damage_per_year > 0.0 {
        1.0 / damage_per_year
    } else {
        f64::INFINITY
    }
}

/// Design check: the damage over the design life times the safety (design fatigue) factor,
/// D_year·T_design·DFF; ≤ 1 passes (e.g. API RP 17B / DNV-OS-F201 practice).
pub fn utilisation(damage_per_year: f64, design_life_years: f64, safety_factor: f64) -> f64 {
    damage_per_year * design_life_years * safety_factor
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rainflow::Rainflow;
    use crate::sn_curve::SnSegment;
    use rand::{Rng, SeedableRng};

    fn one_slope(log_a: f64, m: f64) -> DamageRule {
        DamageRule {
            curve: SnCurve::one_slope(
                "t",
                SnSegment {
                    log10_a_mpa: log_a,
                    m,
                },
            ),
            mean_stress_correction: MeanStressCorrection::None,
            ultimate_tensile_strength_pa: 1.0e9,
            stress_concentration_factor: 1.0,
        }
    }

    /// Γ(x) for x > 0 by the Lanczos approximation (g = 7, n = 9; Numerical Recipes 3rd ed.
    /// §6.1), relative error < 1e-13.
    fn gamma(x: f64) -> f64 {
        const G: [f64; 9] = [
            0.999_999_999_999_809_9,
            676.520_368_121_885_1,
            -1_259.139_216_722_402_8,
            771.323_428_777_653_1,
            -176.615_029_162_140_6,
            12.507_343_278_686_905,
            -0.138_571_095_265_720_12,
            9.984_369_578_019_572e-6,
            1.505_632_735_149_311_6e-7,
        ];
        let x = x - 1.0;
        let mut a = G[0];
        let t = x + 7.5;
        for (i, g) in G.iter().enumerate().skip(1) {
            a += g / (x + i as f64);
        }
        (2.0 * std::f64::consts::PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
    }

    #[test]
    fn gamma_matches_known_values() {
        assert!((gamma(5.0) - 24.0).abs() < 1e-10);
        assert!((gamma(2.5) - 1.329_340_388_179_137).abs() < 1e-12);
    }

    #[test]
    fn constant_amplitude_history_damage_and_annual_weighting() {
        // 1000 full cycles of 50 MPa about 0: D = 1000/N, N = 10^(12 − 3·log10 50).
        let rule = one_slope(12.0, 3.0);
        let mut rf = Rainflow::new();
        let mut cycles = Vec::new();
        for i in 0..=2000 {
            let x = if i % 2 == 0 { -25.0e6 } else { 25.0e6 };
            rf.push(x, |c| cycles.push(c));
        }
        rf.finish(|c| cycles.push(c));
        let n = 10f64.powf(12.0 - 3.0 * 50f64.log10());
        let d = rule.damage(&cycles);
        assert!((d - 1000.0 / n).abs() <= 1e-12 * d, "{d} vs {}", 1000.0 / n);
        // A 3-hour record occurring 876.6 h a year (probability 0.1): ×292.2 per year.
        let yearly = Occurrence::Probability(0.1).annual_damage(d, 3.0 * 3600.0);
        assert!((yearly - d * 0.1 * SECONDS_PER_YEAR / 10_800.0).abs() <= 1e-15 * yearly);
        let h = Occurrence::HoursPerYear(876.6).annual_damage(d, 3.0 * 3600.0);
        assert!((h - yearly).abs() <= 1e-12 * yearly);
        assert!((life_years(yearly) * yearly - 1.0).abs() < 1e-15);
        assert_eq!(utilisation(0.01, 20.0, 10.0), 2.0);
    }

    #[test]
    fn goodman_on_a_constant_mean_series_by_hand() {
        // 250, 150, 250, … MPa (mean 200, range 100), 2001 turning points: 1000 cycles (all
        // counted as halves, ASTM step 5, total 1000). σu = 1000 MPa: Goodman range
        // 100/(1 − 0.2) = 125 MPa; D = 1000/N(125) = 1000/10^(12 − 3·log10 125).
        let mut rule = one_slope(12.0, 3.0);
        rule.mean_stress_correction = MeanStressCorrection::Goodman;
        rule.ultimate_tensile_strength_pa = 1000.0e6;
        let h: Vec<f64> = (0..=2000)
            .map(|i| if i % 2 == 0 { 250.0e6 } else { 150.0e6 })
            .collect();
        let cycles = crate::rainflow::count_cycles(&h);
        assert_eq!(cycles.iter().map(|c| c.count).sum::<f64>(), 1000.0);
        let want = 1000.0 / 10f64.powf(12.0 - 3.0 * 125f64.log10());
        let d = rule.damage(&cycles);
        assert!((d - want).abs() <= 1e-12 * want, "{d} vs {want}");
        // Gerber: 100/(1 − 0.04) MPa.
        rule.mean_stress_correction = MeanStressCorrection::Gerber;
        let want = 1000.0 / 10f64.powf(12.0 - 3.0 * (100.0 / 0.96f64).log10());
        assert!((rule.damage(&cycles) - want).abs() <= 1e-12 * want);
    }

    /// A narrow-band Gaussian process as a sum of cosines with random phases and frequencies
    /// uniform in [f0(1 − b), f0(1 + b)], equal amplitudes A: σ² = K·A²/2, zero up-crossing
    /// rate ν0 = sqrt(Σ f_i²/K) (Rice). Its rainflow damage on a one-slope curve tends to the
    /// Rayleigh (narrow-band) closed form D = (ν0·T/a)·(2√2·σ)^m·Γ(1 + m/2) (e.g. DNV-RP-C203
    /// 2016 §D.3; Wirsching & Light 1980) as the band narrows and the record lengthens.
    #[test]
    fn narrow_band_gaussian_matches_rayleigh_closed_form() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20261216);
        let (f0, b, k) = (0.1, 0.08, 120usize);
        let amp = 10.0e6; // Pa
        let freqs: Vec<f64> = (0..k)
            .map(|_| f0 * (1.0 + b * (2.0 * rng.random::<f64>() - 1.0)))
            .collect();
        let phases: Vec<f64> = (0..k)
            .map(|_| 2.0 * std::f64::consts::PI * rng.random::<f64>())
            .collect();
        let (dt, duration) = (0.1, 400_000.0);
        let steps = (duration / dt) as usize;
        // Rotating phasors: exact sum of cosines without a cos() per term and step.
        let mut re: Vec<f64> = phases.iter().map(|p| p.cos()).collect();
        let mut im: Vec<f64> = phases.iter().map(|p| p.sin()).collect();
        let rot: Vec<(f64, f64)> = freqs
            .iter()
            .map(|f| {
                let w = 2.0 * std::f64::consts::PI * f * dt;
                (w.cos(), w.sin())
            })
            .collect();
        let (log_a, m) = (12.0, 3.0);
        let rule = one_slope(log_a, m);
        let mut rf = Rainflow::new();
        let mut damage = 0.0;
        for _ in 0..=steps {
            let x: f64 = amp * re.iter().sum::<f64>();
            rf.push(x, |c| damage += rule.cycle_damage(&c));
            for i in 0..k {
                let (c, s) = rot[i];
                let (r0, i0) = (re[i], im[i]);
                re[i] = r0 * c - i0 * s;
                im[i] = r0 * s + i0 * c;
            }
        }
        rf.finish(|c| damage += rule.cycle_damage(&c));
        let sigma_mpa = (k as f64 * 0.5).sqrt() * amp / 1.0e6;
        let nu0 = (freqs.iter().map(|f| f * f).sum::<f64>() / k as f64).sqrt();
        let a = 10f64.powf(log_a);
        let rayleigh =
            nu0 * duration / a * (2.0 * 2f64.sqrt() * sigma_mpa).powf(m) * gamma(1.0 + m / 2.0);
        let rel = damage / rayleigh - 1.0;
        eprintln!(
            "narrow band: rainflow D = {damage:.4e}, Rayleigh D = {rayleigh:.4e}, rel {rel:+.3}"
        );
        // Tolerance 5 %: statistical scatter of a 4e5 s record with ~6e3 independent envelope
        // samples (≈ 2.5 % for m = 3) plus the small bandwidth bias (rainflow ≤ Rayleigh).
        assert!(rel.abs() < 0.05, "relative difference {rel}");
    }
}
