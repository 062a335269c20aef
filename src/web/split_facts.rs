//! What the plan page keeps in memory of the stored splits it has shown (beside
//! [`super::page_cache`], which keeps whole pages).

use std::collections::HashMap;
use std::sync::{Arc, Mutex, PoisonError};

use crate::db::runner_splits::{self, Detail};
use crate::error::Error;
use crate::team::split::SplitSummary;

/// What the plan page shows of a stored field plan: its finish and who runs.
#[derive(Clone, Debug)]
pub(super) struct PlanFacts {
    /// When the team is expected to finish, seconds after the start.
    pub(super) finish_s: f64,
    /// Who runs.
    pub(super) runners: Vec<String>,
}

/// Field plans' facts kept at most; then they are read again as the page needs them.
const KEPT_FACTS: usize = 10_000;

/// The key of a stored split: plan, position, members, when computed.
type SplitKey = (i64, i32, Vec<String>, String);

/// The [`PlanFacts`] of the stored splits the plan page has shown: a split is stored once and
/// viewed often, and its field plan is tens of kilobytes of JSON per team, too much to read
/// and parse on every view.
#[derive(Clone, Debug, Default)]
pub(super) struct SplitFacts(Arc<Mutex<HashMap<SplitKey, PlanFacts>>>);

impl SplitFacts {
    /// The facts of `split` of plan `plan_id`, reading its field plan when they are not kept.
    pub(super) async fn of(
        &self,
        db: &crate::db::Db,
        plan_id: i64,
        split: &SplitSummary,
    ) -> Result<Option<PlanFacts>, Error> {
        let key = (
            plan_id,
            split.position,
            split.members.clone(),
            split.computed_at.clone(),
        );
        if let Some(facts) = self.lock().get(&key) {
            return Ok(Some(facts.clone()));
        }
        let stored = runner_splits::find(db, plan_id, split.position, Detail::FieldPlan).await?;
        // Stored again since the summary was read: its job was shown as running just before,
        // so the page looks again (job.js) and the next view reads the new one.
        let Some(stored) =
            stored.filter(|s| s.members == split.members && s.computed_at == split.computed_at)
        else {
            return Ok(None);
        };
        let plan = stored.field_plan;
        let facts = PlanFacts {
            finish_s: plan.finish_s,
            runners: plan.runner_ids().into_iter().map(str::to_owned).collect(),
        };
        let mut kept = self.lock();
        if kept.len() >= KEPT_FACTS {
            kept.clear();
        }
        kept.insert(key, facts.clone());
        Ok(Some(facts))
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<SplitKey, PlanFacts>> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner)
    }
}
