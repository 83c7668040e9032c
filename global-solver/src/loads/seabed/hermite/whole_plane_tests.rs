//! The closed form of a wholly penetrating element on a plane ([`whole_plane_sums`]) against
//! the Gauss points of the general path.

use super::*;
use crate::loads::seabed::surface::Seabed;

/// Every quantity of a contact that the sums set, one vector each (the forces and moments,
/// nodal normal forces, contact lengths and, with the tangent, their derivatives).
fn quantities(c: &ElementContact, tangent: bool) -> Vec<Vec<f64>> {
    let mut q = vec![
        c.force.iter().copied().collect(),
        c.nodal_normal_force_n.to_vec(),
        c.nodal_contact_length_m.to_vec(),
    ];
    if tangent {
        q.push(c.d_force.iter().copied().collect());
        q.push(c.d_nodal_normal_force.iter().flatten().copied().collect());
        q.push(c.d_nodal_contact_length.iter().flatten().copied().collect());
    }
    q
}

/// Elements of 0.5–5 m sunk 0.05–0.5 m into a flat and an inclined plane, bent by up to
/// ±25° at each end in and out of the plane's normal, at a line end and inside, with and
/// without the tangent: the closed form (taken wherever the plane bound settles the element
/// as wholly penetrating) equals the 4-point Gauss rule to 1e-12 of each quantity's
/// largest entry (forces, moments, nodal normal forces and contact lengths, and all their
/// derivatives).
#[test]
fn the_closed_form_is_the_gauss_rule_on_a_plane() {
    let seabeds = [
        Seabed::flat(100.0),
        Seabed::plane(0.0, 0.0, 100.0, 30.0, 12.0),
    ];
    let (d, k, offset) = (0.3, 1e5, 0.15);
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut uniform = || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut closed = 0;
    for seabed in &seabeds {
        for _ in 0..300 {
            let (x, y) = (20.0 * uniform() - 10.0, 20.0 * uniform() - 10.0);
            let n = seabed.normal_at(x, y);
            let length = 0.5 + 4.5 * uniform();
            let heading = std::f64::consts::TAU * uniform();
            let along = Vector3::new(heading.cos(), heading.sin(), 0.0);
            let e = (along - along.dot(&n) * n).normalize();
            let side = n.cross(&e);
            let sink = |u: f64| offset - 0.05 - 0.45 * u;
            let x1 = Vector3::new(x, y, seabed.height_at(x, y)) + sink(uniform()) * n;
            let x2 = x1 + length * e + (sink(uniform()) - sink(0.5)) * n;
            let mut bend = || (50.0 * uniform() - 25.0).to_radians();
            let t1 = e + bend().tan() * n + bend().tan() * side;
            let t2 = e + bend().tan() * n + bend().tan() * side;
            let shape = HermiteShape::new(x1, x2, t1, t2);
            let ends = [seabed.clearance(&x1), seabed.clearance(&x2)];
            let delta = [offset - ends[0].gap_m, offset - ends[1].gap_m];
            let e2 = [&ends[0], &ends[1]];
            if !contact_intervals(seabed, &shape, e2, delta, offset).1 {
                continue;
            }
            closed += 1;
            let c = k * d;
            for line_ends in [[false, false], [true, false], [false, true]] {
                for tangent in [true, false] {
                    let mut fast = ElementContact::clear([0.0; 2], delta);
                    hermite_contact_into(
                        seabed, &shape, e2, d, k, offset, line_ends, tangent, &mut fast,
                    );
                    let mut gauss = ElementContact::clear([0.0; 2], delta);
                    let mut sums = GaussSums::zeros();
                    let point = GaussPointContact {
                        seabed,
                        shape: &shape,
                        c,
                        offset_m: offset,
                        at_line_end: line_ends.contains(&true),
                    };
                    point.sums(&[(0.0, 1.0)], tangent, &mut sums, &mut gauss);
                    sums.finish(&shape, line_ends, tangent, &mut gauss);
                    let (a, b) = (quantities(&fast, tangent), quantities(&gauss, tangent));
                    for (k, (qa, qb)) in a.iter().zip(&b).enumerate() {
                        let scale = qb.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                        for (i, (p, q)) in qa.iter().zip(qb).enumerate() {
                            assert!(
                                (p - q).abs() <= 1e-12 * scale,
                                "quantity {k} entry {i}: {p} against {q} (scale {scale}), \
                                 line ends {line_ends:?}"
                            );
                        }
                    }
                }
            }
        }
    }
    assert!(closed > 300, "the closed form was taken {closed} times");
}
