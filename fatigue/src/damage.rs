//! The fatigue pipeline: for every assessed location (recorded node), layer and point around
//! the circumference, the wire stress history of each case ([`crate::wire_stress`]) at the
//! four corners of the wire, rainflow-counted ([`crate::rainflow`]) and summed by Miner
//! ([`crate::miner`]) to an annual damage weighted by the occurrence of each case.
//!
//! Per point, the reported damage is that of its **worst corner** (the corner with the largest
//! annual damage summed over the cases); the governing case is the case contributing most at
//! that corner; `max_range_pa` is the largest counted range (× SCF) at that corner over all
//! cases. Each location is independent, so the work is split over threads by location and
//! gathered in order: the result does not depend on the number of threads (bit-identical).

use crate::input::FatigueAnalysis;
use crate::miner::{life_years, utilisation, Occurrence};
use crate::point_cycles::{run_points, CornerTotals};
use crate::rainflow::Cycle;
use crate::record::FatigueRecord;
use crate::wire_stress::{dominant_bending_plane_deg, LayerStressFamily, PointStressModel};
use riser_shared::hysteresis::TensionBracket;
use serde::Serialize;

/// One dynamic case's recorded history.
#[derive(Debug, Clone, Copy)]
pub struct CaseHistory<'a> {
    pub name: &'a str,
    pub occurrence: Occurrence,
    pub record: &'a FatigueRecord,
}

/// Why the damage could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DamageError {
    #[error("no dynamic case to assess")]
    NoCases,
    #[error("case \"{case}\": its record has other nodes than case \"{first}\" (all cases must record the same nodes)")]
    NodesDiffer { case: String, first: String },
    #[error("case \"{0}\": the record has fewer than two time steps")]
    ShortRecord(String),
    #[error("no recorded node lies in the arc-length ranges of the analysis")]
    NoLocations,
    #[error("case \"{case}\": {channel} at node {node} (s = {arc_length_m} m), step {step} is not finite")]
    NonFinite {
        case: String,
        channel: &'static str,
        node: usize,
        arc_length_m: f64,
        step: usize,
    },
}

/// The result at one point (location, layer, angle).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointResult {
    pub arc_length_m: f64,
    /// Index into [`FatigueResult::layers`].
    pub layer: usize,
    /// Angle of the point from section axis 1, degrees.
    pub psi_deg: f64,
    /// Annual damage at the worst corner.
    pub damage_per_year: f64,
    pub life_years: f64,
    /// Largest counted stress range (× SCF) at the worst corner, Pa.
    pub max_range_pa: f64,
    /// Index into [`FatigueResult::cases`] of the case contributing most.
    pub governing_case: usize,
    /// Annual damage of each case at the worst corner.
    pub case_damage_per_year: Vec<f64>,
    /// The worst corner (0..4: (+,+), (+,−), (−,+), (−,−) of normal, transverse offsets).
    pub corner: usize,
}

/// One bin of a stress-range histogram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RangeBin {
    pub from_pa: f64,
    pub to_pa: f64,
    pub cycles_per_year: f64,
}

/// One case's share of a hot spot's annual damage.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseShare {
    pub case: String,
    /// Fraction of the annual damage (0–1).
    pub share: f64,
}

/// The most damaged point of a layer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HotSpot {
    pub layer: String,
    pub arc_length_m: f64,
    pub psi_deg: f64,
    pub damage_per_year: f64,
    pub life_years: f64,
    /// D_year·design life·safety factor (≤ 1 passes).
    pub utilisation: f64,
    pub passes: bool,
    pub governing_case: String,
    /// Share of each case in the hot spot's annual damage (sums to 1), by case name.
    pub case_share: Vec<CaseShare>,
    /// Counted ranges (× SCF) at the hot spot's worst corner, cycles per year.
    pub range_histogram: Vec<RangeBin>,
}

/// The whole fatigue result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FatigueResult {
    pub layers: Vec<String>,
    /// The S–N curve of each layer (its name), for traceability.
    pub sn_curves: Vec<String>,
    pub cases: Vec<String>,
    pub design_life_years: f64,
    pub safety_factor: f64,
    /// Location-major, then layer, then point.
    pub points: Vec<PointResult>,
    /// One per layer.
    pub hot_spots: Vec<HotSpot>,
}

/// Bins of the hot-spot stress-range histogram.
pub const HISTOGRAM_BINS: usize = 40;

/// Compute the fatigue result, using the available cores.
pub fn compute(
    analysis: &FatigueAnalysis,
    cases: &[CaseHistory],
) -> Result<FatigueResult, DamageError> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    compute_with_threads(analysis, cases, threads)
}

/// [`compute`] on `threads` threads (1: serial); the result is the same for any count.
pub fn compute_with_threads(
    analysis: &FatigueAnalysis,
    cases: &[CaseHistory],
    threads: usize,
) -> Result<FatigueResult, DamageError> {
    let first = cases.first().ok_or(DamageError::NoCases)?;
    for c in cases {
        if c.record.arc_length_m != first.record.arc_length_m {
            return Err(DamageError::NodesDiffer {
                case: c.name.to_string(),
                first: first.name.to_string(),
            });
        }
        if c.record.steps() < 2 || c.record.duration_s() <= 0.0 {
            return Err(DamageError::ShortRecord(c.name.to_string()));
        }
    }
    let nodes: Vec<usize> = (0..first.record.nodes())
        .filter(|&i| analysis.includes(first.record.arc_length_m[i]))
        .collect();
    if nodes.is_empty() {
        return Err(DamageError::NoLocations);
    }
    for c in cases {
        check_finite(c, &nodes)?;
    }
    let threads = threads.clamp(1, nodes.len());
    let chunk = nodes.len().div_ceil(threads);
    let per_node: Vec<Vec<PointResult>> = if threads == 1 {
        nodes
            .iter()
            .map(|&n| location(analysis, cases, n))
            .collect()
    } else {
        std::thread::scope(|s| {
            let handles: Vec<_> = nodes
                .chunks(chunk)
                .map(|part| {
                    s.spawn(move || {
                        part.iter()
                            .map(|&n| location(analysis, cases, n))
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().expect("a fatigue worker thread panicked"))
                .collect()
        })
    };
    let points: Vec<PointResult> = per_node.into_iter().flatten().collect();
    let hot_spots = (0..analysis.layers.len())
        .map(|l| hot_spot(analysis, cases, &points, l))
        .collect();
    Ok(FatigueResult {
        layers: analysis
            .layers
            .iter()
            .map(|l| l.family.name.clone())
            .collect(),
        sn_curves: analysis
            .layers
            .iter()
            .map(|l| l.rule.curve.name.clone())
            .collect(),
        cases: cases.iter().map(|c| c.name.to_string()).collect(),
        design_life_years: analysis.design_life_years,
        safety_factor: analysis.safety_factor,
        points,
        hot_spots,
    })
}

/// Refuse a record with a NaN or infinite value at an assessed node (a diverged run): it would
/// otherwise count as an infinite stress range.
fn check_finite(case: &CaseHistory, nodes: &[usize]) -> Result<(), DamageError> {
    let r = case.record;
    for &n in nodes {
        for (channel, series) in [
            ("effective_tension_n", &r.tension_n[n]),
            ("curvature_1_per_m", &r.curvature_1_per_m[n]),
            ("curvature_2_per_m", &r.curvature_2_per_m[n]),
        ] {
            if let Some(step) = series.iter().position(|v| !v.is_finite()) {
                return Err(DamageError::NonFinite {
                    case: case.name.to_string(),
                    channel,
                    node: n,
                    arc_length_m: r.arc_length_m[n],
                    step,
                });
            }
        }
    }
    Ok(())
}

/// Angles of the points around the circumference, degrees from section axis 1.
pub fn point_angles_deg(points: usize) -> Vec<f64> {
    (0..points)
        .map(|i| 360.0 * i as f64 / points as f64)
        .collect()
}

/// The tension bracket of each step of a tension history in a layer's family: each step's
/// [`TensionBracket::locate`], bit for bit.
pub(crate) fn tension_brackets(
    family: &LayerStressFamily,
    tension_n: &[f32],
) -> Vec<TensionBracket> {
    let tensions = &family.tensions_n[..];
    let mut previous: Option<TensionBracket> = None;
    tension_n
        .iter()
        .map(|&t| {
            let b = match previous {
                Some(p) => same_interior_bracket(tensions, p, t as f64)
                    .unwrap_or_else(|| TensionBracket::locate(tensions, t as f64)),
                None => TensionBracket::locate(tensions, t as f64),
            };
            previous = Some(b);
            b
        })
        .collect()
}

/// `locate(tensions, t)` when `t` falls strictly inside the tabulated range and in the
/// interior bracket `p` again (the usual case along a history): tensions[lo] ≤ t <
/// tensions[hi] with hi = lo + 1 (tensions strictly increasing) and t > tensions[0] is
/// exactly where `locate` returns (lo, hi), with its weight expression; `None` otherwise
/// (a NaN fails every comparison).
#[inline(always)]
fn same_interior_bracket(tensions: &[f64], p: TensionBracket, t: f64) -> Option<TensionBracket> {
    let (lo, hi) = (p.lo, p.hi);
    if hi != lo + 1 {
        return None;
    }
    let (t_lo, t_hi) = (*tensions.get(lo)?, *tensions.get(hi)?);
    (t_lo <= t && t < t_hi && t > tensions[0]).then(|| TensionBracket {
        lo,
        hi,
        w: (t - t_lo) / (t_hi - t_lo),
    })
}

/// Combine one point's per-case corner totals: annual damage per case and corner, the worst
/// corner (largest annual sum), its governing case and largest range.
fn point_result(
    cases: &[CaseHistory],
    totals: &[&CornerTotals],
    arc_length_m: f64,
    layer: usize,
    psi_deg: f64,
) -> PointResult {
    let mut annual = vec![[0.0f64; 4]; cases.len()];
    let mut max_range = [0.0f64; 4];
    for (ci, (case, tot)) in cases.iter().zip(totals).enumerate() {
        for k in 0..4 {
            annual[ci][k] = case
                .occurrence
                .annual_damage(tot.damage[k], case.record.duration_s());
            max_range[k] = max_range[k].max(tot.max_range[k]);
        }
    }
    let corner_total = |k: usize| annual.iter().map(|a| a[k]).sum::<f64>();
    let corner = (0..4).fold(0, |b, k| {
        if corner_total(k) > corner_total(b) {
            k
        } else {
            b
        }
    });
    let case_damage: Vec<f64> = annual.iter().map(|a| a[corner]).collect();
    let governing = (0..cases.len()).fold(0, |b, c| {
        if case_damage[c] > case_damage[b] {
            c
        } else {
            b
        }
    });
    let d = corner_total(corner);
    PointResult {
        arc_length_m,
        layer,
        psi_deg,
        damage_per_year: d,
        life_years: life_years(d),
        max_range_pa: max_range[corner],
        governing_case: governing,
        case_damage_per_year: case_damage,
        corner,
    }
}

/// All points of all layers at recorded node `node`.
fn location(analysis: &FatigueAnalysis, cases: &[CaseHistory], node: usize) -> Vec<PointResult> {
    let s = cases[0].record.arc_length_m[node];
    let planes: Vec<f64> = cases
        .iter()
        .map(|c| {
            dominant_bending_plane_deg(
                &c.record.curvature_1_per_m[node],
                &c.record.curvature_2_per_m[node],
            )
        })
        .collect();
    let mut out = Vec::with_capacity(analysis.layers.len() * analysis.points_around_circumference);
    // Per case, the tension bracket of every step, shared by the layers whose families
    // have the same tabulated tensions (the brackets depend on nothing else).
    let mut bracket_sets: Vec<(&[f64], Vec<Vec<TensionBracket>>)> = Vec::new();
    for (li, layer) in analysis.layers.iter().enumerate() {
        let tensions = &layer.family.tensions_n[..];
        let set = match bracket_sets.iter().position(|(t, _)| *t == tensions) {
            Some(set) => set,
            None => {
                let brackets = cases
                    .iter()
                    .map(|c| tension_brackets(&layer.family, &c.record.tension_n[node]))
                    .collect();
                bracket_sets.push((tensions, brackets));
                bracket_sets.len() - 1
            }
        };
        let brackets = &bracket_sets[set].1;
        let phis = point_angles_deg(analysis.points_around_circumference);
        // Per case: every point's corner totals.
        let per_case: Vec<Vec<CornerTotals>> = cases
            .iter()
            .enumerate()
            .map(|(ci, case)| {
                let models: Vec<PointStressModel> = phis
                    .iter()
                    .map(|&phi| PointStressModel::new(&layer.family, phi, planes[ci]))
                    .collect();
                run_points(
                    &models,
                    &layer.rule,
                    case.record,
                    node,
                    &brackets[ci],
                    |_, _, _| {},
                )
            })
            .collect();
        for (pi, &phi) in phis.iter().enumerate() {
            let totals: Vec<&CornerTotals> = per_case.iter().map(|c| &c[pi]).collect();
            out.push(point_result(cases, &totals, s, li, phi));
        }
    }
    out
}

/// The hot spot of layer `layer`: the point of largest annual damage (first in order on a tie),
/// with its case shares and its stress-range histogram (recomputed at its worst corner).
fn hot_spot(
    analysis: &FatigueAnalysis,
    cases: &[CaseHistory],
    points: &[PointResult],
    layer: usize,
) -> HotSpot {
    let p = points
        .iter()
        .filter(|p| p.layer == layer)
        .fold(None::<&PointResult>, |b, p| match b {
            Some(b) if b.damage_per_year >= p.damage_per_year => Some(b),
            _ => Some(p),
        })
        .expect("every layer has points");
    let la = &analysis.layers[layer];
    let node = cases[0]
        .record
        .arc_length_m
        .iter()
        .position(|&s| s == p.arc_length_m)
        .expect("the hot spot is a recorded node");
    // Cycles per year of each counted range at the hot spot's corner, over all cases.
    let mut weighted: Vec<(f64, f64)> = Vec::new();
    for c in cases {
        let plane = dominant_bending_plane_deg(
            &c.record.curvature_1_per_m[node],
            &c.record.curvature_2_per_m[node],
        );
        let model = PointStressModel::new(&la.family, p.psi_deg, plane);
        let mut cycles = Vec::new();
        let brackets = tension_brackets(&la.family, &c.record.tension_n[node]);
        let scf = la.rule.stress_concentration_factor;
        run_points(&[model], &la.rule, c.record, node, &brackets, |_, k, cy| {
            if k == p.corner {
                cycles.push(Cycle {
                    range: scf * cy.range,
                    ..*cy
                });
            }
        });
        let per_year = c.occurrence.seconds_per_year() / c.record.duration_s();
        weighted.extend(cycles.iter().map(|cy| (cy.range, cy.count * per_year)));
    }
    let top = weighted.iter().map(|w| w.0).fold(0.0, f64::max);
    let width = if top > 0.0 {
        top / HISTOGRAM_BINS as f64
    } else {
        1.0
    };
    let mut bins: Vec<RangeBin> = (0..HISTOGRAM_BINS)
        .map(|i| RangeBin {
            from_pa: width * i as f64,
            to_pa: width * (i + 1) as f64,
            cycles_per_year: 0.0,
        })
        .collect();
    for (r, n) in weighted {
        let i = ((r / width) as usize).min(HISTOGRAM_BINS - 1);
        bins[i].cycles_per_year += n;
    }
    let total = p.damage_per_year;
    let u = utilisation(total, analysis.design_life_years, analysis.safety_factor);
    HotSpot {
        layer: la.family.name.clone(),
        arc_length_m: p.arc_length_m,
        psi_deg: p.psi_deg,
        damage_per_year: total,
        life_years: p.life_years,
        utilisation: u,
        passes: u <= 1.0,
        governing_case: cases[p.governing_case].name.to_string(),
        case_share: cases
            .iter()
            .zip(&p.case_damage_per_year)
            .map(|(c, d)| CaseShare {
                case: c.name.to_string(),
                share: if total > 0.0 { d / total } else { 0.0 },
            })
            .collect(),
        range_histogram: bins,
    }
}

#[cfg(test)]
#[path = "damage_tests.rs"]
mod tests;
