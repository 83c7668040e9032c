//! Seabed forces on a whole line in one call: normal contact on every element (a Winkler
//! foundation on the element's Hermite shape, [`super::hermite`], or on its chord,
//! [`super::normal`]), friction at every node, and the exact tangent including the couplings of friction
//! through the normal force and the pipe direction. Pure: the caller's assembly receives
//! node-level forces and 3×3 derivative blocks through [`SeabedAssembly`], and keeps the
//! friction anchors in its own committed/trial state.
//!
//! Pipe direction at node n: t_n = Σ (x₂ − x₁) over the elements meeting at n (chords
//! oriented along increasing arc length), i.e. x_{n+1} − x_{n−1} inside a line and the end
//! chord at an end; so ∂t_n/∂x₂ = I, ∂t_n/∂x₁ = −I for each such element.
//!
//! Tangent of the friction force F_n(x_n, N_n, t_n), all couplings exact:
//! ∂F_n/∂x_n (in-plane spring or return map), + ∂F_n/∂N·∂N_n/∂x over the nodes of the
//! elements meeting at n, + ∂F_n/∂t·∂t_n/∂x over the same nodes. All blocks couple a node only
//! to itself and its neighbours, so a banded tangent keeps its bandwidth.

use nalgebra::{Matrix3, SMatrix, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::element_contact::element_contact;
use super::friction::{FrictionAnchor, SeabedFriction};
use super::hermite::ElementContact;
use super::surface::{Clearance, SeabedSurface};

/// The translational or the rotational DOFs of a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeDofs {
    /// Position, conjugate to a force.
    Translation,
    /// Spatial rotation increment, conjugate to a moment.
    Rotation,
}

/// Where the seabed forces go, and where the friction history lives.
pub trait SeabedAssembly {
    /// Add an external force (`Translation`) or moment (`Rotation`) on `node`, N or N·m.
    fn add_load(&mut self, node: usize, dofs: NodeDofs, load: &Vector3<f64>);
    /// Add ∂(external load on the `row_dofs` of `row_node`)/∂(the `col_dofs` of `col_node`).
    /// (A residual r = f_int − f_ext takes −block in its tangent.)
    fn add_load_derivative(
        &mut self,
        row: (usize, NodeDofs),
        col: (usize, NodeDofs),
        block: &Matrix3<f64>,
    );
    /// Add an external force on the translational DOFs of `node`, N.
    fn add_force(&mut self, node: usize, force_n: &Vector3<f64>) {
        self.add_load(node, NodeDofs::Translation, force_n);
    }
    /// Add ∂(external force on `row_node`)/∂(position of `col_node`), N/m.
    fn add_force_derivative(&mut self, row_node: usize, col_node: usize, block: &Matrix3<f64>) {
        let t = NodeDofs::Translation;
        self.add_load_derivative((row_node, t), (col_node, t), block);
    }
    /// Add ∂(external load on the 12 DOFs [x₁, θ₁, x₂, θ₂] of the element `nodes`)/∂(the
    /// same DOFs) at once (an element on its Hermite shape). Default: its sixteen 3×3 blocks
    /// through [`Self::add_load_derivative`]; an assembly with a block-banded matrix can take
    /// it whole (each entry is added once, so the order does not matter).
    fn add_element_load_derivative(&mut self, nodes: [usize; 2], d_load: &SMatrix<f64, 12, 12>) {
        for (a, &n) in nodes.iter().enumerate() {
            for (b, &m) in nodes.iter().enumerate() {
                for (i, ri) in DOFS.iter().enumerate() {
                    for (j, cj) in DOFS.iter().enumerate() {
                        let block = d_load
                            .fixed_view::<3, 3>(6 * a + 3 * i, 6 * b + 3 * j)
                            .into_owned();
                        self.add_load_derivative((n, *ri), (m, *cj), &block);
                    }
                }
            }
        }
    }
    /// Whether the derivatives are wanted: when not, the kernels may skip computing them
    /// (the forces are the same either way) and the `add_*_derivative` calls are ignored.
    /// Default: wanted.
    fn wants_tangent(&self) -> bool {
        true
    }
    /// The friction anchor of `node` at the last converged increment.
    fn committed_anchor(&self, node: usize) -> FrictionAnchor;
    /// Record the trial friction anchor of `node` (committed only if the increment converges).
    fn set_trial_anchor(&mut self, node: usize, anchor: FrictionAnchor);
}

/// Seabed properties needed by the line assembly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeabedLoad {
    /// k, N/m³ (see `SeabedSpec::normal_stiffness_n_per_m3`).
    pub normal_stiffness_n_per_m3: f64,
    /// None: frictionless.
    pub friction: Option<SeabedFriction>,
    /// The element shape the contact is integrated on.
    pub contact_shape: ContactShape,
    /// Where on the pipe's section the seabed is touched.
    pub contact_at: ContactAt,
}

impl SeabedLoad {
    /// A frictionless or frictional seabed of stiffness `k` with the default contact (on
    /// the Hermite shape, at the centreline); `friction`: [`super::FrictionParams`] or
    /// [`super::SoilShearFriction`] (or [`SeabedFriction`]).
    pub fn new<F: Into<SeabedFriction>>(
        normal_stiffness_n_per_m3: f64,
        friction: Option<F>,
    ) -> Self {
        SeabedLoad {
            normal_stiffness_n_per_m3,
            friction: friction.map(Into::into),
            contact_shape: ContactShape::default(),
            contact_at: ContactAt::default(),
        }
    }

    /// Distance from the centreline to the contact surface of a pipe of contact diameter
    /// `d`, m: d/2 at the outer surface, 0 at the centreline.
    pub(crate) fn offset_m(&self, contact_diameter_m: f64) -> f64 {
        match self.contact_at {
            ContactAt::OuterSurface => 0.5 * contact_diameter_m,
            ContactAt::Centreline => 0.0,
        }
    }

    /// The element between `nodes` with contact diameter `d` and the unit pipe tangents of
    /// its nodal triads, as this seabed's contact sees it.
    pub fn element(
        &self,
        nodes: [usize; 2],
        contact_diameter_m: f64,
        tangents: [Vector3<f64>; 2],
    ) -> ContactElement {
        ContactElement {
            nodes,
            contact_diameter_m,
            offset_m: self.offset_m(contact_diameter_m),
            tangents: match self.contact_shape {
                ContactShape::Hermite => Some(tangents),
                ContactShape::Chord => None,
            },
            line_ends: [false; 2],
        }
    }
}

/// The element shape the seabed contact is integrated on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ContactShape {
    /// The element's cubic Hermite centreline, Gauss-integrated over the penetrating part,
    /// with forces and moments (a consistent Winkler foundation: Hetényi's beam within
    /// 0.1 % at β·l = 0.4).
    #[default]
    Hermite,
    /// The straight chord between the nodes, forces only (deflection error (β·l)²/12).
    Chord,
}

/// Where on the pipe's section the seabed is touched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ContactAt {
    /// At the outer surface: the penetration is measured from half the contact diameter
    /// below the centreline (along the seabed normal), as in OrcaFlex, so a pipe resting on
    /// rigid soil has its centreline D/2 above the seabed. Place ends that rest on the
    /// seabed at z = −depth + D/2.
    OuterSurface,
    /// At the centreline (a pipe resting on rigid soil has its centreline on the seabed):
    /// the default, so that models with their anchors at z = −depth (every shipped example)
    /// keep their meaning.
    #[default]
    Centreline,
}

/// One element as the seabed sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactElement {
    /// Node 1 and node 2, in the order of increasing arc length.
    pub nodes: [usize; 2],
    /// Contact diameter D, m (reaction k·D·penetration per unit length).
    pub contact_diameter_m: f64,
    /// Distance from the centreline to the contact surface along the seabed normal, m (the
    /// outer radius for contact at the outer surface, 0 at the centreline).
    pub offset_m: f64,
    /// Unit pipe tangents at the two nodes (the first axes of the nodal triads): the contact
    /// is integrated on the element's Hermite shape, with forces and moments. None: on the
    /// straight chord, forces only (no rotation DOFs involved).
    pub tangents: Option<[Vector3<f64>; 2]>,
    /// Node 1, node 2 is an end of the line (set by [`assemble_line_seabed`]).
    pub line_ends: [bool; 2],
}

/// A chord contact at the centreline: (nodes, contact diameter D).
impl From<([usize; 2], f64)> for ContactElement {
    fn from((nodes, contact_diameter_m): ([usize; 2], f64)) -> Self {
        ContactElement {
            nodes,
            contact_diameter_m,
            offset_m: 0.0,
            tangents: None,
            line_ends: [false; 2],
        }
    }
}

/// Work space of [`assemble_line_seabed`] (allocate once per line, reuse every evaluation),
/// and its per-node outputs.
#[derive(Debug, Clone, Default)]
pub struct SeabedScratch {
    /// Every element's nodes, and the index in `contacts` of its contact if it touches.
    elements: Vec<([usize; 2], Option<usize>)>,
    /// The contacts of the touching elements (a pool: grown, never shrunk; the first
    /// `touching` are this evaluation's).
    contacts: Vec<ElementContact>,
    touching: usize,
    /// The elements as the seabed sees them, and how many elements meet at each node.
    contact_elements: Vec<ContactElement>,
    elements_at_node: Vec<u8>,
    /// The clearance of every node (when some element is on its Hermite shape).
    clearances: Vec<Clearance>,
    normal_force_n: Vec<f64>,
    contact_length_m: Vec<f64>,
    pipe_direction: Vec<Vector3<f64>>,
    reaction_n_per_m: Vec<f64>,
    d_force_d_normal: Vec<Vector3<f64>>,
    d_force_d_length: Vec<Vector3<f64>>,
    d_force_d_direction: Vec<Matrix3<f64>>,
}

impl SeabedScratch {
    pub fn new(nodes: usize, elements: usize) -> Self {
        SeabedScratch {
            elements: Vec::with_capacity(elements),
            contacts: Vec::new(),
            touching: 0,
            contact_elements: Vec::with_capacity(elements),
            elements_at_node: vec![0; nodes],
            clearances: Vec::with_capacity(nodes),
            normal_force_n: vec![0.0; nodes],
            contact_length_m: vec![0.0; nodes],
            pipe_direction: vec![Vector3::zeros(); nodes],
            reaction_n_per_m: vec![0.0; nodes],
            d_force_d_normal: vec![Vector3::zeros(); nodes],
            d_force_d_length: vec![Vector3::zeros(); nodes],
            d_force_d_direction: vec![Matrix3::zeros(); nodes],
        }
    }

    /// Seabed reaction per unit length at each node, k·D·max(δ, 0), N/m (the largest D of the
    /// elements meeting at the node) — the `seabed_reaction_n_per_m` output.
    pub fn reaction_n_per_m(&self) -> &[f64] {
        &self.reaction_n_per_m
    }

    /// Normal force lumped to each node, N.
    pub fn normal_force_n(&self) -> &[f64] {
        &self.normal_force_n
    }

    /// Contact length carried by each node, m (the weights of its normal force without
    /// c·δ: L∫H_a dξ over the penetrating parts of its elements).
    pub fn contact_length_m(&self) -> &[f64] {
        &self.contact_length_m
    }

    /// The pipe direction at every node: the sum of its elements' chords (any length).
    pub fn pipe_direction(&self) -> &[Vector3<f64>] {
        &self.pipe_direction
    }

    fn reset(&mut self, nodes: usize) {
        self.elements.clear();
        self.touching = 0;
        for v in [
            &mut self.normal_force_n,
            &mut self.reaction_n_per_m,
            &mut self.contact_length_m,
        ] {
            v.clear();
            v.resize(nodes, 0.0);
        }
        self.pipe_direction.clear();
        self.pipe_direction.resize(nodes, Vector3::zeros());
        self.d_force_d_normal.clear();
        self.d_force_d_normal.resize(nodes, Vector3::zeros());
        self.d_force_d_length.clear();
        self.d_force_d_length.resize(nodes, Vector3::zeros());
        self.d_force_d_direction.clear();
        self.d_force_d_direction.resize(nodes, Matrix3::zeros());
    }
}

/// Seabed normal contact and friction on a line with node `positions`, and `elements` (see
/// [`ContactElement`]; `(nodes, D)` pairs are chord contacts at the centreline).
/// Forces and exact derivatives go to `out`; trial friction anchors of every node are set
/// (None where the node carries no normal force).
pub fn assemble_line_seabed<S, A, I>(
    seabed: &S,
    load: &SeabedLoad,
    positions: &[Vector3<f64>],
    elements: I,
    scratch: &mut SeabedScratch,
    out: &mut A,
) where
    S: SeabedSurface + ?Sized,
    A: SeabedAssembly,
    I: IntoIterator,
    I::Item: Into<ContactElement>,
{
    scratch.reset(positions.len());
    normal_pass(
        seabed,
        load.normal_stiffness_n_per_m3,
        positions,
        elements,
        scratch,
        out,
    );
    match load.friction {
        Some(friction) => {
            friction_pass(seabed, &friction, positions, scratch, out);
            if out.wants_tangent() {
                coupling_pass(scratch, out);
            }
        }
        None => {
            for n in 0..positions.len() {
                out.set_trial_anchor(n, FrictionAnchor::default());
            }
        }
    }
}

/// Normal contact of every chord; accumulates pipe directions, nodal normal forces and
/// reactions, and keeps the contacts of the touching elements for the coupling pass (in the
/// scratch's pool: no contact is moved).
fn normal_pass<S, A, I>(
    seabed: &S,
    k: f64,
    positions: &[Vector3<f64>],
    elements: I,
    scratch: &mut SeabedScratch,
    out: &mut A,
) where
    S: SeabedSurface + ?Sized,
    A: SeabedAssembly,
    I: IntoIterator,
    I::Item: Into<ContactElement>,
{
    let mut els = std::mem::take(&mut scratch.contact_elements);
    els.clear();
    els.extend(elements.into_iter().map(Into::into));
    let count = &mut scratch.elements_at_node;
    count.clear();
    count.resize(positions.len(), 0);
    for el in &els {
        for n in el.nodes {
            count[n] = count[n].saturating_add(1);
        }
    }
    for el in &mut els {
        el.line_ends = el.nodes.map(|n| count[n] == 1);
    }
    scratch.clearances.clear();
    if els.iter().any(|el| el.tangents.is_some()) {
        scratch
            .clearances
            .extend(positions.iter().map(|x| seabed.clearance(x)));
    }
    for el in &els {
        let pair = el.nodes;
        let [n1, n2] = pair;
        let chord = positions[n2] - positions[n1];
        scratch.pipe_direction[n1] += chord;
        scratch.pipe_direction[n2] += chord;
        if scratch.contacts.len() == scratch.touching {
            scratch
                .contacts
                .push(ElementContact::clear([0.0; 2], [0.0; 2]));
        }
        let c = &mut scratch.contacts[scratch.touching];
        // (The slot holds an earlier contact unless this one touches.)
        let tangent = out.wants_tangent();
        let contact = element_contact(seabed, k, positions, &scratch.clearances, el, tangent, c);
        let reaction = match contact {
            Ok(()) => c.reaction_n_per_m,
            Err(reaction) => reaction,
        };
        for (a, &n) in pair.iter().enumerate() {
            scratch.reaction_n_per_m[n] = scratch.reaction_n_per_m[n].max(reaction[a]);
        }
        if contact.is_err() {
            scratch.elements.push((pair, None));
            continue;
        }
        for (a, &n) in pair.iter().enumerate() {
            scratch.normal_force_n[n] += c.nodal_normal_force_n[a];
            scratch.contact_length_m[n] += c.nodal_contact_length_m[a];
        }
        add_contact_load(c, el, out);
        scratch.elements.push((pair, Some(scratch.touching)));
        scratch.touching += 1;
    }
    scratch.contact_elements = els;
}

/// The forces (and moments, on the Hermite shape) of the touching contact `c` of `el` and
/// their derivatives, into `out`.
fn add_contact_load<A: SeabedAssembly>(c: &ElementContact, el: &ContactElement, out: &mut A) {
    let pair = el.nodes;
    for (a, &n) in pair.iter().enumerate() {
        for (i, dofs) in DOFS.iter().enumerate() {
            let load = c.force.fixed_rows::<3>(6 * a + 3 * i).into_owned();
            if el.tangents.is_some() || i == 0 {
                out.add_load(n, *dofs, &load);
            }
        }
    }
    if !out.wants_tangent() {
        return;
    }
    if el.tangents.is_some() {
        out.add_element_load_derivative(pair, &c.d_force);
        return;
    }
    // The chord: forces on the translations only.
    let t = NodeDofs::Translation;
    for (a, &n) in pair.iter().enumerate() {
        for (b, &m) in pair.iter().enumerate() {
            let block = c.d_force.fixed_view::<3, 3>(6 * a, 6 * b).into_owned();
            out.add_load_derivative((n, t), (m, t), &block);
        }
    }
}

/// The DOF groups of a node, in the order of the 6-vectors of [`ElementContact`].
const DOFS: [NodeDofs; 2] = [NodeDofs::Translation, NodeDofs::Rotation];

/// Friction at every node (trial anchors written), with ∂F/∂x; keeps ∂F/∂N and ∂F/∂t.
fn friction_pass<S, A>(
    seabed: &S,
    friction: &SeabedFriction,
    positions: &[Vector3<f64>],
    scratch: &mut SeabedScratch,
    out: &mut A,
) where
    S: SeabedSurface + ?Sized,
    A: SeabedAssembly,
{
    for (n, x) in positions.iter().enumerate() {
        let mut trial = FrictionAnchor::default();
        let committed = out.committed_anchor(n);
        let f = friction.nodal(
            seabed,
            x,
            &scratch.pipe_direction[n],
            scratch.normal_force_n[n],
            scratch.contact_length_m[n],
            &committed,
            &mut trial,
        );
        out.set_trial_anchor(n, trial);
        if f.force_n != Vector3::zeros() || f.d_force_d_x != Matrix3::zeros() {
            out.add_force(n, &f.force_n);
            out.add_force_derivative(n, n, &f.d_force_d_x);
        }
        scratch.d_force_d_normal[n] = f.d_force_d_normal_force;
        scratch.d_force_d_length[n] = f.d_force_d_contact_length;
        scratch.d_force_d_direction[n] = f.d_force_d_pipe_direction;
    }
}

/// The friction couplings through the pipe direction (∂t_n/∂x₂ = I, ∂t_n/∂x₁ = −I per
/// element at n) and through the normal force (∂F_n/∂N ⊗ ∂N_n/∂x).
fn coupling_pass<A: SeabedAssembly>(scratch: &SeabedScratch, out: &mut A) {
    for (pair, contact) in &scratch.elements {
        let [n1, n2] = *pair;
        let contact = contact.map(|i| &scratch.contacts[i]);
        for n in [n1, n2] {
            let dt = scratch.d_force_d_direction[n];
            if dt != Matrix3::zeros() {
                out.add_force_derivative(n, n2, &dt);
                out.add_force_derivative(n, n1, &(-dt));
            }
        }
        let Some(c) = contact else { continue };
        for (a, &n) in pair.iter().enumerate() {
            let dfdn = scratch.d_force_d_normal[n];
            if dfdn != Vector3::zeros() {
                add_coupling(out, n, pair, &dfdn, &c.d_nodal_normal_force[a]);
            }
            let dfdl = scratch.d_force_d_length[n];
            if dfdl != Vector3::zeros() {
                add_coupling(out, n, pair, &dfdl, &c.d_nodal_contact_length[a]);
            }
        }
    }
}

/// ∂F_n/∂s ⊗ ∂s/∂[x₁, θ₁, x₂, θ₂] of a nodal scalar s of the element `pair` (normal force
/// or contact length), into the rows of node `n`.
fn add_coupling<A: SeabedAssembly>(
    out: &mut A,
    n: usize,
    pair: &[usize; 2],
    d_force: &Vector3<f64>,
    d_scalar: &nalgebra::SVector<f64, 12>,
) {
    for (b, &m) in pair.iter().enumerate() {
        for (j, dofs) in DOFS.iter().enumerate() {
            let grad = d_scalar.fixed_rows::<3>(6 * b + 3 * j);
            if grad.iter().any(|&g| g != 0.0) {
                out.add_load_derivative(
                    (n, NodeDofs::Translation),
                    (m, *dofs),
                    &(d_force * grad.transpose()),
                );
            }
        }
    }
}
