//! Four elements' tangents transformed at once: the frames and local responses element by
//! element, then the transformation of the local pairs to global axes
//! ([`super::global_transform::force_and_tangent_to_global`]) in the four lanes of
//! [`F64x4`], each lane bit for bit the element's own transformation.
//!
//! The transformation is the largest kernel of a tangent evaluation (≈ 12 % of a linear
//! time step one element at a time, BENCHMARKS.md session 19): about 2 000 flops on 7×7 and
//! 9×9 matrices per element, mostly in dependent scalar chains that vectorise poorly within
//! one element; across four elements every operation is one 4-lane operation. The inputs,
//! outputs and intermediate matrices of the four live in the caller's [`FourLaneWork`]
//! (packed in place, never zeroed or copied per group): −49 % of the kernel's instructions.
//! Not 4×: nalgebra's generic code still loads and stores a lane type's operands.

use super::global_transform::{force_and_tangent_to_global, part_force_to_global, TangentScratch};
use super::{
    frame_and_local_response, write_global, CorotatedFrame, ElementNodes, ElementResponse,
    Kinematics, LocalForce,
};
use crate::fem::element::lanes::{pack_into, unpack, zeros, F64x4, LANES};
use crate::fem::element::local::LocalProperties;
use crate::fem::evaluation::Want;
use crate::fem::rotation::{inverse_tangent_and_derivative_with, tangent_coefficients};
use crate::fem::section_law::SectionState;
use crate::fem::state::GAUSS_POINTS;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use num_traits::Zero;

impl Kinematics<F64x4> {
    /// The kinematics of four elements into `self`, lane `k` element `kin[k]`'s.
    #[inline(always)]
    fn pack_from(&mut self, kin: [&Kinematics; LANES]) {
        self.ln = F64x4(kin.map(|k| k.ln));
        pack_into(&mut self.rr, kin.map(|k| &k.rr));
        pack_into(&mut self.theta1, kin.map(|k| &k.theta1));
        pack_into(&mut self.theta2, kin.map(|k| &k.theta2));
        pack_into(&mut self.q, kin.map(|k| &k.q));
        pack_into(&mut self.qn1, kin.map(|k| &k.qn1));
        pack_into(&mut self.qn2, kin.map(|k| &k.qn2));
        pack_into(&mut self.pn1, kin.map(|k| &k.pn1));
        pack_into(&mut self.pn2, kin.map(|k| &k.pn2));
    }
}

/// The four-lane transformation's work space: its packed inputs, its outputs and its
/// intermediate matrices, held by the caller across groups
/// (every entry is overwritten by each group: zeroed once, not per group, and packed in
/// place; a 4.6 kB zero matrix and the packed inputs' copies per group were a fifth of the
/// kernel's instructions).
pub(crate) struct FourLaneWork {
    kin: Kinematics<F64x4>,
    local_force: SVector<F64x4, 7>,
    local_tangent: SMatrix<F64x4, 7, 7>,
    part: SVector<F64x4, 7>,
    force: SVector<F64x4, 12>,
    tangent: SMatrix<F64x4, 12, 12>,
    part_force: SVector<F64x4, 12>,
    scratch: TangentScratch<F64x4>,
}

impl FourLaneWork {
    /// Zeroed work space.
    pub(crate) fn new() -> Self {
        FourLaneWork {
            kin: Kinematics {
                ln: F64x4::zero(),
                rr: zeros(),
                theta1: zeros(),
                theta2: zeros(),
                q: zeros(),
                qn1: zeros(),
                qn2: zeros(),
                pn1: zeros(),
                pn2: zeros(),
            },
            local_force: zeros(),
            local_tangent: zeros(),
            part: zeros(),
            force: zeros(),
            tangent: zeros(),
            part_force: zeros(),
            scratch: TangentScratch::new(),
        }
    }
}

/// Section states of one element: its committed states and its trial ones.
type States<'a> = (
    &'a [SectionState; GAUSS_POINTS],
    &'a mut [SectionState; GAUSS_POINTS],
);

/// [`super::element_response_with`] with the tangent ([`Want::Tangent`]) of four elements,
/// into `r` (every field overwritten): each element's frame and local response, then the
/// four global forces and tangents, and the extra forces' own global forces, at once. The
/// same numbers bit for bit as four calls of [`super::element_response_with`]. When some
/// but not all of the elements have an extra force, each is transformed on its own.
pub(crate) fn element_responses_with_x4<N: FnOnce() -> ElementNodes>(
    nodes: [N; LANES],
    props: [&LocalProperties; LANES],
    states: [States<'_>; LANES],
    extra: [Option<&LocalForce>; LANES],
    mut r: [&mut ElementResponse; LANES],
    out: &mut FourLaneWork,
) {
    let mut frames = [None; LANES];
    for (k, ((n, s), r)) in nodes.into_iter().zip(states).zip(r.iter_mut()).enumerate() {
        frames[k] = Some(frame_and_local_response(
            n,
            props[k],
            s,
            Want::Tangent,
            extra[k],
            r,
        ));
    }
    let frames = frames.map(|f| f.expect("every lane's frame"));
    match extra {
        [Some(a), Some(b), Some(c), Some(d)] => {
            let x = [a, b, c, d];
            let pairs: [_; LANES] = std::array::from_fn(|k| {
                (
                    r[k].local.force + x[k].force,
                    r[k].local.tangent + x[k].tangent,
                )
            });
            let parts = x.map(|x| &x.force);
            transform_x4(&frames, &pairs, Some(parts), r, out);
        }
        [None, None, None, None] => {
            let pairs: [_; LANES] = std::array::from_fn(|k| (r[k].local.force, r[k].local.tangent));
            transform_x4(&frames, &pairs, None, r, out);
        }
        _ => {
            for ((f, x), r) in frames.iter().zip(extra).zip(r) {
                write_global(f, Want::Tangent, x, r);
            }
        }
    }
}

/// The global forces and tangents of the local `pairs` through the four `frames` into
/// `r` (force, tangent; and `extra_force` from `parts`, or zero without), in the lanes of
/// [`F64x4`] (in the CPU's widest vector build, [`riser_shared::simd`]).
fn transform_x4(
    frames: &[CorotatedFrame; LANES],
    pairs: &[(SVector<f64, 7>, SMatrix<f64, 7, 7>); LANES],
    parts: Option<[&SVector<f64, 7>; LANES]>,
    mut r: [&mut ElementResponse; LANES],
    out: &mut FourLaneWork,
) {
    riser_shared::simd::dispatch(
        #[inline(always)]
        || {
            out.kin.pack_from(frames.each_ref().map(|f| &f.kin));
            pack_into(&mut out.local_force, pairs.each_ref().map(|p| &p.0));
            pack_into(&mut out.local_tangent, pairs.each_ref().map(|p| &p.1));
            let kin = &out.kin;
            let ends = end_spin_maps_x4(frames, kin, &out.local_force);
            let g = force_and_tangent_to_global(
                kin,
                &ends,
                (&out.local_force, &out.local_tangent),
                (&mut out.force, &mut out.tangent),
                &mut out.scratch,
            );
            unpack(&out.force, r.each_mut().map(|r| &mut r.force));
            unpack(&out.tangent, r.each_mut().map(|r| &mut r.tangent));
            match parts {
                Some(p) => {
                    pack_into(&mut out.part, p);
                    part_force_to_global(kin, &g, &ends.0, &out.part, &mut out.part_force);
                    unpack(&out.part_force, r.each_mut().map(|r| &mut r.extra_force));
                }
                None => {
                    for r in r.iter_mut() {
                        r.extra_force = SVector::zeros();
                    }
                }
            }
        },
    )
}

/// [`super::global_transform::end_spin_maps`] of four elements: the coefficients lane by
/// lane (they branch on the angle), the matrices in the lanes.
#[inline(always)]
fn end_spin_maps_x4(
    frames: &[CorotatedFrame; LANES],
    kin: &Kinematics<F64x4>,
    local_force: &SVector<F64x4, 7>,
) -> ([Matrix3<F64x4>; 2], [Matrix3<F64x4>; 2]) {
    let coefficients = |theta: fn(&Kinematics) -> &Vector3<f64>| {
        let c = frames
            .each_ref()
            .map(|f| tangent_coefficients(theta(&f.kin).norm()));
        (
            F64x4(c.map(|c| c.0)),
            F64x4(c.map(|c| c.1)),
            F64x4(c.map(|c| c.2)),
            F64x4(c.map(|c| c.3)),
        )
    };
    let f = local_force.as_slice();
    let m1 = Vector3::new(f[1], f[2], f[3]);
    let m2 = Vector3::new(f[4], f[5], f[6]);
    let (ti1, dh1) =
        inverse_tangent_and_derivative_with(&kin.theta1, &m1, coefficients(|k| &k.theta1));
    let (ti2, dh2) =
        inverse_tangent_and_derivative_with(&kin.theta2, &m2, coefficients(|k| &k.theta2));
    ([ti1, ti2], [dh1, dh2])
}

#[cfg(test)]
mod tests {
    use super::super::{element_response_with, ElementResponse};
    use super::*;
    use crate::fem::rotation::exp_map;
    use crate::fem::section_law::SectionLaw;
    use nalgebra::Vector3;
    use rand::{Rng, SeedableRng};

    fn props(rng: &mut impl Rng) -> LocalProperties {
        LocalProperties {
            length_m: rng.random_range(0.5..5.0),
            ea_n: 1e7 * rng.random_range(0.5..2.0),
            gj_nm2: 4e5,
            law: SectionLaw::Linear {
                ei_y_nm2: 8e5,
                ei_z_nm2: 5e5 * rng.random_range(0.5..2.0),
            },
            stiffener: None,
        }
    }

    /// Nodes of an element of about length `l`, bent, twisted and stretched at random, in a
    /// random global orientation (end rotations up to ≈ 0.4 rad, some below the small-angle
    /// switch of the tangent coefficients).
    fn nodes(rng: &mut impl Rng, l: f64) -> ElementNodes {
        let mut v = |s: f64| Vector3::from_fn(|_, _| rng.random_range(-s..s));
        let q = exp_map(&v(3.0));
        let (x1, d) = (v(100.0), Vector3::new(l * 1.01, 0.0, 0.0) + v(0.05 * l));
        let small = v(0.01);
        ElementNodes {
            x1,
            x2: x1 + q * d,
            triad1: q * exp_map(&v(0.4)),
            triad2: q * exp_map(&small),
        }
    }

    fn extra(rng: &mut impl Rng, frame: CorotatedFrame) -> LocalForce {
        LocalForce {
            frame,
            force: SVector::from_fn(|_, _| rng.random_range(-1e3..1e3)),
            tangent: SMatrix::from_fn(|_, _| rng.random_range(-1e4..1e4)),
        }
    }

    fn same_bits(a: &ElementResponse, b: &ElementResponse) {
        let pairs = [
            (a.force.as_slice(), b.force.as_slice(), "force"),
            (a.tangent.as_slice(), b.tangent.as_slice(), "tangent"),
            (
                a.extra_force.as_slice(),
                b.extra_force.as_slice(),
                "extra force",
            ),
            (
                a.local.force.as_slice(),
                b.local.force.as_slice(),
                "local force",
            ),
        ];
        for (x, y, what) in pairs {
            for (i, (x, y)) in x.iter().zip(y).enumerate() {
                assert_eq!(x.to_bits(), y.to_bits(), "{what} [{i}]: {x} against {y}");
            }
        }
    }

    /// Issue 18: four elements through the four-lane transformation give, bit for bit, the
    /// responses of one element at a time (force, tangent, the extra force's own global
    /// force, the local response), with and without an extra local force on every element
    /// and with the extra force on some only (which takes the one-at-a-time path), in both
    /// builds of the kernels.
    #[test]
    fn four_lanes_are_each_element_on_its_own_bit_for_bit() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(19);
        for round in 0..60 {
            let p: [_; LANES] = std::array::from_fn(|_| props(&mut rng));
            let n: [_; LANES] = std::array::from_fn(|k| nodes(&mut rng, p[k].length_m));
            let x: [_; LANES] =
                std::array::from_fn(|k| extra(&mut rng, CorotatedFrame::new(&n[k])));
            let with: [Option<&LocalForce>; LANES] = match round % 3 {
                0 => [None; LANES],
                1 => x.each_ref().map(Some),
                _ => [Some(&x[0]), None, Some(&x[2]), None],
            };
            let committed: [[SectionState; GAUSS_POINTS]; LANES] = Default::default();
            let run = |batched: bool| {
                let mut trial: [[SectionState; GAUSS_POINTS]; LANES] = Default::default();
                let mut r: [ElementResponse; LANES] =
                    std::array::from_fn(|_| ElementResponse::blank());
                if batched {
                    let states: [_; LANES] = {
                        let mut t = trial.iter_mut();
                        std::array::from_fn(|k| (&committed[k], t.next().expect("four")))
                    };
                    element_responses_with_x4(
                        n.map(|n| move || n),
                        p.each_ref(),
                        states,
                        with,
                        r.each_mut(),
                        &mut FourLaneWork::new(),
                    );
                } else {
                    for k in 0..LANES {
                        let states = (&committed[k], &mut trial[k]);
                        let nk = n[k];
                        element_response_with(
                            || nk,
                            &p[k],
                            states,
                            Want::Tangent,
                            with[k],
                            &mut r[k],
                        );
                    }
                }
                r
            };
            for build in [false, true] {
                let (one, four) = if build {
                    riser_shared::simd::baseline(|| (run(false), run(true)))
                } else {
                    (run(false), run(true))
                };
                for k in 0..LANES {
                    same_bits(&one[k], &four[k]);
                }
            }
        }
    }
}
