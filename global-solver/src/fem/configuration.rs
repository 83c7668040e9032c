//! The configuration of a line: the position and the rotation of every node.
//!
//! Degrees of freedom per node, in this order: `ux, uy, uz, θx, θy, θz` in global axes.
//! An increment adds translations and composes rotations on the left with the spatial rotation
//! vector: `x ← x + Δu`, `R ← exp(Δθ̂)·R`. Velocities and accelerations (dynamics) use the
//! same convention (spatial angular velocity).

use crate::fem::rotation::exp_map;
use nalgebra::{UnitQuaternion, Vector3};

/// Degrees of freedom per node.
pub const DOF_PER_NODE: usize = 6;

/// Nodal positions and rotations. `rotations[i]` is the rotation of node i from the
/// stress-free reference (the nodal triad of element e is `rotations[i]·R₀ₑ`).
#[derive(Debug, PartialEq)]
pub struct Configuration {
    pub positions: Vec<Vector3<f64>>,
    pub rotations: Vec<UnitQuaternion<f64>>,
}

impl Clone for Configuration {
    fn clone(&self) -> Self {
        Self {
            positions: self.positions.clone(),
            rotations: self.rotations.clone(),
        }
    }

    /// Field by field, into the storage already held (a derived `clone_from` clones anew
    /// and drops the old vectors: two allocations per call, once per time step).
    fn clone_from(&mut self, source: &Self) {
        self.positions.clone_from(&source.positions);
        self.rotations.clone_from(&source.rotations);
    }
}

impl Configuration {
    /// Nodes at `positions` with no rotation.
    pub(crate) fn unrotated(positions: Vec<Vector3<f64>>) -> Self {
        let n = positions.len();
        Self {
            positions,
            rotations: vec![UnitQuaternion::identity(); n],
        }
    }

    pub fn node_count(&self) -> usize {
        self.positions.len()
    }

    /// Apply `scale × delta` (6 DOF per node): translations added, rotations composed.
    pub fn apply(&mut self, delta: &[f64], scale: f64) {
        for (i, d) in delta.chunks_exact(DOF_PER_NODE).enumerate() {
            self.positions[i] += Vector3::new(d[0], d[1], d[2]) * scale;
            let w = Vector3::new(d[3], d[4], d[5]) * scale;
            if w != Vector3::zeros() {
                self.rotations[i] = exp_map(&w) * self.rotations[i];
            }
        }
    }
}
