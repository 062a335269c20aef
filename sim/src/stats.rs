//! Small statistics for repeated runs: mean, Student-t 95 % interval, Welch's t-test.

use rand::Rng;
use serde::Serialize;

/// Mean and 95 % confidence interval of the mean over repeated runs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// Sample mean.
    pub mean: f64,
    /// Sample standard deviation (0 for a single run).
    pub sd: f64,
    /// Student-t 95 % interval of the mean, [lower, upper] (the mean twice for a single run).
    pub ci95: [f64; 2],
    /// Number of runs.
    pub n: usize,
}

impl Summary {
    /// Summarises `values`; an empty slice gives NaN.
    pub fn of(values: &[f64]) -> Self {
        let n = values.len();
        let mean = values.iter().sum::<f64>() / n as f64;
        let sd = if n > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        let half = if n > 1 {
            t_critical_95((n - 1) as f64) * sd / (n as f64).sqrt()
        } else {
            0.0
        };
        Self {
            mean,
            sd,
            ci95: [mean - half, mean + half],
            n,
        }
    }

    /// Whether Welch's two-sided t-test finds the means of `self` and `other` different at the
    /// 5 % level. Fewer than two runs on either side, or no spread at all, cannot show a
    /// difference unless the means differ with zero spread on both sides.
    pub fn differs_from(&self, other: &Summary) -> bool {
        if self.n < 2 || other.n < 2 {
            return false;
        }
        let (va, vb) = (
            self.sd.powi(2) / self.n as f64,
            other.sd.powi(2) / other.n as f64,
        );
        let se = (va + vb).sqrt();
        if se == 0.0 {
            return self.mean != other.mean;
        }
        let t = (self.mean - other.mean).abs() / se;
        let df = (va + vb).powi(2)
            / (va.powi(2) / (self.n - 1) as f64 + vb.powi(2) / (other.n - 1) as f64);
        two_sided_p(t, df) < 0.05
    }
}

/// Two-sided p-value of Student's t with `df` degrees of freedom: I_{df/(df+t²)}(df/2, 1/2).
pub fn two_sided_p(t: f64, df: f64) -> f64 {
    regularized_beta(df / (df + t * t), df / 2.0, 0.5)
}

/// The t with two-sided p = 0.05 for `df` degrees of freedom (bisection on [`two_sided_p`]).
pub fn t_critical_95(df: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0e4);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if two_sided_p(mid, df) > 0.05 {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

/// The regularized incomplete beta function I_x(a, b), by its continued fraction (modified
/// Lentz), using the symmetry I_x(a, b) = 1 − I_{1−x}(b, a) where that converges faster.
fn regularized_beta(x: f64, a: f64, b: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let ln_front = ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln();
    if x < (a + 1.0) / (a + b + 2.0) {
        ln_front.exp() * beta_fraction(x, a, b) / a
    } else {
        1.0 - ln_front.exp() * beta_fraction(1.0 - x, b, a) / b
    }
}

fn beta_fraction(x: f64, a: f64, b: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let mut c = 1.0;
    let mut d = 1.0 - (a + b) * x / (a + 1.0);
    if d.abs() < TINY {
        d = TINY;
    }
    d = 1.0 / d;
    let mut h = d;
    for m in 1..500 {
        let m = f64::from(m);
        let even = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
        for coef in [
            even,
            -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0)),
        ] {
            d = 1.0 + coef * d;
            if d.abs() < TINY {
                d = TINY;
            }
            c = 1.0 + coef / c;
            if c.abs() < TINY {
                c = TINY;
            }
            d = 1.0 / d;
            h *= d * c;
        }
        if (d * c - 1.0).abs() < 1e-15 {
            break;
        }
    }
    h
}

/// ln Γ(x) for x > 0 (Lanczos approximation, g = 7, nine coefficients).
fn ln_gamma(x: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return (std::f64::consts::PI / (std::f64::consts::PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut sum = G[0];
    for (i, g) in G.iter().enumerate().skip(1) {
        sum += g / (x + i as f64);
    }
    let t = x + 7.5;
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + sum.ln()
}

/// A standard normal draw (Box–Muller; two uniforms per draw).
pub(crate) fn standard_normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.r#gen::<f64>().max(f64::MIN_POSITIVE);
    let u2: f64 = rng.r#gen();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_critical_values_match_the_printed_tables() {
        for (df, t) in [
            (1.0, 12.706),
            (4.0, 2.776),
            (9.0, 2.262),
            (19.0, 2.093),
            (1000.0, 1.962),
        ] {
            assert!(
                (t_critical_95(df) - t).abs() < 2e-3,
                "df {df}: {} vs {t}",
                t_critical_95(df)
            );
        }
    }

    #[test]
    fn summary_of_a_known_sample_has_its_textbook_interval() {
        let s = Summary::of(&[1.0, 2.0, 3.0, 4.0, 5.0]);
        assert!((s.mean - 3.0).abs() < 1e-12);
        assert!((s.sd - 2.5f64.sqrt()).abs() < 1e-12);
        let half = 2.776 * 2.5f64.sqrt() / 5f64.sqrt();
        assert!((s.ci95[1] - 3.0 - half).abs() < 1e-2);
    }

    #[test]
    fn welch_test_tells_clearly_separated_samples_from_overlapping_ones() {
        let a = Summary::of(&[10.0, 11.0, 9.0, 10.5, 9.5]);
        let b = Summary::of(&[20.0, 21.0, 19.0, 20.5, 19.5]);
        let c = Summary::of(&[10.2, 11.1, 9.3, 10.4, 9.9]);
        assert!(a.differs_from(&b));
        assert!(!a.differs_from(&c));
    }
}
