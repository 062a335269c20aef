//! The crew's stochastic parameters as data (Seyyedhasani 2020 §3, §4.3.1; Peng 2021 Ch. 2 §6),
//! and the harvest drawn from them: every picker's values for every tray, drawn from one seed in
//! (picker, tray) order before the run, so that every policy and carrier count sees the same
//! harvest (common random numbers).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::estimate::{DEFAULT_PRIOR_TRAYS, FillPrior};
use crate::error::SimError;

/// A distribution of one parameter: a constant, a normal cut to a range, or a histogram of
/// equal-width bins (the papers' frequency histograms).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Distribution {
    /// Always this value.
    Constant(f64),
    /// Normal with this mean and standard deviation, redrawn (up to 16 times, then clamped)
    /// until it falls within [min, max].
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        sd: f64,
        /// Smallest value allowed.
        min: f64,
        /// Largest value allowed.
        max: f64,
    },
    /// Equal-width bins from `low` to `high` with these weights; uniform within a bin.
    Histogram {
        /// Lower edge of the first bin.
        low: f64,
        /// Upper edge of the last bin.
        high: f64,
        /// One weight per bin (need not sum to 1).
        weights: Vec<f64>,
    },
}

impl Distribution {
    /// Checks the parameters; `name` goes into the message.
    pub fn validate(&self, name: &str) -> Result<(), SimError> {
        let bad = |m: String| Err(SimError::InvalidTeam(format!("{name}: {m}")));
        match self {
            Distribution::Constant(v) if !v.is_finite() => bad(format!("{v} is not a number")),
            Distribution::Normal { mean, sd, min, max }
                if !(mean.is_finite() && *sd >= 0.0 && min <= max) =>
            {
                bad(format!(
                    "normal({mean}, {sd}) in [{min}, {max}] needs sd ≥ 0 and min ≤ max"
                ))
            }
            Distribution::Histogram { low, high, weights }
                if !(low < high
                    && !weights.is_empty()
                    && weights.iter().all(|w| *w >= 0.0 && w.is_finite())
                    && weights.iter().sum::<f64>() > 0.0) =>
            {
                bad(format!(
                    "a histogram needs low < high ({low}, {high}) and non-negative weights with a positive sum"
                ))
            }
            _ => Ok(()),
        }
    }

    /// The distribution's mean.
    pub fn mean(&self) -> f64 {
        match self {
            Distribution::Constant(v) => *v,
            // The cut is symmetric in the scenarios; the untruncated mean is close enough for
            // the one use of this (a runner's walking speed, an estimated self-transport speed).
            Distribution::Normal { mean, min, max, .. } => mean.clamp(*min, *max),
            Distribution::Histogram { low, high, weights } => {
                let width = (high - low) / weights.len() as f64;
                let total: f64 = weights.iter().sum();
                weights
                    .iter()
                    .enumerate()
                    .map(|(i, w)| w * (low + (i as f64 + 0.5) * width))
                    .sum::<f64>()
                    / total
            }
        }
    }

    /// The distribution's standard deviation (for a cut normal, that of the uncut one, as
    /// [`Distribution::mean`] does).
    pub fn sd(&self) -> f64 {
        match self {
            Distribution::Constant(_) => 0.0,
            Distribution::Normal { sd, .. } => *sd,
            Distribution::Histogram { low, high, weights } => {
                let width = (high - low) / weights.len() as f64;
                let total: f64 = weights.iter().sum();
                // A bin is uniform: its second moment is its centre squared plus width² / 12.
                let second: f64 = weights
                    .iter()
                    .enumerate()
                    .map(|(i, w)| {
                        let centre = low + (i as f64 + 0.5) * width;
                        w * (centre * centre + width * width / 12.0)
                    })
                    .sum::<f64>()
                    / total;
                let mean = self.mean();
                (second - mean * mean).max(0.0).sqrt()
            }
        }
    }

    /// One draw.
    pub fn sample(&self, rng: &mut impl Rng) -> f64 {
        match self {
            Distribution::Constant(v) => *v,
            Distribution::Normal { mean, sd, min, max } => {
                let mut v = mean + sd * crate::stats::standard_normal(rng);
                for _ in 0..16 {
                    if (*min..=*max).contains(&v) {
                        break;
                    }
                    v = mean + sd * crate::stats::standard_normal(rng);
                }
                v.clamp(*min, *max)
            }
            Distribution::Histogram { low, high, weights } => {
                let total: f64 = weights.iter().sum();
                let mut pick = rng.r#gen::<f64>() * total;
                let mut bin = weights.len() - 1;
                for (i, w) in weights.iter().enumerate() {
                    if pick < *w {
                        bin = i;
                        break;
                    }
                    pick -= w;
                }
                let width = (high - low) / weights.len() as f64;
                low + (bin as f64 + rng.r#gen::<f64>()) * width
            }
        }
    }
}

/// The crew's parameters, each a [`Distribution`] sampled per picker and tray before the tray
/// starts (Peng Ch. 2 §5; Seyyedhasani §4.3.1).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CrewDistributions {
    /// Δt_pick: picking time to fill one tray, s (Peng Fig. 12).
    pub pick_s: Distribution,
    /// v^p: moving speed while picking, m/s (Peng Fig. 10).
    pub pick_speed_m_per_s: Distribution,
    /// v^w: walking speed with the cart and a tray — relocating, carrying a full tray, going
    /// back with an empty one, m/s (Peng Fig. 11; Seyyedhasani's V_W and V_T are one here).
    pub walk_speed_m_per_s: Distribution,
    /// The service part of Δt_iq, the time at the collection station (Seyyedhasani §4.2.1):
    /// the station's worker taking the full tray and handing an empty one, s. The wait in the
    /// station's line before it is not drawn but happens in the run (the name is kept for the
    /// `--distributions` files that set it).
    pub queue_s: Distribution,
    /// What the stochastic scheduler (MSA) knows of the picker's fill time before the run, e.g.
    /// from their stored check-ins; `None`: the mean and spread of `pick_s` counted as
    /// [`DEFAULT_PRIOR_TRAYS`] trays ([`CrewDistributions::fill_prior_or_default`]). The
    /// scheduler updates it with the picker's trays as the run goes
    /// ([`super::FillEstimate`]); the harvest itself is drawn from `pick_s` whatever it says.
    pub fill_prior: Option<FillPrior>,
}

impl CrewDistributions {
    /// Checks every distribution and that times and speeds stay positive.
    pub fn validate(&self) -> Result<(), SimError> {
        for (name, d) in self.named() {
            d.validate(name)?;
        }
        let positive = |name: &str, d: &Distribution| {
            let low = match d {
                Distribution::Constant(v) => *v,
                Distribution::Normal { min, .. } => *min,
                Distribution::Histogram { low, .. } => *low,
            };
            if low > 0.0 {
                Ok(())
            } else {
                Err(SimError::InvalidTeam(format!(
                    "{name}: every value must be positive (lowest allowed is {low})"
                )))
            }
        };
        positive("pick_s", &self.pick_s)?;
        positive("pick_speed_m_per_s", &self.pick_speed_m_per_s)?;
        positive("walk_speed_m_per_s", &self.walk_speed_m_per_s)?;
        if let Some(prior) = &self.fill_prior {
            prior.validate("fill_prior")?;
        }
        Ok(())
    }

    /// The prior of the picker's fill time: `fill_prior`, or else `pick_s`'s mean and
    /// standard deviation with the weight of [`DEFAULT_PRIOR_TRAYS`] trays.
    pub fn fill_prior_or_default(&self) -> FillPrior {
        self.fill_prior.unwrap_or(FillPrior {
            mean_s: self.pick_s.mean(),
            sd_s: self.pick_s.sd(),
            trays: DEFAULT_PRIOR_TRAYS,
        })
    }

    /// The distributions with the names the CLI's `--distributions` file uses.
    pub fn named(&self) -> [(&'static str, &Distribution); 4] {
        [
            ("pick_s", &self.pick_s),
            ("pick_speed_m_per_s", &self.pick_speed_m_per_s),
            ("walk_speed_m_per_s", &self.walk_speed_m_per_s),
            ("queue_s", &self.queue_s),
        ]
    }

    /// The distribution called `name`, to replace it.
    pub fn by_name_mut(&mut self, name: &str) -> Option<&mut Distribution> {
        match name {
            "pick_s" => Some(&mut self.pick_s),
            "pick_speed_m_per_s" => Some(&mut self.pick_speed_m_per_s),
            "walk_speed_m_per_s" => Some(&mut self.walk_speed_m_per_s),
            "queue_s" => Some(&mut self.queue_s),
            _ => None,
        }
    }
}

/// One picker's values for one tray.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TrayDraw {
    /// Δt_pick, s.
    pub pick_s: f64,
    /// v^p, m/s.
    pub pick_speed_m_per_s: f64,
    /// v^w, m/s.
    pub walk_speed_m_per_s: f64,
    /// The service part of Δt_iq, s.
    pub queue_s: f64,
    /// A uniform draw in [−1, 1]: the tray's prediction bias in units of p_e · mean Δt_pick
    /// (Peng Ch. 3 §4), drawn with the rest so that the stochastic policy's errors are part of
    /// the harvest, not of the policy.
    pub bias_unit: f64,
}

/// Every picker's [`TrayDraw`]s for one run: `trays[picker][tray]`, and what the stochastic
/// scheduler knows of each picker's fill time before it.
#[derive(Clone, Debug, PartialEq)]
pub struct Harvest {
    /// One row per picker of the crew, in crew order.
    pub trays: Vec<Vec<TrayDraw>>,
    /// One fill-time prior per picker, in crew order
    /// ([`CrewDistributions::fill_prior_or_default`]).
    pub fill_priors: Vec<FillPrior>,
}

impl Harvest {
    /// Draws `trays_per_picker` trays for each of `pickers` pickers from `seed`, in (picker,
    /// tray) order; picker p's stream is the same whatever the crew size, so a crew with k
    /// pickers taken out as runners keeps the others' harvest.
    pub fn draw(
        crew: &CrewDistributions,
        pickers: usize,
        trays_per_picker: usize,
        seed: u64,
    ) -> Self {
        let trays = (0..pickers)
            .map(|p| Self::picker_trays(crew, p, trays_per_picker, seed))
            .collect();
        Self {
            trays,
            fill_priors: vec![crew.fill_prior_or_default(); pickers],
        }
    }

    /// Picker `p`'s trays of [`Harvest::draw`]: its own stream of `seed`, drawn from `crew`.
    pub fn picker_trays(
        crew: &CrewDistributions,
        p: usize,
        trays_per_picker: usize,
        seed: u64,
    ) -> Vec<TrayDraw> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(p as u64);
        (0..trays_per_picker)
            .map(|_| TrayDraw {
                pick_s: crew.pick_s.sample(&mut rng),
                pick_speed_m_per_s: crew.pick_speed_m_per_s.sample(&mut rng),
                walk_speed_m_per_s: crew.walk_speed_m_per_s.sample(&mut rng),
                queue_s: crew.queue_s.sample(&mut rng).max(0.0),
                bias_unit: rng.gen_range(-1.0..=1.0),
            })
            .collect()
    }

    /// Number of pickers drawn for.
    pub fn pickers(&self) -> usize {
        self.trays.len()
    }
}
