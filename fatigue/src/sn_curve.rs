//! S–N curves N(Δσ) (cycles to failure at a stress range), one- or two-slope, with an optional
//! endurance limit, a thickness correction and the mean-stress correction of a cycle.
//!
//! A segment is the Basquin line log10 N = log10 a − m·log10 Δσ. Tabulated curves (DNV, wire
//! manufacturers) give log10 a for Δσ in MPa; [`SnSegment`] keeps that convention (named
//! `log10_a_mpa`) and converts internally: Δσ is passed in Pa everywhere.
//!
//! Two-slope curves: the first segment holds for N ≤ `knee_cycles`, the second beyond, i.e.
//! for ranges below the knee range Δσ_k = (a₁/N_k)^{1/m₁} (DNV-RP-C203 §2.4.4). Each segment
//! is evaluated with its own tabulated log10 a, so a named curve reproduces its table exactly.
//!
//! Thickness correction (DNV-RP-C203 §2.4.3): log10 N = log10 a − m·log10(Δσ·(t/t_ref)^k),
//! applied only for t > t_ref (t_ref = 25 mm for welded details).

use crate::dnv_c203::{self, DnvCurve, DnvEnvironment};
use serde::{Deserialize, Serialize};

/// Pa per MPa.
const PA_PER_MPA: f64 = 1.0e6;

/// One Basquin segment log10 N = log10 a − m·log10 Δσ, with Δσ in MPa.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SnSegment {
    /// log10 of the intercept a, for the stress range in MPa (the tabulated convention).
    pub log10_a_mpa: f64,
    /// Inverse slope m (> 0).
    pub m: f64,
}

impl SnSegment {
    /// log10 N at a stress range `range_pa` (Pa).
    #[inline]
    fn log10_cycles(&self, range_pa: f64) -> f64 {
        self.log10_a_mpa - self.m * (range_pa / PA_PER_MPA).log10()
    }
}

/// Mean-stress correction of a cycle's range to the equivalent zero-mean range.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum MeanStressCorrection {
    /// Use the range as counted (the usual practice with S–N curves of welded details, whose
    /// tests already carry high mean stresses).
    #[default]
    None,
    /// Goodman: Δσ_eq = Δσ / (1 − σ_m/σ_u).
    Goodman,
    /// Gerber: Δσ_eq = Δσ / (1 − (σ_m/σ_u)²).
    Gerber,
}

impl MeanStressCorrection {
    /// The equivalent zero-mean range of a cycle of range `range_pa` about `mean_pa`, with the
    /// ultimate tensile strength `uts_pa`. Compressive means (σ_m ≤ 0) get no credit (the
    /// range is returned as is, conservative); a mean at or above σ_u gives +∞ (the wire fails
    /// statically). Goodman and Gerber lines: e.g. Dowling, *Mechanical Behavior of
    /// Materials*, 4th ed., §10.6, Eqs. 10.29–10.30 (written for amplitudes; ranges scale alike).
    #[inline(always)]
    pub fn equivalent_range(self, range_pa: f64, mean_pa: f64, uts_pa: f64) -> f64 {
        if self == MeanStressCorrection::None || mean_pa <= 0.0 {
            return range_pa;
        }
        let r = mean_pa / uts_pa;
        let denom = match self {
            MeanStressCorrection::Goodman => 1.0 - r,
            MeanStressCorrection::Gerber => 1.0 - r * r,
            MeanStressCorrection::None => 1.0,
        };
        if denom <= 0.0 {
            f64::INFINITY
        } else {
            range_pa / denom
        }
    }
}

/// A resolved S–N curve: Δσ (Pa) → cycles to failure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SnCurve {
    /// Name for reports, e.g. `DNV-RP-C203 (2016) D, seawater with CP`.
    pub name: String,
    /// First segment (N ≤ knee), and the second (N > knee) of a two-slope curve.
    segments: Vec<SnSegment>,
    /// Cycles at the knee of a two-slope curve.
    knee_cycles: Option<f64>,
    /// Ranges below this give no damage (after SCF, thickness and mean corrections), Pa.
    pub endurance_limit_pa: Option<f64>,
    /// Thickness factor (t/t_ref)^k ≥ 1 multiplying every range.
    pub thickness_factor: f64,
    /// Range at the knee, Pa (cached: Δσ_k = 10^((log10 a₁ − log10 N_k)/m₁) MPa).
    knee_range_pa: f64,
    /// What [`SnCurve::damage`] needs of each segment, in a fixed array indexed by the
    /// segment (a one-slope curve repeats its segment), so no length is tested per cycle.
    #[serde(skip)]
    power: [SegmentPower; 2],
}

/// A segment as [`SnCurve::damage`] evaluates it: count·Δσ^m·(1/a).
#[derive(Debug, Clone, Copy, PartialEq)]
struct SegmentPower {
    /// 1/a = 10^(−log10 a) (a for Δσ in MPa).
    inverse_a: f64,
    /// m as an integer exponent when it is one in 1–16 (Δσ^m by [`integer_power`], bit for
    /// bit `powi`), `None` for `powf`; cached so that m is not tested per cycle.
    integer_m: Option<i32>,
    m: f64,
}

/// [`SnCurve::power`] of the segments (one or two).
fn segment_powers(segments: &[SnSegment]) -> [SegmentPower; 2] {
    let power = |s: &SnSegment| SegmentPower {
        inverse_a: 10f64.powf(-s.log10_a_mpa),
        integer_m: (s.m.fract() == 0.0 && (1.0..=16.0).contains(&s.m)).then_some(s.m as i32),
        m: s.m,
    };
    let first = power(&segments[0]);
    [first, segments.get(1).map_or(first, power)]
}

/// x^m for an integer m in 1–16 by binary powering (x, x², x⁴, … multiplied in from the
/// lowest bit up): the operations, in order, of compiler-builtins' `__powidf2`, which
/// `f64::powi` calls for an exponent not known at compile time, so the value is bit for bit
/// that of `x.powi(m)` (`1.0·x` is exact), without the call.
///
/// The exponents of the DNV-RP-C203 curves (3, 4, 5) are written out, in that order of
/// operations: x·x², x²·x² (1·x⁴ is exact) and x·x⁴.
#[inline(always)]
fn integer_power(x: f64, m: i32) -> f64 {
    match m {
        3 => return x * (x * x),
        4 => {
            let x2 = x * x;
            return x2 * x2;
        }
        5 => {
            let x2 = x * x;
            return x * (x2 * x2);
        }
        _ => {}
    }
    let (mut x, mut m, mut r) = (x, m.unsigned_abs(), 1.0);
    loop {
        if m & 1 != 0 {
            r *= x;
        }
        m >>= 1;
        if m == 0 {
            break r;
        }
        x *= x;
    }
}

impl SnCurve {
    /// A one-slope curve.
    pub fn one_slope(name: impl Into<String>, segment: SnSegment) -> Self {
        SnCurve {
            name: name.into(),
            power: segment_powers(&[segment]),
            segments: vec![segment],
            knee_cycles: None,
            endurance_limit_pa: None,
            thickness_factor: 1.0,
            knee_range_pa: 0.0,
        }
    }

    /// A two-slope curve: `first` for N ≤ `knee_cycles`, `second` beyond.
    pub fn two_slope(
        name: impl Into<String>,
        first: SnSegment,
        second: SnSegment,
        knee_cycles: f64,
    ) -> Self {
        let knee_range_pa =
            PA_PER_MPA * 10f64.powf((first.log10_a_mpa - knee_cycles.log10()) / first.m);
        SnCurve {
            name: name.into(),
            power: segment_powers(&[first, second]),
            segments: vec![first, second],
            knee_cycles: Some(knee_cycles),
            endurance_limit_pa: None,
            thickness_factor: 1.0,
            knee_range_pa,
        }
    }

    /// A named DNV-RP-C203 (2016) curve ([`dnv_c203`]), with the thickness correction for a
    /// wire (or plate) of thickness `thickness_m` when given.
    pub fn dnv(curve: DnvCurve, environment: DnvEnvironment, thickness_m: Option<f64>) -> Self {
        let row = dnv_c203::row(curve);
        let name = format!(
            "DNV-RP-C203 (2016) {}, {}",
            curve.name(),
            environment.describe()
        );
        let mut c = match environment {
            DnvEnvironment::Air => SnCurve::two_slope(
                name,
                SnSegment {
                    log10_a_mpa: row.air_log10_a1,
                    m: row.m1,
                },
                SnSegment {
                    log10_a_mpa: row.log10_a2,
                    m: dnv_c203::M2,
                },
                dnv_c203::KNEE_AIR,
            ),
            DnvEnvironment::SeawaterCathodicProtection => SnCurve::two_slope(
                name,
                SnSegment {
                    log10_a_mpa: row.cp_log10_a1,
                    m: row.m1,
                },
                SnSegment {
                    log10_a_mpa: row.log10_a2,
                    m: dnv_c203::M2,
                },
                dnv_c203::KNEE_SEAWATER_CP,
            ),
            DnvEnvironment::FreeCorrosion => SnCurve::one_slope(
                name,
                SnSegment {
                    log10_a_mpa: row.free_corrosion_log10_a,
                    m: dnv_c203::M_FREE_CORROSION,
                },
            ),
        };
        if let Some(t) = thickness_m {
            c.thickness_factor = dnv_c203::thickness_factor(t, row.thickness_exponent);
        }
        c
    }

    /// With an endurance limit (ranges below it do no damage).
    pub fn with_endurance_limit(mut self, limit_pa: Option<f64>) -> Self {
        self.endurance_limit_pa = limit_pa;
        self
    }

    /// The segments: the first for N ≤ knee, the second (two-slope curves) beyond.
    pub fn segments(&self) -> &[SnSegment] {
        &self.segments
    }

    /// Cycles at the knee of a two-slope curve.
    pub fn knee_cycles(&self) -> Option<f64> {
        self.knee_cycles
    }

    /// The segment that applies to the (thickness-corrected) range `s_pa` > 0: the second
    /// below the knee range (a one-slope curve's knee range is 0, so always the first).
    #[inline]
    fn segment_index(&self, s_pa: f64) -> usize {
        usize::from(s_pa < self.knee_range_pa)
    }

    /// Cycles to failure at the (already SCF- and mean-corrected) stress range `range_pa`:
    /// +∞ for a zero range or below the endurance limit, 0 for an infinite range.
    pub fn cycles_to_failure(&self, range_pa: f64) -> f64 {
        let s = range_pa * self.thickness_factor;
        if s <= 0.0 || self.endurance_limit_pa.is_some_and(|l| s < l) {
            return f64::INFINITY;
        }
        if !s.is_finite() {
            return 0.0;
        }
        10f64.powf(self.segments[self.segment_index(s)].log10_cycles(s))
    }

    /// Miner damage of `count` cycles of range `range_pa`: count/N(Δσ) = count·Δσ^m/a (Δσ in
    /// MPa), with an integer power for integer m (the usual 3, 4, 5): the same value as
    /// count/[`Self::cycles_to_failure`] to round-off, several times faster.
    #[inline(always)]
    pub fn damage(&self, range_pa: f64, count: f64) -> f64 {
        let s = range_pa * self.thickness_factor;
        if s <= 0.0 || self.endurance_limit_pa.is_some_and(|l| s < l) {
            return 0.0;
        }
        if !s.is_finite() {
            return f64::INFINITY;
        }
        let segment = &self.power[self.segment_index(s)];
        let s_mpa = s / PA_PER_MPA;
        let power = match segment.integer_m {
            Some(m) => integer_power(s_mpa, m),
            None => s_mpa.powf(segment.m),
        };
        count * power * segment.inverse_a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_amplitude_damage_one_slope_is_n_over_capital_n() {
        // N = a·Δσ^-m, log10 a = 12.0 (MPa), m = 3: at 100 MPa, N = 1e12/1e6 = 1e6 exactly in
        // exact arithmetic. 2.5e5 cycles → D = 0.25. Tolerance 1e-12 relative (powf round-off).
        let c = SnCurve::one_slope(
            "x",
            SnSegment {
                log10_a_mpa: 12.0,
                m: 3.0,
            },
        );
        let n = c.cycles_to_failure(100.0e6);
        assert!((n - 1.0e6).abs() <= 1e-12 * 1.0e6, "{n}");
        let d = c.damage(100.0e6, 2.5e5);
        assert!((d - 0.25).abs() <= 1e-12, "{d}");
        // A non-integer m takes the powf path.
        let c = SnCurve::one_slope(
            "y",
            SnSegment {
                log10_a_mpa: 12.0,
                m: 3.5,
            },
        );
        let want = 7.0 / 10f64.powf(12.0 - 3.5 * 2.0);
        assert!((c.damage(100.0e6, 7.0) - want).abs() <= 1e-12 * want);
    }

    #[test]
    fn constant_amplitude_damage_two_slope_on_both_sides_of_the_knee() {
        // DNV-RP-C203 (2016) Table 2-1 curve D in air: log a1 = 12.164, m1 = 3 for N ≤ 1e7;
        // log a2 = 15.606, m2 = 5 beyond; knee range 52.63 MPa (the table's fatigue limit).
        let c = SnCurve::dnv(DnvCurve::D, DnvEnvironment::Air, None);
        // Above the knee, 100 MPa: N = 10^(12.164 − 3·2) = 10^6.164.
        let want_hi = 10f64.powf(6.164);
        let n_hi = c.cycles_to_failure(100.0e6);
        assert!((n_hi - want_hi).abs() <= 1e-12 * want_hi);
        // Below, 40 MPa: N = 10^(15.606 − 5·log10 40).
        let want_lo = 10f64.powf(15.606 - 5.0 * 40f64.log10());
        let n_lo = c.cycles_to_failure(40.0e6);
        assert!((n_lo - want_lo).abs() <= 1e-12 * want_lo);
        assert!((c.damage(40.0e6, 1.0e5) - 1.0e5 / want_lo).abs() <= 1e-12 * 1.0e5 / want_lo);
        // The knee range is the tabulated fatigue limit at 1e7 cycles, 52.63 MPa; log a1 is
        // rounded to 0.001 in the table, i.e. ±0.04 % in stress: tolerance 0.05 %.
        assert!(
            (c.knee_range_pa / 52.63e6 - 1.0).abs() < 5e-4,
            "{}",
            c.knee_range_pa
        );
    }

    #[test]
    fn thickness_and_endurance_limit() {
        // D curve k = 0.20, t_ref = 25 mm: t = 50 mm multiplies ranges by 2^0.2.
        let c = SnCurve::dnv(DnvCurve::D, DnvEnvironment::FreeCorrosion, Some(0.050));
        assert!((c.thickness_factor - 2f64.powf(0.2)).abs() < 1e-15);
        let want = 10f64.powf(11.687 - 3.0 * (100.0 * 2f64.powf(0.2)).log10());
        assert!((c.cycles_to_failure(100.0e6) - want).abs() <= 1e-12 * want);
        // Thinner than t_ref: no correction.
        let thin = SnCurve::dnv(DnvCurve::D, DnvEnvironment::Air, Some(0.006));
        assert_eq!(thin.thickness_factor, 1.0);
        let e = thin.with_endurance_limit(Some(30.0e6));
        assert_eq!(e.damage(29.0e6, 1.0e9), 0.0);
        assert!(e.damage(31.0e6, 1.0e9) > 0.0);
    }

    /// The inlined integer power is `powi` bit for bit (`powi` with an exponent unknown at
    /// compile time, as in [`SnCurve::damage`]) for every cached exponent, on ranges from
    /// 1e-3 to 1e4 MPa and a few exact values.
    #[test]
    fn integer_power_is_powi_bit_for_bit() {
        let mut lcg = crate::synthetic::Lcg(5);
        for m in 1..=16 {
            for i in 0..2000 {
                let x = 10f64.powf(7.0 * lcg.uniform() - 3.0);
                let x = if i < 3 { [0.0, 1.0, 2.0][i] } else { x };
                let want = x.powi(std::hint::black_box(m));
                assert_eq!(integer_power(x, m).to_bits(), want.to_bits(), "{x}^{m}");
            }
        }
    }

    #[test]
    fn goodman_and_gerber_by_hand() {
        // σu = 1000 MPa, mean 250 MPa, range 100 MPa: Goodman 100/0.75, Gerber 100/0.9375.
        let (r, m, u) = (100.0e6, 250.0e6, 1000.0e6);
        let g = MeanStressCorrection::Goodman.equivalent_range(r, m, u);
        assert!((g - 100.0e6 / 0.75).abs() < 1e-6);
        let ge = MeanStressCorrection::Gerber.equivalent_range(r, m, u);
        assert!((ge - 100.0e6 / 0.9375).abs() < 1e-6);
        assert_eq!(MeanStressCorrection::None.equivalent_range(r, m, u), r);
        assert_eq!(MeanStressCorrection::Goodman.equivalent_range(r, -m, u), r);
        assert_eq!(
            MeanStressCorrection::Goodman.equivalent_range(r, u, u),
            f64::INFINITY
        );
    }
}
