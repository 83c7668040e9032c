//! Global assembly of the out-of-balance force `r = f_int − f_ext` and the tangent
//! `K = ∂f_int/∂q − ∂f_ext/∂q` of one line, as a block-tridiagonal line matrix (DOFs numbered
//! node by node, so the half-bandwidth is 11 and the cost is linear in the number of elements).

use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::element::lanes::LANES;
use crate::fem::element::{
    element_response_refreshed, element_response_with, element_responses_with_x4, ElementResponse,
    FourLaneWork, LocalForce, SectionForces,
};
use crate::fem::evaluation::Want;
use crate::fem::line_model::LineModel;
use crate::fem::state::{ElementState, LineState, NodeState, StateStore};
use crate::fem::tangent_refresh::{KeptTangent, TangentPass};
use crate::loads::seabed::{
    assemble_line_seabed, FrictionAnchor, NodeDofs, SeabedAssembly, SeabedScratch,
};
use crate::loads::{ChordInput, ElementLoad};
use crate::solve::linear::LineMatrix;
use nalgebra::{Matrix3, Vector3};
use rayon::prelude::*;

/// Half-bandwidth of a line's tangent: two nodes of 6 DOF.
pub(crate) const HALF_BANDWIDTH: usize = 2 * DOF_PER_NODE - 1;

/// The assembled system and the section forces of every element.
#[derive(Debug, Clone)]
pub struct Assembly {
    /// `f_int − f_ext` per DOF (N, N·m). At a held DOF it is the support reaction on the line.
    pub residual: Vec<f64>,
    /// The elements' internal force `f_int` alone, per DOF (N, N·m): the energy
    /// bookkeeping's internal force at the converged state, without a second pass.
    pub internal_force: Vec<f64>,
    /// The seabed's external force on the line alone (normal contact and friction), per DOF
    /// (N, N·m), as it entered `residual` (with the opposite sign).
    pub seabed_force: Vec<f64>,
    /// The nodal force of the elements' extra local forces alone (the stiffness-proportional
    /// damping of the dynamics, [`assemble_with_local_forces`]), per DOF (N, N·m), part of
    /// `residual`; empty without them.
    pub extra_force: Vec<f64>,
    /// `∂residual/∂q`: current only when `evaluated` is [`Want::Tangent`].
    pub tangent: LineMatrix,
    /// What the last evaluation into this assembly computed ([`Want::Residual`]: the
    /// tangent is that of an earlier evaluation, stale).
    pub evaluated: Want,
    pub sections: Vec<SectionForces>,
    /// Global frames `[r₁ r₂ r₃]` of the elements (to express local moments globally).
    pub frames: Vec<nalgebra::Matrix3<f64>>,
    /// Current chord length lₙ of every element, m (its axial deformation is lₙ − l₀).
    pub chord_length_m: Vec<f64>,
    /// Largest nodal force and moment component carried by the elements and external loads
    /// (scales of the relative tolerance), N and N·m.
    pub force_scale_n: f64,
    pub moment_scale_nm: f64,
    /// Seabed work space and its per-node outputs (reaction per length, normal force).
    pub seabed: SeabedScratch,
    /// The element responses of one parallel chunk (kept to reuse its storage).
    element_buffer: ChunkBuffer,
}

/// Work space of the parallel element loop; a clone of an [`Assembly`] starts with an empty
/// one (it holds nothing between calls worth copying).
#[derive(Debug, Default)]
struct ChunkBuffer(Vec<ElementResponse>);

impl Clone for ChunkBuffer {
    fn clone(&self) -> Self {
        ChunkBuffer::default()
    }
}

impl Assembly {
    /// Storage for `line`.
    pub fn new(line: &LineModel) -> Self {
        let n = line.dof_count();
        Self {
            residual: vec![0.0; n],
            internal_force: vec![0.0; n],
            seabed_force: vec![0.0; n],
            extra_force: Vec::new(),
            tangent: LineMatrix::new(n),
            evaluated: Want::Tangent,
            sections: Vec::with_capacity(line.elements.len()),
            frames: Vec::with_capacity(line.elements.len()),
            chord_length_m: Vec::with_capacity(line.elements.len()),
            force_scale_n: 0.0,
            moment_scale_nm: 0.0,
            seabed: SeabedScratch::new(line.node_count(), line.elements.len()),
            element_buffer: ChunkBuffer::default(),
        }
    }
}

/// Lines with at least this many elements compute their element responses in parallel
/// (rayon, when the pool has more than one thread); below it the threads cost more than they
/// save.
pub(crate) const PARALLEL_MIN_ELEMENTS: usize = 2_000;

/// Elements per parallel chunk: the responses of one chunk are computed in parallel into a
/// buffer, then added to the system one element after the other in element order.
const PARALLEL_CHUNK: usize = 512;

/// The largest force and moment components seen while assembling, N and N·m.
#[derive(Debug, Clone, Copy, Default)]
struct Scales {
    force_n: f64,
    moment_nm: f64,
}

/// Assemble the internal forces of all elements, the distributed `loads` (one call per
/// element each) and the point loads scaled by `point_load_factors`, the supports (twist
/// regularisation, mechanism springs, end springs) and the seabed. The section laws read
/// `state.elements.committed` and write `state.elements.trial`.
///
/// Above [`PARALLEL_MIN_ELEMENTS`] elements the element responses are computed in parallel;
/// every sum is still taken in the serial order (element by element, each element's own terms
/// then its loads), so the result is bit-identical to the serial run at any thread count.
pub fn assemble(
    line: &LineModel,
    config: &Configuration,
    state: &mut LineState,
    point_load_factors: &[f64],
    loads: &[&dyn ElementLoad],
    out: &mut Assembly,
) {
    assemble_for(
        Want::Tangent,
        line,
        config,
        state,
        point_load_factors,
        loads,
        out,
    );
}

/// [`assemble`] of what `want` asks for: with [`Want::Residual`] every force term as
/// [`assemble`] computes it (same numbers, same order, the same trial history written) and
/// no tangent term (`out.tangent` is left stale, `out.evaluated` says so). The end springs
/// still add their (cheap) tangent terms into the stale tangent.
pub fn assemble_for(
    want: Want,
    line: &LineModel,
    config: &Configuration,
    state: &mut LineState,
    point_load_factors: &[f64],
    loads: &[&dyn ElementLoad],
    out: &mut Assembly,
) {
    let no_local_forces = &[];
    assemble_with_local_forces(
        (want, TangentPass::Full),
        line,
        config,
        state,
        point_load_factors,
        loads,
        no_local_forces,
        out,
    );
}

/// [`assemble_for`] with a further local force per element (`local_forces`, one per
/// element, or empty for none: the stiffness-proportional damping of the dynamics),
/// transformed with the element's elastic force ([`element_response_with`]). It enters the
/// residual and the tangent; `internal_force` and the force scales stay the elastic forces'
/// (the extra force's own nodal force, [`ElementResponse::extra_force`], taken back out and
/// summed into `out.extra_force`). `pass` says whether the elements' tangents are kept, or
/// refreshed where stale in an otherwise residual-only assembly
/// ([`crate::fem::tangent_refresh`]; `want` is then [`Want::Residual`]); a pass that keeps
/// tangents runs the element loop serially.
#[allow(clippy::too_many_arguments)] // the assembly's inputs, each one thing
pub(crate) fn assemble_with_local_forces(
    (want, pass): (Want, TangentPass<'_>),
    line: &LineModel,
    config: &Configuration,
    state: &mut LineState,
    point_load_factors: &[f64],
    loads: &[&dyn ElementLoad],
    local_forces: &[LocalForce],
    out: &mut Assembly,
) {
    debug_assert!(local_forces.is_empty() || local_forces.len() == line.elements.len());
    let loads = (loads, ExtraForces(local_forces));
    out.evaluated = want;
    out.residual.iter_mut().for_each(|x| *x = 0.0);
    let n = out.residual.len();
    for v in [&mut out.internal_force, &mut out.seabed_force] {
        v.clear();
        v.resize(n, 0.0);
    }
    out.extra_force.clear();
    if !local_forces.is_empty() {
        out.extra_force.resize(n, 0.0);
    }
    if want.tangent() {
        out.tangent.clear();
    }
    out.sections.clear();
    out.frames.clear();
    out.chord_length_m.clear();
    let mut scales = Scales::default();
    let parallel = !pass.keeps()
        && line.elements.len() >= PARALLEL_MIN_ELEMENTS
        && rayon::current_num_threads() > 1;
    if parallel {
        add_elements_in_parallel(line, config, state, loads, want, out, &mut scales);
    } else {
        add_elements(line, config, state, loads, (want, pass), out, &mut scales);
    }
    add_point_loads(line, point_load_factors, &mut out.residual, &mut scales);
    add_supports(line, config, want, out);
    add_seabed(line, config, state, want, out, &mut scales.force_n);
    out.force_scale_n = scales.force_n;
    out.moment_scale_nm = scales.moment_nm;
}

/// Every element's internal force and (as `want` asks) tangent and its distributed loads,
/// element by element; the elements' tangents kept or refreshed as `pass` says.
fn add_elements(
    line: &LineModel,
    config: &Configuration,
    state: &mut LineState,
    (loads, extra): ElementTerms,
    (want, mut pass): (Want, TangentPass<'_>),
    out: &mut Assembly,
    scales: &mut Scales,
) {
    if let TangentPass::Keep(kept) = &mut pass {
        kept.clear();
    }
    // Tangents from scratch: four elements at a time, the rest below one by one.
    let first = if want.tangent() && !matches!(pass, TangentPass::Refresh { .. }) {
        add_elements_in_fours(line, config, state, (loads, extra), &mut pass, out, scales)
    } else {
        0
    };
    let elements = &mut state.elements;
    // One response, overwritten by every element (none built, zeroed and moved per
    // element).
    let mut r = ElementResponse::blank();
    for (ei, (committed, trial)) in elements
        .committed
        .iter()
        .zip(elements.trial.iter_mut())
        .enumerate()
        .skip(first)
    {
        // The nodes' state is read only when the element has no extra local force, whose
        // frame is built already (the damping's, [`LocalForce::frame`]).
        let nodes = || line.element_nodes(config, ei);
        let states = (&committed.sections, &mut trial.sections);
        let props = &line.elements[ei].local;
        match &mut pass {
            TangentPass::Full => {
                element_response_with(nodes, props, states, want, extra.of(ei), &mut r)
            }
            TangentPass::Keep(kept) => {
                element_response_with(nodes, props, states, want, extra.of(ei), &mut r);
                kept.push(KeptTangent::of(&r));
            }
            TangentPass::Refresh { kept, matrix } => {
                let element = kept.of_mut(ei);
                if let Some(change) =
                    element_response_refreshed(nodes, props, states, extra.of(ei), element, &mut r)
                {
                    matrix.add_element(line.mesh.elements[ei].nodes, &change);
                    kept.count_refreshed();
                }
            }
        }
        add_element(
            line,
            config,
            (loads, extra.of(ei)),
            ei,
            &r,
            want,
            out,
            scales,
        );
    }
}

/// [`add_elements`] with the tangent from scratch (`pass` full or keeping), four elements at
/// a time ([`element_responses_with_x4`]: the same numbers bit for bit as one at a time),
/// each added to the system in element order; returns the number of elements done (a
/// multiple of four; the rest is left to the caller).
fn add_elements_in_fours(
    line: &LineModel,
    config: &Configuration,
    state: &mut LineState,
    (loads, extra): ElementTerms,
    pass: &mut TangentPass<'_>,
    out: &mut Assembly,
    scales: &mut Scales,
) -> usize {
    let elements = &mut state.elements;
    let mut r: [ElementResponse; LANES] = std::array::from_fn(|_| ElementResponse::blank());
    let mut lanes = FourLaneWork::new();
    let fours = elements
        .committed
        .chunks_exact(LANES)
        .zip(elements.trial.chunks_exact_mut(LANES));
    let mut done = 0;
    for (committed, trial) in fours {
        let ei: [usize; LANES] = std::array::from_fn(|k| done + k);
        let states: [_; LANES] = {
            let mut trial = trial.iter_mut();
            std::array::from_fn(|k| {
                let t = trial.next().expect("four trial states");
                (&committed[k].sections, &mut t.sections)
            })
        };
        element_responses_with_x4(
            ei.map(|e| move || line.element_nodes(config, e)),
            ei.map(|e| &line.elements[e].local),
            states,
            ei.map(|e| extra.of(e)),
            r.each_mut(),
            &mut lanes,
        );
        for (k, r) in r.iter().enumerate() {
            if let TangentPass::Keep(kept) = pass {
                kept.push(KeptTangent::of(r));
            }
            let e = ei[k];
            add_element(
                line,
                config,
                (loads, extra.of(e)),
                e,
                r,
                Want::Tangent,
                out,
                scales,
            );
        }
        done += LANES;
    }
    done
}

/// [`add_elements`] with the responses of a chunk of elements computed in parallel, then
/// added to the system in element order (every element's tangent from scratch).
fn add_elements_in_parallel(
    line: &LineModel,
    config: &Configuration,
    state: &mut LineState,
    (loads, extra): ElementTerms,
    want: Want,
    out: &mut Assembly,
    scales: &mut Scales,
) {
    let elements = &mut state.elements;
    let mut buffer = std::mem::take(&mut out.element_buffer.0);
    let n = line.elements.len();
    for start in (0..n).step_by(PARALLEL_CHUNK) {
        let end = (start + PARALLEL_CHUNK).min(n);
        elements.trial[start..end]
            .par_iter_mut()
            .zip(elements.committed[start..end].par_iter())
            .enumerate()
            .map(|(k, (trial, committed))| {
                let ei = start + k;
                element_at(line, config, ei, (committed, trial), want, extra.of(ei))
            })
            .collect_into_vec(&mut buffer);
        for (k, r) in buffer.iter().enumerate() {
            let ei = start + k;
            add_element(
                line,
                config,
                (loads, extra.of(ei)),
                ei,
                r,
                want,
                out,
                scales,
            );
        }
    }
    out.element_buffer = ChunkBuffer(buffer);
}

/// The response of element `ei` in `config` (its section laws read `committed`, write
/// `trial`), with its tangent when `want` asks for it and its `extra` local force.
fn element_at(
    line: &LineModel,
    config: &Configuration,
    ei: usize,
    (committed, trial): (&ElementState, &mut ElementState),
    want: Want,
    extra: Option<&LocalForce>,
) -> ElementResponse {
    let mut r = ElementResponse::blank();
    element_response_with(
        || line.element_nodes(config, ei),
        &line.elements[ei].local,
        (&committed.sections, &mut trial.sections),
        want,
        extra,
        &mut r,
    );
    r
}

/// The distributed loads of the elements and their extra local forces.
type ElementTerms<'l, 'a> = (&'l [&'l dyn ElementLoad], ExtraForces<'a>);

/// The extra local forces of the elements (none when empty).
#[derive(Clone, Copy)]
struct ExtraForces<'a>(&'a [LocalForce]);

impl<'a> ExtraForces<'a> {
    fn of(self, ei: usize) -> Option<&'a LocalForce> {
        self.0.get(ei)
    }
}

/// Add element `ei`'s response `r` (force, tangent when `want` asks, section forces, frame)
/// and then its distributed `loads` to the system; `extra`: the local force transformed with
/// the elastic one into `r` (its own nodal force is not internal force).
#[allow(clippy::too_many_arguments)] // the element, its response and where it goes
fn add_element(
    line: &LineModel,
    config: &Configuration,
    (loads, extra): (&[&dyn ElementLoad], Option<&LocalForce>),
    ei: usize,
    r: &ElementResponse,
    want: Want,
    out: &mut Assembly,
    scales: &mut Scales,
) {
    let [n1, n2] = line.mesh.elements[ei].nodes;
    let dofs = [6 * n1, 6 * n2];
    let elastic = extra.map(|_| r.force - r.extra_force);
    if extra.is_some() {
        for (f, &o) in r
            .extra_force
            .as_slice()
            .chunks_exact(DOF_PER_NODE)
            .zip(&dofs)
        {
            for (e, x) in out.extra_force[o..o + DOF_PER_NODE].iter_mut().zip(f) {
                *e += x;
            }
        }
    }
    let internal_force = elastic.as_ref().unwrap_or(&r.force);
    for ((f, fi), &o) in r
        .force
        .as_slice()
        .chunks_exact(DOF_PER_NODE)
        .zip(internal_force.as_slice().chunks_exact(DOF_PER_NODE))
        .zip(&dofs)
    {
        let residual = &mut out.residual[o..o + DOF_PER_NODE];
        let internal = &mut out.internal_force[o..o + DOF_PER_NODE];
        for k in 0..DOF_PER_NODE {
            residual[k] += f[k];
            internal[k] += fi[k];
        }
        for k in 0..3 {
            scales.force_n = scales.force_n.max(fi[k].abs());
            scales.moment_nm = scales.moment_nm.max(fi[3 + k].abs());
        }
    }
    if want.tangent() {
        out.tangent
            .add_element(line.mesh.elements[ei].nodes, &r.tangent);
    }
    out.sections
        .push(SectionForces::from_response(r, &line.elements[ei].local));
    out.frames.push(r.frame);
    out.chord_length_m.push(r.current_length_m);
    let input = ChordInput {
        element: ei,
        x1: &config.positions[n1],
        x2: &config.positions[n2],
        velocities: None,
    };
    for load in loads {
        if let Some(c) = load.chord_load(line, &input) {
            for a in 0..6 {
                let ga = dofs[a / 3] + a % 3;
                out.residual[ga] -= c.force_n[a];
                scales.force_n = scales.force_n.max(c.force_n[a].abs());
            }
            if !want.tangent() {
                continue;
            }
            // −∂f/∂x on the translations, node block by node block.
            let d = &c.d_force_d_position;
            for (ra, &da) in dofs.iter().enumerate() {
                for (cb, &db) in dofs.iter().enumerate() {
                    out.tangent
                        .add_block3(da, db, |i, j| -d[(3 * ra + i, 3 * cb + j)]);
                }
            }
        }
    }
}

/// The point loads of the line times their factors.
fn add_point_loads(
    line: &LineModel,
    point_load_factors: &[f64],
    residual: &mut [f64],
    scales: &mut Scales,
) {
    for (p, &f) in line.point_loads.iter().zip(point_load_factors) {
        let o = 6 * p.node;
        for k in 0..3 {
            residual[o + k] -= f * p.force_n[k];
            residual[o + 3 + k] -= f * p.moment_nm[k];
            scales.force_n = scales.force_n.max((f * p.force_n[k]).abs());
            scales.moment_nm = scales.moment_nm.max((f * p.moment_nm[k]).abs());
        }
    }
}

/// The supports: the twist regularisation of a free end, the springs on mechanisms (tangent
/// only: nothing to add for [`Want::Residual`]) and the end springs.
fn add_supports(line: &LineModel, config: &Configuration, want: Want, out: &mut Assembly) {
    if want.tangent() {
        add_support_stiffness(line, &mut out.tangent);
    }
    for spring in line.ends.iter().filter_map(|e| e.springs.as_ref()) {
        spring.assemble(config, &mut out.residual, &mut out.tangent);
    }
}

/// The twist regularisation and the mechanism springs: stiffness only.
fn add_support_stiffness(line: &LineModel, tangent: &mut LineMatrix) {
    if let Some((node, axis, k)) = line.twist_regularisation {
        let a: Vector3<f64> = axis;
        let o = 6 * node + 3;
        for i in 0..3 {
            for j in 0..3 {
                tangent.add(o + i, o + j, k * a[i] * a[j]);
            }
        }
    }
    for reg in &line.mechanisms {
        for i in 0..3 {
            for j in 0..3 {
                tangent.add(reg.first_dof + i, reg.first_dof + j, reg.stiffness[(i, j)]);
            }
        }
    }
}

/// The seabed's normal and friction forces (and the trial friction anchors of the nodes).
fn add_seabed(
    line: &LineModel,
    config: &Configuration,
    state: &mut LineState,
    want: Want,
    out: &mut Assembly,
    force_scale_n: &mut f64,
) {
    let Some(sb) = &line.seabed else { return };
    let elements = line.mesh.elements.iter().zip(&line.elements).map(|(m, e)| {
        let t = m.nodes.map(|n| e.pipe_tangent(&config.rotations[n]));
        sb.load.element(m.nodes, e.contact_diameter_m, t)
    });
    let mut sink = SeabedSink {
        residual: &mut out.residual,
        force: &mut out.seabed_force,
        tangent: &mut out.tangent,
        nodes: &mut state.nodes,
        force_scale_n,
        want,
    };
    assemble_line_seabed(
        &sb.surface,
        &sb.load,
        &config.positions,
        elements,
        &mut out.seabed,
        &mut sink,
    );
}

/// Clearance below which a node counts as touching the seabed when friction anchors are
/// seeded, m.
const TOUCHING_GAP_M: f64 = 1e-8;

/// Give every node that touches the seabed at `positions` (the configuration at the start of
/// an increment) but has no committed friction anchor an anchor where it is, so that a line
/// laid exactly on the seabed has friction from its first increment. (A node that lands on
/// the seabed during an increment gets its anchor where it lands, at the end of that
/// increment.) Call before the Newton iterations of an increment or time step.
pub(crate) fn seed_friction_anchors(
    line: &LineModel,
    positions: &[Vector3<f64>],
    nodes: &mut StateStore<NodeState>,
) {
    use crate::loads::seabed::SeabedSurface;
    let Some(sb) = &line.seabed else { return };
    if sb.load.friction.is_none() {
        return;
    }
    // Contact offset of each node: the largest of its elements (outer-surface contact).
    let mut offset = vec![0.0_f64; positions.len()];
    for (m, e) in line.mesh.elements.iter().zip(&line.elements) {
        for n in m.nodes {
            offset[n] = offset[n].max(sb.load.offset_m(e.contact_diameter_m));
        }
    }
    for (i, x) in positions.iter().enumerate() {
        if nodes.committed[i].friction_anchor_m.is_none()
            && sb.surface.clearance(x).gap_m - offset[i] <= TOUCHING_GAP_M
        {
            let a = Some([x.x, x.y, x.z]);
            nodes.committed[i].friction_anchor_m = a;
            nodes.trial[i].friction_anchor_m = a;
        }
    }
}

/// First DOF of a node's translations (0) or rotations (3).
fn dof_offset(dofs: NodeDofs) -> usize {
    match dofs {
        NodeDofs::Translation => 0,
        NodeDofs::Rotation => 3,
    }
}

/// Routes the seabed forces into the residual `f_int − f_ext` and its tangent, and keeps the
/// friction anchors in the nodes' trial/committed state.
struct SeabedSink<'a> {
    residual: &'a mut [f64],
    /// The seabed's external force alone.
    force: &'a mut [f64],
    tangent: &'a mut LineMatrix,
    nodes: &'a mut StateStore<NodeState>,
    force_scale_n: &'a mut f64,
    want: Want,
}

impl SeabedAssembly for SeabedSink<'_> {
    fn add_load(&mut self, node: usize, dofs: NodeDofs, load: &Vector3<f64>) {
        let o = DOF_PER_NODE * node + dof_offset(dofs);
        for k in 0..3 {
            self.residual[o + k] -= load[k];
            self.force[o + k] += load[k];
            if dofs == NodeDofs::Translation {
                *self.force_scale_n = self.force_scale_n.max(load[k].abs());
            }
        }
    }

    fn add_load_derivative(
        &mut self,
        row: (usize, NodeDofs),
        col: (usize, NodeDofs),
        block: &Matrix3<f64>,
    ) {
        if !self.want.tangent() {
            return;
        }
        let r = DOF_PER_NODE * row.0 + dof_offset(row.1);
        let c = DOF_PER_NODE * col.0 + dof_offset(col.1);
        self.tangent.add_block3(r, c, |i, j| -block[(i, j)]);
    }

    fn wants_tangent(&self) -> bool {
        self.want.tangent()
    }

    fn committed_anchor(&self, node: usize) -> FrictionAnchor {
        self.nodes.committed[node].friction_anchor_m.into()
    }

    fn set_trial_anchor(&mut self, node: usize, anchor: FrictionAnchor) {
        self.nodes.trial[node].friction_anchor_m = anchor.into();
    }
}

#[cfg(test)]
mod tests;
