//! Tests of the Hermite seabed contact of one element (`hermite.rs`).

use super::*;
use crate::loads::seabed::surface::Seabed;

/// The bounding test of the line assembly never settles an element that the full contact
/// finds touching, and its reactions are exactly the full contact's: 2.5 m elements above
/// an inclined plane at clearances around their reach, bent towards the seabed by up to
/// 80° at both ends (the largest bow the bound allows for).
#[test]
fn certainly_clear_agrees_with_the_full_contact() {
    let seabed = Seabed::plane(0.0, 0.0, 100.0, 30.0, 5.0);
    let (diameter, k, offset, length) = (0.3, 1e5, 0.15, 2.5);
    let n = seabed.normal_at(0.0, 0.0);
    let along = Vector3::new(30f64.to_radians().cos(), 30f64.to_radians().sin(), 0.0);
    let e = (along - along.dot(&n) * n).normalize();
    let (mut settled, mut touching_near_bound) = (0, 0);
    for i in 0..80 {
        let gap = offset - 0.2 + 0.05 * f64::from(i);
        for bend_deg in [0.0, 20.0, 45.0, 80.0] {
            let b = f64::to_radians(bend_deg);
            let x1 = Vector3::new(0.0, 0.0, -100.0) + gap * n;
            let x2 = x1 + length * e + 0.1 * n;
            let t1 = b.cos() * e - b.sin() * n;
            let t2 = b.cos() * e + b.sin() * n;
            let full = element_hermite_contact(
                &seabed,
                &HermiteShape::new(x1, x2, t1, t2),
                diameter,
                k,
                offset,
                [false; 2],
            );
            let ends = [seabed.clearance(&x1), seabed.clearance(&x2)];
            let length = (x2 - x1).norm();
            match certainly_clear(&seabed, [&ends[0], &ends[1]], length, k * diameter, offset) {
                Some(reaction) => {
                    settled += 1;
                    assert!(!full.touching, "settled but touching at gap {gap}");
                    assert_eq!(reaction, full.reaction_n_per_m);
                    assert_eq!(full.force, SVector::<f64, 12>::zeros());
                }
                None => touching_near_bound += usize::from(full.touching),
            }
        }
    }
    assert!(
        settled > 100 && touching_near_bound > 10,
        "{settled} {touching_near_bound}"
    );
}

/// Every field of a contact, as bits (for exact comparisons).
fn bits(c: &ElementContact, tangent: bool) -> Vec<u64> {
    let mut v: Vec<f64> = c.force.iter().copied().collect();
    v.extend(c.nodal_normal_force_n);
    v.extend(c.reaction_n_per_m);
    v.extend(c.penetration_m);
    v.extend(c.nodal_contact_length_m);
    v.push(f64::from(u8::from(c.touching)));
    if tangent {
        v.extend(c.d_force.iter());
        v.extend(c.d_nodal_normal_force.iter().flat_map(|d| d.iter()));
        v.extend(c.d_nodal_contact_length.iter().flat_map(|d| d.iter()));
    }
    v.into_iter().map(f64::to_bits).collect()
}

/// Written into a slot holding another element's contact, a contact is the fresh one
/// bit for bit (every field it owns overwritten): with the tangent all of it, without it
/// the forces, nodal forces and lengths; fully, partly and not penetrating elements at
/// a line end and inside, on a flat, an inclined and a profile seabed.
#[test]
fn contact_into_a_used_slot_is_the_fresh_contact() {
    use crate::loads::seabed::surface::Profile;
    let profile = Profile::new(0.0, &[[-50.0, 100.0], [1.0, 100.2], [50.0, 99.0]]);
    let seabeds = [
        Seabed::flat(100.0),
        Seabed::plane(0.0, 0.0, 100.0, 30.0, 5.0),
        Seabed::Profile(std::sync::Arc::new(profile)),
    ];
    let (d, k, offset) = (0.3, 1e5, 0.15);
    for seabed in &seabeds {
        let at = |x: f64, dz: f64| Vector3::new(x, 0.3 * x, seabed.height_at(x, 0.3 * x) + dz);
        let shape = |z1: f64, z2: f64, bend: f64| {
            let (x1, x2) = (at(0.0, z1), at(2.5, z2));
            let e = (x2 - x1).normalize();
            let up = Vector3::z();
            HermiteShape::new(x1, x2, e - bend * up, e + bend * up)
        };
        let mut dirty =
            element_hermite_contact(seabed, &shape(-0.4, -0.5, 0.2), d, k, 0.0, [true, true]);
        dirty.d_force.fill(7.0);
        for (z1, z2, bend) in [
            (-0.3, -0.2, 0.1),
            (0.1, 0.2, 0.3),
            (0.05, -0.05, -0.2),
            (2.0, 2.5, 0.0),
        ] {
            let s = shape(z1, z2, bend);
            let ends = [seabed.clearance(&s.x[0]), seabed.clearance(&s.x[1])];
            for line_ends in [[true, false], [false, false]] {
                let fresh = element_hermite_contact(seabed, &s, d, k, offset, line_ends);
                for tangent in [true, false] {
                    let mut slot = dirty;
                    let e = [&ends[0], &ends[1]];
                    hermite_contact_into(
                        seabed, &s, e, d, k, offset, line_ends, tangent, &mut slot,
                    );
                    assert_eq!(slot.touching, fresh.touching);
                    assert_eq!(slot.reaction_n_per_m, fresh.reaction_n_per_m);
                    if fresh.touching {
                        assert_eq!(bits(&slot, tangent), bits(&fresh, tangent));
                    }
                }
            }
        }
    }
}
