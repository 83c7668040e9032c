//! Tests of the Iwan law against the closed-form Masing rules, the backbone, a closed-form
//! steady state under rotating curvature, and finite differences.

use super::test_support::*;
use super::*;
use crate::bending_table::Backbone;

/// Drives a law along a curvature path, committing every step.
struct Driver<'a> {
    law: &'a IwanLaw,
    state: IwanState,
    trial: IwanState,
    dissipated: f64,
}

impl<'a> Driver<'a> {
    fn new(law: &'a IwanLaw) -> Self {
        Driver {
            law,
            state: law.initial_state(),
            trial: law.initial_state(),
            dissipated: 0.0,
        }
    }
    fn step(&mut self, kappa: [f64; 2]) -> BendingResponse {
        let r = self.law.respond(&self.state, kappa, &mut self.trial);
        self.dissipated += self.law.dissipation(&self.state, &self.trial);
        std::mem::swap(&mut self.state, &mut self.trial);
        r
    }
}

/// Sample points from `from` to `to` (excluded, included) with steps no longer than `h`.
fn leg(from: f64, to: f64, h: f64) -> Vec<f64> {
    let n = ((to - from).abs() / h).ceil().max(1.0) as usize;
    (1..=n)
        .map(|i| {
            if i == n {
                to
            } else {
                from + (to - from) * i as f64 / n as f64
            }
        })
        .collect()
}

/// A leg of a curvature history: from, to, expected moment as a function of curvature.
type Leg<'a> = (f64, f64, Box<dyn Fn(f64) -> f64 + 'a>);

/// The Masing bookkeeping, written out by hand for the history
/// 0 → a → −a → b → c → a2 → −a2 → −a3, with c < b < a < a2 < a3 and −a < c:
/// each leg's expected moment as a function of curvature.
fn masing_history(bb: &Backbone) -> Vec<Leg<'_>> {
    let f = move |k: f64| bb.moment_at(k);
    let mb = move |kr: f64, mr: f64, k: f64| masing_branch_moment(bb, kr, mr, k);
    let (a, b, c, a2, a3) = (2.5e-3, 0.8e-3, -1.2e-3, 4.0e-3, 4.6e-3);
    let m_b = mb(-a, -f(a), b);
    let m_c = mb(b, m_b, c);
    vec![
        // Virgin loading on the backbone.
        (0.0, a, Box::new(f)),
        // Outer descending branch.
        (a, -a, Box::new(move |k| mb(a, f(a), k))),
        // Outer ascending branch, reversed at b before reaching a.
        (-a, b, Box::new(move |k| mb(-a, -f(a), k))),
        // Inner descending branch from (b, M_b) to c.
        (b, c, Box::new(move |k| mb(b, m_b, k))),
        // Inner ascending branch from (c, M_c); at κ = b the inner loop closes and the law
        // rejoins the outer ascending branch from −a, which meets the backbone at κ = a and
        // follows it beyond the previous maximum.
        (
            c,
            a2,
            Box::new(move |k| {
                if k <= b {
                    mb(c, m_c, k)
                } else if k <= a {
                    mb(-a, -f(a), k)
                } else {
                    f(k)
                }
            }),
        ),
        // Descending from the new maximum a2; it meets the backbone at −a2 and follows it.
        (
            a2,
            -a3,
            Box::new(move |k| if k >= -a2 { mb(a2, f(a2), k) } else { f(k) }),
        ),
    ]
}

fn check_history_along(direction_deg: f64) -> f64 {
    let bb = progressive_slip_backbone();
    let law = IwanLaw::from_backbone(&bb);
    let (s, c) = direction_deg.to_radians().sin_cos();
    let mut d = Driver::new(&law);
    let scale = bb.moment_at(4.6e-3);
    let mut worst: f64 = 0.0;
    for (from, to, expected) in masing_history(&bb) {
        // 0.037e-3 1/m steps: not aligned with the breakpoints.
        for k in leg(from, to, 0.037e-3) {
            let r = d.step([k * c, k * s]);
            let along = r.moment_nm[0] * c + r.moment_nm[1] * s;
            let across = -r.moment_nm[0] * s + r.moment_nm[1] * c;
            let err = (along - expected(k)).abs().max(across.abs()) / scale;
            worst = worst.max(err);
        }
    }
    worst
}

#[test]
fn uniaxial_history_follows_masing_rules() {
    // Reference: the closed-form Masing branches, hand bookkeeping of reversals, inner-loop
    // closure and rejoining the backbone (masing_history). Tolerance: 1e-9 of the moment scale
    // f(4.6e-3) at every point (measured ≈ 1e-15).
    let worst = check_history_along(0.0);
    eprintln!("uniaxial Masing history: worst error {worst:.1e} of the moment scale");
    assert!(worst <= 1e-9, "worst relative error {worst:e}");
}

#[test]
fn any_fixed_direction_gives_the_uniaxial_curve() {
    // Same history along 37° and 200°: the moment along the direction equals the 1D Masing
    // value and the transverse moment vanishes. Tolerance 1e-9 of the moment scale.
    for deg in [37.0, 200.0] {
        let worst = check_history_along(deg);
        eprintln!("history along {deg}°: worst error {worst:.1e} of the moment scale");
        assert!(worst <= 1e-9, "{deg}°: worst relative error {worst:e}");
    }
}

#[test]
fn element_parameters_are_the_slope_drops() {
    let bb = progressive_slip_backbone();
    let law = IwanLaw::from_backbone(&bb);
    // Hand values: k_j = S_{j−1} − S_j at the interior breakpoints, spring = last slope.
    let want_k = [7.0e5, 7.0e5, 5.0e5, 3.5e5, 1.5e5];
    assert_eq!(law.slip_curvatures_per_m(), &bb.curvature_per_m[1..6]);
    for (k, w) in law.element_stiffnesses_nm2().iter().zip(want_k) {
        assert!((k - w).abs() <= 1e-9 * w, "{k} vs {w}");
    }
    assert!((law.elastic_stiffness_nm2() - 1.0e5).abs() <= 1e-6);
    assert!((law.initial_stiffness_nm2() - 2.5e6).abs() <= 1e-6);
}

#[test]
fn dissipation_per_cycle_equals_closed_form() {
    // Reference: W = 8∫f − 4κa·f(κa) (loop_energy_closed_form). Tolerance 1e-9 relative, for
    // fine and for single-step half cycles (the 1D return map is exact whatever the step), and
    // along an oblique direction.
    let bb = progressive_slip_backbone();
    let law = IwanLaw::from_backbone(&bb);
    for (ka, h, deg) in [
        (2.5e-3, 0.041e-3, 0.0),
        (3.7e-3, 1.0, 0.0),
        (1.15e-3, 0.01e-3, 37.0),
    ] {
        let (s, c) = f64::to_radians(deg).sin_cos();
        let mut d = Driver::new(&law);
        for k in leg(0.0, ka, h) {
            d.step([k * c, k * s]);
        }
        d.dissipated = 0.0;
        for k in leg(ka, -ka, h).into_iter().chain(leg(-ka, ka, h)) {
            d.step([k * c, k * s]);
        }
        let want = loop_energy_closed_form(&bb, ka);
        let rel = (d.dissipated - want).abs() / want;
        eprintln!(
            "cycle κa={ka}, step {h}, {deg}°: dissipation {want:.6e} J/m, rel error {rel:.1e}"
        );
        assert!(rel <= 1e-9, "κa={ka}: {} vs {want} ({rel:e})", d.dissipated);
    }
}

/// Moment magnitude of the discrete steady state of a curvature vector of magnitude `a`
/// rotating by `dtheta` per step after radial loading, in closed form. Per slipping element
/// (κ_j < a) its plastic curvature circles at radius r with the chord from the previous
/// position, extended by κ_j, reaching κ: a² = r² + 2·r·κ_j·sin(Δθ/2) + κ_j², so
/// r = −κ_j·s + √(κ_j²s² + a² − κ_j²); the element moment k_j·κ_j lies along the chord, with
/// components (r·s + κ_j)/a along κ and r·cos(Δθ/2)/a ahead of it. Elements with κ_j > a
/// stay stuck (moment k_j·κ). As Δθ → 0 this is the continuous tractrix steady state.
fn rotating_steady_moment(law: &IwanLaw, a: f64, dtheta: f64) -> (f64, f64) {
    let (s, c) = (0.5 * dtheta).sin_cos();
    let mut along = law.elastic_stiffness_nm2() * a;
    let mut ahead = 0.0;
    let mut dissipation_per_step = 0.0;
    for (&kj, &cj) in law
        .element_stiffnesses_nm2()
        .iter()
        .zip(law.slip_curvatures_per_m())
    {
        if cj >= a {
            along += kj * a;
        } else {
            let r = -cj * s + (cj * cj * s * s + a * a - cj * cj).sqrt();
            along += kj * cj * (r * s + cj) / a;
            ahead += kj * cj * r * c / a;
            dissipation_per_step += kj * cj * 2.0 * r * s;
        }
    }
    (along.hypot(ahead), dissipation_per_step)
}

#[test]
fn rotating_curvature_reaches_closed_form_steady_state() {
    // Radial loading to |κ| = 2.0e-3 (between breakpoints: 4 elements slip, 1 sticks), then
    // 8 turns at 1° per step. Reference: the closed-form discrete steady state above. The
    // approach is a tractrix-like exponential transient, about a factor 50 per turn (measured
    // relative |M| error 6e-3 after half a turn, 1e-3 after 1 turn, 2e-5 after 2, 9e-9 after
    // 4, 4e-12 after 6, round-off from 8); the elements closest to |κ| converge slowest.
    // Tolerances: 2e-3 after 1 turn, 5e-5 after 2, and 1e-10 (constant magnitude, and the
    // dissipation per step) over turns 6–8.
    let bb = progressive_slip_backbone();
    let law = IwanLaw::from_backbone(&bb);
    let a = 2.0e-3;
    let steps_per_turn = 360;
    let dtheta = std::f64::consts::TAU / steps_per_turn as f64;
    let (m_ss, w_ss) = rotating_steady_moment(&law, a, dtheta);
    let mut d = Driver::new(&law);
    for k in leg(0.0, a, 0.05e-3) {
        d.step([k, 0.0]);
    }
    let mut turn_errors = Vec::new();
    for i in 1..=8 * steps_per_turn {
        let th = dtheta * i as f64;
        let before = d.dissipated;
        let r = d.step([a * th.cos(), a * th.sin()]);
        let err = (r.moment_magnitude_nm() - m_ss).abs() / m_ss;
        if i % steps_per_turn == 0 {
            turn_errors.push(err);
        }
        if i > 6 * steps_per_turn {
            assert!(err <= 1e-10, "step {i}: |M| error {err:e}");
            let w = d.dissipated - before;
            assert!(
                (w - w_ss).abs() <= 1e-10 * w_ss,
                "step {i}: dissipation {w} vs {w_ss}"
            );
        }
    }
    let shown: Vec<String> = turn_errors.iter().map(|e| format!("{e:.1e}")).collect();
    eprintln!("rotating: |M| relative error after each turn: {shown:?}");
    assert!(
        turn_errors[0] <= 2e-3 && turn_errors[1] <= 5e-5,
        "{shown:?}"
    );
    // The continuous (Δθ → 0) steady state is within O(Δθ) of the discrete one.
    let (m_cont, _) = rotating_steady_moment(&law, a, 0.0);
    assert!((m_cont - m_ss).abs() <= dtheta * m_ss);
}

#[test]
fn consistent_tangent_matches_finite_differences() {
    // Central differences with h = 1e-8 1/m (truncation ~ (h/κ_j)² ~ 1e-10); every element is
    // at least 1e-3·κ_j from its stick/slip switch. Tolerance 1e-6 relative to the tangent.
    let bb = progressive_slip_backbone();
    let law = IwanLaw::from_backbone(&bb);
    let slip = law.slip_curvatures_per_m().to_vec();
    let virgin = law.initial_state();
    // A biaxially slipped state: out along x to 2.5e-3, then sideways to (2.5e-3, 1.5e-3).
    let mut d = Driver::new(&law);
    for k in leg(0.0, 2.5e-3, 0.05e-3) {
        d.step([k, 0.0]);
    }
    for k in leg(0.0, 1.5e-3, 0.05e-3) {
        d.step([2.5e-3, k]);
    }
    let cases: [(&str, &IwanState, [f64; 2]); 5] = [
        ("sticking", &virgin, [0.3e-3, 0.2e-3]),
        ("slipping 1D", &virgin, [1.5e-3, 0.0]),
        ("slipping oblique", &virgin, [1.1e-3, -1.9e-3]),
        ("biaxial, mixed", &d.state, [1.9e-3, 2.4e-3]),
        ("biaxial, unloading", &d.state, [2.3e-3, 1.2e-3]),
    ];
    for (name, state, kappa) in cases {
        let margin = switch_margin(&slip, state, kappa);
        assert!(margin > 1e-3, "{name}: too close to a switch ({margin:e})");
        let mut scratch = law.initial_state();
        let err = tangent_fd_error(|k| law.respond(state, k, &mut scratch), kappa, 1e-8);
        eprintln!("Iwan tangent {name}: FD rel error {err:.1e}");
        assert!(err <= 1e-6, "{name}: tangent error {err:e}");
    }
}

#[test]
fn backbone_elastic_response_and_its_tangent() {
    let bb = progressive_slip_backbone();
    // Along a direction: M = f(|κ|)·n (reference: moment_at), relative 1e-12.
    let (s, c) = f64::to_radians(37.0).sin_cos();
    let r = backbone_elastic_response(&bb, [2.0e-3 * c, 2.0e-3 * s]);
    let f = bb.moment_at(2.0e-3);
    assert!((r.moment_nm[0] - f * c).abs() <= 1e-12 * f);
    assert!((r.moment_nm[1] - f * s).abs() <= 1e-12 * f);
    // Tangent against central differences (h = 1e-8, away from breakpoints), 1e-6 relative.
    for kappa in [
        [2.0e-3 * c, 2.0e-3 * s],
        [0.2e-3, -0.1e-3],
        [-3.5e-3, 1.0e-3],
    ] {
        let err = tangent_fd_error(|k| backbone_elastic_response(&bb, k), kappa, 1e-8);
        eprintln!("elastic tangent at {kappa:?}: FD rel error {err:.1e}");
        assert!(err <= 1e-6, "{kappa:?}: {err:e}");
    }
}

#[test]
fn zero_curvature_is_well_defined() {
    let bb = progressive_slip_backbone();
    let law = IwanLaw::from_backbone(&bb);
    let s0 = law.initial_stiffness_nm2();
    let mut trial = law.initial_state();
    let r = law.respond(&law.initial_state(), [0.0, 0.0], &mut trial);
    assert_eq!(r.moment_nm, [0.0, 0.0]);
    assert!((r.tangent_nm2[0][0] - s0).abs() <= 1e-9 * s0 && r.tangent_nm2[0][1] == 0.0);
    let e = backbone_elastic_response(&bb, [0.0, 0.0]);
    assert_eq!(e.tangent_nm2, [[2.5e6, 0.0], [0.0, 2.5e6]]);
    // Back through zero after slipping: finite moment and tangent.
    let mut d = Driver::new(&law);
    d.step([3.0e-3, 1.0e-3]);
    let r = d.step([0.0, 0.0]);
    let all = r.moment_nm.iter().chain(r.tangent_nm2.iter().flatten());
    assert!(all.into_iter().all(|x| x.is_finite()), "{r:?}");
    // A two-point (linear) backbone has no elements and is linear elastic.
    let lin = IwanLaw::from_backbone(&Backbone {
        curvature_per_m: vec![0.0, 1.0],
        moment_nm: vec![0.0, 3.0e5],
    });
    assert_eq!(lin.element_count(), 0);
    let mut t = lin.initial_state();
    let r = lin.respond(&lin.initial_state(), [1e-3, -2e-3], &mut t);
    assert!((r.moment_nm[0] - 300.0).abs() < 1e-9 && (r.moment_nm[1] + 600.0).abs() < 1e-9);
}

/// The slip length of the dissipation skips `hypot` where a component is 0: it must equal
/// `hypot` bit for bit everywhere (signed zeros, subnormals, huge, infinite and NaN values).
#[test]
fn slip_length_is_hypot_bit_for_bit() {
    let values = [
        0.0,
        -0.0,
        1e-3,
        -2.5e-4,
        5e-324,
        -1e-310,
        1.0,
        3.0,
        4.0,
        1e300,
        -1e308,
        f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];
    for &x in &values {
        for &y in &values {
            let (got, want) = (super::iwan::slip_length(x, y), x.hypot(y));
            assert!(
                got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                "slip_length({x:e}, {y:e}) = {got:e}, hypot = {want:e}"
            );
        }
    }
}
