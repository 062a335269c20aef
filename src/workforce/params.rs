//! The worker model's parameters, as a validated builder in the style of linfa.

use linfa::ParamGuard;

use super::{LevelOverride, MeasuredSpeed, ModelError, PickingDay, WorkerModel};

/// Checked parameters of the worker model; made by [`WorkerModelParams::check`].
#[derive(Clone, Debug, PartialEq)]
pub struct WorkerModelValidParams {
    levels: usize,
    default_factor: f64,
    fallback_speed_g_per_s: f64,
    seed: u64,
    max_iterations: u64,
}

/// Parameters of the worker model (§3.1), unchecked until [`ParamGuard::check`] or
/// [`WorkerModelParams::fit`].
#[derive(Clone, Debug, PartialEq)]
pub struct WorkerModelParams(WorkerModelValidParams);

impl Default for WorkerModelParams {
    fn default() -> Self {
        Self::new()
    }
}

impl WorkerModelParams {
    /// The paper's settings: 6 levels (§3.1), unknown pairs at 80 % of the level-0 centre,
    /// 1 g/s for a fruit nobody has a speed for yet, seed 0, at most 300 k-means iterations.
    pub fn new() -> Self {
        Self(WorkerModelValidParams {
            levels: 6,
            default_factor: 0.8,
            fallback_speed_g_per_s: 1.0,
            seed: 0,
            max_iterations: 300,
        })
    }

    /// The number of k-means clusters (expertise levels 0..levels−1) per fruit; fewer are
    /// used when a fruit has fewer distinct measured speeds.
    pub fn levels(mut self, levels: usize) -> Self {
        self.0.levels = levels;
        self
    }

    /// The default speed of an unknown worker–fruit pair, as a fraction of the fruit's
    /// level-0 centre (strictly between 0 and 1, so it lies below level 0).
    pub fn default_factor(mut self, factor: f64) -> Self {
        self.0.default_factor = factor;
        self
    }

    /// The default speed for a fruit with no measured speed at all, in g/s.
    pub fn fallback_speed_g_per_s(mut self, speed_g_per_s: f64) -> Self {
        self.0.fallback_speed_g_per_s = speed_g_per_s;
        self
    }

    /// The seed of the k-means initialisation; the same seed gives the same model.
    pub fn seed(mut self, seed: u64) -> Self {
        self.0.seed = seed;
        self
    }

    /// The most k-means iterations per run.
    pub fn max_iterations(mut self, max_iterations: u64) -> Self {
        self.0.max_iterations = max_iterations;
        self
    }

    /// Checks the parameters, then builds the model from per-day aggregates and a manager's
    /// level overrides (see [`WorkerModelValidParams::fit`]).
    pub fn fit(
        &self,
        days: &[PickingDay],
        overrides: &[LevelOverride],
    ) -> Result<WorkerModel, ModelError> {
        self.check_ref()?.fit(days, overrides)
    }

    /// Checks the parameters, then builds the model from measured speeds (see
    /// [`WorkerModelValidParams::fit_measured`]).
    pub fn fit_measured(
        &self,
        measured: &[MeasuredSpeed],
        overrides: &[LevelOverride],
    ) -> Result<WorkerModel, ModelError> {
        self.check_ref()?.fit_measured(measured, overrides)
    }
}

impl ParamGuard for WorkerModelParams {
    type Checked = WorkerModelValidParams;
    type Error = ModelError;

    fn check_ref(&self) -> Result<&Self::Checked, Self::Error> {
        let params = &self.0;
        if !(1..=100).contains(&params.levels) {
            Err(ModelError::Levels(params.levels))
        } else if !(params.default_factor > 0.0 && params.default_factor < 1.0) {
            Err(ModelError::DefaultFactor(params.default_factor))
        } else if !(params.fallback_speed_g_per_s.is_finite()
            && params.fallback_speed_g_per_s > 0.0)
        {
            Err(ModelError::FallbackSpeed(params.fallback_speed_g_per_s))
        } else if params.max_iterations == 0 {
            Err(ModelError::Iterations)
        } else {
            Ok(params)
        }
    }

    fn check(self) -> Result<Self::Checked, Self::Error> {
        self.check_ref()?;
        Ok(self.0)
    }
}

impl WorkerModelValidParams {
    /// The most expertise levels per fruit.
    pub fn levels(&self) -> usize {
        self.levels
    }

    /// The default speed's fraction of the level-0 centre.
    pub fn default_factor(&self) -> f64 {
        self.default_factor
    }

    /// The default speed for a fruit with no measured speed, in g/s.
    pub fn fallback_speed_g_per_s(&self) -> f64 {
        self.fallback_speed_g_per_s
    }

    /// The k-means seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The most k-means iterations per run.
    pub fn max_iterations(&self) -> u64 {
        self.max_iterations
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_valid_and_follow_the_paper() {
        let params = WorkerModelParams::new().check().unwrap();
        assert_eq!(params.levels(), 6);
        assert_eq!(params.default_factor(), 0.8);
    }

    #[test]
    fn out_of_range_parameters_are_refused_with_their_value() {
        let cases = [
            (WorkerModelParams::new().levels(0), ModelError::Levels(0)),
            (
                WorkerModelParams::new().levels(101),
                ModelError::Levels(101),
            ),
            (
                WorkerModelParams::new().default_factor(1.0),
                ModelError::DefaultFactor(1.0),
            ),
            (
                WorkerModelParams::new().default_factor(0.0),
                ModelError::DefaultFactor(0.0),
            ),
            (
                WorkerModelParams::new().fallback_speed_g_per_s(f64::INFINITY),
                ModelError::FallbackSpeed(f64::INFINITY),
            ),
            (
                WorkerModelParams::new().max_iterations(0),
                ModelError::Iterations,
            ),
        ];
        for (params, error) in cases {
            assert_eq!(params.check(), Err(error));
        }
        assert!(
            WorkerModelParams::new()
                .default_factor(f64::NAN)
                .check()
                .is_err()
        );
    }
}
