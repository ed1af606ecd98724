//! The closed-form receptance of an infinite Euler–Bernoulli beam on a viscoelastic Winkler
//! foundation (docs/model.md#closed-form-beam-on-a-damped-foundation), the reference of the
//! embedded rail on a rigid slab.

use nalgebra::Complex;

type C64 = Complex<f64>;

/// An infinite Euler–Bernoulli beam on a viscoelastic Winkler foundation: its bending stiffness,
/// mass and foundation, and its receptance ([`WinklerBeam::receptance_m_per_n`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinklerBeam {
    pub bending_stiffness_nm2: f64,
    pub mass_per_length_kg_m: f64,
    pub stiffness_n_m2: f64,
    pub damping_ns_m2: f64,
}

impl WinklerBeam {
    /// The wavenumber `k` with `k^4 = (m w^2 - k_f - i w c_f) / EI` in the fourth quadrant
    /// (`Re k > 0`, `Im k <= 0`), so that `exp(-i k |x|)` and `exp(-k |x|)` do not grow.
    pub fn wavenumber_rad_m(&self, frequency_hz: f64) -> C64 {
        let omega = 2.0 * std::f64::consts::PI * frequency_hz;
        let s = C64::new(self.stiffness_n_m2, omega * self.damping_ns_m2);
        let z = (C64::new(self.mass_per_length_kg_m * omega * omega, 0.0) - s) / self.bending_stiffness_nm2;
        let root = z.powf(0.25);
        let quarter = C64::new(0.0, -1.0);
        (0..4).map(|n| root * quarter.powi(n)).find(|k| k.re > 0.0 && k.im <= 0.0).unwrap_or(root)
    }

    /// Receptance (m/N, complex, time dependence `exp(i w t)`) at `distance_m` from a harmonic
    /// point force: `u(x) = -i / (4 EI k^3) (exp(-i k |x|) - i exp(-k |x|))`.
    pub fn receptance_m_per_n(&self, frequency_hz: f64, distance_m: f64) -> C64 {
        let k = self.wavenumber_rad_m(frequency_hz);
        let x = distance_m.abs();
        let i = C64::new(0.0, 1.0);
        -i / (4.0 * self.bending_stiffness_nm2 * k * k * k) * ((-i * k * x).exp() - i * (-k * x).exp())
    }
}

/// An infinite Timoshenko beam on a viscoelastic Winkler foundation
/// (docs/model.md#closed-form-timoshenko-beam-on-a-damped-foundation), the reference of the
/// embedded rail on a rigid slab with `track.rail.beam = "timoshenko"`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimoshenkoWinklerBeam {
    pub bending_stiffness_nm2: f64,
    pub mass_per_length_kg_m: f64,
    /// `kappa G A` (N).
    pub shear_stiffness_n: f64,
    /// `rho I` per length (kg m).
    pub rotary_inertia_kg_m: f64,
    pub stiffness_n_m2: f64,
    pub damping_ns_m2: f64,
}

impl TimoshenkoWinklerBeam {
    /// The two exponents `lambda_j` (`Re lambda_j < 0`) of the waves `exp(lambda_j x)` that decay
    /// for `x > 0`: `lambda^2` are the roots of
    /// `kGA EI mu^2 + (kGA rho I w^2 - s EI) mu + s (kGA - rho I w^2) = 0`, `s = k_f + i w c_f - rho A w^2`.
    pub fn exponents(&self, frequency_hz: f64) -> [C64; 2] {
        let omega = 2.0 * std::f64::consts::PI * frequency_hz;
        let (ei, r, rho_i) = (self.bending_stiffness_nm2, self.shear_stiffness_n, self.rotary_inertia_kg_m);
        let s = C64::new(self.stiffness_n_m2 - self.mass_per_length_kg_m * omega * omega, omega * self.damping_ns_m2);
        let a = C64::new(r * ei, 0.0);
        let b = r * rho_i * omega * omega - s * ei;
        let c = s * (r - rho_i * omega * omega);
        let root = (b * b - 4.0 * a * c).sqrt();
        // the root of larger magnitude without cancellation, the other from the product c / a
        let q = -0.5 * (b + if (b.conj() * root).re >= 0.0 { root } else { -root });
        let mu = [q / a, c / q];
        mu.map(|m| {
            let l = m.sqrt();
            if l.re > 0.0 {
                -l
            } else {
                l
            }
        })
    }

    /// Receptance (m/N, complex, `exp(i w t)`) at `distance_m` from a harmonic point force:
    /// `u(x) = (b_2 exp(l_1 |x|) - b_1 exp(l_2 |x|)) / (2 kGA (b_1 l_2 - b_2 l_1))` with
    /// `b_j = (kGA l_j^2 - s) / (kGA l_j)` the rotation over the deflection of wave `j`.
    pub fn receptance_m_per_n(&self, frequency_hz: f64, distance_m: f64) -> C64 {
        let omega = 2.0 * std::f64::consts::PI * frequency_hz;
        let r = self.shear_stiffness_n;
        let s = C64::new(self.stiffness_n_m2 - self.mass_per_length_kg_m * omega * omega, omega * self.damping_ns_m2);
        let [l1, l2] = self.exponents(frequency_hz);
        let (b1, b2) = ((r * l1 * l1 - s) / (r * l1), (r * l2 * l2 - s) / (r * l2));
        let x = distance_m.abs();
        (b2 * (l1 * x).exp() - b1 * (l2 * x).exp()) / (2.0 * r * (b1 * l2 - b2 * l1))
    }
}

/// The pinned-pinned frequency (Hz) of a Timoshenko beam on rigid supports at `span_m`: the
/// lowest root of `rho A rho I w^4 - (kGA rho A + k^2 (kGA rho I + rho A EI)) w^2 + kGA EI k^4 = 0`
/// at `k = pi / span` (a wavelength of twice the span). Without shear flexibility and rotary
/// inertia it is the Euler–Bernoulli `pi / (2 span^2) sqrt(EI / rho A)`.
pub fn timoshenko_pinned_pinned_hz(
    bending_stiffness_nm2: f64,
    mass_per_length_kg_m: f64,
    shear_stiffness_n: f64,
    rotary_inertia_kg_m: f64,
    span_m: f64,
) -> f64 {
    let (ei, m, r, rho_i) = (bending_stiffness_nm2, mass_per_length_kg_m, shear_stiffness_n, rotary_inertia_kg_m);
    let k = std::f64::consts::PI / span_m;
    let a = m * rho_i;
    let b = r * m + k * k * (r * rho_i + m * ei);
    let c = r * ei * k.powi(4);
    // the smaller root of a w^4 - b w^2 + c = 0, without cancellation
    let omega2 = 2.0 * c / (b + (b * b - 4.0 * a * c).sqrt());
    omega2.sqrt() / (2.0 * std::f64::consts::PI)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_limit_is_the_winkler_deflection() {
        let b = WinklerBeam {
            bending_stiffness_nm2: 4.9266e6,
            mass_per_length_kg_m: 54.43,
            stiffness_n_m2: 5.25e7,
            damping_ns_m2: 4.98e3,
        };
        let beta = (b.stiffness_n_m2 / (4.0 * b.bending_stiffness_nm2)).powf(0.25);
        for x in [0.0, 0.4, 1.3] {
            let exact = (-beta * x).exp() * ((beta * x).cos() + (beta * x).sin())
                / (8.0 * b.bending_stiffness_nm2 * beta.powi(3));
            let u = b.receptance_m_per_n(1e-6, x);
            assert!((u.re - exact).abs() < 1e-9 * exact.abs().max(1e-12) + 1e-20, "{u} vs {exact}");
        }
    }

    fn timoshenko(shear_stiffness_n: f64, rotary_inertia_kg_m: f64) -> TimoshenkoWinklerBeam {
        TimoshenkoWinklerBeam {
            bending_stiffness_nm2: 4.9266e6,
            mass_per_length_kg_m: 54.43,
            shear_stiffness_n,
            rotary_inertia_kg_m,
            stiffness_n_m2: 5.25e7,
            damping_ns_m2: 4.98e3,
        }
    }

    /// Stiff in shear and without rotary inertia, the Timoshenko beam is the Euler one.
    #[test]
    fn timoshenko_tends_to_euler_as_shear_stiffness_grows() {
        let e = WinklerBeam {
            bending_stiffness_nm2: 4.9266e6,
            mass_per_length_kg_m: 54.43,
            stiffness_n_m2: 5.25e7,
            damping_ns_m2: 4.98e3,
        };
        let t = timoshenko(1e15, 0.0);
        for f in [1.0, 100.0, 1000.0, 3000.0] {
            for x in [0.0, 0.3, 2.0] {
                let (a, b) = (t.receptance_m_per_n(f, x), e.receptance_m_per_n(f, x));
                assert!((a - b).norm() < 1e-6 * e.receptance_m_per_n(f, 0.0).norm(), "{f} Hz {x} m: {a} vs {b}");
            }
        }
        let euler = std::f64::consts::PI / (2.0 * 0.36) * (6.4155e6f64 / 60.21).sqrt();
        assert!((timoshenko_pinned_pinned_hz(6.4155e6, 60.21, 1e16, 0.0, 0.6) / euler - 1.0).abs() < 1e-8);
    }

    /// The waves satisfy the equations: a finite-difference check of the field equations away
    /// from the force, of `theta(0) = 0` and of the jump of the shear force, at 2 kHz.
    #[test]
    fn timoshenko_receptance_satisfies_the_beam_equations() {
        let t = timoshenko(2.2e8, 0.184);
        let f = 2000.0;
        let omega = 2.0 * std::f64::consts::PI * f;
        let s = C64::new(t.stiffness_n_m2 - t.mass_per_length_kg_m * omega * omega, omega * t.damping_ns_m2);
        let r = t.shear_stiffness_n;
        let [l1, l2] = t.exponents(f);
        for l in [l1, l2] {
            assert!(l.re < 0.0);
            // the dispersion relation
            let d = (s - r * l * l) * (r - t.bending_stiffness_nm2 * l * l - t.rotary_inertia_kg_m * omega * omega)
                + r * r * l * l;
            assert!(d.norm() < 1e-9 * (r * r * l.norm_sqr()), "{d}");
        }
        // the shear force just right of the force is -F / 2 (w' - theta = -1 / (2 kGA) per unit force)
        let (b1, b2) = ((r * l1 * l1 - s) / (r * l1), (r * l2 * l2 - s) / (r * l2));
        let den = 2.0 * r * (b1 * l2 - b2 * l1);
        let (a1, a2) = (b2 / den, -b1 / den);
        let theta0 = a1 * b1 + a2 * b2;
        let gamma0 = a1 * (l1 - b1) + a2 * (l2 - b2);
        assert!(theta0.norm() < 1e-12 * (a1 * b1).norm());
        assert!((gamma0 * 2.0 * r + 1.0).norm() < 1e-9);
        assert_eq!(t.receptance_m_per_n(f, 0.0), a1 + a2);
    }
}
