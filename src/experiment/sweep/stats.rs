//! The success rate's 95 % confidence interval: Wilson's score interval, which stays inside
//! [0, 1] and is sound for small counts and for rates near 0 or 1 (where the normal
//! approximation's interval is not).

use serde::{Deserialize, Serialize};

/// z for a two-sided 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

/// `k` successes of `n` trials: the rate and its 95 % Wilson interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rate {
    pub k: u64,
    pub n: u64,
    /// k / n (0 when n = 0).
    pub rate: f64,
    pub ci95: [f64; 2],
}

impl Rate {
    pub fn new(k: u64, n: u64) -> Rate {
        if n == 0 {
            return Rate {
                k,
                n,
                rate: 0.0,
                ci95: [0.0, 1.0],
            };
        }
        let (kf, nf) = (k as f64, n as f64);
        let p = kf / nf;
        let z2 = Z95 * Z95;
        let denom = 1.0 + z2 / nf;
        let centre = (p + z2 / (2.0 * nf)) / denom;
        let half = Z95 / denom * (p * (1.0 - p) / nf + z2 / (4.0 * nf * nf)).sqrt();
        Rate {
            k,
            n,
            rate: p,
            ci95: [(centre - half).max(0.0), (centre + half).min(1.0)],
        }
    }

    /// `61.5 % (95 % CI 54.6–68.0 %, 123 of 200)`.
    pub fn describe(&self) -> String {
        format!(
            "{:.1} % (95 % CI {:.1}–{:.1} %, {} of {})",
            100.0 * self.rate,
            100.0 * self.ci95[0],
            100.0 * self.ci95[1],
            self.k,
            self.n
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_matches_reference_values() {
        // 9 of 24 (the first trial): 0.375, Wilson 95 % [0.2116, 0.5729].
        let r = Rate::new(9, 24);
        assert!((r.rate - 0.375).abs() < 1e-12);
        assert!((r.ci95[0] - 0.2116).abs() < 5e-4, "{:?}", r.ci95);
        assert!((r.ci95[1] - 0.5729).abs() < 5e-4, "{:?}", r.ci95);
        // All successes: the upper bound is 1, the lower one n / (n + z²).
        let all = Rate::new(200, 200);
        assert!((all.ci95[1] - 1.0).abs() < 1e-12);
        assert!((all.ci95[0] - 200.0 / (200.0 + Z95 * Z95)).abs() < 1e-9);
        assert_eq!(Rate::new(0, 0).ci95, [0.0, 1.0]);
        assert!(Rate::new(0, 10).ci95[0] == 0.0 && Rate::new(0, 10).ci95[1] > 0.2);
    }
}
