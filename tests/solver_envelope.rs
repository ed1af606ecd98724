//! The envelope Cholesky factor of the track (linalg/envelope.rs) against faer's general sparse
//! Cholesky on the four tracks of the paper, static and effective matrices: the same solutions,
//! and the band structure the ring numbering is meant to give (a narrow band, closed by the few
//! DOFs of node 0). A factor refactored for another matrix on the track's one structure solves
//! as a new factor does.

use darts::linalg::sparse::{MatrixKind, SparseCholesky};
use darts::solver::hht::Hht;
use darts::track::{TrackKind, TrackModel};

fn track(kind: TrackKind) -> TrackModel {
    let mut s = darts::Scenario::default();
    s.track.kind = kind;
    TrackModel::assemble(&s.track.description().unwrap().unwrap()).unwrap()
}

#[test]
fn envelope_solves_equal_faer_solves_on_every_paper_track() {
    // band width and full rows: rail (w, theta) per node; + a sleeper every 4th node; + the slab
    // (w, theta) per node, without w at the piles (node 0 has a pile)
    let expected = [
        (TrackKind::Ballasted, (4, 2)),
        (TrackKind::ErsRigid, (3, 2)),
        (TrackKind::ErsPiles3m, (7, 3)),
        (TrackKind::ErsPiles6m, (7, 3)),
    ];
    for (kind, structure) in expected {
        let t = track(kind);
        assert_eq!(t.envelope.band_width_and_full_rows(), structure, "{}", kind.name());
        // one factor for every matrix: the static stiffness, then the effective matrices of
        // three step sizes, each refactored on the memory of the last
        let mut envelope = t.factor([0.0, 0.0, 1.0]).unwrap();
        let mut work = vec![0.0; envelope.solve_work_len()];
        let steps = [0.0015, 0.0005, 0.004].map(|dt| Hht::new(dt, -0.1).effective_weights());
        for weights in [[0.0, 0.0, 1.0]].into_iter().chain(steps) {
            envelope.refactor(&t.matrices.combination(weights)).unwrap();
            let fresh = t.factor(weights).unwrap();
            assert!(std::sync::Arc::ptr_eq(envelope.structure(), fresh.structure()));
            let mut reference = SparseCholesky::new(&t.matrices.combination(weights).to_faer()).unwrap();
            // a load all round the ring, and a point load at the ring's seam
            let spread: Vec<f64> = (0..t.ndof).map(|i| ((i * 7919) % 101) as f64 - 50.0).collect();
            let mut seam = vec![0.0; t.ndof];
            seam[t.rail_dofs[0][0]] = 1.0;
            seam[t.rail_dofs[t.nodes() - 1][1]] = -0.3;
            for b in [spread, seam] {
                let (mut x, mut x_ref, mut x_fresh) = (b.clone(), b.clone(), b.clone());
                envelope.solve_in_place(&mut x, &mut work);
                fresh.solve_in_place(&mut x_fresh, &mut work);
                assert_eq!(x, x_fresh, "{}: refactored and new factor", kind.name());
                reference.solve_in_place(&mut x_ref);
                let scale = x_ref.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let worst = x.iter().zip(&x_ref).fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
                eprintln!(
                    "{:<13} weights {weights:?}: envelope vs faer, largest difference {:.1e} of the largest value",
                    kind.name(),
                    worst / scale
                );
                assert!(scale > 0.0 && worst <= 1e-11 * scale, "{}: {worst} vs {scale}", kind.name());
            }
        }
    }
}

#[test]
fn rail_dofs_are_numbered_along_the_ring() {
    for kind in TrackKind::PAPER {
        let t = track(kind);
        // node 1 first, node 0 last
        assert_eq!(t.rail_dofs[1][0], 0, "{}", kind.name());
        for node in 1..t.nodes() - 1 {
            let [w, theta] = t.rail_dofs[node];
            assert_eq!(theta, w + 1);
            assert!(t.rail_dofs[node + 1][0] > theta, "{} node {node}", kind.name());
        }
        assert!(t.rail_dofs[0][1] >= t.ndof - 3, "{}", kind.name());
    }
}

/// The step's mass/damping product on the band (sparse.rs) equals the plain products by columns.
#[test]
fn ring_product_equals_the_column_products_on_every_paper_track() {
    for kind in TrackKind::PAPER {
        let t = track(kind);
        let n = t.ndof;
        let xm: Vec<f64> = (0..n).map(|i| ((i * 31) % 17) as f64 - 8.0).collect();
        let xc: Vec<f64> = (0..n).map(|i| ((i * 7) % 13) as f64 * 0.5 - 3.0).collect();
        let p: Vec<f64> = (0..n).map(|i| (i % 5) as f64).collect();
        let mut x = t.matrices.product_vectors();
        x.interiors_mut().0.copy_from_slice(&xm);
        x.interiors_mut().1.copy_from_slice(&xc);
        let mut y = vec![0.0; n];
        t.matrices.mul_mass_damping(&mut x, 0.25, &p, &mut y);
        let (mut m, mut c) = (vec![0.0; n], vec![0.0; n]);
        t.matrices.mul_one(MatrixKind::Mass, &xm, &mut m);
        t.matrices.mul_one(MatrixKind::Damping, &xc, &mut c);
        let scale = m.iter().chain(&c).fold(0.0f64, |s, v| s.max(v.abs()));
        for i in 0..n {
            let expect = m[i] + c[i] + 0.25 * p[i];
            assert!((y[i] - expect).abs() <= 1e-12 * scale, "{} DOF {i}: {} vs {expect}", kind.name(), y[i]);
        }
    }
}

/// The solve and the step's product give the same bits on every instruction set they run with
/// (linalg/lanes.rs), on every paper track and the transition's segmented track: a result does not
/// depend on the machine.
#[test]
fn every_instruction_set_gives_the_same_bits() {
    use darts::linalg::lanes::Isa;
    let fast = Isa::detect();
    eprintln!("instruction set of this machine: {fast:?}");
    let mut tracks: Vec<TrackModel> = TrackKind::PAPER.into_iter().map(track).collect();
    tracks.push(transition_track());
    for mut t in tracks {
        let n = t.ndof;
        let weights = Hht::new(0.0015, -0.1).effective_weights();
        let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 23) as f64 / 3.0 - 3.5).collect();
        let mut factor = t.factor(weights).unwrap();
        let mut work = vec![0.0; factor.solve_work_len()];
        let (mut x_fast, mut x_portable) = (b.clone(), b.clone());
        factor.set_isa(fast);
        factor.solve_in_place(&mut x_fast, &mut work);
        factor.set_isa(Isa::Portable);
        factor.solve_in_place(&mut x_portable, &mut work);
        assert!(x_fast.iter().zip(&x_portable).all(|(p, q)| p.to_bits() == q.to_bits()), "{n} DOFs: the solve");
        let mut x_into = vec![f64::NAN; n];
        factor.solve_into(&b, &mut x_into, &mut work);
        assert!(x_into.iter().zip(&x_portable).all(|(p, q)| p.to_bits() == q.to_bits()), "{n} DOFs: solve_into");
        let mut x = t.matrices.product_vectors();
        x.interiors_mut().0.copy_from_slice(&b);
        x.interiors_mut().1.iter_mut().zip(&b).for_each(|(c, v)| *c = 0.5 - v);
        let (mut y_fast, mut y_portable) = (vec![0.0; n], vec![0.0; n]);
        t.matrices.set_isa(fast);
        t.matrices.mul_mass_damping(&mut x, 0.3, &b, &mut y_fast);
        t.matrices.set_isa(Isa::Portable);
        t.matrices.mul_mass_damping(&mut x, 0.3, &b, &mut y_portable);
        assert!(y_fast.iter().zip(&y_portable).all(|(p, q)| p.to_bits() == q.to_bits()), "{n} DOFs: the product");
    }
}

/// The default scenario's track with the transition example's segments.
fn transition_track() -> TrackModel {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scenarios/transition.toml"))
        .expect("the transition example is committed");
    let s = darts::Scenario::from_toml_str(&text, concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scenarios")).unwrap();
    TrackModel::assemble(&s.track.description().unwrap().unwrap()).unwrap()
}

/// The step's product repeats by the track's repeating unit: one sleeper bay on the ballasted
/// track (a sleeper placed a rounding off its node would couple to the node's rotation and break
/// it), one rail node on the rigid slab, one pile spacing on the piles; the transition does not
/// repeat.
#[test]
fn the_product_repeats_by_the_tracks_unit() {
    use darts::track::Layer;
    for kind in TrackKind::PAPER {
        let t = track(kind);
        let d = &t.description;
        let sleepers = d.layers.iter().find_map(|l| match l {
            Layer::Masses { spacing_m, .. } => Some(*spacing_m),
            _ => None,
        });
        let unit_m = match (kind, sleepers) {
            (TrackKind::Ballasted, Some(spacing)) => spacing,
            (TrackKind::ErsRigid, None) => d.element_length_m(),
            (TrackKind::ErsPiles3m, None) => 3.0,
            (TrackKind::ErsPiles6m, None) => 6.0,
            other => panic!("{other:?}: not a paper track"),
        };
        let units = (d.ring_length_m / unit_m).round() as usize;
        assert_eq!(t.matrices.product_period(), Some(t.ndof / units), "{kind:?}: {} DOFs, {units} units", t.ndof);
    }
    let t = transition_track();
    assert_eq!(t.matrices.product_period(), Some(t.ndof), "the transition does not repeat");
}
