//! The forces on a line state split by kind, for the energy bookkeeping
//! ([`super::energy::EnergyBalance`]): the step's residual `f_int − f_ext` holds them all in
//! one vector; here each cheap external kind is evaluated on its own at the converged state,
//! and the internal force and the seabed's are those the step's last Newton evaluation
//! assembled at that state ([`Assembly::internal_force`], [`Assembly::seabed_force`]: Newton
//! evaluates the residual after its last correction, so they are the forces of the
//! converged state and of `r`). The sea's load (drag, fluid inertia and, with waves, the
//! buoyancy under the instantaneous surface) is what the residual holds besides them,
//! `f_sea = f_int − r − Σ_kinds f_kind`; the trapezoidal work is linear in the force, so the
//! bookkeeping takes the sea's work as that same remainder of the works and no sea force is
//! formed.
//!
//! Kinds: weight in air, still-water buoyancy (when the weight carries it), point loads at
//! their dynamic factors and the harmonic forces, seabed normal penalty, seabed friction, end
//! springs, and the internal force. All as external forces on the line (the internal one as
//! `f_int`), 6 per node (N, N·m).

use super::excitation::HarmonicForce;
use super::DynamicProblem;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::loads::seabed::FrictionAnchor;
use crate::loads::{ChordInput, ElementLoad, Weight};

/// The kinds of force whose work is reported, in the order of [`ForcesByKind::kinds`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Gravity,
    Buoyancy,
    PointLoads,
    SeabedNormal,
    SeabedFriction,
    EndSprings,
    /// The internal (element) force, `f_int`, not an external load.
    Internal,
}

/// Number of [`Kind`]s.
pub const KINDS: usize = 7;

/// The DOFs where the force of a kind may be non-zero (it is +0.0 at the others).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum Reach {
    /// Zero everywhere (no load of the kind on the line).
    #[default]
    Nowhere,
    /// The vertical (z) translations only: the weight and the still-water buoyancy.
    Vertical,
    /// Any DOF.
    Anywhere,
}

/// One force vector per [`Kind`] (index `kind as usize`).
#[derive(Debug, Clone, Default)]
pub struct ForcesByKind {
    pub kinds: [Vec<f64>; KINDS],
    /// Where each kind may be non-zero in the last evaluation.
    reach: [Reach; KINDS],
}

impl ForcesByKind {
    /// The force of `kind`.
    pub fn of(&self, kind: Kind) -> &[f64] {
        &self.kinds[kind as usize]
    }

    /// Where the force of `kind` may be non-zero ([`Reach`]).
    pub fn reach(&self, kind: Kind) -> Reach {
        self.reach[kind as usize]
    }

    /// Size every kind to `n` DOFs and zero what the evaluation accumulates into: the z
    /// entries of the weight and buoyancy (their other entries are never written), the
    /// point loads, end springs and friction when the line has them; the internal and (with
    /// a seabed) seabed normal forces are written whole, the kinds the line has none
    /// of stay zero from their first sizing. Sets [`Self::reach`].
    fn prepare(&mut self, n: usize, point_loads: bool, end_springs: bool, seabed: (bool, bool)) {
        use Reach::{Anywhere, Nowhere, Vertical};
        let reach = |present: bool| if present { Anywhere } else { Nowhere };
        self.reach[Kind::Gravity as usize] = Vertical;
        self.reach[Kind::Buoyancy as usize] = Vertical;
        self.reach[Kind::PointLoads as usize] = reach(point_loads);
        self.reach[Kind::SeabedNormal as usize] = reach(seabed.0);
        self.reach[Kind::SeabedFriction as usize] = reach(seabed.0 && seabed.1);
        self.reach[Kind::EndSprings as usize] = reach(end_springs);
        self.reach[Kind::Internal as usize] = Anywhere;
        let accumulated = [Kind::PointLoads, Kind::EndSprings, Kind::SeabedFriction];
        for (k, v) in self.kinds.iter_mut().enumerate() {
            if v.len() != n {
                v.clear();
                v.resize(n, 0.0);
            } else if self.reach[k] == Vertical {
                v.iter_mut()
                    .skip(2)
                    .step_by(DOF_PER_NODE)
                    .for_each(|x| *x = 0.0);
            } else if self.reach[k] == Anywhere && accumulated.iter().any(|&a| a as usize == k) {
                v.fill(0.0);
            }
        }
    }

    /// Evaluate every kind at `config` and time `time_s` of `p` (its committed history: call
    /// after the step converged), with the evaluation `a` at `config` (the last of the
    /// step's Newton iterations: its internal and seabed forces are taken as they are, no
    /// second pass over the elements or the seabed) and the harmonic forces `harmonic` of
    /// the run.
    pub(crate) fn evaluate(
        &mut self,
        p: &DynamicProblem<'_>,
        config: &Configuration,
        time_s: f64,
        a: &Assembly,
        harmonic: &[HarmonicForce],
    ) {
        let line = p.statics.line;
        let n = line.dof_count();
        let seabed = line.seabed.as_ref();
        self.prepare(
            n,
            !line.point_loads.is_empty() || !harmonic.is_empty(),
            line.ends.iter().any(|e| e.springs.is_some()),
            (
                seabed.is_some(),
                seabed.is_some_and(|sb| sb.load.friction.is_some()),
            ),
        );
        self.weight_and_buoyancy(p, config);
        let k = &mut self.kinds[Kind::PointLoads as usize];
        for (l, &f) in line.point_loads.iter().zip(&p.statics.point_load_factors) {
            let o = DOF_PER_NODE * l.node;
            for i in 0..3 {
                k[o + i] += f * l.force_n[i];
                k[o + 3 + i] += f * l.moment_nm[i];
            }
        }
        for h in harmonic {
            let f = h.force_n(time_s);
            for &(node, w) in &h.shares {
                for i in 0..3 {
                    k[DOF_PER_NODE * node + i] += w * f[i];
                }
            }
        }
        let s = &mut self.kinds[Kind::EndSprings as usize];
        for spring in line.ends.iter().filter_map(|e| e.springs.as_ref()) {
            let (f, m) = spring.load_on_line(config);
            let o = DOF_PER_NODE * spring.node;
            for i in 0..3 {
                s[o + i] += f[i];
                s[o + 3 + i] += m[i];
            }
        }
        self.seabed(p, config, a);
        self.kinds[Kind::Internal as usize].copy_from_slice(&a.internal_force);
    }

    /// The weight in air (−½·f·w·l on the z of each node of an element, as
    /// [`crate::loads::Weight`]) and the still-water buoyancy of the weight's load less it.
    fn weight_and_buoyancy(&mut self, p: &DynamicProblem<'_>, config: &Configuration) {
        let line = p.statics.line;
        let factor = p.statics.weight_factor;
        let with_buoyancy = Weight {
            factor,
            buoyancy: !p.statics.buoyancy_elsewhere,
        };
        for (ei, (e, m)) in line.elements.iter().zip(&line.mesh.elements).enumerate() {
            let half = 0.5 * factor * e.weight_in_air_n_per_m * e.local.length_m;
            let input = ChordInput {
                element: ei,
                x1: &config.positions[m.nodes[0]],
                x2: &config.positions[m.nodes[1]],
                velocities: None,
            };
            let total = with_buoyancy.chord_load(line, &input);
            for (a, &node) in m.nodes.iter().enumerate() {
                let dof = DOF_PER_NODE * node + 2;
                self.kinds[Kind::Gravity as usize][dof] -= half;
                if let Some(c) = &total {
                    self.kinds[Kind::Buoyancy as usize][dof] += c.force_n[3 * a + 2] + half;
                }
            }
        }
    }

    /// The seabed's force split into its normal part and its friction: the total as the
    /// converged evaluation `a` assembled it ([`Assembly::seabed_force`]), the friction at
    /// every node recomputed from that evaluation's nodal normal forces, contact lengths and
    /// pipe directions and the committed anchors
    /// ([`crate::loads::seabed::SeabedFriction::nodal`]), the normal part the rest.
    fn seabed(&mut self, p: &DynamicProblem<'_>, config: &Configuration, a: &Assembly) {
        let line = p.statics.line;
        let Some(sb) = &line.seabed else { return };
        let nodes = &p.statics.state.nodes.committed;
        self.kinds[Kind::SeabedNormal as usize].copy_from_slice(&a.seabed_force);
        let Some(params) = sb.load.friction else {
            return;
        };
        let [normal, friction] = self
            .kinds
            .get_disjoint_mut([Kind::SeabedNormal as usize, Kind::SeabedFriction as usize])
            .expect("two kinds");
        let contact = &a.seabed;
        for (i, &n) in contact.normal_force_n().iter().enumerate() {
            if n <= 0.0 {
                continue;
            }
            let mut trial = FrictionAnchor::default();
            let f = params.nodal(
                &sb.surface,
                &config.positions[i],
                &contact.pipe_direction()[i],
                n,
                contact.contact_length_m()[i],
                &nodes[i].friction_anchor_m.into(),
                &mut trial,
            );
            for k in 0..3 {
                friction[DOF_PER_NODE * i + k] = f.force_n[k];
                normal[DOF_PER_NODE * i + k] -= f.force_n[k];
            }
        }
    }
}
