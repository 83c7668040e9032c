//! What one evaluation of a line must produce: the out-of-balance force alone, or the
//! force and its tangent.
//!
//! Newton's last evaluation of an increment or time step only decides that the iterations
//! end, and its tangent is never factorised. An evaluation asked for [`Want::Residual`]
//! computes every force term with the same numbers in the same order as a full one (the
//! history laws write the same trial state) and skips every tangent term: the element's
//! frame variation and spin transformation of its stiffness, the seabed's, the Morison and
//! mass blocks, the damping's (issue 18).

/// What an evaluation computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Want {
    /// The residual (and everything recovered with it: section forces, frames, chord
    /// lengths, seabed outputs, the trial history); the tangent is left as it was, stale.
    Residual,
    /// The residual and its consistent tangent.
    Tangent,
}

impl Want {
    /// Whether the tangent is computed.
    #[inline(always)]
    pub fn tangent(self) -> bool {
        self == Want::Tangent
    }
}
