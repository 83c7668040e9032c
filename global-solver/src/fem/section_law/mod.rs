//! Bending laws of a cross-section, evaluated at the element's integration points.
//!
//! A law takes the local curvature vector `[κ_y, κ_z]` (1/m, rotation rate about the element's
//! local y and z axes) and the element's current effective tension (N, for laws whose stiffness
//! depends on tension, e.g. the tension families of a `riser-bending-table/1` file) and returns
//! the bending moment `[M_y, M_z]` (N·m) and its 2×2 tangent `∂M/∂κ` (N·m²).
//!
//! Three laws:
//! - [`SectionLaw::Linear`]: `M = EI·κ`.
//! - [`SectionLaw::NonlinearElastic`]: the backbone of a bending table, loading and unloading
//!   alike, `M = f_T(|κ|)·κ/|κ|` ([`BackboneFamily`]).
//! - [`SectionLaw::Hysteretic`]: the isotropic biaxial Iwan model of the same backbone
//!   (`riser_shared::hysteresis`): in 1D exactly the Masing rules, in 2D a circular slip
//!   surface per slider element in curvature-vector space, with the exact consistent tangent.
//!
//! # Tension dependence
//! With a family of backbones tabulated at several effective tensions (same pressures), both
//! table laws interpolate in the element's current effective tension T between the two
//! bracketing cases, with the C¹ weight of `riser_shared::hysteresis::blended_weight` (linear
//! in T but for the rounded 10 % at each end of a bracket: the free energy's ∂Ψ_b/∂T, which
//! enters the axial force, is then continuous), and use the nearest case outside the
//! tabulated range. The
//! hysteretic law interpolates the *stiffnesses* of its slider elements over slip curvatures
//! common to all tensions ([`TensionFamilyLaw`]), so its backbone at T is exactly the
//! interpolated backbone (1 − w)·f_lo + w·f_hi of the nonlinear-elastic law, and its state —
//! the slip curvature vector of each slider — lives in curvature space and does not depend on
//! T: a change of tension changes the moment but never makes a stuck slider slip, dissipates
//! nothing, and needs no remapping of the state when T moves from one bracket to the next.
//!
//! # History
//! History-dependent laws keep a [`SectionState`] per integration point, in two copies: the
//! *committed* state (the last converged increment or time step), only read, and the *trial*
//! state written by each evaluation. [`crate::fem::state::StateStore`] commits or reverts with
//! `clone_from`; [`SectionState`] implements `clone_from` by copying into the existing slider
//! vector, so a commit allocates nothing as long as the containers forward `clone_from` to it
//! (a derived `Clone` does not: it clones and drops). A committed [`SectionState::Elastic`]
//! (the default) is read by the hysteretic law as its virgin state, so the stores need no
//! law-specific initialisation. [`SectionLaw::respond`] allocates only the first time a
//! trial state is used by a hysteretic law.
//!
//! # Energy
//! [`SectionLaw::dissipation`] is the energy dissipated per unit length at an integration
//! point between the committed and the trial state (slider friction work, exact for the
//! radial return). Summed as `Σ_elements Σ_g w_g·l₀·dissipation` over converged steps it is
//! the bending hysteresis energy of the line ([`element_dissipation_j`]).

pub use riser_shared::hysteresis::BackboneFamily;
pub use riser_shared::hysteresis::{
    BendingResponse, EnergyTensionDerivatives, TensionTermsResponse,
};

use riser_shared::bending_table::{Backbone, BendingTable};
use riser_shared::hysteresis::{IwanState, TensionFamilyError, TensionFamilyLaw};
use std::sync::Arc;

/// History variables of one integration point.
#[derive(Debug, Default, PartialEq)]
pub enum SectionState {
    /// No history (elastic laws), or the virgin state of a hysteretic law.
    #[default]
    Elastic,
    /// Slip curvature vectors of the sliders of a hysteretic law.
    Hysteretic(IwanState),
}

impl Clone for SectionState {
    fn clone(&self) -> Self {
        match self {
            SectionState::Elastic => SectionState::Elastic,
            SectionState::Hysteretic(s) => SectionState::Hysteretic(s.clone()),
        }
    }

    /// Copies into the existing slider vector when both are hysteretic (no allocation).
    fn clone_from(&mut self, source: &Self) {
        match (self, source) {
            (SectionState::Hysteretic(a), SectionState::Hysteretic(b)) => a.clone_from(b),
            (s, src) => *s = src.clone(),
        }
    }
}

impl SectionState {
    /// The slider state, if the point has hysteresis history.
    pub fn iwan(&self) -> Option<&IwanState> {
        match self {
            SectionState::Hysteretic(s) => Some(s),
            SectionState::Elastic => None,
        }
    }
}

/// Whether a bending table is used with or without hysteresis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableLawKind {
    /// Backbone only, loading and unloading alike.
    NonlinearElastic,
    /// Iwan / Masing hysteresis.
    Hysteretic,
}

/// The hysteretic law of a tension family: the Iwan law and the tabulated backbones it was
/// built from (for the backbone, slip stiffness and reports), plus its virgin state.
#[derive(Debug, Clone, PartialEq)]
pub struct HystereticLaw {
    /// The tension-interpolated Iwan law.
    pub iwan: TensionFamilyLaw,
    /// The tabulated backbones.
    pub backbones: BackboneFamily,
    /// Every slider unslipped (read when the committed state is [`SectionState::Elastic`]).
    virgin: IwanState,
}

impl HystereticLaw {
    /// Build from a backbone family.
    pub fn new(backbones: BackboneFamily) -> Result<Self, TensionFamilyError> {
        let iwan = TensionFamilyLaw::from_cases(
            backbones
                .tensions_n()
                .iter()
                .copied()
                .zip(backbones.backbones()),
        )?;
        let virgin = iwan.initial_state();
        Ok(HystereticLaw {
            iwan,
            backbones,
            virgin,
        })
    }

    /// The stored bending energy per unit length Ψ_b of `state` at curvature `kappa_per_m`
    /// and effective tension `tension_n`, J/m ([`TensionFamilyLaw::stored_energy_per_m`]).
    pub fn stored_energy_per_m(
        &self,
        state: &SectionState,
        kappa_per_m: [f64; 2],
        tension_n: f64,
    ) -> f64 {
        self.iwan
            .stored_energy_per_m(self.committed(state), kappa_per_m, tension_n)
    }

    /// The committed slider state, the virgin one for a point with no history yet.
    fn committed<'a>(&'a self, s: &'a SectionState) -> &'a IwanState {
        match s {
            SectionState::Hysteretic(s) => s,
            SectionState::Elastic => &self.virgin,
        }
    }
}

/// The bending law of a line type, ready to evaluate. Cloning is cheap (the table laws are
/// shared behind an [`Arc`]), so every element can hold its own copy.
#[derive(Debug, Clone, PartialEq)]
pub enum SectionLaw {
    /// `M = EI·κ` with possibly different stiffness in the two bending planes.
    Linear { ei_y_nm2: f64, ei_z_nm2: f64 },
    /// The backbone of a bending table (tension-interpolated), no hysteresis.
    NonlinearElastic(Arc<BackboneFamily>),
    /// Iwan / Masing hysteresis on the backbone of a bending table (tension-interpolated).
    Hysteretic(Arc<HystereticLaw>),
}

impl SectionLaw {
    /// Isotropic linear law.
    pub fn linear(ei_nm2: f64) -> Self {
        SectionLaw::Linear {
            ei_y_nm2: ei_nm2,
            ei_z_nm2: ei_nm2,
        }
    }

    /// A table law from a backbone family.
    pub fn from_family(
        family: BackboneFamily,
        kind: TableLawKind,
    ) -> Result<Self, TensionFamilyError> {
        Ok(match kind {
            TableLawKind::NonlinearElastic => SectionLaw::NonlinearElastic(Arc::new(family)),
            TableLawKind::Hysteretic => {
                SectionLaw::Hysteretic(Arc::new(HystereticLaw::new(family)?))
            }
        })
    }

    /// A table law from the cases `family` of `table` (indices, e.g. one entry of
    /// [`BendingTable::tension_families`]).
    pub fn from_table_family(
        table: &BendingTable,
        family: &[usize],
        kind: TableLawKind,
    ) -> Result<Self, TensionFamilyError> {
        Self::from_family(BackboneFamily::from_table_family(table, family)?, kind)
    }

    /// A table law of one backbone (no tension dependence). The backbone must be valid.
    pub fn from_backbone(
        backbone: Backbone,
        kind: TableLawKind,
    ) -> Result<Self, TensionFamilyError> {
        Self::from_family(BackboneFamily::from_cases(vec![(0.0, backbone)])?, kind)
    }

    /// The response to curvature `kappa_per_m` at effective tension `effective_tension_n`
    /// given the `committed` history; writes the updated history into `trial`. Never modifies
    /// `committed` (it is reused on cut-back). The tangent is the exact consistent tangent
    /// `∂M/∂κ` at fixed tension; see [`Self::moment_tension_derivative`] for `∂M/∂T`.
    pub fn respond(
        &self,
        committed: &SectionState,
        kappa_per_m: [f64; 2],
        effective_tension_n: f64,
        trial: &mut SectionState,
    ) -> BendingResponse {
        match self {
            SectionLaw::Linear { ei_y_nm2, ei_z_nm2 } => {
                set_elastic(trial);
                BendingResponse {
                    moment_nm: [ei_y_nm2 * kappa_per_m[0], ei_z_nm2 * kappa_per_m[1]],
                    tangent_nm2: [[*ei_y_nm2, 0.0], [0.0, *ei_z_nm2]],
                }
            }
            SectionLaw::NonlinearElastic(f) => {
                set_elastic(trial);
                f.respond(kappa_per_m, effective_tension_n)
            }
            SectionLaw::Hysteretic(h) => {
                if !matches!(trial, SectionState::Hysteretic(_)) {
                    *trial = SectionState::Hysteretic(IwanState::default());
                }
                let SectionState::Hysteretic(t) = trial else {
                    unreachable!()
                };
                h.iwan
                    .respond(h.committed(committed), kappa_per_m, effective_tension_n, t)
            }
        }
    }

    /// [`Self::respond`], [`Self::energy_tension_derivative`] and, when `with_tangent`,
    /// [`Self::moment_tension_derivative`] in one call, the same bit for bit: the hysteretic
    /// law locates its tension bracket once and walks its sliders once
    /// ([`TensionFamilyLaw::respond_with_tension_terms`]). Without `with_tangent` the hysteretic
    /// law leaves the tangent ∂M/∂κ zero, and ∂M/∂T is zero for every law.
    pub(crate) fn respond_with_tension_terms(
        &self,
        committed: &SectionState,
        kappa_per_m: [f64; 2],
        effective_tension_n: f64,
        trial: &mut SectionState,
        with_tangent: bool,
    ) -> TensionTermsResponse {
        let SectionLaw::Hysteretic(h) = self else {
            let bending = self.respond(committed, kappa_per_m, effective_tension_n, trial);
            let energy =
                self.energy_tension_derivative(committed, trial, kappa_per_m, effective_tension_n);
            // Both elastic laws' ∂²Ψ_b/∂T∂κ is their ∂M/∂T, the same computation.
            let moment_tension = if with_tangent {
                energy.d2psi_dt_dkappa
            } else {
                [0.0; 2]
            };
            return TensionTermsResponse {
                bending,
                energy,
                moment_tension,
            };
        };
        if !matches!(trial, SectionState::Hysteretic(_)) {
            *trial = SectionState::Hysteretic(IwanState::default());
        }
        let SectionState::Hysteretic(t) = trial else {
            unreachable!()
        };
        h.iwan.respond_with_tension_terms(
            h.committed(committed),
            kappa_per_m,
            effective_tension_n,
            t,
            with_tangent,
        )
    }

    /// `∂M/∂T` at fixed curvature (N·m per N of effective tension) for the response that
    /// wrote `trial` (call after [`Self::respond`] with the same curvature and tension). For a
    /// fully consistent element tangent, add `w_g·l₀·B_a·(∂M/∂T)·(∂T/∂ū)` to the
    /// (bending, axial) block. Zero for the linear law and outside the tabulated tensions.
    pub fn moment_tension_derivative(
        &self,
        trial: &SectionState,
        kappa_per_m: [f64; 2],
        effective_tension_n: f64,
    ) -> [f64; 2] {
        match self {
            SectionLaw::Linear { .. } => [0.0; 2],
            SectionLaw::NonlinearElastic(f) => {
                f.moment_tension_derivative(kappa_per_m, effective_tension_n)
            }
            SectionLaw::Hysteretic(h) => h.iwan.moment_tension_derivative(
                h.committed(trial),
                kappa_per_m,
                effective_tension_n,
            ),
        }
    }

    /// The tension derivatives of the law's stored bending energy per unit length at the
    /// trial state (call after [`Self::respond`]): with the free energy
    /// `Ψ(ε, κ, κp) = ½EA·ε² + Ψ_b(T(ε), κ, κp)`, T = EA·ε, the axial force is
    /// `EA·ε + EA·∂Ψ_b/∂T`, its derivatives `EA + EA²·∂²Ψ_b/∂T²` in ε and `EA·∂²Ψ_b/∂T∂κ` in κ,
    /// the mirror of `EA·∂M/∂T` in the (bending, axial) block: the element tangent is the
    /// Hessian of Ψ (symmetric) while no slider slips, and a closed (ε, κ) path without slip
    /// does no work. Zero for the linear law.
    pub(crate) fn energy_tension_derivative(
        &self,
        committed: &SectionState,
        trial: &SectionState,
        kappa_per_m: [f64; 2],
        effective_tension_n: f64,
    ) -> EnergyTensionDerivatives {
        match self {
            SectionLaw::Linear { .. } => EnergyTensionDerivatives::ZERO,
            SectionLaw::NonlinearElastic(f) => {
                f.energy_tension_derivative(kappa_per_m, effective_tension_n)
            }
            SectionLaw::Hysteretic(h) => h.iwan.energy_tension_derivative(
                h.committed(committed),
                h.committed(trial),
                kappa_per_m,
                effective_tension_n,
            ),
        }
    }

    /// Energy dissipated per unit length between `committed` and `trial` at effective tension
    /// `effective_tension_n`, J/m: Σ_j k_j(T)·κ_j·|Δκp_j| (slip moment × slip of each slider).
    /// Zero for the elastic laws.
    pub fn dissipation(
        &self,
        committed: &SectionState,
        trial: &SectionState,
        effective_tension_n: f64,
    ) -> f64 {
        match self {
            SectionLaw::Hysteretic(h) => h.iwan.dissipation(
                h.committed(committed),
                h.committed(trial),
                effective_tension_n,
            ),
            _ => 0.0,
        }
    }

    /// The initial (small-curvature) bending stiffness, N·m², for scaling and reporting: the
    /// largest over the bending planes and over the tabulated tensions.
    pub fn initial_stiffness_nm2(&self) -> f64 {
        match self {
            SectionLaw::Linear { ei_y_nm2, ei_z_nm2 } => ei_y_nm2.max(*ei_z_nm2),
            SectionLaw::NonlinearElastic(f) => f.max_initial_stiffness_nm2(),
            SectionLaw::Hysteretic(h) => h.backbones.max_initial_stiffness_nm2(),
        }
    }

    /// The tabulated backbones of a table law (None for the linear law).
    pub fn backbones(&self) -> Option<&BackboneFamily> {
        match self {
            SectionLaw::Linear { .. } => None,
            SectionLaw::NonlinearElastic(f) => Some(f),
            SectionLaw::Hysteretic(h) => Some(&h.backbones),
        }
    }

    /// Initial (all-stick) bending stiffness at effective tension `effective_tension_n`,
    /// N·m² (for the linear law: the larger EI).
    pub fn stick_stiffness_nm2(&self, effective_tension_n: f64) -> f64 {
        match self.backbones() {
            Some(f) => f.initial_stiffness_nm2(effective_tension_n),
            None => self.initial_stiffness_nm2(),
        }
    }

    /// Full-slip bending stiffness (the last slope of the backbone) at effective tension
    /// `effective_tension_n`, N·m², e.g. for a comparison run with linear bending at the slip
    /// stiffness. For the linear law: the larger EI.
    pub fn slip_stiffness_nm2(&self, effective_tension_n: f64) -> f64 {
        match self.backbones() {
            Some(f) => f.slip_stiffness_nm2(effective_tension_n),
            None => self.initial_stiffness_nm2(),
        }
    }

    /// Whether the law has history (hysteresis).
    pub fn is_hysteretic(&self) -> bool {
        matches!(self, SectionLaw::Hysteretic(_))
    }
}

fn set_elastic(trial: &mut SectionState) {
    if !matches!(trial, SectionState::Elastic) {
        *trial = SectionState::Elastic;
    }
}

/// Bending energy dissipated in one element between its committed and trial states, J:
/// `Σ_g w_g·l₀·dissipation_g` with the 2-point Gauss weights ½ on [0, 1] used by the element
/// ([`crate::fem::element::GAUSS_XI`]), at the element's effective tension.
pub fn element_dissipation_j(
    law: &SectionLaw,
    length_m: f64,
    committed: &[SectionState; crate::fem::state::GAUSS_POINTS],
    trial: &[SectionState; crate::fem::state::GAUSS_POINTS],
    effective_tension_n: f64,
) -> f64 {
    // The element's 2-point Gauss–Legendre rule on [0, 1] has weights ½.
    const _: () = assert!(crate::fem::state::GAUSS_POINTS == 2);
    let w = 0.5 * length_m;
    committed
        .iter()
        .zip(trial)
        .map(|(c, t)| w * law.dissipation(c, t, effective_tension_n))
        .sum()
}
