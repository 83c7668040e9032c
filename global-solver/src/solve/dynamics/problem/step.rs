//! One step: the predictor and the start data (`begin_step`), the step's residual and
//! tangent as a [`NewtonSystem`] (inertia, damping and the mass blocks of the iteration
//! matrix, see the parent module), the converged end (`finish_step`) or its abandon.

use super::{DynamicProblem, StepState};
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::evaluation::Want;
use crate::fem::rotation::{exp_map, log_map};
use crate::solve::dynamics::chord_projection;
use crate::solve::linear::{LineFactorisation, LineMatrix, SingularMatrix};
use crate::solve::statics::newton::NewtonScratch;
use crate::solve::statics::NewtonSystem;
use nalgebra::Vector3;

impl DynamicProblem<'_> {
    /// Prepare the step from `start` over `dt`: the mass at the start configuration, the
    /// constant part p_n, and the predicted configuration (the [`super::Predictor`]'s
    /// extrapolation at free DOFs, the prescribed positions at moving ends, then the chord
    /// lengths corrected, [`Self::correct_chord_lengths`]) into `config`.
    pub(crate) fn begin_step(&mut self, start: &StepState, dt: f64, config: &mut Configuration) {
        self.work.refresh.start_step();
        let c = self.coefficients;
        let n = self.ndof();
        self.update_mass(&start.config, start.time_s);
        self.step.dt = dt;
        self.step.time_s = start.time_s + dt;
        let mut p = std::mem::take(&mut self.step.constant_part);
        p.clear();
        p.resize(n, 0.0);
        if c.alpha_m != 0.0 || c.alpha_f != 0.0 {
            // M·a_n, C·v_n (every entry written: the buffers are only sized).
            let [mut ma, mut cv] = std::mem::take(&mut self.work.start_forces);
            ma.resize(n, 0.0);
            cv.resize(n, 0.0);
            self.mass_times(&start.acceleration, &mut ma);
            self.damping_force_at_start(&start.velocity, &mut cv);
            let s = 1.0 / (1.0 - c.alpha_f);
            for i in 0..n {
                if !self.statics.constrained[i] {
                    p[i] = s * (c.alpha_m * ma[i] + c.alpha_f * (cv[i] + start.static_residual[i]));
                }
            }
            self.work.start_forces = [ma, cv];
        }
        self.step.constant_part = p;
        // Nodes that touched the seabed since the last step get their friction anchor.
        self.statics.seed_friction_anchors(&start.config);
        config.clone_from(&start.config);
        let t1 = self.step.time_s;
        let previous = self.work.previous.as_ref().filter(|p| p.0 < start.time_s);
        let jerk = |i: usize| -> Option<f64> {
            previous.map(|(t0, a0)| (start.acceleration[i] - a0[i]) / (start.time_s - t0))
        };
        for node in 0..self.statics.line.node_count() {
            let o = DOF_PER_NODE * node;
            if let Some((x0, m)) = self.end_motion(node, t1) {
                config.positions[node] = x0 + m.displacement_m;
                if let (Some(r0), Some(r1)) = (
                    self.end_rotation(node, start.time_s),
                    self.end_rotation(node, t1),
                ) {
                    // R₁ = R(t₁)·R(t₀)ᵀ·R₀: the clamp turns with its support.
                    config.rotations[node] =
                        r1.rotation * r0.rotation.inverse() * start.config.rotations[node];
                }
            } else if !self.translation_held(node) {
                for k in (0..3).filter(|&k| !self.statics.constrained[o + k]) {
                    config.positions[node][k] += self.predictor.increment(
                        &c,
                        dt,
                        start.velocity[o + k],
                        start.acceleration[o + k],
                        jerk(o + k),
                    );
                }
            }
            let mut w = Vector3::zeros();
            for k in 0..3 {
                if !self.statics.constrained[o + 3 + k] {
                    w[k] = self.predictor.increment(
                        &c,
                        dt,
                        start.velocity[o + 3 + k],
                        start.acceleration[o + 3 + k],
                        jerk(o + 3 + k),
                    );
                }
            }
            if w != Vector3::zeros() {
                config.rotations[node] = exp_map(&w) * start.config.rotations[node];
            }
        }
        self.correct_chord_lengths(start, config, t1);
        match &mut self.step.start {
            Some(s) => s.clone_from(start),
            None => self.step.start = Some(start.clone()),
        }
        for l in &mut self.loads {
            l.begin_step(t1, config);
        }
    }

    /// Move the predicted free nodes of `config` back to the chord lengths of the start of
    /// the step, each chord stretching elastically ([`chord_projection`]). A node moves
    /// against the Newton tangent's mass term `c_m·m` plus the bending stiffness
    /// `Σ 12·EI/l³` of its elements (initial EI of the law; a node of a stiffened element
    /// does not move): where bending, not inertia, holds a node over a step (the stick-stiff
    /// hysteretic pipe, a bend stiffener's short elements) the correction would only trade
    /// axial force for bending moment. A node with a held or prescribed translation stays;
    /// the rotations keep their prediction.
    fn correct_chord_lengths(&mut self, start: &StepState, config: &mut Configuration, t1: f64) {
        let c = self.coefficients;
        let c_m = c.mass_factor(self.step.dt) / c.stiffness_factor();
        let line = self.statics.line;
        let mut w = std::mem::take(&mut self.work.chords);
        if w.node_bending_stiffness.len() != line.node_count() {
            w.node_bending_stiffness = vec![0.0; line.node_count()];
            for (el, me) in line.elements.iter().zip(&line.mesh.elements) {
                let l = el.local.length_m;
                let k = if el.local.stiffener.is_some() {
                    f64::INFINITY
                } else {
                    12.0 * el.local.law.initial_stiffness_nm2() / (l * l * l)
                };
                for n in me.nodes {
                    w.node_bending_stiffness[n] += k;
                }
            }
            w.elements = line.mesh.elements.iter().map(|e| e.nodes).collect();
        }
        w.inverse_mass.clear();
        w.inverse_mass.extend(
            w.node_bending_stiffness
                .iter()
                .enumerate()
                .map(|(node, &k)| {
                    let o = DOF_PER_NODE * node;
                    let m = c_m * self.mass[node].translational.trace() / 3.0 + k;
                    let free = self.end_motion(node, t1).is_none()
                        && (0..3).all(|k| !self.statics.constrained[o + k]);
                    if free && m > 0.0 && m.is_finite() {
                        1.0 / m
                    } else {
                        0.0
                    }
                }),
        );
        w.target_m.clear();
        w.target_m.extend(
            w.elements
                .iter()
                .map(|&[a, b]| (start.config.positions[b] - start.config.positions[a]).norm()),
        );
        w.compliance_m_per_n.clear();
        w.compliance_m_per_n
            .extend(line.elements.iter().zip(&w.target_m).map(|(el, l)| {
                if el.local.ea_n > 0.0 {
                    l / el.local.ea_n
                } else {
                    f64::INFINITY
                }
            }));
        let chords = chord_projection::Chords {
            elements: &w.elements,
            target_m: &w.target_m,
            compliance_m_per_n: &w.compliance_m_per_n,
            inverse_mass: &w.inverse_mass,
        };
        chord_projection::project(&mut config.positions, &chords, &mut w.scratch);
        self.work.chords = w;
    }

    /// The second-order correction of a Newton or chord step from `start` to `config`
    /// ([`NewtonSystem::correct_step`]): the free nodes moved to the chord lengths the
    /// linearisation the step was solved with predicted
    /// ([`chord_projection::linearised_lengths`] along the chords of the configuration
    /// whose tangent was last evaluated, the factorised one: `start` for a Newton step, an
    /// earlier iterate for a chord step), with the weights and compliances of the step's
    /// predictor correction ([`Self::correct_chord_lengths`]). A transverse correction δ of
    /// a chord of length l stretches it by δ²/(2l) beyond its linearisation — with EA = 5e8
    /// N and l = 2.5 m a 3 cm correction at the whipping touchdown is 1.8e-4 m and 3.6e4 N
    /// of spurious axial force, which the next iteration would have to undo; this removes it
    /// before the iterate is evaluated, and after a chord step also the stretch the turned
    /// chords add to first order (BENCHMARKS.md, session 13). Rotations are left as the
    /// step put them.
    fn correct_step_chord_lengths(&mut self, start: &Configuration, config: &mut Configuration) {
        let w = &mut self.work.chords;
        if w.elements.is_empty() {
            return;
        }
        let along = if w.tangent_positions.len() == start.positions.len() {
            &w.tangent_positions
        } else {
            &start.positions
        };
        chord_projection::linearised_lengths(
            &w.elements,
            (&start.positions, along),
            &config.positions,
            &mut w.step_target_m,
        );
        let chords = chord_projection::Chords {
            elements: &w.elements,
            target_m: &w.step_target_m,
            compliance_m_per_n: &w.compliance_m_per_n,
            inverse_mass: &w.inverse_mass,
        };
        chord_projection::project(&mut config.positions, &chords, &mut w.scratch);
    }

    /// The converged end-of-step state (call after Newton converged at `config`; commits
    /// the history).
    pub(crate) fn finish_step(&mut self, config: &Configuration) -> StepState {
        self.kinematics(config);
        if let Some(s) = &self.step.start {
            match &mut self.work.previous {
                Some((t, a)) => {
                    *t = s.time_s;
                    a.clone_from(&s.acceleration);
                }
                None => self.work.previous = Some((s.time_s, s.acceleration.clone())),
            }
        }
        self.statics.state.commit();
        if let Some(k) = &mut self.damping.stiffness_part {
            k.commit();
        }
        StepState {
            time_s: self.step.time_s,
            config: config.clone(),
            velocity: self.work.v1.clone(),
            acceleration: self.work.a1.clone(),
            static_residual: self.work.static_residual.clone(),
        }
    }

    /// Discard the trial history (the step is retried).
    pub(crate) fn abandon_step(&mut self) {
        self.statics.state.revert();
    }

    /// Largest nodal rotation over the step (the incremental rotation vectors of the last
    /// evaluation), rad, and its node.
    pub(crate) fn largest_step_rotation(&self) -> (f64, usize) {
        self.work
            .theta
            .iter()
            .enumerate()
            .fold(
                (0.0, 0),
                |m, (i, t)| if t.norm() > m.0 { (t.norm(), i) } else { m },
            )
    }

    /// v₁, a₁ and the incremental rotation vectors at `config`: Newmark's relations on the
    /// increment at the free DOFs, the prescribed motion at the held ones.
    pub(super) fn kinematics(&mut self, config: &Configuration) {
        // In the CPU's widest vector build ([`riser_shared::simd`]).
        riser_shared::simd::dispatch(
            #[inline(always)]
            || {
                let n = self.ndof();
                let start = self.step.start.as_ref().expect("begin_step first");
                let (c, dt, t1) = (self.coefficients, self.step.dt, self.step.time_s);
                let w = &mut self.work;
                w.v1.resize(n, 0.0);
                w.a1.resize(n, 0.0);
                w.theta.resize(config.node_count(), Vector3::zeros());
                // Every DOF by Newmark's relations (no branch per DOF), then the held ones
                // overwritten by their prescribed motion below.
                let nodes = (w.v1.chunks_exact_mut(DOF_PER_NODE))
                    .zip(w.a1.chunks_exact_mut(DOF_PER_NODE))
                    .zip(start.velocity.chunks_exact(DOF_PER_NODE))
                    .zip(start.acceleration.chunks_exact(DOF_PER_NODE))
                    .zip(w.theta.iter_mut());
                for (node, ((((v1, a1), vn), an), theta)) in nodes.enumerate() {
                    let du = config.positions[node] - start.config.positions[node];
                    *theta =
                        log_map(&(config.rotations[node] * start.config.rotations[node].inverse()));
                    let dq = [du.x, du.y, du.z, theta.x, theta.y, theta.z];
                    for k in 0..DOF_PER_NODE {
                        v1[k] = c.velocity(dt, dq[k], vn[k], an[k]);
                        a1[k] = c.acceleration(dt, dq[k], vn[k], an[k]);
                    }
                }
                for node in 0..config.node_count() {
                    let o = DOF_PER_NODE * node;
                    if self.statics.constrained[o..o + DOF_PER_NODE].contains(&true) {
                        self.held_kinematics(node, t1);
                    }
                }
            },
        )
    }

    /// v₁, a₁ at the held DOFs of `node` at `t1`: its prescribed motion (translations; the
    /// rotations when it is clamped and turns), zero without one.
    fn held_kinematics(&mut self, node: usize, t1: f64) {
        let o = DOF_PER_NODE * node;
        let end = self.moving_ends.iter().find(|e| e.node == node);
        let prescribed = end.map(|e| e.motion.at(t1));
        let turning = end
            .filter(|_| self.statics.constrained[o + 3])
            .and_then(|e| e.motion.rotation_at(t1));
        let w = &mut self.work;
        for k in (0..DOF_PER_NODE).filter(|&k| self.statics.constrained[o + k]) {
            let (v, a) = match (&prescribed, k < 3) {
                (Some(m), true) => (m.velocity_m_per_s[k], m.acceleration_m_per_s2[k]),
                (Some(_), false) => turning.map_or((0.0, 0.0), |r| {
                    (
                        r.angular_velocity_rad_per_s[k - 3],
                        r.angular_acceleration_rad_per_s2[k - 3],
                    )
                }),
                _ => (0.0, 0.0),
            };
            w.v1[o + k] = v;
            w.a1[o + k] = a;
        }
    }
}

impl NewtonSystem for DynamicProblem<'_> {
    fn correct_step(&mut self, start: &Configuration, config: &mut Configuration) {
        if self.step_correction {
            self.correct_step_chord_lengths(start, config);
        }
    }

    /// The step's residual (module documentation of the parent) and, as `want` asks, its
    /// iteration matrix `K + c_d·C + c_m·M`.
    fn evaluate_for(&mut self, config: &Configuration, out: &mut Assembly, want: Want) {
        let refresh = self.refreshes(want);
        let counts = &mut self.evaluations;
        match want {
            Want::Tangent if refresh => counts.with_refreshed_tangent += 1,
            Want::Tangent => counts.with_tangent += 1,
            Want::Residual => counts.residual_only += 1,
        }
        if want == Want::Tangent {
            // The configuration of the tangent the next correction factorises (the
            // linearisation of a chord step, [`Self::correct_step_chord_lengths`]).
            let w = &mut self.work.chords;
            w.tangent_positions.clone_from(&config.positions);
        }
        self.kinematics(config);
        let c = self.coefficients;
        let dt = self.step.dt;
        // The stiffness part of the damping per element, assembled with the elastic forces.
        let mut damping = std::mem::take(&mut self.work.damping_local);
        damping.clear();
        if let Some(k) = &mut self.damping.stiffness_part {
            k.local_forces(self.statics.line, config, (&c, dt), want, &mut damping);
        }
        let v1 = std::mem::take(&mut self.work.v1);
        self.evaluate_elements_and_loads(config, (&v1, &damping), (want, refresh), out);
        self.work.v1 = v1;
        self.work.damping_local = damping;
        let n = self.ndof();
        // f_int − f_ext without the damping force.
        self.work.static_residual.clear();
        self.work.static_residual.extend_from_slice(&out.residual);
        if let Some(k) = &mut self.damping.stiffness_part {
            k.set_trial_force(&out.extra_force);
            for (r, f) in self.work.static_residual.iter_mut().zip(k.trial_force()) {
                *r -= f;
            }
        }

        let ratio = (1.0 - c.alpha_m) / (1.0 - c.alpha_f);
        let c_m = c.mass_factor(dt) / c.stiffness_factor();
        let c_d = c.gamma / (c.beta * dt);
        let a0 = self.damping.mass_coefficient_per_s;

        // Inertia M·a₁ and damping C·v₁ into the residual.
        let mut inertia = std::mem::take(&mut self.work.inertia);
        inertia.resize(n, 0.0);
        self.mass_times(&self.work.a1, &mut inertia);
        let constrained = &self.statics.constrained;
        for i in 0..n {
            let w = if constrained[i] { 1.0 } else { ratio };
            out.residual[i] += w * inertia[i] + self.step.constant_part[i];
        }
        if a0 != 0.0 {
            self.mass_times(&self.work.v1, &mut inertia);
            for (r, mv) in out.residual.iter_mut().zip(&inertia) {
                *r += a0 * mv;
            }
        }
        self.work.inertia = inertia;
        self.finish_iteration_matrix((want, refresh), c_m + c_d * a0, out);
    }

    fn constrained(&self) -> &[bool] {
        &self.statics.constrained
    }

    /// An iterate stretched ten times beyond the plausible bound
    /// ([`crate::solve::dynamics::step_check::diverged_iterate`]).
    fn iterate_diverged(&self, work: &Assembly) -> bool {
        crate::solve::dynamics::step_check::diverged_iterate(self.statics.line, work)
    }

    fn take_newton_scratch(&mut self) -> NewtonScratch {
        self.work.newton.take().unwrap_or_default()
    }

    fn keep_newton_scratch(&mut self, scratch: NewtonScratch) {
        self.work.newton = Some(scratch);
    }

    /// The line matrix's block LU with the factorisation work space kept between
    /// iterations and steps (band LU with partial pivoting when a block pivot is too small).
    fn solve_linear(
        &mut self,
        tangent: &mut LineMatrix,
        b: &mut [f64],
    ) -> Result<(), SingularMatrix> {
        self.work.factorisation.factorise(tangent)?;
        self.work.factorisation.solve_in_place(b)
    }
    fn kept_factorisation(&mut self) -> Option<&mut LineFactorisation> {
        self.chord_steps.then_some(&mut self.work.factorisation)
    }
}
