//! The fused evaluation of the tension family ([`TensionFamilyLaw::respond_with_tension_terms`])
//! against the three separate calls, bit for bit.

use super::test_support::*;
use super::*;
use crate::bending_table::Backbone;

/// A small deterministic generator (xorshift64*), uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [−a, a).
    fn sym(&mut self, a: f64) -> f64 {
        a * (2.0 * self.uniform() - 1.0)
    }
}

/// The table family (3 bilinear cases at 0, 250, 500 kN) and a family of four progressive
/// backbones with different breakpoints (many sliders, some stiff in one case only).
fn laws() -> Vec<TensionFamilyLaw> {
    let table = table_with_family();
    let fam = &table.tension_families()[0];
    let a = TensionFamilyLaw::from_table_family(&table, fam).unwrap();
    let cases: Vec<(f64, Backbone)> = (0..4)
        .map(|c| {
            let s = 1.0 + 0.3 * c as f64;
            let k: Vec<f64> = [0.0, 0.6e-3, 1.0e-3, 1.3e-3, 1.7e-3, 2.2e-3, 3.0e-3]
                .iter()
                .map(|&x| x * (0.8 + 0.15 * c as f64))
                .collect();
            let slopes = [2.5e6, 1.8e6, 1.1e6, 6.0e5, 2.5e5, 1.0e5].map(|x| x * s);
            (-1.0e5 + 2.0e5 * c as f64, backbone_from_slopes(&k, &slopes))
        })
        .collect();
    let b = TensionFamilyLaw::from_cases(cases.iter().map(|(t, b)| (*t, b))).unwrap();
    vec![a, b]
}

/// Tensions inside, outside, at and next to the tabulated ones, in the rounded ends of the
/// weight, NaN, and random ones over the range.
fn tensions(law: &TensionFamilyLaw, rng: &mut Rng) -> Vec<f64> {
    let t = law.tensions_n();
    let (first, last) = (t[0], t[t.len() - 1]);
    let mut out = vec![first - 1.0e5, last + 1.0e5, f64::NAN, f64::INFINITY];
    for w in t.windows(2) {
        let d = w[1] - w[0];
        out.extend([w[0], w[0] + 0.03 * d, w[0] + 0.5 * d, w[1] - 0.04 * d]);
        out.extend([w[0] + 1e-9 * d, w[1] - 1e-9 * d]);
    }
    out.push(last);
    out.extend((0..20).map(|_| first + (last - first) * (1.2 * rng.uniform() - 0.1)));
    out
}

fn bits2(x: [f64; 2]) -> [u64; 2] {
    x.map(f64::to_bits)
}

fn state_bits(s: &IwanState) -> Vec<[u64; 2]> {
    s.plastic_curvature_per_m()
        .iter()
        .map(|&p| bits2(p))
        .collect()
}

fn energy_bits(e: &EnergyTensionDerivatives) -> [u64; 4] {
    [
        e.dpsi_dt.to_bits(),
        e.d2psi_dt2.to_bits(),
        e.d2psi_dt_dkappa[0].to_bits(),
        e.d2psi_dt_dkappa[1].to_bits(),
    ]
}

/// One comparison: the separate calls, then the fused one with and without the tangent, from
/// the same committed state into fresh trial states. Returns (slipping, stuck) slider counts.
fn compare(law: &TensionFamilyLaw, committed: &IwanState, kappa: [f64; 2], t: f64) -> [usize; 2] {
    let mut trial = IwanState::default();
    let r = law.respond(committed, kappa, t, &mut trial);
    let dm = law.moment_tension_derivative(&trial, kappa, t);
    let e = law.energy_tension_derivative(committed, &trial, kappa, t);
    for with_tangent in [true, false] {
        let mut fused_trial = law.initial_state();
        let f = law.respond_with_tension_terms(committed, kappa, t, &mut fused_trial, with_tangent);
        let at = format!("T={t} κ={kappa:?} tangent={with_tangent}");
        assert_eq!(state_bits(&fused_trial), state_bits(&trial), "{at}");
        assert_eq!(bits2(f.bending.moment_nm), bits2(r.moment_nm), "{at}");
        assert_eq!(energy_bits(&f.energy), energy_bits(&e), "{at}");
        if with_tangent {
            for a in 0..2 {
                assert_eq!(
                    bits2(f.bending.tangent_nm2[a]),
                    bits2(r.tangent_nm2[a]),
                    "{at}"
                );
            }
            assert_eq!(bits2(f.moment_tension), bits2(dm), "{at}");
        }
    }
    let slipping = committed
        .plastic_curvature_per_m()
        .iter()
        .zip(trial.plastic_curvature_per_m())
        .filter(|(c, p)| c != p)
        .count();
    [slipping, law.element_count() - slipping]
}

#[test]
fn fused_call_equals_the_three_separate_calls_bit_for_bit() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut counts = [0usize; 2];
    for law in laws() {
        let kmax = 2.0 * law.slip_curvatures_per_m().last().unwrap();
        let ts = tensions(&law, &mut rng);
        // Random admissible histories: a random walk, committed at random tensions.
        let mut state = law.initial_state();
        let mut scratch = law.initial_state();
        for step in 0..400 {
            let t = ts[step % ts.len()];
            let kappa = [rng.sym(kmax), rng.sym(kmax)];
            let c = compare(&law, &state, kappa, t);
            counts[0] += c[0];
            counts[1] += c[1];
            // Small steps from the committed curvature too (mostly stuck sliders).
            let k_small = [kappa[0] + rng.sym(1e-5), kappa[1] + rng.sym(1e-5)];
            compare(&law, &state, k_small, t);
            if t.is_finite() {
                law.respond(&state, kappa, t, &mut scratch);
                std::mem::swap(&mut state, &mut scratch);
                // Back at the same curvature: every slider sticks.
                compare(&law, &state, kappa, t);
            }
        }
        // Arbitrary (not necessarily admissible) states.
        for _ in 0..200 {
            let s = IwanState::from_plastic_curvatures(
                (0..law.element_count())
                    .map(|_| [rng.sym(kmax), rng.sym(kmax)])
                    .collect(),
            );
            let t = ts[(rng.uniform() * ts.len() as f64) as usize];
            compare(&law, &s, [rng.sym(kmax), rng.sym(kmax)], t);
        }
    }
    assert!(
        counts[0] > 100 && counts[1] > 100,
        "slipping/stuck {counts:?}"
    );
}

/// The fused call from a committed state with a stuck tail against the same call from the
/// same plastic curvatures without one (every slider returned): the same trial state bit for
/// bit, the moment, tangent and tension terms to rounding. Returns whether the tail was used.
fn compare_tail(law: &TensionFamilyLaw, committed: &IwanState, kappa: [f64; 2], t: f64) -> bool {
    let bare = IwanState::from_plastic_curvatures(committed.plastic_curvature_per_m().to_vec());
    let used = !t.is_nan() && committed.stuck_tail().is_some_and(|s| s.covers(kappa));
    // Rounding scale: the stick stiffness times the largest curvature involved.
    let stick = law
        .initial_stiffness_nm2(t)
        .max(law.initial_stiffness_nm2(0.0));
    let kmax = 2.0 * law.slip_curvatures_per_m().last().unwrap();
    let scale = stick * kmax.max(kappa[0].abs()).max(kappa[1].abs());
    let close = |a: f64, b: f64, s: f64, what: &str| {
        assert!(
            (a - b).abs() <= 1e-12 * s || (a.is_nan() && b.is_nan()),
            "{what}: {a} vs {b} (scale {s}) at T={t} κ={kappa:?}"
        );
    };
    for with_tangent in [true, false] {
        let mut a = law.initial_state();
        let mut b = law.initial_state();
        let fa = law.respond_with_tension_terms(committed, kappa, t, &mut a, with_tangent);
        let fb = law.respond_with_tension_terms(&bare, kappa, t, &mut b, with_tangent);
        assert_eq!(state_bits(&a), state_bits(&b), "T={t} κ={kappa:?}");
        for i in 0..2 {
            close(
                fa.bending.moment_nm[i],
                fb.bending.moment_nm[i],
                scale,
                "moment",
            );
            for j in 0..2 {
                let (x, y) = (fa.bending.tangent_nm2[i][j], fb.bending.tangent_nm2[i][j]);
                close(x, y, stick, "tangent");
            }
            // Per newton of tension: the stiffness differences times the curvature, per N.
            let per_n = scale / 1.0e4;
            close(fa.moment_tension[i], fb.moment_tension[i], per_n, "∂M/∂T");
            let (x, y) = (fa.energy.d2psi_dt_dkappa[i], fb.energy.d2psi_dt_dkappa[i]);
            close(x, y, per_n, "∂²Ψ/∂T∂κ");
        }
        let e_scale = scale * kmax / 1.0e4;
        close(fa.energy.dpsi_dt, fb.energy.dpsi_dt, e_scale, "∂Ψ/∂T");
        close(
            fa.energy.d2psi_dt2,
            fb.energy.d2psi_dt2,
            e_scale / 1.0e4,
            "∂²Ψ/∂T²",
        );
    }
    used
}

#[test]
fn a_stuck_tail_gives_the_slider_by_slider_response_to_rounding() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let (mut used, mut calls) = (0usize, 0usize);
    for law in laws() {
        let slip = law.slip_curvatures_per_m();
        let kmax = 2.0 * slip.last().unwrap();
        let ts = tensions(&law, &mut rng);
        // A random walk committed through the fused call (so the states carry tails), with
        // steps from a small fraction of the smallest slip curvature to beyond the largest.
        let mut state = law.initial_state();
        let mut scratch = law.initial_state();
        let mut kappa = [0.0, 0.0];
        for step in 0..600 {
            let t = ts[step % ts.len()];
            let size = kmax * [1e-3, 1e-2, 0.1, 1.0][step % 4];
            let next = [kappa[0] + rng.sym(size), kappa[1] + rng.sym(size)];
            for probe in [next, kappa, [next[0], kappa[1]]] {
                used += usize::from(compare_tail(&law, &state, probe, t));
                calls += 1;
            }
            if t.is_finite() {
                law.respond_with_tension_terms(&state, next, t, &mut scratch, step % 3 == 0);
                std::mem::swap(&mut state, &mut scratch);
                kappa = next;
            }
        }
    }
    // The tail must really be exercised, and not always.
    assert!(
        used > calls / 10 && used < calls,
        "tail used in {used} of {calls}"
    );
}

#[test]
fn a_stuck_tail_only_covers_curvatures_at_which_its_sliders_stick() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for law in laws() {
        let slip = law.slip_curvatures_per_m().to_vec();
        let kmax = 2.0 * slip.last().unwrap();
        let mut state = law.initial_state();
        let mut scratch = law.initial_state();
        for step in 0..400 {
            let kappa = [rng.sym(kmax), rng.sym(kmax)];
            law.respond_with_tension_terms(&state, kappa, 1.0e5, &mut scratch, step % 2 == 0);
            std::mem::swap(&mut state, &mut scratch);
            let Some(tail) = state.stuck_tail() else {
                continue;
            };
            // Curvatures on the edge of the covered disc and just past it.
            let a = rng.uniform() * std::f64::consts::TAU;
            let r = tail.margin_per_m;
            let edge = [
                tail.reference_curvature_per_m[0] + 0.999_999 * r * a.cos(),
                tail.reference_curvature_per_m[1] + 0.999_999 * r * a.sin(),
            ];
            assert!(tail.covers(edge) || r == 0.0);
            let p = state.plastic_curvature_per_m();
            for j in tail.start..slip.len() {
                let e = [edge[0] - p[j][0], edge[1] - p[j][1]];
                assert!(
                    (e[0] * e[0] + e[1] * e[1]).sqrt() <= slip[j],
                    "slider {j} of the tail slips at {edge:?}"
                );
            }
            let beyond = [
                tail.reference_curvature_per_m[0] + 1.01 * r * a.cos(),
                tail.reference_curvature_per_m[1] + 1.01 * r * a.sin(),
            ];
            assert!(!tail.covers(beyond));
        }
    }
}

#[test]
fn the_stored_energy_through_a_stuck_tail_is_the_slider_sum() {
    let mut rng = Rng(0x0bad_cafe_f00d_d00d);
    let mut with_tail = 0;
    for law in laws() {
        let kmax = 2.0 * law.slip_curvatures_per_m().last().unwrap();
        let ts = tensions(&law, &mut rng);
        let mut state = law.initial_state();
        let mut scratch = law.initial_state();
        let mut kappa = [0.0, 0.0];
        for step in 0..400 {
            let t = ts[step % ts.len()];
            if !t.is_finite() {
                continue;
            }
            let size = kmax * [1e-2, 0.1, 1.0][step % 3];
            kappa = [kappa[0] + rng.sym(size), kappa[1] + rng.sym(size)];
            law.respond_with_tension_terms(&state, kappa, t, &mut scratch, true);
            std::mem::swap(&mut state, &mut scratch);
            with_tail += usize::from(state.stuck_tail().is_some());
            // Ψ_b = ½·S·|κ|² + ½·Σ k_j·|κ − κp_j|², slider by slider, at the state's curvature
            // and at another one.
            for k in [kappa, [rng.sym(kmax), rng.sym(kmax)]] {
                let kj = law.element_stiffnesses_nm2(t);
                let s = law.initial_stiffness_nm2(t) - kj.iter().sum::<f64>();
                let direct: f64 = 0.5 * s * (k[0] * k[0] + k[1] * k[1])
                    + kj.iter()
                        .zip(state.plastic_curvature_per_m())
                        .map(|(k_j, p)| {
                            let e = [k[0] - p[0], k[1] - p[1]];
                            0.5 * k_j * (e[0] * e[0] + e[1] * e[1])
                        })
                        .sum::<f64>();
                let psi = law.stored_energy_per_m(&state, k, t);
                let scale = law.initial_stiffness_nm2(t) * kmax * kmax;
                assert!(
                    (psi - direct).abs() <= 1e-12 * scale,
                    "Ψ {psi} vs {direct} at T={t} κ={k:?}"
                );
            }
        }
    }
    assert!(with_tail > 100, "states with a tail: {with_tail}");
}

/// The solver's use of the states: one trial state per point, reused by every iteration,
/// committed and reverted by `clone_from`. Copies and dissipations that pass over a shared
/// stuck tail must give the plastic curvatures and dissipation of full copies, bit for bit.
#[test]
fn reused_states_with_a_shared_tail_copy_and_dissipate_like_full_copies() {
    let mut rng = Rng(0x5eed_0000_1111_2222);
    let mut shared_tails = 0;
    for law in laws() {
        let kmax = 2.0 * law.slip_curvatures_per_m().last().unwrap();
        let (mut committed, mut trial) = (law.initial_state(), law.initial_state());
        let mut kappa = [0.0, 0.0];
        for step in 0..500 {
            let t = 1.0e5 + 2.0e5 * rng.uniform();
            let size = kmax * [1e-3, 1e-2, 0.1][step % 3];
            let target = [kappa[0] + rng.sym(size), kappa[1] + rng.sym(size)];
            // Three iterations converging on the target, each into the same trial state.
            for it in 0..3 {
                let f = 0.5 + 0.25 * it as f64;
                let k = [
                    kappa[0] + f * (target[0] - kappa[0]),
                    kappa[1] + f * (target[1] - kappa[1]),
                ];
                law.respond_with_tension_terms(&committed, k, t, &mut trial, it < 2);
                let bare = IwanState::from_plastic_curvatures(
                    committed.plastic_curvature_per_m().to_vec(),
                );
                let mut fresh = law.initial_state();
                law.respond_with_tension_terms(&bare, k, t, &mut fresh, true);
                assert_eq!(
                    state_bits(&trial),
                    state_bits(&fresh),
                    "step {step} it {it}"
                );
            }
            let shared = committed.stuck_tail().zip(trial.stuck_tail());
            shared_tails += usize::from(shared.is_some_and(|(a, b)| a.id == b.id));
            let full = law.dissipation(
                &IwanState::from_plastic_curvatures(committed.plastic_curvature_per_m().to_vec()),
                &IwanState::from_plastic_curvatures(trial.plastic_curvature_per_m().to_vec()),
                t,
            );
            let d = law.dissipation(&committed, &trial, t);
            assert_eq!(d.to_bits(), full.to_bits(), "step {step}");
            let (into, from) = if step % 7 == 3 {
                (&mut trial, &committed) // a cut-back
            } else {
                kappa = target;
                (&mut committed, &trial)
            };
            let expected = state_bits(from);
            into.clone_from(from);
            assert_eq!(state_bits(into), expected, "step {step}");
        }
    }
    assert!(
        shared_tails > 100,
        "steps with a shared tail: {shared_tails}"
    );
}
