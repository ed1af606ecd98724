//! External irregularity inputs (FMU and C API): an extra depth under each wheel, and a depth
//! measured at the leading wheel that every following wheel meets again at the same track
//! position.

/// Records the leading wheel's input depth along the travelled position on a uniform grid, so
/// that a wheel `s` metres behind reads what the leading wheel met at `x - s`. Fixed memory:
/// the grid covers the train's length (plus a margin) and older samples are overwritten.
#[derive(Clone, Debug)]
pub struct LeadingProfile {
    spacing_m: f64,
    /// Grid index stored in each slot (`i64::MIN`: empty), and its depth.
    index: Vec<i64>,
    depth: Vec<f64>,
    /// Last recorded point: position and depth.
    last: Option<(f64, f64)>,
    /// What the last [`record`](Self::record) overwrote, for [`undo_record`](Self::undo_record):
    /// `(slot, index, depth)` before it, and `last` before it (capacity: every slot, so that
    /// recording never allocates).
    undo: Vec<(usize, i64, f64)>,
    undo_last: Option<(f64, f64)>,
}

impl LeadingProfile {
    /// Grid spacing of the recorded profile (m).
    pub const SPACING_M: f64 = 0.01;

    /// A recorder for a train whose last wheel is `train_length_m` behind the first.
    pub fn new(train_length_m: f64) -> Self {
        let slots = ((train_length_m + 1.0) / Self::SPACING_M).ceil() as usize + 2;
        Self {
            spacing_m: Self::SPACING_M,
            index: vec![i64::MIN; slots],
            depth: vec![0.0; slots],
            last: None,
            undo: Vec::with_capacity(slots),
            undo_last: None,
        }
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        self.index.iter_mut().for_each(|i| *i = i64::MIN);
        self.last = None;
        self.undo.clear();
        self.undo_last = None;
    }

    /// The leading wheel is at `x` with input depth `r`: records the grid points passed since
    /// the last call, interpolating linearly between the two calls.
    pub fn record(&mut self, x: f64, r: f64) {
        let n = self.index.len() as i64;
        let (x0, r0) = self.last.unwrap_or((x, r));
        // (f64 to i64 saturates; the additions must too)
        let g_start = if self.last.is_some() {
            ((x0 / self.spacing_m).floor() as i64).saturating_add(1)
        } else {
            (x / self.spacing_m).ceil() as i64
        };
        let g_end = (x / self.spacing_m).floor() as i64;
        self.undo.clear();
        self.undo_last = self.last;
        // only the last `n` grid points can be kept
        for g in g_start.max(g_end.saturating_sub(n - 1))..=g_end {
            let xg = g as f64 * self.spacing_m;
            let t = if x > x0 { ((xg - x0) / (x - x0)).clamp(0.0, 1.0) } else { 1.0 };
            let slot = g.rem_euclid(n) as usize;
            self.undo.push((slot, self.index[slot], self.depth[slot]));
            self.index[slot] = g;
            self.depth[slot] = r0 + t * (r - r0);
        }
        if self.last.is_none_or(|(xl, _)| x >= xl) {
            self.last = Some((x, r));
        }
    }

    /// Takes the last [`record`](Self::record) back (a time step that failed); once only.
    pub fn undo_record(&mut self) {
        for &(slot, index, depth) in self.undo.iter().rev() {
            (self.index[slot], self.depth[slot]) = (index, depth);
        }
        self.undo.clear();
        self.last = self.undo_last;
    }

    /// Depth recorded at travelled position `x` (0 where the leading wheel has not been).
    pub fn depth_at(&self, x: f64) -> f64 {
        let n = self.index.len() as i64;
        let s = x / self.spacing_m;
        let g0 = s.floor() as i64;
        let value = |g: i64| {
            let slot = g.rem_euclid(n) as usize;
            (self.index[slot] == g).then_some(self.depth[slot])
        };
        match (value(g0), value(g0 + 1)) {
            (Some(a), Some(b)) => a + (s - g0 as f64) * (b - a),
            (Some(a), None) if (s - g0 as f64) < 1e-9 => a,
            (None, Some(b)) if (g0 as f64 + 1.0 - s) < 1e-9 => b,
            _ => match self.last {
                Some((xl, rl)) if (x - xl).abs() < 1e-12 => rl,
                _ => 0.0,
            },
        }
    }

    /// The recorded samples, for saving a state: `(grid index, depth)` of the filled slots.
    pub fn samples(&self) -> impl Iterator<Item = (i64, f64)> + '_ {
        self.index.iter().zip(&self.depth).filter(|(i, _)| **i != i64::MIN).map(|(&i, &d)| (i, d))
    }

    /// The last recorded point.
    pub fn last(&self) -> Option<(f64, f64)> {
        self.last
    }

    /// Restores from [`LeadingProfile::samples`] and [`LeadingProfile::last`].
    pub fn restore(&mut self, samples: &[(i64, f64)], last: Option<(f64, f64)>) {
        self.clear();
        let n = self.index.len() as i64;
        for &(g, d) in samples {
            let slot = g.rem_euclid(n) as usize;
            self.index[slot] = g;
            self.depth[slot] = d;
        }
        self.last = last;
    }
}

impl PartialEq for LeadingProfile {
    /// The recorded profile (not what an undo would restore).
    fn eq(&self, other: &Self) -> bool {
        (self.spacing_m, &self.index, &self.depth, self.last)
            == (other.spacing_m, &other.index, &other.depth, other.last)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_following_wheel_reads_what_the_leader_met() {
        let profile = |x: f64| 1e-3 * (x * 0.7).sin();
        let mut p = LeadingProfile::new(100.0);
        let mut x = 120.0;
        p.record(x, profile(x));
        while x < 260.0 {
            x += 0.135;
            p.record(x, profile(x));
        }
        // a wheel 99.7 m behind, and one 3 m behind, between grid points: the error is that of
        // linear interpolation between the steps, h^2/8 max|r''|, plus the grid's
        let bound = 0.135f64.powi(2) / 8.0 * 1e-3 * 0.49 + 1e-9;
        for s in [3.0, 42.123, 99.7] {
            let xs = x - s;
            assert!((p.depth_at(xs) - profile(xs)).abs() < bound, "s = {s}");
        }
        // behind the start, or further back than the grid keeps: nothing recorded
        assert_eq!(p.depth_at(119.0), 0.0);
        assert_eq!(p.depth_at(x - 150.0), 0.0);
        // the leading wheel itself reads its own last input
        assert_eq!(p.depth_at(x), profile(x));
        // saving and restoring gives the same profile
        let samples: Vec<_> = p.samples().collect();
        let mut q = LeadingProfile::new(100.0);
        q.restore(&samples, p.last());
        assert_eq!(p, q);
    }

    #[test]
    fn a_record_can_be_taken_back() {
        let mut p = LeadingProfile::new(5.0);
        p.record(1.0, 0.0);
        p.record(3.0, 1.0);
        let before = p.clone();
        // a step over more than the whole grid overwrites every slot
        p.record(20.0, 5.0);
        assert_ne!(p, before);
        p.undo_record();
        assert_eq!(p, before);
        p.record(3.5, 2.0);
        assert!((p.depth_at(3.25) - 1.5).abs() < 1e-12, "recording goes on from the restored point");
    }

    #[test]
    fn standing_still_keeps_the_profile() {
        let mut p = LeadingProfile::new(10.0);
        p.record(0.0, 0.0);
        p.record(5.0, 1.0);
        for _ in 0..100_000 {
            p.record(5.0, 2.0);
        }
        assert!((p.depth_at(2.5) - 0.5).abs() < 1e-12);
    }
}
