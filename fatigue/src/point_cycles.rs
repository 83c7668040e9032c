//! The inner loop of the fatigue pipeline: the wire stress histories of the points of one
//! location (node) and layer through one case, each point's four corners rainflow-counted and
//! summed by Miner as the cycles come out.
//!
//! The history is processed in blocks of [`BLOCK`] steps: per block, what every point shares
//! (the tension bracket, the mean stress, the curvature decoded from f32) is computed once;
//! then per point its Masing path is advanced over the block into a friction-stress array,
//! and each corner's stress is formed and fed to its own streaming rainflow counter in a
//! tight loop of its own. The state carried from block to block is plain (one Masing memory
//! and four rainflow stacks per point), so the per-point work is a few arithmetic operations
//! and one well-predicted branch per corner and step. Every stress is the same expression as
//! [`PointStressModel::step_in_bracket`] and every cycle reaches the sums in the same order,
//! so the damage is bit-identical to the step-by-step evaluation.

use crate::masing_path::{bracket_runs, BracketRun, MasingPath, LANES};
use crate::miner::DamageRule;
use crate::rainflow::{Cycle, Rainflow};
use crate::record::FatigueRecord;
use crate::wire_stress::PointStressModel;
use riser_shared::hysteresis::TensionBracket;

/// Steps per block: the eight per-step arrays of a block (8 × 4 kB) stay in the L1/L2 cache.
pub(crate) const BLOCK: usize = 512;

/// Per-corner accumulation of one point over one case history.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct CornerTotals {
    pub damage: [f64; 4],
    pub max_range: [f64; 4],
}

/// What the points of a block share, step by step: the curvatures, the mean stress, the
/// tension weight w of each step's bracket, and the runs of steps in one bracket (over a
/// run each point's local bending coefficients are constant, so its corner stresses are an
/// element-wise, vectorised loop, and its Masing path holds the bracket's two backbones).
struct SharedBlock {
    /// Steps in the block; every array below but `runs` holds [`PAD`] more (zeros).
    n: usize,
    k1: Vec<f64>,
    k2: Vec<f64>,
    mean: Vec<f64>,
    w: Vec<f64>,
    runs: Vec<BracketRun>,
}

impl SharedBlock {
    /// Fill the block with the steps of brackets `br` and curvatures `k1`, `k2` (f32, as
    /// recorded), the mean stress of `model`'s layer at each step.
    fn fill(&mut self, model: &PointStressModel, br: &[TensionBracket], k1: &[f32], k2: &[f32]) {
        self.k1.clear();
        self.k1.extend(k1.iter().map(|&x| x as f64));
        self.k2.clear();
        self.k2.extend(k2.iter().map(|&x| x as f64));
        self.w.clear();
        self.w.extend(br.iter().map(|b| b.w));
        bracket_runs(br, &mut self.runs);
        // model.mean_stress of each step, its two case stresses read once per run.
        self.mean.clear();
        for run in &self.runs {
            let (a, b) = model.case_mean_stresses(run.lo, run.hi);
            self.mean
                .extend(br[run.start..run.end].iter().map(|t| t.mix(a, b)));
        }
        self.n = br.len();
        for v in [&mut self.k1, &mut self.k2, &mut self.mean, &mut self.w] {
            v.resize(self.n + PAD, 0.0);
        }
    }
}

/// Lanes of the vectorised corner loop (4 doubles with AVX2), less one: each run's corner
/// loop runs to a whole number of lanes, past the run's end into the next run's first
/// steps (which that run then writes again, its own values last) or into this padding at
/// the end of the block, so that no run ends in a scalar remainder loop.
const PAD: usize = 3;

/// A point's own per-step arrays of a block: its friction stress and the stress at each of
/// its four corners.
struct PointBlock {
    friction: Vec<f64>,
    corners: [Vec<f64>; 4],
}

/// The points with the point whose Masing path they share: `(p, Some(q))` when q is p's
/// mirror image (φ + 180°, same backbones: [`PointStressModel::is_mirror_of`]), whose
/// friction stress is the negative of p's (Masing's rules are odd), which halves the work.
fn mirror_pairs(models: &[PointStressModel]) -> Vec<(usize, Option<usize>)> {
    let mut done = vec![false; models.len()];
    let mut pairs = Vec::with_capacity(models.len());
    for p in 0..models.len() {
        if done[p] {
            continue;
        }
        let mirror =
            (p + 1..models.len()).find(|&q| !done[q] && models[q].is_mirror_of(&models[p]));
        done[p] = true;
        if let Some(q) = mirror {
            done[q] = true;
        }
        pairs.push((p, mirror));
    }
    pairs
}

/// Run points (all at node `node`, same layer) through one case: per point, the damage of
/// the history (not yet annual) and the largest range (× SCF) per corner; every counted cycle
/// also goes to `each(point, corner, cycle)`. `brackets` is the tension bracket of each step
/// in the layer's family.
pub(crate) fn run_points(
    models: &[PointStressModel],
    rule: &DamageRule,
    record: &FatigueRecord,
    node: usize,
    brackets: &[TensionBracket],
    each: impl FnMut(usize, usize, &Cycle),
) -> Vec<CornerTotals> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has just been found to support AVX2.
        return unsafe { run_points_avx2(models, rule, record, node, brackets, each) };
    }
    run_points_in_blocks(models, rule, record, node, brackets, each)
}

/// [`run_points_in_blocks`] compiled for AVX2 (VEX three-operand forms, 4 doubles per
/// vector). No FMA is enabled and vectorisation never reorders floating-point operations, so
/// every stress and cycle is bit for bit that of the baseline build (the identity tests
/// below compare this path with the step-by-step loop compiled for the baseline).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn run_points_avx2(
    models: &[PointStressModel],
    rule: &DamageRule,
    record: &FatigueRecord,
    node: usize,
    brackets: &[TensionBracket],
    each: impl FnMut(usize, usize, &Cycle),
) -> Vec<CornerTotals> {
    run_points_in_blocks(models, rule, record, node, brackets, each)
}

/// The body of [`run_points`].
#[inline(always)]
fn run_points_in_blocks(
    models: &[PointStressModel],
    rule: &DamageRule,
    record: &FatigueRecord,
    node: usize,
    brackets: &[TensionBracket],
    mut each: impl FnMut(usize, usize, &Cycle),
) -> Vec<CornerTotals> {
    let (k1, k2) = (
        &record.curvature_1_per_m[node],
        &record.curvature_2_per_m[node],
    );
    let steps = brackets.len().min(k1.len()).min(k2.len());
    let pairs = mirror_pairs(models);
    let mut paths: Vec<MasingPath> = pairs
        .iter()
        .map(|&(p, _)| models[p].virgin_path())
        .collect();
    let mut counters: Vec<[Rainflow; 4]> = (0..models.len())
        .map(|_| std::array::from_fn(|_| Rainflow::with_capacity(64)))
        .collect();
    let mut totals = vec![CornerTotals::default(); models.len()];
    let mut shared = SharedBlock {
        n: 0,
        k1: Vec::with_capacity(BLOCK + PAD),
        k2: Vec::with_capacity(BLOCK + PAD),
        mean: Vec::with_capacity(BLOCK + PAD),
        w: Vec::with_capacity(BLOCK + PAD),
        runs: Vec::new(),
    };
    let mut driving = Vec::with_capacity(BLOCK);
    let mut friction: [Vec<f64>; LANES] = std::array::from_fn(|_| Vec::with_capacity(BLOCK + PAD));
    let mut own = PointBlock {
        friction: Vec::with_capacity(BLOCK + PAD),
        corners: std::array::from_fn(|_| Vec::with_capacity(BLOCK + PAD)),
    };
    let mut sink = |p: usize, corner: usize, c: Cycle, tot: &mut CornerTotals| {
        tot.damage[corner] += rule.cycle_damage(&c);
        tot.max_range[corner] =
            tot.max_range[corner].max(rule.stress_concentration_factor * c.range);
        each(p, corner, &c);
    };
    let Some(first) = models.first() else {
        return totals;
    };
    for start in (0..steps).step_by(BLOCK) {
        let end = (start + BLOCK).min(steps);
        let br = &brackets[start..end];
        shared.fill(first, br, &k1[start..end], &k2[start..end]);
        // The pairs LANES at a time: their Masing paths in lock-step, then each pair's
        // points counted in order (the order of the cycles is that of one pair at a time).
        for (group, group_paths) in pairs.chunks(LANES).zip(paths.chunks_mut(LANES)) {
            let n = shared.n;
            PointStressModel::friction_lanes(
                std::array::from_fn(|l| group.get(l).map(|&(p, _)| &models[p])),
                group_paths,
                (br, &shared.runs),
                (&shared.k1[..n], &shared.k2[..n]),
                &mut driving,
                &mut friction,
            );
            for (&(p, mirror), lane_friction) in group.iter().zip(friction.iter_mut()) {
                // The lane's friction block becomes the point block's (swapped, not copied).
                std::mem::swap(&mut own.friction, lane_friction);
                own.friction.resize(n + PAD, 0.0);
                count_block(
                    &models[p],
                    &shared,
                    &mut own,
                    1.0,
                    &mut counters[p],
                    |c, cy| sink(p, c, cy, &mut totals[p]),
                );
                if let Some(q) = mirror {
                    count_block(
                        &models[q],
                        &shared,
                        &mut own,
                        -1.0,
                        &mut counters[q],
                        |c, cy| sink(q, c, cy, &mut totals[q]),
                    );
                }
                std::mem::swap(&mut own.friction, lane_friction);
            }
        }
    }
    // End of the history: each point's residues as half cycles (ASTM E1049-85 step 6).
    for (p, rf) in counters.iter_mut().enumerate() {
        for (c, r) in rf.iter_mut().enumerate() {
            r.finish(|cy| sink(p, c, cy, &mut totals[p]));
        }
    }
    totals
}

/// One block of one point: each corner's stress history (mean + `sign`·friction ± normal
/// ± transverse local bending, the expression and association of
/// [`PointStressModel::corners`]) built run by run of the tension bracket, then fed to the
/// corner's rainflow counter.
#[inline(always)]
fn count_block(
    m: &PointStressModel,
    shared: &SharedBlock,
    own: &mut PointBlock,
    sign: f64,
    rf: &mut [Rainflow; 4],
    mut sink: impl FnMut(usize, Cycle),
) {
    let n = shared.n;
    for c in own.corners.iter_mut() {
        c.resize(n + PAD, 0.0);
    }
    // Every array cut to the block's n + PAD steps once, so that one test of a run's end
    // against that length serves all nine slices of the run.
    let len = n + PAD;
    let (k1, k2, w, mean, friction) = (
        &shared.k1[..len],
        &shared.k2[..len],
        &shared.w[..len],
        &shared.mean[..len],
        &own.friction[..len],
    );
    let [c0, c1, c2, c3] = &mut own.corners;
    let (c0, c1, c2, c3) = (
        &mut c0[..len],
        &mut c1[..len],
        &mut c2[..len],
        &mut c3[..len],
    );
    for run in &shared.runs {
        // To a whole number of lanes (see PAD): at most PAD steps past the run's end.
        let r = run.start..run.start + (run.end - run.start).next_multiple_of(STEP_LANES);
        corners_over_run(
            (m.local_per_curvature(run.lo), m.local_per_curvature(run.hi)),
            sign,
            RunInputs {
                k1: &k1[r.clone()],
                k2: &k2[r.clone()],
                w: &w[r.clone()],
                mean: &mean[r.clone()],
                friction: &friction[r.clone()],
            },
            [
                &mut c0[r.clone()],
                &mut c1[r.clone()],
                &mut c2[r.clone()],
                &mut c3[r],
            ],
        );
    }
    for (c, (r, corner)) in rf.iter_mut().zip(&own.corners).enumerate() {
        r.push_slice(&corner[..n], |cy| sink(c, cy));
    }
}

/// Lanes of the vectorised corner loop (4 doubles with AVX2): [`PAD`] + 1.
const STEP_LANES: usize = PAD + 1;

/// The per-step inputs of one run of steps (all of one length).
struct RunInputs<'a> {
    k1: &'a [f64],
    k2: &'a [f64],
    w: &'a [f64],
    mean: &'a [f64],
    friction: &'a [f64],
}

/// The four corner stresses over a run of steps in one tension bracket, whose cases have the
/// local bending coefficients `a` (lower) and `b` (upper): per step, with the step's weight
/// w, exactly [`PointStressModel::local_bending`] (`mix` = (1 − w)·a + w·b of each
/// coefficient, times κ₁ and κ₂) and the corner sums of [`crate::wire_stress::corner_stresses`].
///
/// The run's length is a whole number of [`STEP_LANES`] (see [`PAD`]). Each group of `STEP_LANES`
/// steps is read into plain arrays, computed lane by lane and written back: the compiler
/// makes one vector operation of each lane-wise operation (never reordering an operation
/// of a step, so every stress is bit for bit the scalar one), and as every read of a group
/// comes before its writes it needs no run-time test that the output arrays do not overlap
/// the inputs (which a loop over the slices, held in structs, needed once per run).
#[inline(always)]
fn corners_over_run(
    (a, b): ([f64; 4], [f64; 4]),
    sign: f64,
    input: RunInputs,
    [s0, s1, s2, s3]: [&mut [f64]; 4],
) {
    let n = input.k1.len();
    debug_assert_eq!(n % STEP_LANES, 0);
    let (k1, k2, w, mean, f) = (
        &input.k1[..n],
        &input.k2[..n],
        &input.w[..n],
        &input.mean[..n],
        &input.friction[..n],
    );
    let (s0, s1, s2, s3) = (&mut s0[..n], &mut s1[..n], &mut s2[..n], &mut s3[..n]);
    let lanes = |x: &[f64], j: usize| -> [f64; STEP_LANES] {
        x[j..j + STEP_LANES].try_into().expect("STEP_LANES steps")
    };
    let mut j = 0;
    while j + STEP_LANES <= n {
        let (k1, k2, w, mean, f) = (
            lanes(k1, j),
            lanes(k2, j),
            lanes(w, j),
            lanes(mean, j),
            lanes(f, j),
        );
        let mut out = [[0.0; STEP_LANES]; 4];
        for i in 0..STEP_LANES {
            let (v, w) = (1.0 - w[i], w[i]);
            let ln = (v * a[0] + w * b[0]) * k1[i] + (v * a[1] + w * b[1]) * k2[i];
            let lt = (v * a[2] + w * b[2]) * k1[i] + (v * a[3] + w * b[3]) * k2[i];
            // sign·f is exact (±1), so mean + (−f) is the mirror point's base bit for bit;
            // then (base ± ln) ± lt as in corner_stresses.
            let base = mean[i] + sign * f[i];
            let (plus, minus) = (base + ln, base - ln);
            out[0][i] = plus + lt;
            out[1][i] = plus - lt;
            out[2][i] = minus + lt;
            out[3][i] = minus - lt;
        }
        s0[j..j + STEP_LANES].copy_from_slice(&out[0]);
        s1[j..j + STEP_LANES].copy_from_slice(&out[1]);
        s2[j..j + STEP_LANES].copy_from_slice(&out[2]);
        s3[j..j + STEP_LANES].copy_from_slice(&out[3]);
        j += STEP_LANES;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dnv_c203::{DnvCurve, DnvEnvironment};
    use crate::sn_curve::{MeanStressCorrection, SnCurve};
    use crate::synthetic::{irregular_record, two_layer_table};
    use crate::wire_stress::{dominant_bending_plane_deg, LayerStressFamily};

    /// The step-by-step evaluation this module replaces (session 2's loop, kept verbatim as
    /// the reference): per step and point pair, the Masing path, then the eight corner
    /// stresses into their counters.
    fn step_by_step(
        models: &[PointStressModel],
        rule: &DamageRule,
        record: &FatigueRecord,
        node: usize,
        brackets: &[TensionBracket],
        cycles: &mut [Vec<(usize, Cycle)>],
    ) -> Vec<CornerTotals> {
        let (k1, k2) = (
            &record.curvature_1_per_m[node],
            &record.curvature_2_per_m[node],
        );
        let scf = rule.stress_concentration_factor;
        let mut sink = |p: usize, corner: usize, c: Cycle, tot: &mut CornerTotals| {
            tot.damage[corner] += rule.cycle_damage(&c);
            tot.max_range[corner] = tot.max_range[corner].max(scf * c.range);
            cycles[p].push((corner, c));
        };
        let mut totals = vec![CornerTotals::default(); models.len()];
        for (p, q) in mirror_pairs(models) {
            let m = &models[p];
            let mut path = m.virgin_path();
            let mut rf: [Rainflow; 4] = Default::default();
            let mut rf_q: [Rainflow; 4] = Default::default();
            let (mut tot, mut tot_q) = (CornerTotals::default(), CornerTotals::default());
            for ((b, &a1), &a2) in brackets.iter().zip(k1).zip(k2) {
                let kv = [a1 as f64, a2 as f64];
                let f = m.friction(&mut path, b, kv);
                for (c, (r, s)) in rf.iter_mut().zip(m.corners(b, kv, f)).enumerate() {
                    r.push(s, |cy| sink(p, c, cy, &mut tot));
                }
                if let Some(q) = q {
                    for (c, (r, s)) in rf_q
                        .iter_mut()
                        .zip(models[q].corners(b, kv, -f))
                        .enumerate()
                    {
                        r.push(s, |cy| sink(q, c, cy, &mut tot_q));
                    }
                }
            }
            for (c, r) in rf.iter_mut().enumerate() {
                r.finish(|cy| sink(p, c, cy, &mut tot));
            }
            totals[p] = tot;
            if let Some(q) = q {
                for (c, r) in rf_q.iter_mut().enumerate() {
                    r.finish(|cy| sink(q, c, cy, &mut tot_q));
                }
                totals[q] = tot_q;
            }
        }
        totals
    }

    /// The same on the shipped seed wire-stress table (its real backbones and tension family,
    /// both tensile layers at 10 MPa bore) with the synthetic irregular record.
    #[test]
    fn blocked_loop_is_bit_identical_on_the_seed_table() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../data/tables/seed-7in-wire-stress.json"
        );
        let table =
            riser_shared::wire_stress_table::WireStressTable::read(std::path::Path::new(path))
                .unwrap();
        let rule = DamageRule {
            curve: SnCurve::dnv(
                DnvCurve::D,
                DnvEnvironment::SeawaterCathodicProtection,
                None,
            ),
            mean_stress_correction: MeanStressCorrection::Goodman,
            ultimate_tensile_strength_pa: 1.4e9,
            stress_concentration_factor: 1.0,
        };
        let record = irregular_record(2 * BLOCK + 100, 25);
        for layer in table.layers.iter().filter(|l| l.name.contains("tensile")) {
            let family = LayerStressFamily::from_table(&table, &layer.name, 1.0e7, 0.0).unwrap();
            for node in [5, 20] {
                let brackets: Vec<TensionBracket> = record.tension_n[node]
                    .iter()
                    .map(|&t| TensionBracket::locate(&family.tensions_n, t as f64))
                    .collect();
                let plane = dominant_bending_plane_deg(
                    &record.curvature_1_per_m[node],
                    &record.curvature_2_per_m[node],
                );
                let models: Vec<PointStressModel> = (0..16)
                    .map(|i| PointStressModel::new(&family, 22.5 * i as f64, plane))
                    .collect();
                let mut want_cycles = vec![Vec::new(); models.len()];
                let want = step_by_step(&models, &rule, &record, node, &brackets, &mut want_cycles);
                let mut got_cycles = vec![Vec::new(); models.len()];
                let got = run_points(&models, &rule, &record, node, &brackets, |p, c, cy| {
                    got_cycles[p].push((c, *cy))
                });
                for p in 0..models.len() {
                    assert_eq!(
                        got[p].damage, want[p].damage,
                        "{} node {node} point {p}",
                        layer.name
                    );
                    assert_eq!(got[p].max_range, want[p].max_range);
                    assert_eq!(got_cycles[p].len(), want_cycles[p].len());
                }
            }
        }
    }

    /// The blocked loop gives the step-by-step damage, largest range and cycle sequence of
    /// every point and corner bit for bit (an irregular tension and curvature-vector history
    /// over 2.5 blocks, crossing tension brackets; 16 points of which 8 mirror pairs, and a
    /// bending plane that makes no pair: both code paths).
    #[test]
    fn blocked_loop_is_bit_identical_to_the_step_by_step_loop() {
        let table = two_layer_table();
        let family = LayerStressFamily::from_table(&table, "inner_tensile", 0.0, 0.0).unwrap();
        let rule = DamageRule {
            curve: SnCurve::dnv(
                DnvCurve::D,
                DnvEnvironment::SeawaterCathodicProtection,
                None,
            ),
            mean_stress_correction: MeanStressCorrection::Goodman,
            ultimate_tensile_strength_pa: 1.4e9,
            stress_concentration_factor: 1.3,
        };
        let steps = 2 * BLOCK + BLOCK / 2 + 7;
        let record = irregular_record(steps, 25);
        let node = 20;
        let brackets: Vec<TensionBracket> = record.tension_n[node]
            .iter()
            .map(|&t| TensionBracket::locate(&family.tensions_n, t as f64))
            .collect();
        assert!(brackets.iter().any(|b| b.lo != brackets[0].lo));
        let plane = dominant_bending_plane_deg(
            &record.curvature_1_per_m[node],
            &record.curvature_2_per_m[node],
        );
        for plane in [plane, 10.0] {
            let models: Vec<PointStressModel> = (0..16)
                .map(|i| PointStressModel::new(&family, 22.5 * i as f64, plane))
                .collect();
            let mut want_cycles = vec![Vec::new(); models.len()];
            let want = step_by_step(&models, &rule, &record, node, &brackets, &mut want_cycles);
            let mut got_cycles = vec![Vec::new(); models.len()];
            let got = run_points(&models, &rule, &record, node, &brackets, |p, c, cy| {
                got_cycles[p].push((c, *cy))
            });
            for p in 0..models.len() {
                assert_eq!(got[p].damage, want[p].damage, "point {p}");
                assert_eq!(got[p].max_range, want[p].max_range, "point {p}");
                for c in 0..4 {
                    let per_corner = |v: &Vec<(usize, Cycle)>| -> Vec<Cycle> {
                        v.iter().filter(|x| x.0 == c).map(|x| x.1).collect()
                    };
                    let (g, w) = (per_corner(&got_cycles[p]), per_corner(&want_cycles[p]));
                    assert!(w.len() > 10, "point {p} corner {c}: {} cycles", w.len());
                    assert_eq!(g, w, "point {p} corner {c}");
                }
            }
        }
    }
}
