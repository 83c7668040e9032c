//! Tests of the line matrix and its block factorisation (`line_matrix.rs`).

use super::*;
use rand::{Rng, SeedableRng};

/// A random unsymmetric line matrix (12×12 element blocks) plus `diagonal` on the
/// diagonal.
fn random_line_matrix(nodes: usize, seed: u64, diagonal: f64) -> LineMatrix {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let n = 6 * nodes;
    let mut a = LineMatrix::new(n);
    for e in 0..nodes - 1 {
        for i in 0..12 {
            let row: Vec<f64> = (0..12).map(|_| rng.random_range(-1.0..1.0)).collect();
            a.add_row_segment(6 * e + i, 6 * e, &row[..6]);
            a.add_row_segment(6 * e + i, 6 * e + 6, &row[6..]);
        }
    }
    for i in 0..n {
        a.add(i, i, diagonal);
    }
    a
}

fn max_error(x: &[f64], y: &[f64]) -> f64 {
    x.iter()
        .zip(y)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

#[test]
fn block_lu_solves_a_diagonally_dominant_line_like_the_band_lu() {
    for (nodes, seed) in [(2, 1), (7, 2), (40, 3)] {
        let a = random_line_matrix(nodes, seed, 30.0);
        let x0: Vec<f64> = (0..6 * nodes).map(|i| (i as f64 * 0.7).sin()).collect();
        let b = a.multiply(&x0);
        let mut f = LineFactorisation::new();
        f.factorise(&a).unwrap();
        assert_eq!(f.kind(), FactorisationKind::Block);
        let mut x = b.clone();
        f.solve_in_place(&mut x).unwrap();
        let mut band = a.to_band();
        let mut xb = b.clone();
        band.factorise().unwrap();
        band.solve_in_place(&mut xb);
        assert!(
            max_error(&x, &x0) < 1e-12,
            "{nodes} nodes: {:e}",
            max_error(&x, &x0)
        );
        assert!(max_error(&x, &xb) < 1e-12);
    }
}

#[test]
fn a_small_block_pivot_falls_back_to_the_pivoting_band_lu() {
    // Zero diagonal: the first block's pivots are random; make the (0,0) block singular
    // so that only pivoting across blocks solves it.
    let mut a = random_line_matrix(10, 5, 0.0);
    for r in 0..6 {
        for c in 0..6 {
            let v = a.get(r, c);
            a.add(r, c, -v);
        }
    }
    a.add(0, 0, 1e-3);
    let x0: Vec<f64> = (0..60).map(|i| (0.3 * i as f64).cos()).collect();
    let mut x = a.multiply(&x0);
    let mut f = LineFactorisation::new();
    f.factorise(&a).unwrap();
    assert_eq!(f.kind(), FactorisationKind::PivotedBand);
    f.solve_in_place(&mut x).unwrap();
    assert!(max_error(&x, &x0) < 1e-8, "{:e}", max_error(&x, &x0));
    // Refactorised with a dominant diagonal, the same object goes back to blocks.
    let a = random_line_matrix(10, 5, 30.0);
    f.factorise(&a).unwrap();
    assert_eq!(f.kind(), FactorisationKind::Block);
}

#[test]
fn identity_rows_of_held_dofs_and_singular_matrices() {
    let mut a = random_line_matrix(5, 9, 30.0);
    for i in 0..6 {
        a.set_identity_row(i);
    }
    let x0: Vec<f64> = (0..30)
        .map(|i| if i < 6 { 0.0 } else { i as f64 })
        .collect();
    let mut b = a.multiply(&x0);
    solve(&a, &mut b).unwrap();
    assert!(max_error(&b, &x0) < 1e-10);
    let z = LineMatrix::new(12);
    let mut b = vec![1.0; 12];
    assert_eq!(solve(&z, &mut b), Err(SingularMatrix { equation: 0 }));
}

#[test]
fn an_element_matrix_adds_like_its_rows() {
    let k = SMatrix::<f64, 12, 12>::from_fn(|i, j| (i * 12 + j) as f64 - 70.0);
    for nodes in [[1, 2], [2, 1]] {
        let mut by_blocks = LineMatrix::new(24);
        by_blocks.add_element(nodes, &k);
        let mut by_rows = LineMatrix::new(24);
        for a in 0..12 {
            for (blk, node) in nodes.iter().enumerate() {
                let row: Vec<f64> = (0..6).map(|c| k[(a, 6 * blk + c)]).collect();
                by_rows.add_row_segment(6 * nodes[a / 6] + a % 6, 6 * node, &row);
            }
        }
        assert_eq!(by_blocks, by_rows);
    }
}

/// The 3×3 block additions (chord loads, seabed, springs) equal the entry-by-entry
/// additions they replace, bit for bit, at every translation/rotation offset.
#[test]
fn a_three_by_three_block_adds_like_its_entries() {
    let mut by_blocks = random_line_matrix(4, 13, 1.0);
    let mut by_entries = by_blocks.clone();
    let m = nalgebra::Matrix3::from_fn(|i, j| (3 * i + j) as f64 * 0.37 - 1.1);
    for (i0, j0) in [(0, 0), (3, 6), (9, 3), (12, 15), (21, 21)] {
        by_blocks.add_block3(i0, j0, |r, c| -m[(r, c)]);
        for r in 0..3 {
            for c in 0..3 {
                by_entries.add(i0 + r, j0 + c, -m[(r, c)]);
            }
        }
    }
    assert_eq!(by_blocks, by_entries);
}

#[test]
fn entries_outside_the_blocks_read_zero_and_rows_match_the_band() {
    let a = random_line_matrix(4, 11, 2.0);
    let band = a.to_band();
    for i in 0..24 {
        for j in 0..24 {
            assert_eq!(a.get(i, j), band.get(i, j), "({i}, {j})");
            assert_eq!(a.in_band(i, j), (i / 6).abs_diff(j / 6) <= 1);
        }
    }
    assert_eq!(a.get(0, 12), 0.0);
}

/// One pass adding two terms per entry gives the numbers of two passes, bit for bit.
#[test]
fn a_block_added_twice_in_one_pass_is_two_additions() {
    let mut one_pass = random_line_matrix(3, 7, 1.0);
    let mut two_passes = one_pass.clone();
    let first = |r: usize, c: usize| 0.1 + (r as f64).sin() * 1e3 - c as f64 / 3.0;
    let second = |r: usize, c: usize| ((r * 3 + c) as f64).cos() * 1e-7;
    for (i0, j0) in [(0, 0), (3, 9), (9, 3), (15, 15), (6, 3)] {
        one_pass.add_block3_twice(i0, j0, first, second);
        two_passes.add_block3(i0, j0, first);
        two_passes.add_block3(i0, j0, second);
    }
    for i in 0..18 {
        for j in 0..18 {
            assert_eq!(one_pass.get(i, j).to_bits(), two_passes.get(i, j).to_bits());
        }
    }
}
