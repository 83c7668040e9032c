//! Time-integration schemes of the Newmark family, written as the coefficients of one
//! generalised-α step (Chung & Hulbert 1993, J. Appl. Mech. 60:371–375).
//!
//! The discrete equation of motion at step n → n+1 is
//!
//! ```text
//! (1−α_m)·M·a_{n+1} + α_m·M·a_n + (1−α_f)·[C·v_{n+1} + f_int(q_{n+1}) − f_ext(t_{n+1})]
//!                                + α_f ·[C·v_n     + f_int(q_n)     − f_ext(t_n)]     = 0
//! ```
//!
//! with the Newmark relations for the increment Δq = q_{n+1} − q_n
//!
//! ```text
//! a_{n+1} = Δq/(β·Δt²) − v_n/(β·Δt) − (1/(2β) − 1)·a_n
//! v_{n+1} = γ/(β·Δt)·Δq + (1 − γ/β)·v_n + Δt·(1 − γ/(2β))·a_n
//! ```
//!
//! The internal force is averaged between the two ends of the step rather than evaluated at an
//! intermediate configuration (the "generalised trapezoidal" form used for nonlinear
//! structures, e.g. Erlicher, Bonaventura & Bursi 2002, Comput. Mech. 28:83–104), so that
//! nodal rotations are only ever evaluated at converged or trial end-of-step states.
//! With α_m = α_f = 0, β = 1/4, γ = 1/2 the step is Newmark's average acceleration
//! (trapezoidal) rule, unconditionally stable and energy conserving for linear systems.
//!
//! For rotational degrees of freedom Δq is the spatial incremental rotation vector of the
//! node over the step (R_{n+1} = exp(Δθ̂)·R_n), and v, a are spatial angular velocity and
//! acceleration; with an isotropic nodal rotary inertia there is no gyroscopic term.

/// Which member of the family, as named in the model file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scheme {
    /// Newmark with user β, γ (β = 1/4, γ = 1/2: average acceleration).
    Newmark { beta: f64, gamma: f64 },
    /// Chung–Hulbert generalised-α with spectral radius at infinite frequency ρ∞ ∈ [0, 1].
    GeneralisedAlpha { rho_infinity: f64 },
}

/// The four coefficients of a generalised-α step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    pub alpha_m: f64,
    pub alpha_f: f64,
    pub beta: f64,
    pub gamma: f64,
}

impl Scheme {
    /// Newmark's average acceleration rule (β = 1/4, γ = 1/2).
    pub const AVERAGE_ACCELERATION: Scheme = Scheme::Newmark {
        beta: 0.25,
        gamma: 0.5,
    };

    /// The step coefficients. For generalised-α (Chung & Hulbert eq. 25, 17, 20):
    /// α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ − α_m + α_f, β = ¼(1 − α_m + α_f)².
    pub fn coefficients(&self) -> Coefficients {
        match *self {
            Scheme::Newmark { beta, gamma } => Coefficients {
                alpha_m: 0.0,
                alpha_f: 0.0,
                beta,
                gamma,
            },
            Scheme::GeneralisedAlpha { rho_infinity: r } => {
                let alpha_m = (2.0 * r - 1.0) / (r + 1.0);
                let alpha_f = r / (r + 1.0);
                let gamma = 0.5 - alpha_m + alpha_f;
                let beta = 0.25 * (1.0 - alpha_m + alpha_f).powi(2);
                Coefficients {
                    alpha_m,
                    alpha_f,
                    beta,
                    gamma,
                }
            }
        }
    }
}

impl Coefficients {
    /// a_{n+1} from the increment Δq and the start-of-step velocity and acceleration
    /// (the factors 1/(β·Δt²) and 1/(β·Δt) as products: a loop over the DOFs of one step
    /// takes their divisions once).
    #[inline]
    pub fn acceleration(&self, dt: f64, dq: f64, v_n: f64, a_n: f64) -> f64 {
        dq * (1.0 / (self.beta * dt * dt))
            - v_n * (1.0 / (self.beta * dt))
            - (0.5 / self.beta - 1.0) * a_n
    }

    /// v_{n+1} from the increment Δq and the start-of-step velocity and acceleration.
    #[inline]
    pub fn velocity(&self, dt: f64, dq: f64, v_n: f64, a_n: f64) -> f64 {
        self.gamma / (self.beta * dt) * dq
            + (1.0 - self.gamma / self.beta) * v_n
            + dt * (1.0 - 0.5 * self.gamma / self.beta) * a_n
    }

    /// Predictor Δq = Δt·v_n + Δt²/2·a_n (constant-acceleration extrapolation), the
    /// starting guess of the Newton iterations of a step.
    #[inline]
    pub fn predictor(&self, dt: f64, v_n: f64, a_n: f64) -> f64 {
        dt * v_n + 0.5 * dt * dt * a_n
    }

    /// Factor on M in the effective tangent: ∂[(1−α_m)·M·a_{n+1}]/∂Δq = (1−α_m)/(β·Δt²)·M.
    #[inline]
    pub(crate) fn mass_factor(&self, dt: f64) -> f64 {
        (1.0 - self.alpha_m) / (self.beta * dt * dt)
    }

    /// Factor on C in the effective tangent: (1−α_f)·γ/(β·Δt).
    #[inline]
    fn damping_factor(&self, dt: f64) -> f64 {
        (1.0 - self.alpha_f) * self.gamma / (self.beta * dt)
    }

    /// Factor on the stiffness (and on all end-of-step force terms): (1−α_f).
    #[inline]
    pub(crate) fn stiffness_factor(&self) -> f64 {
        1.0 - self.alpha_f
    }
}

/// One step of the scheme for a linear single-degree-of-freedom oscillator
/// m·a + c·v + k·q = f(t), solved exactly (no iteration): the reference recurrence that the
/// nonlinear solver must reproduce on a linear model. Returns (q, v, a) at t_{n+1}.
#[allow(clippy::too_many_arguments)]
pub fn linear_sdof_step(
    coef: &Coefficients,
    dt: f64,
    m: f64,
    c: f64,
    k: f64,
    state: (f64, f64, f64),
    f_n: f64,
    f_n1: f64,
) -> (f64, f64, f64) {
    let (q, v, a) = state;
    // Residual is linear in Δq: r(Δq) = r0 + K_eff·Δq.
    let r_at = |dq: f64| {
        let a1 = coef.acceleration(dt, dq, v, a);
        let v1 = coef.velocity(dt, dq, v, a);
        (1.0 - coef.alpha_m) * m * a1
            + coef.alpha_m * m * a
            + (1.0 - coef.alpha_f) * (c * v1 + k * (q + dq) - f_n1)
            + coef.alpha_f * (c * v + k * q - f_n)
    };
    let k_eff =
        coef.mass_factor(dt) * m + coef.damping_factor(dt) * c + coef.stiffness_factor() * k;
    let dq = -r_at(0.0) / k_eff;
    (
        q + dq,
        coef.velocity(dt, dq, v, a),
        coef.acceleration(dt, dq, v, a),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Average acceleration on an undamped linear oscillator conserves ½mv² + ½kq² exactly
    /// (to round-off) for any Δt.
    #[test]
    fn average_acceleration_conserves_energy() {
        let coef = Scheme::AVERAGE_ACCELERATION.coefficients();
        let (m, k) = (2.0, 50.0);
        let mut s = (0.1, 0.0, -k * 0.1 / m);
        let e0 = 0.5 * k * s.0 * s.0;
        for _ in 0..10_000 {
            s = linear_sdof_step(&coef, 0.37, m, 0.0, k, s, 0.0, 0.0);
        }
        let e = 0.5 * m * s.1 * s.1 + 0.5 * k * s.0 * s.0;
        assert!((e - e0).abs() < 1e-10 * e0, "energy {e} vs {e0}");
    }

    /// Average acceleration's period elongation: ω̄Δt = 2·atan(ωΔt/2) (Hughes 1987 §9.3).
    #[test]
    fn average_acceleration_period_matches_closed_form() {
        let coef = Scheme::AVERAGE_ACCELERATION.coefficients();
        let (m, k, dt) = (1.0, 1.0, 0.5_f64);
        let omega_bar = 2.0 * (0.5 * dt).atan() / dt;
        let mut s = (1.0, 0.0, -1.0);
        for n in 1..=200 {
            s = linear_sdof_step(&coef, dt, m, 0.0, k, s, 0.0, 0.0);
            let exact = (omega_bar * dt * n as f64).cos();
            assert!((s.0 - exact).abs() < 1e-9, "step {n}: {} vs {exact}", s.0);
        }
    }

    /// Generalised-α: second-order accurate, and its spectral radius as ωΔt → ∞ is ρ∞
    /// (Chung & Hulbert 1993): the amplitude of a very stiff oscillator decays by ρ∞ per step.
    #[test]
    fn generalised_alpha_high_frequency_dissipation_is_rho_infinity() {
        for rho in [0.0, 0.4, 0.8, 1.0] {
            let coef = Scheme::GeneralisedAlpha { rho_infinity: rho }.coefficients();
            assert!((coef.gamma - (0.5 - coef.alpha_m + coef.alpha_f)).abs() < 1e-15);
            // Growth rate over many steps of an extremely stiff oscillator (ωΔt = 1e6): the
            // amplification matrix has a double eigenvalue −ρ∞ there, so measure the mean
            // log-decrement between steps 1000 and 3000 (the n·ρⁿ factor adds < 1e-3).
            let (m, k, dt) = (1.0_f64, 1.0e12_f64, 1.0);
            let w = (k / m).sqrt();
            let norm = |s: (f64, f64, f64)| s.0.abs() + s.1.abs() / w + s.2.abs() / (w * w);
            let mut s = (1.0, 0.0, -k);
            let mut log_amp = 0.0;
            let mut log_at_1000 = 0.0;
            for n in 1..=3000 {
                s = linear_sdof_step(&coef, dt, m, 0.0, k, s, 0.0, 0.0);
                let a = norm(s);
                if a == 0.0 {
                    break;
                }
                log_amp += a.ln();
                s = (s.0 / a, s.1 / a, s.2 / a);
                if n == 1000 {
                    log_at_1000 = log_amp;
                }
            }
            if rho > 0.0 {
                let ratio = ((log_amp - log_at_1000) / 2000.0).exp();
                assert!(
                    (ratio - rho).abs() < 1e-3 * rho.max(0.1),
                    "rho {rho}: ratio {ratio}"
                );
            } else {
                assert!(norm(s) == 0.0 || log_amp < -60.0, "rho 0 must annihilate");
            }
        }
    }

    /// Second-order accuracy: halving Δt divides the phase error by ~4.
    #[test]
    fn generalised_alpha_is_second_order() {
        let coef = Scheme::GeneralisedAlpha { rho_infinity: 0.4 }.coefficients();
        let err = |dt: f64| {
            let n = (10.0 / dt).round() as usize;
            let mut s = (1.0, 0.0, -1.0);
            for _ in 0..n {
                s = linear_sdof_step(&coef, dt, 1.0, 0.0, 1.0, s, 0.0, 0.0);
            }
            (s.0 - (10.0f64).cos()).abs()
        };
        let (e1, e2) = (err(0.02), err(0.01));
        let order = (e1 / e2).log2();
        assert!((order - 2.0).abs() < 0.15, "order {order} ({e1}, {e2})");
    }
}
