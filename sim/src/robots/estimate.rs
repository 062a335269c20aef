//! What the stochastic scheduler believes of a picker's tray fill time Δt_pick, learnt from
//! the trays that picker has filled (Peng Ch. 3 §1, Eq. 23: the scheduler's picker figures come
//! "from the historic data of pickers"), and how that belief is combined with the load cells'
//! prediction of the tray being filled (Ch. 3 §1: ℵ(Δt_f) from the load cells; §4: simulated as
//! the true remaining time plus a bias, with standard error σ_e).
//!
//! The update rule. A [`FillPrior`] counts as `trays` earlier trays with mean `mean_s` and
//! standard deviation `sd_s`; every tray the picker fills in the run adds its fill time. With
//! n = `trays` + k trays, the estimate is the pooled mean and standard deviation of those n
//! (prior trays entering with their mean and spread):
//!
//! - mean μ̂ = (n₀ μ₀ + Σ x) / n;
//! - variance ŝ² = (n₀ (s₀² + μ₀²) + Σ x²) / n − μ̂²;
//!
//! so a prior far from the truth is outweighed in proportion n₀ / n. A new tray's fill time is
//! then predicted as N(μ̂, ŝ √(1 + 1/n)): the tray-to-tray spread and the uncertainty of the
//! mean (which shrinks as trays come in) both enter the scenarios.
//!
//! The combination ([`FillEstimate::remaining_belief`]). When a request enters, the picker has
//! picked `picked_s` of this tray. The estimate says the remaining time R is
//! N(μ̂ − picked_s, ŝ √(1 + 1/n)); the load cells say N(m, σ_e). Taking the two as independent,
//! the belief is their product, N(μ_b, σ_b) with precision-weighted mean and
//! 1/σ_b² = 1/ŝ'² + 1/σ_e², cut at R ≥ 0 (the tray is not yet full) when a scenario draws from it.
//! With σ_e = 0 (perfect prediction) the load cells decide alone; an estimate without spread
//! (every tray the same) decides alone.

use serde::Serialize;

use crate::error::SimError;

/// How many earlier trays a prior made from the crew's distribution counts as (when a picker
/// has no [`FillPrior`] of their own): a few, so that the picker's own trays soon outweigh it.
pub const DEFAULT_PRIOR_TRAYS: usize = 3;

/// What is known of a picker's tray fill time Δt_pick before the run, e.g. from their stored
/// check-ins: the mean and standard deviation of `trays` earlier fill times.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FillPrior {
    /// Mean fill time of the earlier trays, s.
    pub mean_s: f64,
    /// Their standard deviation, s (0 for a single tray).
    pub sd_s: f64,
    /// How many trays the figures come from (at least 1): the weight of the prior.
    pub trays: usize,
}

impl FillPrior {
    /// Checks that the figures make sense; `name` goes into the message.
    pub fn validate(&self, name: &str) -> Result<(), SimError> {
        if !(self.mean_s.is_finite() && self.mean_s > 0.0) {
            return Err(SimError::InvalidTeam(format!(
                "{name}: a fill time prior needs a positive mean, not {}",
                self.mean_s
            )));
        }
        if !(self.sd_s.is_finite() && self.sd_s >= 0.0) {
            return Err(SimError::InvalidTeam(format!(
                "{name}: a fill time prior needs a standard deviation of 0 or more, not {}",
                self.sd_s
            )));
        }
        if self.trays == 0 {
            return Err(SimError::InvalidTeam(format!(
                "{name}: a fill time prior must come from at least one tray"
            )));
        }
        Ok(())
    }
}

/// A picker's running estimate of their fill time: the prior and the trays filled so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FillEstimate {
    /// n: prior trays plus trays observed.
    count: f64,
    /// Σ x, the prior's trays counted at its mean.
    sum_s: f64,
    /// Σ x², the prior's trays counted with its mean and spread.
    sum_sq_s2: f64,
}

impl FillEstimate {
    /// The estimate before any tray of the run.
    pub fn new(prior: FillPrior) -> Self {
        let n = prior.trays as f64;
        Self {
            count: n,
            sum_s: n * prior.mean_s,
            sum_sq_s2: n * (prior.sd_s * prior.sd_s + prior.mean_s * prior.mean_s),
        }
    }

    /// Adds one filled tray's fill time.
    pub fn observe(&mut self, fill_s: f64) {
        self.count += 1.0;
        self.sum_s += fill_s;
        self.sum_sq_s2 += fill_s * fill_s;
    }

    /// Trays the estimate rests on, the prior's included.
    pub fn trays(&self) -> f64 {
        self.count
    }

    /// μ̂, s.
    pub fn mean_s(&self) -> f64 {
        self.sum_s / self.count
    }

    /// ŝ, s.
    pub fn sd_s(&self) -> f64 {
        let mean = self.mean_s();
        (self.sum_sq_s2 / self.count - mean * mean).max(0.0).sqrt()
    }

    /// ŝ √(1 + 1/n): the spread of the next tray's fill time, the mean's uncertainty included.
    pub fn predictive_sd_s(&self) -> f64 {
        self.sd_s() * (1.0 + 1.0 / self.count).sqrt()
    }

    /// The belief about the remaining fill time of a tray already picked for `picked_s`, given
    /// the load cells' prediction N(`predicted_s`, `sigma_e_s`): (mean, standard deviation), s,
    /// of the normal that the scenarios cut at 0 (see the module's text).
    pub fn remaining_belief(&self, picked_s: f64, predicted_s: f64, sigma_e_s: f64) -> (f64, f64) {
        let own_mean = self.mean_s() - picked_s;
        let own_sd = self.predictive_sd_s();
        if sigma_e_s <= 0.0 {
            return (predicted_s, 0.0);
        }
        if own_sd <= 0.0 {
            return (own_mean, 0.0);
        }
        let (w_cells, w_own) = (1.0 / (sigma_e_s * sigma_e_s), 1.0 / (own_sd * own_sd));
        let mean = (w_cells * predicted_s + w_own * own_mean) / (w_cells + w_own);
        (mean, (1.0 / (w_cells + w_own)).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::standard_normal;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    const PRIOR: FillPrior = FillPrior {
        mean_s: 275.5,
        sd_s: 70.0,
        trays: 3,
    };

    #[test]
    fn the_estimate_converges_to_the_pickers_true_mean_and_spread() {
        let mut estimate = FillEstimate::new(PRIOR);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..5000 {
            estimate.observe(400.0 + 40.0 * standard_normal(&mut rng));
        }
        assert!(
            (estimate.mean_s() - 400.0).abs() < 3.0,
            "{}",
            estimate.mean_s()
        );
        assert!((estimate.sd_s() - 40.0).abs() < 3.0, "{}", estimate.sd_s());
        assert!((estimate.predictive_sd_s() - estimate.sd_s()).abs() < 0.01);
    }

    #[test]
    fn a_prior_far_from_the_truth_is_outweighed_in_proportion_to_its_trays() {
        let far = FillPrior {
            mean_s: 600.0,
            sd_s: 10.0,
            trays: 3,
        };
        let mut estimate = FillEstimate::new(far);
        for _ in 0..27 {
            estimate.observe(250.0);
        }
        // 3 of 30 trays at 600 s: the error is a tenth of the prior's.
        assert!((estimate.mean_s() - 285.0).abs() < 1e-9);
        for _ in 0..270 {
            estimate.observe(250.0);
        }
        assert!((estimate.mean_s() - 253.5).abs() < 1e-9);
        assert!(estimate.sd_s() < 0.2 * 350.0);
    }

    #[test]
    fn the_belief_weighs_the_load_cells_and_the_estimate_by_their_precision() {
        let estimate = FillEstimate::new(FillPrior {
            mean_s: 300.0,
            sd_s: 30.0,
            trays: 1_000_000,
        });
        // Perfect load cells decide alone.
        assert_eq!(estimate.remaining_belief(200.0, 80.0, 0.0), (80.0, 0.0));
        // Equal spreads: the midpoint of 80 s (load cells) and 100 s (the estimate).
        let (mean, sd) = estimate.remaining_belief(200.0, 80.0, 30.0);
        assert!((mean - 90.0).abs() < 1e-3, "{mean}");
        assert!((sd - 30.0 / 2f64.sqrt()).abs() < 1e-3, "{sd}");
        // An estimate without spread decides alone.
        let sure = FillEstimate::new(FillPrior {
            mean_s: 300.0,
            sd_s: 0.0,
            trays: 5,
        });
        assert_eq!(sure.remaining_belief(200.0, 80.0, 30.0), (100.0, 0.0));
    }

    #[test]
    fn a_prior_needs_a_positive_mean_a_spread_and_a_tray() {
        assert!(PRIOR.validate("p").is_ok());
        for bad in [
            FillPrior {
                mean_s: 0.0,
                ..PRIOR
            },
            FillPrior {
                sd_s: -1.0,
                ..PRIOR
            },
            FillPrior { trays: 0, ..PRIOR },
        ] {
            assert!(bad.validate("p").is_err(), "{bad:?}");
        }
    }
}
