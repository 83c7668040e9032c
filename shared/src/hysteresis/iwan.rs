//! The Iwan (parallel elastic–slider) bending law, biaxial and isotropic.
//!
//! A piecewise-linear softening backbone with breakpoints κ_0 = 0 < κ_1 < … < κ_{n−1} and
//! segment slopes S_0 ≥ S_1 ≥ … ≥ S_{n−2} (the last continuing beyond κ_{n−1}) is exactly
//! M(κ) = S_{n−2}·κ + Σ_{j=1}^{n−2} k_j·min(κ, κ_j), k_j = S_{j−1} − S_j:
//! an elastic spring with the last slope in parallel with one element per interior breakpoint,
//! a spring k_j in series with a slider that slips when the spring carries k_j·κ_j
//! (Iwan 1966, J. Appl. Mech. 33; Tan, Quiggin & Sheldrake, OMAE2007-29315).
//!
//! State: each element j has a plastic (slip) curvature vector κp_j. Its elastic part
//! e_j = κ − κp_j is confined to the disc |e_j| ≤ κ_j (a circular slip surface, so the law is
//! isotropic in the plane of bending); the moment is M = S_{n−2}·κ + Σ k_j·e_j. Given a new
//! curvature, the return map is closed-form and exact for each element (radial return,
//! backward Euler): e_trial = κ − κp_j,old; if |e_trial| ≤ κ_j the element sticks, otherwise
//! e_j = κ_j·e_trial/|e_trial| and κp_j moves by (|e_trial| − κ_j) along it.
//!
//! In 1D this reproduces the Masing rules exactly for any step size, including inner loops
//! that close on the branch they left and branches that rejoin the backbone (the state of an
//! element is a 1D play operator, Masing's rules are a property of any parallel set of them).
//! Note that the state is purely kinematic (curvatures): the stiffnesses only weight it, which
//! is what lets [`super::TensionFamilyLaw`] vary them with tension.

use super::response::BendingResponse;
use super::stuck_tail::{self, StuckTail};
use crate::bending_table::Backbone;

/// The state of a hysteretic bending law at one integration point: the plastic (slip)
/// curvature vector of each slider element, 1/m. Create it with the law's `initial_state`
/// (or [`IwanState::from_plastic_curvatures`]).
///
/// A tension family's evaluation may also leave in it the sums of its certainly-stuck
/// sliders (`stuck_tail`), valid for exactly these plastic curvatures: the fields are
/// private so that nothing changes one without the other.
#[derive(Debug, Default)]
pub struct IwanState {
    /// Plastic curvature vector κp_j of each slider element, 1/m, in the law's element order.
    plastic_curvature_per_m: Vec<[f64; 2]>,
    /// The certainly-stuck sliders of this state, summed (`id` 0: none known).
    tail: StuckTail,
}

/// `clone_from` reuses the vectors (a state is copied at every commit and revert).
impl Clone for IwanState {
    fn clone(&self) -> Self {
        IwanState {
            plastic_curvature_per_m: self.plastic_curvature_per_m.clone(),
            tail: self.tail.clone(),
        }
    }

    /// With the same tail on both sides only the sliders before it are copied (the rest are
    /// equal, see `StuckTail::id`).
    fn clone_from(&mut self, source: &Self) {
        let n = source.plastic_curvature_per_m.len();
        let m = stuck_tail::differing_prefix(self.stuck_tail(), source.stuck_tail(), n);
        if m < n && self.plastic_curvature_per_m.len() == n {
            self.plastic_curvature_per_m[..m].copy_from_slice(&source.plastic_curvature_per_m[..m]);
        } else {
            self.plastic_curvature_per_m
                .clone_from(&source.plastic_curvature_per_m);
        }
        self.tail.clone_from(&source.tail);
    }
}

/// Two states are equal when their plastic curvatures are (the stuck tail is a cache).
impl PartialEq for IwanState {
    fn eq(&self, other: &Self) -> bool {
        self.plastic_curvature_per_m == other.plastic_curvature_per_m
    }
}

impl IwanState {
    /// A virgin state (every element unslipped) with `elements` elements.
    pub fn virgin(elements: usize) -> Self {
        Self::from_plastic_curvatures(vec![[0.0, 0.0]; elements])
    }

    /// The state with plastic curvature vectors `plastic_curvature_per_m` (1/m, one per
    /// slider element in the law's element order).
    pub fn from_plastic_curvatures(plastic_curvature_per_m: Vec<[f64; 2]>) -> Self {
        IwanState {
            plastic_curvature_per_m,
            tail: StuckTail::default(),
        }
    }

    /// Plastic curvature vector κp_j of each slider element, 1/m, in the law's element order.
    pub fn plastic_curvature_per_m(&self) -> &[[f64; 2]] {
        &self.plastic_curvature_per_m
    }

    /// Give `self` `elements` elements (allocates only if the size differs) and forget its
    /// stuck tail: the caller is about to overwrite the plastic curvatures.
    pub(crate) fn prepare_trial(&mut self, elements: usize) -> &mut [[f64; 2]] {
        self.tail.id = 0;
        if self.plastic_curvature_per_m.len() != elements {
            self.plastic_curvature_per_m.resize(elements, [0.0, 0.0]);
        }
        &mut self.plastic_curvature_per_m
    }

    /// The plastic curvatures before the stuck tail, to overwrite, keeping the tail (valid for
    /// the sliders after it, which are not exposed); None without a tail.
    pub(crate) fn head_before_tail_mut(&mut self) -> Option<&mut [[f64; 2]]> {
        let start = self.stuck_tail()?.start;
        Some(&mut self.plastic_curvature_per_m[..start])
    }

    /// The stuck tail, if this state has one.
    pub(crate) fn stuck_tail(&self) -> Option<&StuckTail> {
        (self.tail.id != 0).then_some(&self.tail)
    }

    /// The plastic curvatures to overwrite and the tail slot to fill, together.
    pub(crate) fn parts_mut(&mut self) -> (&mut [[f64; 2]], &mut StuckTail) {
        (&mut self.plastic_curvature_per_m, &mut self.tail)
    }
}

/// Result of the radial return of one element.
pub(crate) struct ElementReturn {
    /// New plastic curvature κp_j, 1/m.
    pub plastic: [f64; 2],
    /// Elastic curvature e_j = κ − κp_j (|e_j| ≤ κ_j), 1/m.
    pub elastic: [f64; 2],
    /// ∂e_j/∂κ: I when sticking, (κ_j/|e_trial|)·(I − n nᵀ) when slipping.
    pub tangent: [[f64; 2]; 2],
    /// Whether the element sticks (|e_trial| ≤ κ_j: `plastic` is `old`, `tangent` is I).
    pub stuck: bool,
    /// κ_j − |e_j|: how far the element's new elastic curvature is from its slip circle
    /// (0 when it slips), 1/m.
    pub margin: f64,
}

/// Radial return of one element with slip curvature `slip` (> 0) from plastic curvature
/// `old` to total curvature `kappa`. Exact (closed form) for the circular slip surface.
#[inline]
pub(crate) fn element_return(kappa: [f64; 2], old: [f64; 2], slip: f64) -> ElementReturn {
    let e = [kappa[0] - old[0], kappa[1] - old[1]];
    // Plain sqrt rather than hypot (several times faster); curvatures are far from overflow.
    let r = (e[0] * e[0] + e[1] * e[1]).sqrt();
    if r <= slip {
        return ElementReturn {
            plastic: old,
            elastic: e,
            tangent: [[1.0, 0.0], [0.0, 1.0]],
            stuck: true,
            margin: slip - r,
        };
    }
    let n = [e[0] / r, e[1] / r];
    let s = slip / r;
    ElementReturn {
        plastic: [kappa[0] - slip * n[0], kappa[1] - slip * n[1]],
        elastic: [slip * n[0], slip * n[1]],
        tangent: [
            [s * (1.0 - n[0] * n[0]), -s * n[0] * n[1]],
            [-s * n[1] * n[0], s * (1.0 - n[1] * n[1])],
        ],
        stuck: false,
        margin: 0.0,
    }
}

/// The slope drops of a backbone: (slip curvature κ_j, stiffness k_j) of each interior
/// breakpoint, and the last slope (the elastic spring). Elements with k_j = 0 exactly (collinear
/// points) are kept: a caller sharing one grid between backbones needs them in place.
pub(crate) fn slope_drops(b: &Backbone) -> (Vec<f64>, Vec<f64>, f64) {
    assert!(
        b.len() >= 2 && b.curvature_per_m.len() == b.moment_nm.len(),
        "a hysteretic law needs a validated backbone with at least 2 points"
    );
    let s = b.slopes();
    let n = s.len();
    let curv = b.curvature_per_m[1..n].to_vec();
    let k = (1..n).map(|j| s[j - 1] - s[j]).collect();
    (curv, k, s[n - 1])
}

/// Accumulate `w`·`t` into `acc` (2×2).
#[inline]
pub(crate) fn add_scaled(acc: &mut [[f64; 2]; 2], w: f64, t: &[[f64; 2]; 2]) {
    for a in 0..2 {
        for c in 0..2 {
            acc[a][c] += w * t[a][c];
        }
    }
}

/// The Iwan law of one backbone: elastic spring plus one elastic–slider element per slope drop.
#[derive(Debug, Clone, PartialEq)]
pub struct IwanLaw {
    /// Slip curvature κ_j of each element (the backbone breakpoint), 1/m.
    slip_curvature_per_m: Vec<f64>,
    /// Stiffness k_j of each element (the slope drop at its breakpoint), N·m².
    element_stiffness_nm2: Vec<f64>,
    /// Stiffness of the parallel elastic spring (the backbone's last slope), N·m².
    elastic_stiffness_nm2: f64,
}

impl IwanLaw {
    /// Build the law from a validated backbone (see the module doc). Breakpoints where the
    /// slope does not change give no element; the tiny negative slope drops that the
    /// bending-table softening tolerance admits (round-off of a sampled curve) are kept, so
    /// the backbone is reproduced exactly.
    ///
    /// # Panics
    /// If the backbone has fewer than 2 points or columns of different lengths (a bending
    /// table is validated on load, so this is a programming error).
    pub fn from_backbone(b: &Backbone) -> Self {
        let (curv, k, elastic) = slope_drops(b);
        let (slip_curvature_per_m, element_stiffness_nm2) =
            curv.into_iter().zip(k).filter(|&(_, kj)| kj != 0.0).unzip();
        IwanLaw {
            slip_curvature_per_m,
            element_stiffness_nm2,
            elastic_stiffness_nm2: elastic,
        }
    }

    /// Number of slider elements.
    pub fn element_count(&self) -> usize {
        self.slip_curvature_per_m.len()
    }

    /// Slip curvature κ_j of each element, 1/m.
    pub fn slip_curvatures_per_m(&self) -> &[f64] {
        &self.slip_curvature_per_m
    }

    /// Stiffness k_j of each element, N·m²; its slip moment is k_j·κ_j.
    pub fn element_stiffnesses_nm2(&self) -> &[f64] {
        &self.element_stiffness_nm2
    }

    /// Stiffness of the parallel elastic spring (the full-slip stiffness), N·m².
    pub fn elastic_stiffness_nm2(&self) -> f64 {
        self.elastic_stiffness_nm2
    }

    /// Initial (all-stick) bending stiffness S_0 = elastic + Σ k_j, N·m².
    pub fn initial_stiffness_nm2(&self) -> f64 {
        self.elastic_stiffness_nm2 + self.element_stiffness_nm2.iter().sum::<f64>()
    }

    /// The virgin state (no slip anywhere).
    pub fn initial_state(&self) -> IwanState {
        IwanState::virgin(self.element_count())
    }

    /// Trial response at total curvature vector `curvature` (1/m) from the `committed` state;
    /// the trial state is written into `trial` (no allocation once `trial` has the right size;
    /// the caller commits by swapping or copying it). The tangent is the exact consistent
    /// tangent of the radial return: k_j·I for sticking elements,
    /// k_j·κ_j/|κ − κp_j,old|·(I − n nᵀ) for slipping ones, plus the elastic spring.
    pub fn respond(
        &self,
        committed: &IwanState,
        curvature: [f64; 2],
        trial: &mut IwanState,
    ) -> BendingResponse {
        respond_with(
            self.elastic_stiffness_nm2,
            &self.slip_curvature_per_m,
            self.element_stiffness_nm2.iter().copied(),
            committed,
            curvature,
            trial,
        )
    }

    /// Energy dissipated per unit length between `committed` and `trial`,
    /// Σ_j k_j·κ_j·|Δκp_j| (the slip moment times the slip), J/m. Exact for the radial return.
    pub fn dissipation(&self, committed: &IwanState, trial: &IwanState) -> f64 {
        dissipation_with(
            &self.slip_curvature_per_m,
            self.element_stiffness_nm2.iter().copied(),
            committed,
            trial,
        )
    }
}

/// The common response of a parallel set of elements whose stiffnesses k_j are the items of
/// `stiffness` (one per slip curvature, in element order; an iterator so that a caller mixing
/// two stiffness rows pays no index or bounds check per element).
#[inline]
pub(crate) fn respond_with(
    elastic_stiffness: f64,
    slip: &[f64],
    stiffness: impl Iterator<Item = f64>,
    committed: &IwanState,
    curvature: [f64; 2],
    trial: &mut IwanState,
) -> BendingResponse {
    let n = slip.len();
    assert_eq!(
        committed.plastic_curvature_per_m.len(),
        n,
        "hysteresis state has the wrong number of elements for this law"
    );
    let trial_plastic = trial.prepare_trial(n);
    let mut m = [
        elastic_stiffness * curvature[0],
        elastic_stiffness * curvature[1],
    ];
    let mut t = [[elastic_stiffness, 0.0], [0.0, elastic_stiffness]];
    let pairs = committed
        .plastic_curvature_per_m
        .iter()
        .zip(trial_plastic.iter_mut());
    for ((&slip_j, (&old, new)), kj) in slip.iter().zip(pairs).zip(stiffness) {
        let r = element_return(curvature, old, slip_j);
        *new = r.plastic;
        m[0] += kj * r.elastic[0];
        m[1] += kj * r.elastic[1];
        add_scaled(&mut t, kj, &r.tangent);
    }
    BendingResponse {
        moment_nm: m,
        tangent_nm2: t,
    }
}

/// Σ_j k_j·κ_j·|Δκp_j|, J/m, with k_j the items of `stiffness` (one per slip curvature).
/// |Δκp_j| is `hypot` of the slip's components, taken as exactly 0 for a stuck element and as
/// the other component's magnitude when one component is 0 (what `hypot` returns there,
/// C99 Annex F.9.4.3, so the sum is unchanged bit for bit and most elements skip the call).
#[inline]
pub(crate) fn dissipation_with(
    slip: &[f64],
    stiffness: impl Iterator<Item = f64>,
    committed: &IwanState,
    trial: &IwanState,
) -> f64 {
    let n = slip.len();
    let before = &committed.plastic_curvature_per_m[..n];
    let after = &trial.plastic_curvature_per_m[..n];
    slip.iter()
        .zip(stiffness)
        .zip(before.iter().zip(after))
        .map(|((&kj_slip, k), (a, b))| k * kj_slip * slip_length(b[0] - a[0], b[1] - a[1]))
        .sum()
}

/// `x.hypot(y)`, bit for bit, without the call when a component is 0 (C99 Annex F.9.4.3:
/// hypot(x, ±0) = |x|).
#[inline]
pub(super) fn slip_length(x: f64, y: f64) -> f64 {
    if y == 0.0 {
        x.abs()
    } else if x == 0.0 {
        y.abs()
    } else {
        x.hypot(y)
    }
}
