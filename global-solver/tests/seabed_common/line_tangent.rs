//! The whole-line seabed assembly evaluated into a dense force vector and Jacobian, and the
//! wavy test line, for the finite-difference checks of its tangent (6 DOFs per node:
//! position, then the rotation vector applied on the left to the base tangents).

use global_solver::element::exp_map;
use global_solver::seabed::{
    assemble_line_seabed, ContactElement, FrictionAnchor, NodeDofs, Seabed, SeabedAssembly,
    SeabedLoad, SeabedScratch, SeabedSurface,
};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// Nodes of the test line.
pub const NODES: usize = 7;

/// The assembled seabed force and its Jacobian, with the friction anchors read and written.
pub struct Dense {
    pub force: DVector<f64>,
    pub jac: DMatrix<f64>,
    pub committed: Vec<FrictionAnchor>,
    pub trial: Vec<FrictionAnchor>,
}

fn at(node: usize, d: NodeDofs) -> usize {
    6 * node + if d == NodeDofs::Rotation { 3 } else { 0 }
}

impl SeabedAssembly for Dense {
    fn add_load(&mut self, node: usize, d: NodeDofs, f: &Vector3<f64>) {
        for k in 0..3 {
            self.force[at(node, d) + k] += f[k];
        }
    }
    fn add_load_derivative(
        &mut self,
        r: (usize, NodeDofs),
        c: (usize, NodeDofs),
        b: &Matrix3<f64>,
    ) {
        let (r, c) = (at(r.0, r.1), at(c.0, c.1));
        for i in 0..3 {
            for j in 0..3 {
                self.jac[(r + i, c + j)] += b[(i, j)];
            }
        }
    }
    fn committed_anchor(&self, node: usize) -> FrictionAnchor {
        self.committed[node]
    }
    fn set_trial_anchor(&mut self, node: usize, a: FrictionAnchor) {
        self.trial[node] = a;
    }
}

/// Forces and Jacobian at the state `q` (elements 0.3 m in diameter).
pub fn evaluate(
    seabed: &Seabed,
    load: &SeabedLoad,
    q: &DVector<f64>,
    t0: &[Vector3<f64>],
    committed: &[FrictionAnchor],
) -> Dense {
    let v = |i: usize| Vector3::new(q[i], q[i + 1], q[i + 2]);
    let positions: Vec<Vector3<f64>> = (0..NODES).map(|n| v(6 * n)).collect();
    let tangents: Vec<Vector3<f64>> = (0..NODES).map(|n| exp_map(&v(6 * n + 3)) * t0[n]).collect();
    let mut out = Dense {
        force: DVector::zeros(6 * NODES),
        jac: DMatrix::zeros(6 * NODES, 6 * NODES),
        committed: committed.to_vec(),
        trial: vec![FrictionAnchor::default(); NODES],
    };
    let mut scratch = SeabedScratch::new(NODES, NODES - 1);
    let elements = (0..NODES - 1).map(|e| -> ContactElement {
        load.element([e, e + 1], 0.3, [tangents[e], tangents[e + 1]])
    });
    assemble_line_seabed(seabed, load, &positions, elements, &mut scratch, &mut out);
    out
}

/// A wavy line on `seabed`: nodes 0–4 2–7 cm into the soil, 5–6 lifting off, tangents tilted
/// out of the chord; friction anchors `anchor_offsets_m[0]` away at nodes 0–1 (sticking for a
/// small offset), `anchor_offsets_m[1]` at nodes 2–3 (sliding for a large one), none at 4–6.
/// Returns the state `q`, the base tangents and the committed anchors.
pub fn wavy_line(
    seabed: &Seabed,
    anchor_offsets_m: [f64; 2],
) -> (DVector<f64>, Vec<Vector3<f64>>, Vec<FrictionAnchor>) {
    let n = seabed.normal_at(0.0, 0.0);
    let mut q = DVector::zeros(6 * NODES);
    let mut t0 = Vec::new();
    let mut committed = vec![FrictionAnchor::default(); NODES];
    for (i, anchor) in committed.iter_mut().enumerate() {
        let (x, y) = (2.0 * i as f64, 0.4 * (0.9 * i as f64).sin());
        let depth = if i < 5 {
            0.02 + 0.05 * ((i as f64) * 1.3).cos().abs()
        } else {
            -0.1 * (i - 4) as f64
        };
        let p = Vector3::new(x, y, seabed.height_at(x, y)) + (0.15 - depth) * n;
        q.rows_mut(6 * i, 3).copy_from(&p);
        t0.push(Vector3::new(1.0, 0.2 * (i as f64).cos(), 0.1 * (i as f64 - 3.0)).normalize());
        let offset = match i {
            0..=1 => anchor_offsets_m[0],
            2..=3 => anchor_offsets_m[1],
            _ => continue,
        };
        let dir = Vector3::new((i as f64).cos(), (i as f64).sin(), 0.3);
        let in_plane = (dir - n * n.dot(&dir)).normalize();
        *anchor = FrictionAnchor {
            anchor_m: Some(p - offset * in_plane),
        };
    }
    (q, t0, committed)
}

/// Central-difference Jacobian of the assembled force at `q`, step `h`.
pub fn finite_difference_jacobian(
    seabed: &Seabed,
    load: &SeabedLoad,
    q: &DVector<f64>,
    t0: &[Vector3<f64>],
    committed: &[FrictionAnchor],
    h: f64,
) -> DMatrix<f64> {
    let mut fd = DMatrix::zeros(6 * NODES, 6 * NODES);
    for j in 0..6 * NODES {
        let (mut qp, mut qm) = (q.clone(), q.clone());
        qp[j] += h;
        qm[j] -= h;
        let col = (evaluate(seabed, load, &qp, t0, committed).force
            - evaluate(seabed, load, &qm, t0, committed).force)
            / (2.0 * h);
        fd.set_column(j, &col);
    }
    fd
}
