//! Tests of the assembly: the parallel element loop against the serial one, and the
//! element tangents kept and refreshed ([`super::TangentPass`]).

use super::*;
use crate::fem::tangent_refresh::ElementTangents;
use crate::fem::test_models::deformed_catenary;
use crate::loads::Weight;

/// Assembly in a rayon pool of `threads` threads: residual, tangent rows and section
/// forces as bit patterns.
fn assembled_bits(line: &LineModel, config: &Configuration, threads: usize) -> Vec<u64> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool");
    pool.install(|| {
        let mut state = LineState::new(line.node_count(), line.elements.len());
        let mut out = Assembly::new(line);
        let weight = Weight {
            factor: 1.0,
            buoyancy: true,
        };
        let factors = vec![1.0; line.point_loads.len()];
        assemble(line, config, &mut state, &factors, &[&weight], &mut out);
        let mut bits: Vec<u64> = out.residual.iter().map(|x| x.to_bits()).collect();
        let n = out.tangent.size();
        for i in 0..n {
            let lo = i.saturating_sub(HALF_BANDWIDTH);
            let hi = (i + HALF_BANDWIDTH).min(n - 1);
            bits.extend((lo..=hi).map(|j| out.tangent.get(i, j).to_bits()));
        }
        for s in &out.sections {
            bits.push(s.effective_tension_n.to_bits());
            bits.extend(s.moment_nm.iter().flatten().map(|x| x.to_bits()));
        }
        bits.push(out.force_scale_n.to_bits());
        bits.push(out.moment_scale_nm.to_bits());
        bits
    })
}

/// The line matrix's entries within the band, row by row.
fn band_entries(m: &LineMatrix) -> Vec<f64> {
    let n = m.size();
    (0..n)
        .flat_map(|i| {
            let lo = i.saturating_sub(HALF_BANDWIDTH);
            let hi = (i + HALF_BANDWIDTH).min(n - 1);
            (lo..=hi).map(move |j| m.get(i, j))
        })
        .collect()
}

/// The bookkeeping of [`TangentPass`]: elements kept at one configuration and refreshed
/// at another give the fresh assembly's residual and section forces bit for bit and its
/// tangent to round-off (every element stale: the second shape turns every frame by
/// ≈ 1e-3 rad); refreshed where nothing went stale, the matrix is left as it was, bit for
/// bit. Elements alone (no distributed loads), 20 elements of the catenary.
#[test]
fn refreshed_tangents_are_the_fresh_tangents() {
    let (line, c0) = deformed_catenary(20, 1e-3);
    let (_, c1) = deformed_catenary(20, 2e-3);
    let n_el = line.elements.len();
    let assembled = |config: &Configuration, pass: TangentPass<'_>, want: Want| {
        let mut state = LineState::new(line.node_count(), n_el);
        let mut out = Assembly::new(&line);
        let factors = vec![1.0; line.point_loads.len()];
        assemble_with_local_forces(
            (want, pass),
            &line,
            config,
            &mut state,
            &factors,
            &[],
            &[],
            &mut out,
        );
        out
    };
    let mut kept = ElementTangents::default();
    let a0 = assembled(&c0, TangentPass::Keep(&mut kept), Want::Tangent);
    let full0 = assembled(&c0, TangentPass::Full, Want::Tangent);
    assert_eq!(band_entries(&a0.tangent), band_entries(&full0.tangent));
    let mut matrix = a0.tangent.clone();

    let full1 = assembled(&c1, TangentPass::Full, Want::Tangent);
    let refreshed = assembled(
        &c1,
        TangentPass::Refresh {
            kept: &mut kept,
            matrix: &mut matrix,
        },
        Want::Residual,
    );
    assert_eq!(kept.refreshed(), n_el as u64, "every element stale");
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&refreshed.residual), bits(&full1.residual));
    assert_eq!(refreshed.sections, full1.sections);
    let (fresh, hybrid) = (band_entries(&full1.tangent), band_entries(&matrix));
    let scale = fresh.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let worst = fresh
        .iter()
        .zip(&hybrid)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(worst <= 1e-12 * scale, "{worst:e} of {scale:e}");
    assert!(
        band_entries(&full0.tangent) != fresh,
        "the two shapes differ"
    );

    // At the same configuration again nothing is stale and the matrix stays.
    let before = band_entries(&matrix);
    assembled(
        &c1,
        TangentPass::Refresh {
            kept: &mut kept,
            matrix: &mut matrix,
        },
        Want::Residual,
    );
    assert_eq!(kept.refreshed(), n_el as u64, "none refreshed again");
    assert_eq!(bits(&before), bits(&band_entries(&matrix)));
}

/// Issue 18: the parallel assembly of a 5 000-element line (above
/// [`PARALLEL_MIN_ELEMENTS`], 10 chunks) is bit-identical to the serial one (one thread)
/// with 2 and 4 threads.
#[test]
fn parallel_assembly_is_bit_identical_to_serial() {
    let (line, config) = deformed_catenary(5_000, 1e-3);
    assert!(line.elements.len() >= PARALLEL_MIN_ELEMENTS);
    let serial = assembled_bits(&line, &config, 1);
    // The deformed state loads the elements (not a trivially zero system).
    assert!(f64::from_bits(serial[serial.len() - 1]) > 0.0);
    for threads in [2, 4] {
        let parallel = assembled_bits(&line, &config, threads);
        assert_eq!(serial.len(), parallel.len());
        let differing = serial.iter().zip(&parallel).filter(|(a, b)| a != b).count();
        assert_eq!(differing, 0, "{threads} threads: {differing} values differ");
    }
}
