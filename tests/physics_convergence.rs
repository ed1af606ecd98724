//! Check 6: Convergence of the defaults (dt 1.5 ms, refined to 30 steps per shortest wavelength,
//! HHT alpha -0.1): a step four times smaller than the one used changes the maximum contact force
//! (all wheels, t = 1.8 .. 2.4 s) by less than 1 %, and on a smooth rail at 90 m/s every contact
//! force stays within 1 % of its static value.
#![allow(clippy::field_reassign_with_default)]

mod common;

use common::*;
use darts::track::TrackKind;
use darts::Scenario;

/// Maximum contact force over all wheels in t = 1.8 .. 2.4 s, and the share of wheel-steps out
/// of contact there.
fn max_force(s: &Scenario) -> (f64, f64) {
    let mut sim = sim(s);
    let (mut max, mut lost, mut all) = (f64::MIN, 0usize, 0usize);
    run(&mut sim, s.steps(), |sim| {
        if sim.time_s() >= 1.8 - 1e-9 {
            for w in &sim.output().wheels {
                max = max.max(w.contact_force_n);
                lost += usize::from(!w.in_contact);
                all += 1;
            }
        }
    });
    (max, lost as f64 / all as f64)
}

/// Runs `s` with its defaults and with a step four times smaller than the one it used; returns
/// (max force, out-of-contact share) for both.
fn coarse_and_fine(s: &Scenario) -> ((f64, f64), (f64, f64)) {
    assert_eq!(s.solver.time_step_s, 0.0015);
    assert_eq!(s.run.duration_s, 2.4);
    let mut fine = s.clone();
    fine.solver.time_step_s = s.effective_time_step_s() / 4.0;
    assert!((fine.effective_time_step_s() - fine.solver.time_step_s).abs() < 1e-15);
    (max_force(s), max_force(&fine))
}

fn check_time_step_convergence(name: &str, s: &Scenario) {
    let ((f1, lost1), (f4, lost4)) = coarse_and_fine(s);
    let e = rel(f1, f4);
    eprintln!(
        "{name}: max contact force {:.2} kN at dt, {:.2} kN at dt/4 (change {:.3} %); out of contact {:.1} % / {:.1} % \
         of wheel-steps",
        f1 / 1e3,
        f4 / 1e3,
        100.0 * e,
        100.0 * lost1,
        100.0 * lost4
    );
    assert!(e < 0.01, "{name}: max contact force {f1} N at dt, {f4} N at dt/4");
}

/// The headline case: Thalys on the rigid ERS at 90 m/s, L 12.5 m, A 3 mm. (Much smaller steps
/// on the default mesh start to resolve the wheels crossing the 0.15 m elements, a 600 Hz ripple
/// of the mesh that HHT damps at the default step: dt/16 gives +0.5 %. On 4000 elements dt, dt/4
/// and dt/16 agree within 0.02 % with the default run.)
#[test]
fn headline_case_converges_in_the_time_step() {
    check_time_step_convergence("headline (L 12.5 m, A 3 mm, 90 m/s)", &Scenario::default());
}

/// The short wave at 90 m/s, L 3 m, A 1.5 mm, with the linear contact law (the paper's likely
/// reading): the default step is refined to 0.75 ms (at least 30 steps per wavelength); the paper's 1.5 ms
/// would be 1.6 % off here (182.2 against 179.2 kN).
#[test]
fn short_wave_case_converges_in_the_time_step() {
    let mut s = Scenario::default();
    s.irregularity = cosine(1.5e-3, 3.0);
    s.contact.law = darts::contact::ContactLawKind::Linear;
    assert!((s.effective_time_step_s() - 0.00075).abs() < 1e-15);
    check_time_step_convergence("short wave, linear law (L 3 m, A 1.5 mm, 90 m/s)", &s);
}

/// The short wave at 60 m/s keeps the paper's 1.5 ms (33 steps per wavelength), on the rigid ERS and
/// on the 6 m piles (the largest error of the four tracks and two laws there: 0.77 %, Hertz).
#[test]
fn short_wave_at_60_m_s_converges_at_the_papers_step() {
    for (kind, law) in [
        (TrackKind::ErsRigid, darts::contact::ContactLawKind::Linear),
        (TrackKind::ErsPiles6m, darts::contact::ContactLawKind::Hertz),
    ] {
        let mut s = Scenario::default();
        s.track.kind = kind;
        s.contact.law = law;
        s.run.speed_m_s = 60.0;
        s.irregularity = cosine(1.5e-3, 3.0);
        assert!((s.effective_time_step_s() - 0.0015).abs() < 1e-15);
        check_time_step_convergence(&format!("short wave at 60 m/s, {} law, {}", law.name(), kind.name()), &s);
    }
}

/// The same short wave with the Hertz law: the wheels hop (out of contact about 60 % of the
/// wheel-steps), so the maximum is an impact peak that no practical step resolves: a relative
/// change of 1e-9 in the amplitude moves it by 2 %, and it keeps rising as the step shrinks
/// (dt/4 of the 0.75 ms used: +7.6 %; dt/128 of 1.5 ms: +25 %). What does converge is the share
/// of time out of contact, and the impacts stay in the same range.
#[test]
fn short_wave_hertz_case_hops_alike_at_every_step() {
    let mut s = Scenario::default();
    s.irregularity = cosine(1.5e-3, 3.0);
    let ((f1, lost1), (f4, lost4)) = coarse_and_fine(&s);
    eprintln!(
        "short wave, Hertz: max {:.1} / {:.1} kN, out of contact {:.1} % / {:.1} % of wheel-steps",
        f1 / 1e3,
        f4 / 1e3,
        100.0 * lost1,
        100.0 * lost4
    );
    assert!(lost1 > 0.4 && lost4 > 0.4, "the wheels hop");
    assert!((lost1 - lost4).abs() < 0.02, "out of contact {lost1} at dt, {lost4} at dt/4");
    assert!(f1 > 5.0 * 83_350.0 && f4 > 5.0 * 83_350.0 && rel(f1, f4) < 0.15, "{f1} vs {f4}");
}

/// A perfectly smooth rail at 90 m/s on the rigid ERS: after the start (0.3 s) every contact
/// force stays within 1 % of its static value to the end of a 6 s run (the ring is passed
/// 3.6 times, the seam 3 times).
#[test]
fn smooth_rail_keeps_static_contact_forces() {
    let mut s = smooth(TrackKind::ErsRigid);
    s.run.duration_s = 6.0;
    let mut sim = sim(&s);
    let f0 = sim.static_contact_forces().to_vec();
    let (mut worst, mut worst_late) = (0.0f64, 0.0f64);
    run(&mut sim, s.steps(), |sim| {
        if sim.time_s() >= 0.3 - 1e-9 {
            for (w, f) in sim.output().wheels.iter().zip(&f0) {
                let e = rel(w.contact_force_n, *f);
                worst = worst.max(e);
                if sim.time_s() >= 3.0 {
                    worst_late = worst_late.max(e);
                }
            }
        }
    });
    assert!((sim.time_s() - 6.0).abs() < 1e-9);
    eprintln!(
        "smooth rail, 90 m/s, 6 s: largest contact force deviation from static {:.3} % after 0.3 s, {:.3} % after 3 s",
        100.0 * worst,
        100.0 * worst_late
    );
    assert!(worst < 0.01, "a contact force strays {worst} from static");
}
