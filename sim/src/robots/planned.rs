//! A planned team's crew: unlike the papers' crews, whose pickers share one set of
//! distributions, a farm's team has each picker's own modelled speed, so each picker has their
//! own [`CrewDistributions`] (their tray fill time), and the Monte Carlo runs draw the harvest
//! picker by picker.

use rayon::prelude::*;

use super::block::Block;
use super::crew::{CrewDistributions, Harvest};
use super::metrics::{RobotsReport, RunMetrics, summarise};
use super::policy::RunSetup;
use super::run::run;
use crate::error::SimError;

/// A crew whose pickers each have their own distributions, in crew order (runners, when
/// taken, are the last of it: [`super::Carriers::Runners`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedCrew {
    /// One set of distributions per picker.
    pub pickers: Vec<CrewDistributions>,
}

impl PlannedCrew {
    /// Checks that there is a picker and every distribution is valid.
    pub fn validate(&self) -> Result<(), SimError> {
        if self.pickers.is_empty() {
            return Err(SimError::InvalidTeam("a crew needs a picker".into()));
        }
        self.pickers
            .iter()
            .try_for_each(CrewDistributions::validate)
    }

    /// Trays to draw per picker: three times the fastest picker's expected share of the block
    /// and ten more (as [`super::trays_per_picker`] does for a crew of equals).
    pub fn trays_per_picker(&self, block: &Block) -> usize {
        let rate = |c: &CrewDistributions| 1.0 / c.pick_s.mean().max(f64::MIN_POSITIVE);
        let total_rate: f64 = self.pickers.iter().map(rate).sum();
        let block_m = block.furrows as f64 * block.furrow_length_m;
        self.pickers
            .iter()
            .map(|c| {
                let tray_m = c.pick_s.mean() * c.pick_speed_m_per_s.mean();
                let share = rate(c) / total_rate;
                (3.0 * share * block_m / tray_m.max(f64::MIN_POSITIVE)).ceil() as usize + 10
            })
            .max()
            .unwrap_or(10)
    }

    /// The harvest of one run: picker p's trays are exactly those [`Harvest::draw`] gives
    /// picker p from `seed` (its own random stream) with p's own distributions, so the
    /// harvest is the same whatever the carriers.
    pub fn harvest(&self, trays_per_picker: usize, seed: u64) -> Harvest {
        let trays = self
            .pickers
            .iter()
            .enumerate()
            .map(|(p, crew)| Harvest::picker_trays(crew, p, trays_per_picker, seed))
            .collect();
        Harvest {
            trays,
            fill_priors: self
                .pickers
                .iter()
                .map(CrewDistributions::fill_prior_or_default)
                .collect(),
        }
    }
}

/// [`super::monte_carlo`] for a [`PlannedCrew`]: `runs` harvests in parallel with seeds
/// `seed`, `seed + 1`, …; `progress` is called once per finished run.
pub fn monte_carlo_planned(
    block: &Block,
    crew: &PlannedCrew,
    setup: &RunSetup,
    runs: usize,
    seed: u64,
    progress: &(dyn Fn() + Sync),
) -> Result<RobotsReport, SimError> {
    crew.validate()?;
    super::metrics::check_runs(runs)?;
    let per_picker = crew.trays_per_picker(block);
    let metrics: Vec<RunMetrics> = (0..runs)
        .into_par_iter()
        .map(|i| {
            let s = seed.wrapping_add(i as u64);
            let outcome = run(block, &crew.harvest(per_picker, s), setup, s)?;
            progress();
            RunMetrics::of(&outcome)
                .ok_or_else(|| SimError::InvalidCrop("the block gave no full tray".into()))
        })
        .collect::<Result<_, _>>()?;
    Ok(summarise(*setup, &metrics))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robots::{Carriers, Distribution, Policy, peng_2021_crew};

    /// Pickers filling a tray over 20 m of furrow in these times.
    fn crew_of(fill_s: &[f64]) -> PlannedCrew {
        PlannedCrew {
            pickers: fill_s
                .iter()
                .map(|&mean| CrewDistributions {
                    pick_s: Distribution::Constant(mean),
                    pick_speed_m_per_s: Distribution::Constant(20.0 / mean),
                    ..peng_2021_crew()
                })
                .collect(),
        }
    }

    #[test]
    fn each_picker_keeps_their_own_fill_time_and_the_stream_harvest_draw_gives_them() {
        let crew = crew_of(&[200.0, 400.0]);
        let harvest = crew.harvest(5, 7);
        assert!(harvest.trays[0].iter().all(|t| t.pick_s == 200.0));
        assert!(harvest.trays[1].iter().all(|t| t.pick_s == 400.0));
        let alone = Harvest::draw(&crew.pickers[1], 2, 5, 7);
        assert_eq!(harvest.trays[1], alone.trays[1]);
    }

    #[test]
    fn each_pickers_own_fill_prior_reaches_the_harvest_and_the_others_get_the_default() {
        let mut crew = crew_of(&[200.0, 400.0]);
        let stored = crate::robots::FillPrior {
            mean_s: 380.0,
            sd_s: 45.0,
            trays: 12,
        };
        crew.pickers[1].fill_prior = Some(stored);
        let harvest = crew.harvest(5, 7);
        assert_eq!(harvest.fill_priors[1], stored);
        assert_eq!(
            harvest.fill_priors[0],
            crate::robots::FillPrior {
                mean_s: 200.0,
                sd_s: 0.0,
                trays: crate::robots::DEFAULT_PRIOR_TRAYS,
            }
        );
    }

    #[test]
    fn a_faster_crew_picks_a_block_sooner() {
        let block = Block {
            furrows: 6,
            furrow_length_m: 30.0,
            ..Block::peng_2021()
        };
        let manual = RunSetup::new(Policy::Manual, Carriers::None);
        let time = |fill: f64| {
            monte_carlo_planned(&block, &crew_of(&[fill; 3]), &manual, 2, 1, &|| {})
                .unwrap()
                .block_time_s
                .mean
        };
        assert!(time(150.0) < time(300.0));
    }
}
