//! The band substitutions of the envelope factor as four independent chains on SIMD lanes.
//!
//! A band substitution `z_i = b_i - sum_t l[i][t] z_(i-w+t)` is a recurrence: each row waits for
//! the one before it, one fused multiply-add latency a row, while the CPU's units idle. The
//! recurrence is linear, so it can be cut into four consecutive parts run at once, each part a
//! lane of an AVX2 register: every part but the first starts from a zero window (the `w`
//! unknowns before it), and is then corrected by its response to its true window, `z += R t`,
//! once the part before it is final (`R` holds the part's response to each unit window, found
//! when the matrix is factored, and kept while it exceeds [`RESPONSE_CUTOFF`]: it decays as the
//! rows of the inverse do). The corrections are independent multiply-adds, which run at the
//! units' throughput. The back substitution is cut the same way, from the other end.
//!
//! The parts are held side by side (`[k][part]`: row `k` of every part, [`BandChains::lane_of`]),
//! so that a step of the four chains is one register. Every lane runs the operations of the
//! portable code in the same order (fused multiply-adds, [`super::lanes`]): every instruction set
//! gives the same bits.
//!
//! ```
//! use darts::linalg::band_chains::BandChains;
//! use darts::linalg::lanes::Isa;
//! // z_i = b_i - 0.25 z_(i-2) - 0.5 z_(i-1) over 203 rows (width 2): one chain, then four
//! let (w, rows) = (2, 203);
//! let band: Vec<f64> = (0..rows).flat_map(|_| [0.25, 0.5]).collect();
//! let chains = BandChains::new(&band, &band, w, rows).expect("long enough to cut");
//! let b: Vec<f64> = (0..rows).map(|i| (i as f64 * 0.1).sin()).collect();
//! let mut one = vec![0.0; w + rows];
//! one[w..].copy_from_slice(&b);
//! for i in 0..rows {
//!     one[w + i] -= 0.25 * one[i] + 0.5 * one[i + 1];
//! }
//! // the head rows (before the parts) alone, then the parts side by side
//! let head = chains.head();
//! let mut lanes = vec![0.0; chains.lanes_len()];
//! (head..rows).for_each(|i| lanes[chains.lane_of(i)] = b[i]);
//! chains.forward(Isa::detect(), &one[head..head + w], &mut lanes);
//! assert!((head..rows).all(|i| (lanes[chains.lane_of(i)] - one[w + i]).abs() < 1e-14));
//! ```

use super::lanes::Isa;

/// The parts a substitution is cut into: the lanes of an AVX2 register of `f64`.
pub const PARTS: usize = 4;

/// Rows a part must have at least (and `w` at least): below this the cut does not pay.
const MIN_PART_ROWS: usize = 32;

/// Widest band cut into chains. A wider band's parts respond to their windows over most of
/// their rows (the slab on piles: width 7), and the corrections then cost what the chains save
/// (measured: its solve 1.1-1.2 x as long cut as whole).
pub const MAX_WIDTH: usize = 4;

/// A part's response to a unit window is kept where it exceeds this: the terms it drops are
/// below the rounding of the sums they would enter.
pub const RESPONSE_CUTOFF: f64 = 1e-18;

/// A band recurrence of width `w` over `rows` rows, cut into [`PARTS`] parts after `head` rows,
/// for both the forward substitution (band rows: `z_i = b_i - sum_t l[i][t] z_(i-w+t)`) and the
/// back substitution (band by columns: `y_j = z_j - sum_t c[j][t] y_(j+w-t)`).
#[derive(Clone, Debug, PartialEq)]
pub struct BandChains {
    w: usize,
    rows: usize,
    /// Rows before the parts (`rows % PARTS`): the caller's, run alone.
    head: usize,
    /// Rows of each part.
    part_rows: usize,
    /// The parts' rows side by side, in the order a substitution takes them (the back
    /// substitution's from each part's last row), then `w` rows of zeros: `[step][t][part]`.
    forward_rows: Vec<f64>,
    backward_rows: Vec<f64>,
    /// Row `k` of every part from a unit window `t`, `[t][k][part]`; zero for the part whose
    /// window is true (the first forward, the last backward) and past the reach.
    forward_response: Vec<f64>,
    backward_response: Vec<f64>,
    /// The rows a response is kept on: forward `0..reach`, backward the last `reach` of a part.
    forward_reach: usize,
    backward_reach: usize,
}

impl BandChains {
    /// The chains of the forward rows `band` and the back substitution's `band_by_columns` (each
    /// `w` per row over `rows` rows); `None` when the band is too wide or too short to cut.
    pub fn new(band: &[f64], band_by_columns: &[f64], w: usize, rows: usize) -> Option<Self> {
        if w == 0 || w > MAX_WIDTH || rows < PARTS * MIN_PART_ROWS.max(w) {
            return None;
        }
        let part_rows = rows / PARTS;
        let steps = (part_rows + w) * w * PARTS;
        let responses = w * part_rows * PARTS;
        let mut chains = Self {
            w,
            rows,
            head: rows % PARTS,
            part_rows,
            forward_rows: vec![0.0; steps],
            backward_rows: vec![0.0; steps],
            forward_response: vec![0.0; responses],
            backward_response: vec![0.0; responses],
            forward_reach: 0,
            backward_reach: 0,
        };
        chains.refill(band, band_by_columns);
        Some(chains)
    }

    /// The same for new values of the band (a refactored matrix), on this memory.
    pub fn refill(&mut self, band: &[f64], band_by_columns: &[f64]) {
        let (w, l, head) = (self.w, self.part_rows, self.head);
        assert!(band.len() == self.rows * w && band_by_columns.len() == self.rows * w, "a band of other rows");
        for p in 0..PARTS {
            let first = head + p * l;
            for m in 0..l {
                for t in 0..w {
                    self.forward_rows[(m * w + t) * PARTS + p] = band[(first + m) * w + t];
                    self.backward_rows[(m * w + t) * PARTS + p] = band_by_columns[(first + l - 1 - m) * w + t];
                }
            }
        }
        let (mut window, mut out) = (vec![0.0; w], vec![0.0; l]);
        let (mut forward_reach, mut backward_reach) = (0, 0);
        for p in 0..PARTS {
            let forward = &band[(head + p * l) * w..][..l * w];
            let backward = &band_by_columns[(head + p * l) * w..][..l * w];
            for t in 0..w {
                for (response, rows, is_backward, exact) in [
                    (&mut self.forward_response, forward, false, p == 0),
                    (&mut self.backward_response, backward, true, p == PARTS - 1),
                ] {
                    unit_response(rows, &mut window, t, &mut out, is_backward);
                    for (k, &x) in out.iter().enumerate() {
                        let kept = !exact && x.abs() > RESPONSE_CUTOFF;
                        response[(t * l + k) * PARTS + p] = if kept { x } else { 0.0 };
                        if kept && is_backward {
                            backward_reach = backward_reach.max(l - k);
                        } else if kept {
                            forward_reach = forward_reach.max(k + 1);
                        }
                    }
                }
            }
        }
        (self.forward_reach, self.backward_reach) = (forward_reach, backward_reach);
    }

    /// The rows before the parts, which the caller runs alone (the forward substitution's first,
    /// the back substitution's last).
    pub fn head(&self) -> usize {
        self.head
    }

    /// Length of the parts side by side.
    pub fn lanes_len(&self) -> usize {
        PARTS * self.part_rows
    }

    /// Where band row `i` (at least [`Self::head`]) is in the parts side by side.
    #[inline]
    pub fn lane_of(&self, i: usize) -> usize {
        let r = i - self.head;
        (r % self.part_rows) * PARTS + r / self.part_rows
    }

    /// The forward substitution of the parts in place (`lanes`: [`Self::lanes_len`] values, each
    /// row at [`Self::lane_of`]), the first part's window being `window` (the `w` rows before
    /// it, the oldest first).
    pub fn forward(&self, isa: Isa, window: &[f64], lanes: &mut [f64]) {
        assert!(window.len() == self.w && lanes.len() == self.lanes_len(), "a window or parts of other rows");
        match isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `Isa::Avx2Fma` is only made by `Isa::detect` on a CPU with AVX2 and FMA.
            Isa::Avx2Fma => unsafe { self.forward_avx2_fma(window, lanes) },
            _ => self.forward_width::<false>(window, lanes),
        }
    }

    /// The back substitution of the parts in place, by columns, the unknowns after the band
    /// rows taken as zero (the head rows and the full rows are the caller's).
    pub fn backward(&self, isa: Isa, lanes: &mut [f64]) {
        assert!(lanes.len() == self.lanes_len(), "parts of other rows");
        match isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `Isa::Avx2Fma` is only made by `Isa::detect` on a CPU with AVX2 and FMA.
            Isa::Avx2Fma => unsafe { self.backward_avx2_fma(lanes) },
            _ => self.backward_width::<false>(lanes),
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn forward_avx2_fma(&self, window: &[f64], lanes: &mut [f64]) {
        self.forward_width::<true>(window, lanes)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn backward_avx2_fma(&self, lanes: &mut [f64]) {
        self.backward_width::<true>(lanes)
    }

    #[inline(always)]
    fn forward_width<const AVX2: bool>(&self, window: &[f64], lanes: &mut [f64]) {
        match self.w {
            1 => self.forward_with::<1, AVX2>(window, lanes),
            2 => self.forward_with::<2, AVX2>(window, lanes),
            3 => self.forward_with::<3, AVX2>(window, lanes),
            _ => self.forward_with::<4, AVX2>(window, lanes),
        }
    }

    #[inline(always)]
    fn backward_width<const AVX2: bool>(&self, lanes: &mut [f64]) {
        match self.w {
            1 => self.backward_with::<1, AVX2>(lanes),
            2 => self.backward_with::<2, AVX2>(lanes),
            3 => self.backward_with::<3, AVX2>(lanes),
            _ => self.backward_with::<4, AVX2>(lanes),
        }
    }

    /// The parts side by side (the first from its true window, the others from zero), the
    /// windows of the parts in turn (the last `W` rows of the part before, corrected), then
    /// every part corrected at once.
    #[inline(always)]
    fn forward_with<const W: usize, const AVX2: bool>(&self, window: &[f64], lanes: &mut [f64]) {
        let l = self.part_rows;
        let first_window: [f64; W] = std::array::from_fn(|t| window[t]);
        run_lanes::<W, AVX2, false>(&self.forward_rows, lanes, first_window);
        let mut windows = [[0.0; PARTS]; W];
        for p in 1..PARTS {
            for t in 0..W {
                windows[t][p] = corrected(lanes, &self.forward_response, &windows, l - W + t, p - 1);
            }
        }
        correct::<W, AVX2>(lanes, &self.forward_response, &windows, 0..self.forward_reach);
    }

    /// The parts side by side from zero windows (the last part's is true: nothing after the
    /// band), the windows in turn from the last part (the first `W` rows of the part after,
    /// corrected, the farthest first), then every part corrected at once.
    #[inline(always)]
    fn backward_with<const W: usize, const AVX2: bool>(&self, lanes: &mut [f64]) {
        let l = self.part_rows;
        run_lanes::<W, AVX2, true>(&self.backward_rows, lanes, [0.0; W]);
        let mut windows = [[0.0; PARTS]; W];
        for p in (0..PARTS - 1).rev() {
            for t in 0..W {
                windows[t][p] = corrected(lanes, &self.backward_response, &windows, W - 1 - t, p + 1);
            }
        }
        correct::<W, AVX2>(lanes, &self.backward_response, &windows, l - self.backward_reach..l);
    }
}

/// The recurrence over `rows` (`w` each; `backward`: from the last) from zero values and the
/// unit window `t`, into `out` (one value a row).
fn unit_response(rows: &[f64], window: &mut [f64], t: usize, out: &mut [f64], backward: bool) {
    let (w, l) = (window.len(), out.len());
    window.iter_mut().enumerate().for_each(|(s, x)| *x = if s == t { 1.0 } else { 0.0 });
    for step in 0..l {
        let k = if backward { l - 1 - step } else { step };
        let row = &rows[k * w..][..w];
        let acc = row.iter().zip(window.iter()).fold(0.0, |acc: f64, (r, x)| (-r).mul_add(*x, acc));
        out[k] = acc;
        window.rotate_left(1);
        window[w - 1] = acc;
    }
}

/// Row `k` of part `p` corrected by its window, the terms in the order of `t` (as [`correct`]
/// takes them).
#[inline(always)]
fn corrected<const W: usize>(lanes: &[f64], response: &[f64], windows: &[[f64; PARTS]; W], k: usize, p: usize) -> f64 {
    let l = lanes.len() / PARTS;
    let mut x = lanes[k * PARTS + p];
    for (t, window) in windows.iter().enumerate() {
        x = window[p].mul_add(response[(t * l + k) * PARTS + p], x);
    }
    x
}

/// Every part's rows `rows` corrected by its window: `lanes[k][part] += sum_t windows[t][part]
/// response[t][k][part]`, the terms in the order of `t`.
#[inline(always)]
fn correct<const W: usize, const AVX2: bool>(
    lanes: &mut [f64],
    response: &[f64],
    windows: &[[f64; PARTS]; W],
    rows: std::ops::Range<usize>,
) {
    let l = lanes.len() / PARTS;
    assert!(response.len() == W * l * PARTS && rows.end <= l, "the responses are of these parts");
    #[cfg(target_arch = "x86_64")]
    if AVX2 {
        // SAFETY: `AVX2` is set only by the callers compiled for AVX2 and FMA, which run on a CPU
        // with them (`Isa::Avx2Fma`).
        unsafe { correct_avx2_fma::<W>(lanes, response, windows, rows) };
        return;
    }
    for k in rows {
        let lane = &mut lanes[k * PARTS..][..PARTS];
        for (t, window) in windows.iter().enumerate() {
            let r = &response[(t * l + k) * PARTS..][..PARTS];
            for p in 0..PARTS {
                lane[p] = window[p].mul_add(r[p], lane[p]);
            }
        }
    }
}

/// [`correct`] in AVX2 registers, operation for operation.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
fn correct_avx2_fma<const W: usize>(
    lanes: &mut [f64],
    response: &[f64],
    windows: &[[f64; PARTS]; W],
    rows: std::ops::Range<usize>,
) {
    use std::arch::x86_64::*;
    let l = lanes.len() / PARTS;
    let load = |x: &[f64]| {
        let x = &x[..PARTS];
        // SAFETY: `x` holds `PARTS` = 4 values; unaligned loads are allowed.
        unsafe { _mm256_loadu_pd(x.as_ptr()) }
    };
    let w: [__m256d; W] = std::array::from_fn(|t| load(&windows[t]));
    let columns: [&[f64]; W] = std::array::from_fn(|t| &response[t * l * PARTS..][..l * PARTS]);
    for k in rows {
        let lane = &mut lanes[k * PARTS..][..PARTS];
        let mut acc = load(lane);
        for t in 0..W {
            acc = _mm256_fmadd_pd(w[t], load(&columns[t][k * PARTS..]), acc);
        }
        // SAFETY: `lane` holds `PARTS` = 4 values; unaligned stores are allowed.
        unsafe { _mm256_storeu_pd(lane.as_mut_ptr(), acc) };
    }
}

/// The parts' recurrences side by side on `z` (`[k][part]`), step `m` at row `m` (`BACKWARD`:
/// `l - 1 - m`), from windows of zero but the first part's `first_window` (the oldest first).
/// `rows` holds each step's row, `[m][t][part]` in step order, then `W` rows of zeros.
///
/// Right-looking: a step's result is multiplied into the pending sums of the `W` steps after it
/// at once, so only one fused multiply-add a step is on the recurrence's path (a row summed
/// left-looking puts all `W` of it there). Each sum still takes its terms oldest first, in the
/// order of the left-looking loop.
#[inline(always)]
fn run_lanes<const W: usize, const AVX2: bool, const BACKWARD: bool>(
    rows: &[f64],
    z: &mut [f64],
    first_window: [f64; W],
) {
    let l = z.len() / PARTS;
    assert_eq!(rows.len(), (l + W) * W * PARTS, "the rows are of these parts");
    #[cfg(target_arch = "x86_64")]
    if AVX2 {
        // SAFETY: `AVX2` is set only by the callers compiled for AVX2 and FMA, which run on a CPU
        // with them (`Isa::Avx2Fma`).
        unsafe { run_lanes_avx2_fma::<W, BACKWARD>(rows, z, first_window) };
        return;
    }
    let row = |m: usize| if BACKWARD { l - 1 - m } else { m };
    let get = |z: &[f64], m: usize| -> [f64; PARTS] { std::array::from_fn(|p| z[row(m) * PARTS + p]) };
    let update = |sum: &mut [f64; PARTS], c: &[f64], x: &[f64; PARTS]| {
        (0..PARTS).for_each(|p| sum[p] = (-c[p]).mul_add(x[p], sum[p]));
    };
    let mut pending: [[f64; PARTS]; W] = std::array::from_fn(|s| get(z, s));
    let first = &rows[..W * W * PARTS];
    for (j, &x) in first_window.iter().enumerate() {
        let x = [x, 0.0, 0.0, 0.0];
        for (s, sum) in pending.iter_mut().enumerate().take(j + 1) {
            update(sum, &first[(s * W + j - s) * PARTS..][..PARTS], &x);
        }
    }
    for m in 0..l {
        let x = pending[0];
        z[row(m) * PARTS..][..PARTS].copy_from_slice(&x);
        let entering = if m + W < l { get(z, m + W) } else { [0.0; PARTS] };
        pending = std::array::from_fn(|s| if s + 1 < W { pending[s + 1] } else { entering });
        // the rows of steps m + 1 ..= m + W
        let next = &rows[(m + 1) * W * PARTS..][..W * W * PARTS];
        for (s, sum) in pending.iter_mut().enumerate() {
            update(sum, &next[(s * W + W - 1 - s) * PARTS..][..PARTS], &x);
        }
    }
}

/// [`run_lanes`] in AVX2 registers, operation for operation.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
fn run_lanes_avx2_fma<const W: usize, const BACKWARD: bool>(rows: &[f64], z: &mut [f64], first_window: [f64; W]) {
    use std::arch::x86_64::*;
    let l = z.len() / PARTS;
    let row = |m: usize| if BACKWARD { l - 1 - m } else { m };
    let load = |c: &[f64], at: usize| {
        let c = &c[at * PARTS..][..PARTS];
        // SAFETY: `c` holds `PARTS` = 4 values; unaligned loads are allowed.
        unsafe { _mm256_loadu_pd(c.as_ptr()) }
    };
    // -(c x) + sum, rounded once: the portable `(-c).mul_add(x, sum)`
    let mut pending: [__m256d; W] = std::array::from_fn(|s| load(z, row(s)));
    let first = &rows[..W * W * PARTS];
    for (j, &x) in first_window.iter().enumerate() {
        let x = _mm256_set_pd(0.0, 0.0, 0.0, x);
        for (s, sum) in pending.iter_mut().enumerate().take(j + 1) {
            *sum = _mm256_fnmadd_pd(load(first, s * W + j - s), x, *sum);
        }
    }
    for m in 0..l {
        let x = pending[0];
        let out = &mut z[row(m) * PARTS..][..PARTS];
        // SAFETY: `out` holds `PARTS` = 4 values; unaligned stores are allowed.
        unsafe { _mm256_storeu_pd(out.as_mut_ptr(), x) };
        let entering = if m + W < l { load(z, row(m + W)) } else { _mm256_setzero_pd() };
        pending = std::array::from_fn(|s| if s + 1 < W { pending[s + 1] } else { entering });
        let next = &rows[(m + 1) * W * PARTS..][..W * W * PARTS];
        for (s, sum) in pending.iter_mut().enumerate() {
            *sum = _mm256_fnmadd_pd(load(next, s * W + W - 1 - s), x, *sum);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A band of width `w` whose recurrences decay (as a factor's do): `sum_t |l[i][t]| < 1`.
    fn band(w: usize, rows: usize, seed: usize) -> Vec<f64> {
        (0..rows * w).map(|k| (((k * 7919 + seed) % 101) as f64 / 101.0 - 0.3) / (w as f64 + 0.5)).collect()
    }

    /// Every width, with and without head rows: both substitutions cut into chains equal the
    /// single recurrence (to rounding), and every instruction set gives the same bits.
    #[test]
    fn the_chains_are_the_recurrence() {
        for w in 1..=MAX_WIDTH {
            for rows in [PARTS * MIN_PART_ROWS.max(w), 401, 1002, 1003] {
                let (forward, by_columns) = (band(w, rows, 1), band(w, rows, 2));
                let chains = BandChains::new(&forward, &by_columns, w, rows).expect("long enough");
                let b: Vec<f64> = (0..rows).map(|i| ((i * 31) % 17) as f64 - 8.0).collect();
                // the single recurrences, the rows after the band zero
                let mut one = vec![0.0; 2 * w + rows];
                one[w..w + rows].copy_from_slice(&b);
                for i in 0..rows {
                    for t in 0..w {
                        one[w + i] = (-forward[i * w + t]).mul_add(one[i + t], one[w + i]);
                    }
                }
                let mut back = one.clone();
                for j in (0..rows).rev() {
                    for t in 0..w {
                        back[w + j] = (-by_columns[j * w + t]).mul_add(back[2 * w + j - t], back[w + j]);
                    }
                }
                let head = chains.head();
                let mut results = Vec::new();
                for isa in [Isa::Portable, Isa::detect()] {
                    let mut lanes = vec![0.0; chains.lanes_len()];
                    (head..rows).for_each(|i| lanes[chains.lane_of(i)] = b[i]);
                    chains.forward(isa, &one[head..head + w], &mut lanes);
                    let scale = one.iter().fold(1.0f64, |m, x| m.max(x.abs()));
                    for i in head..rows {
                        let e = (lanes[chains.lane_of(i)] - one[w + i]).abs();
                        assert!(e < 1e-13 * scale, "w {w}, {rows} rows, forward row {i}: off by {e}");
                    }
                    (head..rows).for_each(|i| lanes[chains.lane_of(i)] = one[w + i]);
                    chains.backward(isa, &mut lanes);
                    let scale = back.iter().fold(1.0f64, |m, x| m.max(x.abs()));
                    for j in head..rows {
                        let e = (lanes[chains.lane_of(j)] - back[w + j]).abs();
                        assert!(e < 1e-13 * scale, "w {w}, {rows} rows, backward row {j}: off by {e}");
                    }
                    results.push(lanes);
                }
                assert!(results[0].iter().zip(&results[1]).all(|(a, b)| a.to_bits() == b.to_bits()), "w {w}");
            }
        }
    }

    #[test]
    fn a_band_too_short_or_too_wide_is_not_cut() {
        let rows = PARTS * MIN_PART_ROWS - 1;
        assert!(BandChains::new(&band(2, rows, 0), &band(2, rows, 0), 2, rows).is_none());
        let w = MAX_WIDTH + 1;
        assert!(BandChains::new(&band(w, 1000, 0), &band(w, 1000, 0), w, 1000).is_none());
    }
}
