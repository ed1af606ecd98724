//! Check 8: The periodic rail compliance (solver/periodic.rs), built from the columns of one period,
//! against direct solves with the whole track matrix: the deflection at one rail point under a
//! unit force at another, for points in different periods, inside elements and across the
//! ring seam, on tracks with and without a period shorter than the ring.
#![allow(clippy::field_reassign_with_default)]

mod common;

use darts::linalg::sparse::SparseCholesky;
use darts::solver::hht::Hht;
use darts::solver::periodic::PeriodicCompliance;
use darts::track::{TrackKind, TrackModel};

fn track(kind: TrackKind, elements: usize) -> TrackModel {
    let mut s = darts::Scenario::default();
    s.track.kind = kind;
    s.track.elements = elements;
    TrackModel::assemble(&s.track.description().unwrap().unwrap()).unwrap()
}

#[test]
fn periodic_compliance_equals_direct_solves() {
    let xs = [0.0, 0.07, 0.6, 3.0, 10.33, 59.95, 74.99, 120.0, 120.3, 149.9, 149.999];
    for (kind, period) in
        [(TrackKind::Ballasted, 4), (TrackKind::ErsPiles3m, 20), (TrackKind::ErsPiles6m, 40), (TrackKind::ErsRigid, 1)]
    {
        let t = track(kind, 1000);
        assert_eq!(t.period_elements, period, "{}", kind.name());
        // the static stiffness, and the effective matrix of the default step
        for (matrix, weights) in
            [("static", [0.0, 0.0, 1.0]), ("dt 1.5 ms", Hht::new(0.0015, -0.1).effective_weights())]
        {
            let a = t.matrices.combination(weights).to_faer();
            let periodic_factor = t.factor(weights).unwrap();
            let g = PeriodicCompliance::new(&periodic_factor, &t.rail_dofs, t.period_elements);
            let mut direct = SparseCholesky::new(&a).unwrap();
            let (mut worst, mut scale) = (0.0f64, 0.0f64);
            for &xb in &xs {
                let b = t.rail_point(xb);
                let mut u = vec![0.0; t.ndof];
                for (d, s) in b.dofs().iter().zip(&b.shape) {
                    u[*d] += s;
                }
                direct.solve_in_place(&mut u);
                scale = scale.max(b.interpolate(&u).abs());
                for &xa in &xs {
                    let pa = t.rail_point(xa);
                    worst = worst.max((g.between(&pa, &b) - pa.interpolate(&u)).abs());
                }
            }
            eprintln!(
                "periodic compliance, {:<12} (period {period:>2} elements), {matrix:<9} matrix: largest difference \
                 from direct solves {:.1e} of the largest compliance",
                kind.name(),
                worst / scale
            );
            assert!(scale > 0.0 && worst <= 1e-10 * scale, "{}: {worst} vs {scale}", kind.name());
        }
    }
}

/// A track whose period does not divide the mesh falls back to all columns, and still agrees.
#[test]
fn non_dividing_period_falls_back_to_the_whole_ring() {
    // 999 elements of 0.15015 m: the 0.6 m sleeper spacing is no whole number of elements
    let t = track(TrackKind::Ballasted, 999);
    assert_eq!(t.period_elements, 999);
    let a = t.matrices.combination([0.0, 0.0, 1.0]).to_faer();
    let mut f = SparseCholesky::new(&a).unwrap();
    let g = PeriodicCompliance::new(&t.factor([0.0, 0.0, 1.0]).unwrap(), &t.rail_dofs, t.period_elements);
    let b = t.rail_point(149.95);
    let mut u = vec![0.0; t.ndof];
    for (d, s) in b.dofs().iter().zip(&b.shape) {
        u[*d] += s;
    }
    f.solve_in_place(&mut u);
    for xa in [0.0, 1.0, 149.95, 75.3] {
        let pa = t.rail_point(xa);
        let (gp, d) = (g.between(&pa, &b), pa.interpolate(&u));
        assert!((gp - d).abs() <= 1e-10 * b.interpolate(&u).abs(), "{xa}: {gp} vs {d}");
    }
}

/// The free rail deflection the time step takes from the windowed columns of the inverse
/// (`PeriodicCompliance::deflection`, instead of a solve) against faer's solve of the same
/// right-hand side: a load on every DOF all round the ring, at points in every period, inside
/// elements and across the ring's seam; at the default step, where the columns decay within a
/// fraction of the ring, and at the largest step, where they span it; on a track whose period does
/// not divide the mesh (every node's columns) and on a segmented (transition) track.
#[test]
fn free_deflection_from_the_columns_equals_a_solve() {
    let xs = [0.0, 0.07, 0.6, 3.0, 10.33, 59.95, 74.99, 120.0, 120.3, 149.9, 149.999];
    let mut tracks: Vec<(String, TrackModel)> =
        [TrackKind::Ballasted, TrackKind::ErsRigid, TrackKind::ErsPiles3m, TrackKind::ErsPiles6m]
            .into_iter()
            .map(|k| (k.name().to_string(), track(k, 1000)))
            .collect();
    tracks.push(("ballasted, 999 elements".into(), track(TrackKind::Ballasted, 999)));
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scenarios/transition.toml"))
        .expect("the transition example is committed");
    let s = darts::Scenario::from_toml_str(&text, concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scenarios")).unwrap();
    tracks.push(("transition".into(), TrackModel::assemble(&s.track.description().unwrap().unwrap()).unwrap()));
    for (name, t) in &tracks {
        for dt in [0.0015, darts::limits::TIME_STEP_MAX_S] {
            let weights = Hht::new(dt, -0.1).effective_weights();
            let factor = t.factor(weights).unwrap();
            let g = PeriodicCompliance::new(&factor, &t.rail_dofs, t.period_elements);
            let rhs: Vec<f64> = (0..t.ndof).map(|i| ((i * 7919) % 101) as f64 / 50.0 - 1.0).collect();
            let mut u = rhs.clone();
            SparseCholesky::new(&t.matrices.combination(weights).to_faer()).unwrap().solve_in_place(&mut u);
            let scale = u.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let ring = t.description.ring_length_m;
            let worst = xs
                .iter()
                .map(|&x| {
                    let p = t.rail_point(x * ring / 150.0);
                    (g.deflection(&p, &rhs) - p.interpolate(&u)).abs()
                })
                .fold(0.0f64, f64::max);
            eprintln!("free deflection from the columns, {name:<24} dt {dt:<6} s: largest difference from faer {:.1e} of the largest", worst / scale);
            assert!(scale > 0.0 && worst <= 1e-12 * scale, "{name}, dt {dt}: {worst} vs {scale}");
        }
    }
}
