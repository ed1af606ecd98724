//! The vertical ride-comfort indices at one car-body point, and a monitor for a whole train
//! (docs/model.md#ride-comfort).

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use super::weighting::{check_time_step, DigitalWeighting, Weighting};
use crate::bytes::{ByteReader, ByteWriter};
use crate::error::{Error, Result};
use crate::limits::COMFORT_STORED_SAMPLES_MAX;

/// The band of Sperling's index (Hz): the spectral lines from 0.5 to 30 Hz count.
pub const SPERLING_BAND_MIN_HZ: f64 = 0.5;
pub const SPERLING_BAND_MAX_HZ: f64 = 30.0;

/// The length of the sliding window of EN 12299's continuous comfort `Cc` (s).
pub const CONTINUOUS_COMFORT_WINDOW_S: f64 = 5.0;

/// The sliding window of `Cc` is held as at most this many block sums: at time steps down to
/// `5 s / 8192` (0.61 ms) a block is one sample and the window slides every sample.
const CONTINUOUS_COMFORT_BLOCKS_MAX: usize = 8192;

/// Sperling's vertical weighting `B(f)` (Gangadharan's equations (7)–(8), as in the Wz codes
/// cited in docs/model.md#ride-comfort): `0.588 √((1.911 f² + (0.25 f²)²) / ((1 − 0.277 f²)² +
/// (1.563 f − 0.0368 f³)²))`, `f` in Hz.
pub fn sperling_b_vertical(frequency_hz: f64) -> f64 {
    let f2 = frequency_hz * frequency_hz;
    let numerator = 1.911 * f2 + (0.25 * f2).powi(2);
    let denominator = (1.0 - 0.277 * f2).powi(2) + (1.563 * frequency_hz - 0.0368 * f2 * frequency_hz).powi(2);
    0.588 * (numerator / denominator).sqrt()
}

/// Sperling's ride index of one spectral line: `Wz_i = (a_i³ B(f_i)³)^(1/10)` with the amplitude
/// `a_i` in cm/s² (the classical formula's unit); here `amplitude_m_s2` in m/s².
pub fn sperling_wz_line(amplitude_m_s2: f64, frequency_hz: f64) -> f64 {
    (100.0 * amplitude_m_s2.abs() * sperling_b_vertical(frequency_hz)).powf(0.3)
}

/// Sperling's vertical ride index `Wz` of a signal (m/s², uniform `time_step_s`): the amplitude
/// of each spectral line of its discrete Fourier transform over the whole signal in
/// [`SPERLING_BAND_MIN_HZ`, `SPERLING_BAND_MAX_HZ`], `Wz = (Σ Wz_i^10)^(1/10)`. A direct DFT of
/// the band's lines only: `O(N × lines)`, cheap for windows of some thousand samples.
pub fn sperling_wz(accelerations_m_s2: &[f64], time_step_s: f64) -> Result<f64> {
    if accelerations_m_s2.is_empty() {
        return Err(Error::invalid("accelerations_m_s2", "Sperling's Wz needs at least one sample"));
    }
    if !(time_step_s.is_finite() && time_step_s > 0.0) {
        return Err(Error::invalid("solver.time_step_s", format!("must be finite and > 0, got {time_step_s}")));
    }
    let n = accelerations_m_s2.len();
    let duration_s = n as f64 * time_step_s;
    let first = (SPERLING_BAND_MIN_HZ * duration_s).ceil().max(1.0) as usize;
    let last = ((SPERLING_BAND_MAX_HZ * duration_s).floor() as usize).min(n / 2);
    let sum: f64 = (first..=last)
        .map(|k| {
            let amplitude = line_amplitude(accelerations_m_s2, k);
            sperling_wz_line(amplitude, k as f64 / duration_s).powi(10)
        })
        .sum();
    Ok(sum.powf(0.1))
}

/// The amplitude of line `k` (0 < k <= N/2) of the DFT: `2 |X_k| / N`, `|X_k| / N` at N/2.
fn line_amplitude(samples: &[f64], k: usize) -> f64 {
    let n = samples.len();
    let rotation = Complex::from_polar(1.0, -2.0 * std::f64::consts::PI * k as f64 / n as f64);
    let mut phasor = Complex::new(1.0, 0.0);
    let mut sum = Complex::new(0.0, 0.0);
    for &x in samples {
        sum += phasor * x;
        phasor *= rotation;
    }
    let factor = if 2 * k == n { 1.0 } else { 2.0 };
    factor * sum.norm() / n as f64
}

/// The mean square over a sliding window of a fixed number of samples, held as a ring of block
/// sums (memory allocated once). Before the window is full: the mean over what is available.
#[derive(Clone, Debug)]
pub struct SlidingMeanSquare {
    block_sums: Vec<f64>,
    block_len: usize,
    next: usize,
    filled: usize,
    total: f64,
    /// The block sums written since the window last wrapped, added as they were written: at the
    /// wrap, the exact sum of every block in order (`block_sums.iter().sum()`, bit for bit)
    /// without a pass over the window in one step.
    pass_sum: f64,
    partial_sum: f64,
    partial_len: usize,
}

impl SlidingMeanSquare {
    /// A window of about `window_samples` samples (a whole number of blocks).
    pub fn new(window_samples: usize) -> SlidingMeanSquare {
        let window_samples = window_samples.max(1);
        let block_len = window_samples.div_ceil(CONTINUOUS_COMFORT_BLOCKS_MAX);
        let blocks = window_samples.div_ceil(block_len);
        SlidingMeanSquare {
            block_sums: vec![0.0; blocks],
            block_len,
            next: 0,
            filled: 0,
            total: 0.0,
            // the neutral element of a float sum
            pass_sum: -0.0,
            partial_sum: 0.0,
            partial_len: 0,
        }
    }

    /// Adds the square of `value`.
    pub fn push(&mut self, value: f64) {
        self.partial_sum += value * value;
        self.partial_len += 1;
        if self.partial_len < self.block_len {
            return;
        }
        let blocks = self.block_sums.len();
        self.total += self.partial_sum - self.block_sums[self.next];
        self.block_sums[self.next] = self.partial_sum;
        self.pass_sum += self.partial_sum;
        self.next = (self.next + 1) % blocks;
        self.filled = (self.filled + 1).min(blocks);
        if self.next == 0 {
            // Once a window: the exact sum again, so that rounding does not accumulate.
            self.total = self.pass_sum;
            self.pass_sum = -0.0;
        }
        self.partial_sum = 0.0;
        self.partial_len = 0;
    }

    /// Writes the window's state (for saved states; [`Self::read_state`] reads it back).
    pub fn write_state(&self, w: &mut ByteWriter) {
        w.put_f64s(&self.block_sums);
        w.put_u64(self.next as u64);
        w.put_u64(self.filled as u64);
        w.put_u64(self.partial_len as u64);
        w.put_f64(self.total);
        w.put_f64(self.partial_sum);
    }

    /// Reads a state [`Self::write_state`] wrote into this window, which must have as many blocks
    /// (the same window at the same time step); on an error the window may be partly changed.
    pub fn read_state(&mut self, r: &mut ByteReader<'_>) -> std::result::Result<(), String> {
        r.get_f64s_into(&mut self.block_sums, "comfort window")?;
        let blocks = self.block_sums.len();
        let (next, filled, partial_len) = (r.get_u64()?, r.get_u64()?, r.get_u64()?);
        let fits = |v: u64, n: usize| usize::try_from(v).ok().filter(|&v| v <= n);
        let (Some(next), Some(filled), Some(partial_len)) =
            (fits(next, blocks - 1), fits(filled, blocks), fits(partial_len, self.block_len - 1))
        else {
            return Err("corrupt state (comfort window position)".into());
        };
        (self.next, self.filled, self.partial_len) = (next, filled, partial_len);
        // the blocks before `next` are those written since the window last wrapped, in order
        self.pass_sum = self.block_sums[..next].iter().sum();
        (self.total, self.partial_sum) = (r.get_f64()?, r.get_f64()?);
        // the running total may round below 0; the block sums are sums of squares
        let finite = self.total.is_finite() && self.partial_sum.is_finite();
        if !(finite && self.block_sums.iter().all(|v| v.is_finite() && *v >= 0.0)) {
            return Err("corrupt state (comfort window sums)".into());
        }
        Ok(())
    }

    /// Whether the window holds its full length.
    pub fn is_full(&self) -> bool {
        self.filled == self.block_sums.len()
    }

    /// The samples the mean is over.
    pub fn samples(&self) -> usize {
        if self.is_full() {
            self.filled * self.block_len
        } else {
            self.filled * self.block_len + self.partial_len
        }
    }

    /// The samples of a full window.
    pub fn window_samples(&self) -> usize {
        self.block_sums.len() * self.block_len
    }

    /// The samples the window slides by.
    pub fn step_samples(&self) -> usize {
        self.block_len
    }

    /// The mean square over [`Self::samples`] (0 before any sample).
    pub fn mean_square(&self) -> f64 {
        let (sum, count) =
            if self.is_full() { (self.total, self.samples()) } else { (self.total + self.partial_sum, self.samples()) };
        if count == 0 {
            0.0
        } else {
            (sum / count as f64).max(0.0)
        }
    }
}

/// The comfort indices at one car-body point, fed one vertical acceleration per time step.
#[derive(Clone, Debug)]
pub struct PointComfort {
    time_step_s: f64,
    wb: DigitalWeighting,
    wk: DigitalWeighting,
    continuous_comfort: SlidingMeanSquare,
    continuous_comfort_max_m_s2: f64,
    wk_sum_squares: f64,
    wk_sum_fourth_powers: f64,
    samples: usize,
    window_accelerations_m_s2: Vec<f64>,
    stored: usize,
}

impl PointComfort {
    /// A point at `time_step_s` that stores up to `samples_in_window` accelerations for Sperling's
    /// index.
    pub fn new(time_step_s: f64, samples_in_window: usize) -> Result<PointComfort> {
        check_time_step(time_step_s)?;
        let window_samples = (CONTINUOUS_COMFORT_WINDOW_S / time_step_s).round() as usize;
        Ok(PointComfort {
            time_step_s,
            wb: DigitalWeighting::new(Weighting::WbEn12299, time_step_s)?,
            wk: DigitalWeighting::new(Weighting::Wk, time_step_s)?,
            continuous_comfort: SlidingMeanSquare::new(window_samples),
            continuous_comfort_max_m_s2: 0.0,
            wk_sum_squares: 0.0,
            wk_sum_fourth_powers: 0.0,
            samples: 0,
            window_accelerations_m_s2: vec![0.0; samples_in_window],
            stored: 0,
        })
    }

    /// The next acceleration (m/s²): through the filters always, into the indices if `counts`.
    pub fn observe(&mut self, acceleration_m_s2: f64, counts: bool) {
        let wb = self.wb.filter(acceleration_m_s2);
        let wk = self.wk.filter(acceleration_m_s2);
        if !counts {
            return;
        }
        self.continuous_comfort.push(wb);
        if self.continuous_comfort.is_full() {
            self.continuous_comfort_max_m_s2 = self.continuous_comfort_max_m_s2.max(self.cc_z_running_m_s2());
        }
        let wk2 = wk * wk;
        self.wk_sum_squares += wk2;
        self.wk_sum_fourth_powers += wk2 * wk2;
        self.samples += 1;
        if let Some(slot) = self.window_accelerations_m_s2.get_mut(self.stored) {
            *slot = acceleration_m_s2;
            self.stored += 1;
        }
    }

    /// `Cc,z` now (m/s²): the r.m.s. of the Wb-weighted acceleration over the last 5 s, or over
    /// what the window has had if shorter ([`Self::cc_z_duration_s`]).
    pub fn cc_z_running_m_s2(&self) -> f64 {
        self.continuous_comfort.mean_square().sqrt()
    }

    /// The duration the running `Cc,z` is over (s).
    pub fn cc_z_duration_s(&self) -> f64 {
        self.continuous_comfort.samples() as f64 * self.time_step_s
    }

    /// The step the 5 s window slides by (s): one time step down to 0.61 ms.
    pub fn cc_z_step_s(&self) -> f64 {
        self.continuous_comfort.step_samples() as f64 * self.time_step_s
    }

    /// The largest `Cc,z` over full 5 s windows (m/s²); if the window has not reached 5 s, the
    /// running value over all of it.
    pub fn cc_z_max_m_s2(&self) -> f64 {
        if self.continuous_comfort.is_full() {
            self.continuous_comfort_max_m_s2
        } else {
            self.cc_z_running_m_s2()
        }
    }

    /// ISO 2631-1's `a_w`: the r.m.s. of the Wk-weighted acceleration over the window (m/s²).
    pub fn wk_rms_m_s2(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            (self.wk_sum_squares / self.samples as f64).sqrt()
        }
    }

    /// ISO 2631-1's vibration dose value `(∫ a_w⁴ dt)^(1/4)` over the window (m/s^1.75).
    pub fn vdv_m_s1_75(&self) -> f64 {
        (self.wk_sum_fourth_powers * self.time_step_s).powf(0.25)
    }

    /// The samples that counted.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// Sperling's `Wz` of the stored accelerations of the window (the first `samples_in_window`
    /// of it); 0 before any.
    pub fn sperling_wz(&self) -> f64 {
        let stored = &self.window_accelerations_m_s2[..self.stored];
        if stored.is_empty() {
            return 0.0;
        }
        sperling_wz(stored, self.time_step_s).unwrap_or(0.0)
    }
}

/// The comfort indices of a train over the reporting window, one entry per car body:
/// `[front, centre, rear]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ComfortSummary {
    pub sperling_wz: Vec<[f64; 3]>,
    pub comfort_ccz_max_m_s2: Vec<[f64; 3]>,
    pub wk_rms_m_s2: Vec<[f64; 3]>,
    pub vdv_m_s1_75: Vec<[f64; 3]>,
}

/// The comfort indices at the three points of every car body, driven once per time step. All
/// memory is allocated in [`ComfortMonitor::new`]; [`ComfortMonitor::observe`] allocates nothing.
#[derive(Clone, Debug)]
pub struct ComfortMonitor {
    window_start_s: f64,
    carbodies: Vec<[PointComfort; 3]>,
}

impl ComfortMonitor {
    /// A monitor of `carbodies` car bodies at `time_step_s`, counting steps from `window_start_s`
    /// on and storing up to `samples_in_window` accelerations per point for Sperling's index
    /// (at most `COMFORT_STORED_SAMPLES_MAX` in all).
    pub fn new(carbodies: usize, time_step_s: f64, window_start_s: f64, samples_in_window: usize) -> Result<Self> {
        check_time_step(time_step_s)?;
        if !window_start_s.is_finite() {
            return Err(Error::invalid(
                "run.report_window_s",
                format!("the window start must be finite, got {window_start_s}"),
            ));
        }
        let stored = carbodies.saturating_mul(3).saturating_mul(samples_in_window);
        if stored > COMFORT_STORED_SAMPLES_MAX {
            return Err(Error::invalid(
                "run.report_window_s",
                format!(
                    "the comfort indices would store {stored} accelerations ({carbodies} car bodies x 3 points x \
                     {samples_in_window} steps); at most {COMFORT_STORED_SAMPLES_MAX}"
                ),
            ));
        }
        let point = PointComfort::new(time_step_s, samples_in_window)?;
        let carbodies = (0..carbodies).map(|_| [point.clone(), point.clone(), point.clone()]).collect();
        Ok(ComfortMonitor { window_start_s, carbodies })
    }

    /// The step at `time_s`: per car body the accelerations `[front, centre, rear]` (m/s²,
    /// downward positive as in `crate::output::CarbodyOutput`). An error if their number is not
    /// the monitor's.
    pub fn observe(&mut self, time_s: f64, accelerations_m_s2: &[[f64; 3]]) -> Result<()> {
        if accelerations_m_s2.len() != self.carbodies.len() {
            return Err(Error::invalid(
                "accelerations",
                format!("{} car bodies given, the monitor has {}", accelerations_m_s2.len(), self.carbodies.len()),
            ));
        }
        let counts = time_s >= self.window_start_s - 1e-9 * self.window_start_s.abs().max(1.0);
        for (points, accelerations) in self.carbodies.iter_mut().zip(accelerations_m_s2) {
            for (point, &acceleration) in points.iter_mut().zip(accelerations) {
                point.observe(acceleration, counts);
            }
        }
        Ok(())
    }

    /// The number of car bodies.
    pub fn carbodies(&self) -> usize {
        self.carbodies.len()
    }

    /// The point `position` (0 front, 1 centre, 2 rear) of car body `carbody`, if there is one.
    pub fn point(&self, carbody: usize, position: usize) -> Option<&PointComfort> {
        self.carbodies.get(carbody).and_then(|points| points.get(position))
    }

    /// The indices of every point over the window (Sperling's `Wz` computed here).
    pub fn summary(&self) -> ComfortSummary {
        let per_point = |index: fn(&PointComfort) -> f64| -> Vec<[f64; 3]> {
            self.carbodies.iter().map(|points| points.each_ref().map(index)).collect()
        };
        ComfortSummary {
            sperling_wz: per_point(PointComfort::sperling_wz),
            comfort_ccz_max_m_s2: per_point(PointComfort::cc_z_max_m_s2),
            wk_rms_m_s2: per_point(PointComfort::wk_rms_m_s2),
            vdv_m_s1_75: per_point(PointComfort::vdv_m_s1_75),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At every wrap the running total is the exact sum of the blocks in order (what the window
    /// summed in one pass before), and a window restored in the middle of a pass wraps to the
    /// same bits as the one it was saved from.
    #[test]
    fn the_total_at_each_wrap_is_the_exact_sum_of_the_blocks() {
        let value = |n: usize| ((n as f64) * 0.37).sin() * (1.0 + 1e-3 * n as f64);
        let mut window = SlidingMeanSquare::new(3333);
        let mut restored = None;
        let mut wraps = 0;
        for n in 0..20_000 {
            window.push(value(n));
            if n == 4321 {
                let mut w = ByteWriter::default();
                window.write_state(&mut w);
                let bytes = w.into_bytes();
                let mut copy = SlidingMeanSquare::new(3333);
                copy.read_state(&mut ByteReader::new(&bytes)).unwrap();
                restored = Some(copy);
            } else if let Some(copy) = &mut restored {
                copy.push(value(n));
            }
            if window.next == 0 && window.partial_len == 0 {
                wraps += 1;
                let exact: f64 = window.block_sums.iter().sum();
                assert_eq!(window.total.to_bits(), exact.to_bits(), "wrap {wraps}");
                if let Some(copy) = &restored {
                    assert_eq!(copy.total.to_bits(), window.total.to_bits(), "the restored window at wrap {wraps}");
                }
            }
        }
        assert_eq!(wraps, 20_000 / 3333);
        assert!(restored.is_some(), "restored mid-pass");
    }
}
