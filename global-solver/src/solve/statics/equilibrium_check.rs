//! Is a converged static state a true, stable, physically plausible equilibrium?
//!
//! Newton can converge to any root of the out-of-balance: a line folded back on itself in
//! compression balances its forces as well as the catenary does. After each stage the
//! converged state is checked:
//! - **Stability** — everywhere (on and off the seabed, with friction, current drag and
//!   tension-dependent bending tables) except where a point moment acts (not conservative:
//!   see [`applies_point_moments`]), the inertia of the symmetric *stability tangent*
//!   ([`super::stability_tangent`]: elastic + geometric + normal contact, friction frozen at
//!   the converged state as stick springs or, at sliding nodes, on its loading branch,
//!   current drag as a dead load). By Sylvester's law of inertia the signs of the pivots of
//!   K = L·D·Lᵀ are those of its eigenvalues (Golub & Van Loan §8.1), and any negative pivot
//!   is a direction of negative second-order work, an unstable equilibrium (Bažant &
//!   Cedolin ch. 10; Hill 1958). Cost: one evaluation and one band L·D·Lᵀ
//!   ([`super::symmetric_band`]): 0.5–1 ms at 240 elements, 15–25 ms at 2 400.
//!
//!   Why not the symmetric part of the Newton tangent (the former check, skipped on the
//!   seabed for this reason): on the seed free hang (linear bending) at 2 400 elements it
//!   has one negative pivot (−0.192 of its diagonal, θy at s = 63.65 m; at 240 elements
//!   −0.369 at s = 63.5 m) in the stages where the grounded part slides, but none at the
//!   same configuration when the friction is evaluated from the committed anchors (every
//!   contact node sticking, couplings included), none without friction, none with the
//!   frozen friction. The negative pivot is the friction of the *sliding* nodes in the last
//!   Newton iteration: the exact return-map tangent of a non-associated Coulomb law
//!   (force ∝ N, anisotropic μ_a ≠ μ_l, direction following the pipe) is unsymmetric and
//!   its symmetric part is indefinite. It is neither the element geometric stiffness, nor
//!   the normal penalty, nor round-off (−0.19 of the diagonal is 2e7 times the threshold
//!   [`NEGATIVE_PIVOT_RELATIVE`]). A pivot's DOF is where
//!   the elimination order meets the negative direction, not where the mode lives; the
//!   mode is located by inverse iteration (the eigenvector of the eigenvalue nearest zero).
//! - **Plausibility** — bounds no riser, umbilical or cable reaches in an elastic static
//!   state: axial strain ≤ [`MAX_AXIAL_STRAIN`]; κ·D/2 ≤ [`MAX_BENDING_STRAIN`] (bending
//!   radius not below the outer radius; D the contact diameter, the outer diameter unless set); a
//!   rotation κ·l over one element ≤ [`MAX_ELEMENT_TURN_RAD`] (beyond it the element no
//!   longer resolves the shape: a fold); compression ≤ the element's Euler load π²·EI/l²
//!   (pinned-pinned, the smallest) — a compression the bending stiffness cannot carry.

use super::newton::NewtonSystem;
use super::problem::StaticProblem;
use super::stability_tangent::{stability_tangent, stability_tangent_with, FrictionInCheck};
use super::symmetric_band::{LdlFactors, SymmetricBand};
use crate::fem::assembly::Assembly;
use crate::fem::configuration::Configuration;
use crate::fem::line_model::LineModel;

/// Largest axial strain of a plausible static state (5 %: steel yields at 0.2 %, the
/// polymers of a flexible pipe and synthetic ropes stay within a few per cent elastically).
pub(crate) const MAX_AXIAL_STRAIN: f64 = 0.05;
/// Largest κ·D/2: a bending radius below the outer radius D/2 makes the cross-section
/// overlap itself (geometrically impossible, whatever the material); 1 % above that limit so
/// that a line bent exactly to it (the closed-form roll-up tests) is not refused for the
/// discretisation's round-off.
const MAX_BENDING_STRAIN: f64 = 1.01;
/// Largest change of direction over one element, rad (a quarter turn: a coarse but true
/// large-deflection mesh turns ≈ 1 rad per element; the folds met turn 7–14 rad).
const MAX_ELEMENT_TURN_RAD: f64 = std::f64::consts::FRAC_PI_2;

/// Why a converged state is not accepted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Rejection {
    #[error("unstable equilibrium: the tangent has {count} negative eigenvalue(s), the softest mode largest at node {node} (arc length {arc_length_m:.3} m) — a direction in which the line would snap away")]
    Unstable {
        count: usize,
        node: usize,
        arc_length_m: f64,
    },
    #[error("implausible state at arc length {arc_length_m:.3} m (element {element}): {what}")]
    Implausible {
        element: usize,
        arc_length_m: f64,
        what: String,
    },
}

impl Rejection {
    /// What usually leads there and how to avoid it.
    pub fn hint(&self) -> &'static str {
        "a false equilibrium (e.g. a line folded in compression): apply the weight in a \
         stage of its own, move the ends in more increments, or start from the catenary \
         (\"initial_shape\": \"catenary\")"
    }
}

/// Check the converged state `config` of `problem` (its history committed) whose
/// evaluation is `a` (residual and tangent at the converged configuration): plausibility,
/// then stability by the inertia of the stability tangent
/// ([`super::stability_tangent`]), one extra evaluation and one L·D·Lᵀ.
pub(crate) fn check_equilibrium(
    problem: &mut StaticProblem<'_>,
    config: &Configuration,
    a: &Assembly,
) -> Result<(), Rejection> {
    let line = problem.line;
    plausibility(line, a)?;
    if applies_point_moments(problem) {
        return Ok(());
    }
    let t0 = std::time::Instant::now();
    let mut scratch = a.clone();
    let k = stability_tangent(problem, config, &mut scratch);
    let f = k.factorise(NEGATIVE_PIVOT_RELATIVE);
    if log::log_enabled!(log::Level::Debug) {
        log::debug!(
            "stability check of {} DOFs: {:.1} ms (one evaluation, one L·D·Lᵀ)",
            k.size(),
            1e3 * t0.elapsed().as_secs_f64()
        );
        log_diagnosis(problem, config, a, &scratch, &f);
    }
    if f.negative > 0 {
        let node = softest_mode_node(&f, &problem.constrained).unwrap_or(0);
        return Err(Rejection::Unstable {
            count: f.negative,
            node,
            arc_length_m: line.mesh.arc_length_m[node],
        });
    }
    Ok(())
}

/// A point moment acts (a dead moment about a fixed axis: not conservative in 3D, its
/// load stiffness is unsymmetric and no potential exists, so the static — divergence —
/// criterion does not decide stability; Ziegler, *Principles of Structural Stability*,
/// ch. 1; Argyris et al., Comput. Methods Appl. Mech. Eng. 17/18 (1979) 401–427). The
/// symmetric part of the tangent of a cantilever rolled into a full circle by an end moment
/// (a stable state) has one negative pivot.
fn applies_point_moments(problem: &StaticProblem<'_>) -> bool {
    problem
        .line
        .point_loads
        .iter()
        .zip(&problem.point_load_factors)
        .any(|(p, &f)| f != 0.0 && p.moment_nm.norm() > 0.0)
}

/// Debug log: the inertia of the check's tangent and of the variants that explain it (the
/// symmetric part of the Newton tangent as the last iteration assembled it, that of the
/// committed state with its friction couplings, and without friction).
fn log_diagnosis(
    problem: &mut StaticProblem<'_>,
    config: &Configuration,
    newton: &Assembly,
    committed: &Assembly,
    check: &LdlFactors,
) {
    // Newton's last evaluation may have skipped its tangent (`Want::Residual`): the
    // tangent of that state is then evaluated here (the same numbers).
    let full;
    let newton = if newton.evaluated.tangent() {
        newton
    } else {
        let mut a = newton.clone();
        problem.evaluate(config, &mut a);
        full = a;
        &full
    };
    let line = problem.line;
    let describe = |name: &str, f: &LdlFactors| {
        match f.most_negative {
        Some((i, r)) => log::debug!(
            "stability [{name}]: {} negative pivot(s), most negative {r:.3e} of its diagonal at DOF {} of node {} (s = {:.3} m)",
            f.negative,
            i % 6,
            i / 6,
            line.mesh.arc_length_m[i / 6]
        ),
        None => log::debug!("stability [{name}]: no negative pivot"),
    }
    };
    describe("check: frozen friction, dead drag", check);
    let n = line.dof_count();
    let b = crate::fem::assembly::HALF_BANDWIDTH;
    let mut k = SymmetricBand::zeros(n, b);
    for i in 0..n {
        for j in i.saturating_sub(b)..(i + b + 1).min(n) {
            k.add_symmetric_part(i, j, newton.tangent.get(i, j));
        }
    }
    for (i, held) in problem.constrained.iter().enumerate() {
        if *held {
            k.hold(i);
        }
    }
    describe(
        "symmetric part of the last Newton tangent",
        &k.factorise(NEGATIVE_PIVOT_RELATIVE),
    );
    for (name, mode) in [
        (
            "committed state, friction couplings as assembled",
            FrictionInCheck::AsAssembled,
        ),
        (
            "committed state, without friction",
            FrictionInCheck::Without,
        ),
    ] {
        let k = stability_tangent_with(problem, config, committed, mode);
        describe(name, &k.factorise(NEGATIVE_PIVOT_RELATIVE));
    }
}

/// The bounds on strain, curvature and compression (see the module documentation).
fn plausibility(line: &LineModel, a: &Assembly) -> Result<(), Rejection> {
    for (ei, (el, sf)) in line.elements.iter().zip(&a.sections).enumerate() {
        let l = el.local.length_m;
        let n = sf.effective_tension_n;
        let s = {
            let me = &line.mesh.elements[ei];
            0.5 * (line.mesh.arc_length_m[me.nodes[0]] + line.mesh.arc_length_m[me.nodes[1]])
        };
        let reject = |what: String| {
            Err(Rejection::Implausible {
                element: ei,
                arc_length_m: s,
                what,
            })
        };
        if el.local.ea_n > 0.0 {
            let strain = n / el.local.ea_n;
            if strain.abs() > MAX_AXIAL_STRAIN {
                return reject(format!(
                    "axial strain {strain:.4} (force {n:.4e} N) beyond ±{MAX_AXIAL_STRAIN}"
                ));
            }
        }
        let kappa = sf
            .curvature_per_m
            .iter()
            .map(|c| c[0].hypot(c[1]))
            .fold(0.0f64, f64::max);
        if kappa * l > MAX_ELEMENT_TURN_RAD {
            return reject(format!(
                "curvature {kappa:.4} 1/m turns the line by {:.3} rad over one {l:.3} m element (beyond {MAX_ELEMENT_TURN_RAD} rad)",
                kappa * l
            ));
        }
        let d = el.contact_diameter_m;
        if d > 0.0 && 0.5 * kappa * d > MAX_BENDING_STRAIN {
            return reject(format!(
                "curvature {kappa:.4} 1/m: bending radius {:.4} m below the pipe's outer radius {} m",
                1.0 / kappa,
                0.5 * d
            ));
        }
        let euler = std::f64::consts::PI.powi(2) * el.local.law.stick_stiffness_nm2(n) / (l * l);
        // Tolerance: compression at round-off level in a cable (EI ≈ 0) is not a state.
        let slack = 1e-9 * el.local.ea_n;
        if -n > euler + slack {
            return reject(format!(
                "compression {:.4e} N beyond the element's Euler load π²EI/l² = {euler:.4e} N",
                -n
            ));
        }
    }
    Ok(())
}

/// The node where the mode of the eigenvalue nearest zero of the factorised stability
/// tangent `f` (free DOFs) moves most, by four steps of inverse iteration from a uniform start.
fn softest_mode_node(f: &LdlFactors, constrained: &[bool]) -> Option<usize> {
    let mut x: Vec<f64> = constrained
        .iter()
        .map(|&c| if c { 0.0 } else { 1.0 })
        .collect();
    for _ in 0..4 {
        f.solve_in_place(&mut x);
        for (v, &c) in x.iter_mut().zip(constrained) {
            if c {
                *v = 0.0;
            }
        }
        let norm = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        x.iter_mut().for_each(|v| *v /= norm);
    }
    let node = x
        .chunks_exact(6)
        .map(|d| d[0].hypot(d[1]).hypot(d[2]))
        .enumerate()
        .fold(
            (0, -1.0),
            |best, (i, m)| if m > best.1 { (i, m) } else { best },
        )
        .0;
    Some(node)
}

/// A pivot below −this × the magnitude of its diagonal entry counts as negative (round-off
/// of a zero-stiffness direction stays far inside it).
const NEGATIVE_PIVOT_RELATIVE: f64 = 1e-8;

/// Number of negative eigenvalues of `k` (its negative pivots).
pub fn negative_pivots(k: &SymmetricBand) -> usize {
    k.factorise(NEGATIVE_PIVOT_RELATIVE).negative
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Symmetric part of a dense matrix, held DOFs replaced by the identity.
    fn band_from_dense(a: &[Vec<f64>], b: usize, held: &[bool]) -> SymmetricBand {
        let n = a.len();
        let mut m = SymmetricBand::zeros(n, b);
        for (i, row) in a.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                if v != 0.0 {
                    m.add_symmetric_part(i, j, v);
                }
            }
        }
        for (i, &h) in held.iter().enumerate() {
            if h {
                m.hold(i);
            }
        }
        m
    }

    /// A string of 10 nodes (x DOF only, the others held), tridiagonal 2, −1 shifted by σ:
    /// eigenvalues 2 − 2cos(kπ/11) − σ; the number of negative pivots is the number below σ,
    /// and the softest mode (σ just above
    /// the first eigenvalue: sin(πx)) is largest in the middle.
    #[test]
    fn inertia_and_softest_mode_of_a_string() {
        let nodes = 10;
        let n = 6 * nodes;
        let lambda = |k: f64| 2.0 - 2.0 * (k * std::f64::consts::PI / 11.0).cos();
        let held: Vec<bool> = (0..n).map(|i| i % 6 != 0).collect();
        for sigma in [
            -0.1,
            0.0,
            lambda(1.0) + 0.2 * (lambda(2.0) - lambda(1.0)),
            0.5,
            1.7,
            3.5,
        ] {
            let mut a = vec![vec![0.0; n]; n];
            for i in 0..nodes {
                a[6 * i][6 * i] = 2.0 - sigma;
                if i + 1 < nodes {
                    a[6 * i][6 * (i + 1)] = -1.0;
                    a[6 * (i + 1)][6 * i] = -1.0;
                }
            }
            let expect = (1..=nodes).filter(|&k| lambda(k as f64) < sigma).count();
            let k = band_from_dense(&a, 11, &held);
            assert_eq!(negative_pivots(&k), expect, "σ = {sigma}");
            if expect == 1 {
                let f = k.factorise(NEGATIVE_PIVOT_RELATIVE);
                assert!(matches!(softest_mode_node(&f, &held), Some(4 | 5)));
            }
        }
    }

    /// A held DOF removes its row and column; a skew part does not count.
    #[test]
    fn held_dofs_and_skew_parts() {
        let k = |a: [[f64; 2]; 2], held: &[bool]| {
            band_from_dense(&[a[0].to_vec(), a[1].to_vec()], 1, held)
        };
        let free = [false, false];
        assert_eq!(negative_pivots(&k([[1.0, 3.0], [-3.0, 1.0]], &free)), 0);
        assert_eq!(negative_pivots(&k([[0.1, 3.0], [3.0, 1.0]], &free)), 1);
        assert_eq!(
            negative_pivots(&k([[-5.0, 0.0], [0.0, 1.0]], &[true, false])),
            0
        );
        assert_eq!(negative_pivots(&k([[-5.0, 0.0], [0.0, -1.0]], &free)), 2);
    }
}
