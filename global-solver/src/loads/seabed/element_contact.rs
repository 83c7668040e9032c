//! The normal contact of one element of a line ([`super::line`]): on its Hermite shape
//! ([`super::hermite`]) or on its chord ([`super::normal`]), written into the line's pool.

use nalgebra::Vector3;

use super::hermite::{certainly_clear, hermite_contact_into, ElementContact, HermiteShape};
use super::line::ContactElement;
use super::normal::element_normal_contact;
use super::surface::{Clearance, SeabedSurface};

/// The normal contact of `el` at `positions` (nodal clearances `clearances`, each computed
/// once per evaluation, on the Hermite shape only), on its Hermite shape (its derivatives
/// only with `tangent`) or its chord: `Err` with
/// the nodal reactions (k·D·max(δ, 0), for output) when no part of it touches, else `Ok`
/// with the contact written into `out`. An element clear of a plane seabed by more than its
/// reach is settled by one bounding test ([`certainly_clear`]), nothing built or moved.
pub(super) fn element_contact<S: SeabedSurface + ?Sized>(
    seabed: &S,
    k: f64,
    positions: &[Vector3<f64>],
    clearances: &[Clearance],
    el: &ContactElement,
    tangent: bool,
    out: &mut ElementContact,
) -> Result<(), [f64; 2]> {
    let [n1, n2] = el.nodes;
    let (x1, x2) = (positions[n1], positions[n2]);
    match el.tangents {
        Some([t1, t2]) => {
            let c = k * el.contact_diameter_m;
            let ends = [&clearances[n1], &clearances[n2]];
            let length = (x2 - x1).norm();
            if let Some(reaction) = certainly_clear(seabed, ends, length, c, el.offset_m) {
                return Err(reaction);
            }
            let shape = HermiteShape::new(x1, x2, t1, t2);
            hermite_contact_into(
                seabed,
                &shape,
                ends,
                el.contact_diameter_m,
                k,
                el.offset_m,
                el.line_ends,
                tangent,
                out,
            );
        }
        None => {
            let c = if el.offset_m == 0.0 {
                element_normal_contact(seabed, &x1, &x2, el.contact_diameter_m, k)
            } else {
                // The contact surface is the chord moved by the offset against the normal
                // (exact for a plane seabed).
                let n = seabed.clearance(&x1).normal * el.offset_m;
                element_normal_contact(seabed, &(x1 - n), &(x2 - n), el.contact_diameter_m, k)
            };
            *out = ElementContact {
                force: Default::default(),
                d_force: Default::default(),
                nodal_normal_force_n: c.nodal_normal_force_n,
                d_nodal_normal_force: Default::default(),
                reaction_n_per_m: c.reaction_n_per_m,
                penetration_m: c.penetration_m,
                nodal_contact_length_m: c.nodal_contact_length_m,
                d_nodal_contact_length: Default::default(),
                touching: c.penetration_m.iter().any(|&d| d >= 0.0),
            };
            for a in 0..2 {
                out.force
                    .fixed_rows_mut::<3>(6 * a)
                    .copy_from(&c.force_n.fixed_rows::<3>(3 * a));
                for k in 0..2 {
                    out.d_nodal_normal_force[k]
                        .fixed_rows_mut::<3>(6 * a)
                        .copy_from(&c.d_nodal_normal_force_d_x[k].fixed_rows::<3>(3 * a));
                    out.d_nodal_contact_length[k]
                        .fixed_rows_mut::<3>(6 * a)
                        .copy_from(&c.d_nodal_contact_length_d_x[k].fixed_rows::<3>(3 * a));
                }
                for b in 0..2 {
                    out.d_force
                        .fixed_view_mut::<3, 3>(6 * a, 6 * b)
                        .copy_from(&c.d_force_d_x.fixed_view::<3, 3>(3 * a, 3 * b));
                }
            }
        }
    }
    if out.touching {
        Ok(())
    } else {
        Err(out.reaction_n_per_m)
    }
}
