//! Results kept in memory by the stored data they were worked out from: the Pay page, the
//! day-after page and the overview's season top-up each read every check-in and timesheet
//! spell of their range (a week of a 600-worker farm is 0.2 s of work), and are opened far
//! more often than what they read changes.
//!
//! A result is served only for the exact [`pay_fingerprint`] it was kept under: the data's
//! version (`db::overview::data_version`: the newest import — every import, `--replace` and
//! timesheet writes one — and the experts' overrides) and the newest audit event (every pay
//! rule, setting and hours correction writes one in its own transaction). Callers read the
//! fingerprint *before* they work the result out, so a change racing with the work can only
//! make a kept result newer than its fingerprint, never older.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, PoisonError};

use crate::db::overview::data_version;
use crate::db::{Db, audit};
use crate::error::Result;

/// Results kept at most; when full, the store starts again empty (it refills on demand).
const KEPT: usize = 64;

/// Results by key, each with the fingerprint it was worked out at.
#[derive(Clone, Debug)]
pub(super) struct Kept<V>(Arc<Mutex<HashMap<String, (String, V)>>>);

impl<V> Default for Kept<V> {
    fn default() -> Self {
        Kept(Arc::default())
    }
}

impl<V: Clone> Kept<V> {
    /// The result kept under `key` at exactly `fingerprint`.
    pub(super) fn get(&self, key: &str, fingerprint: &str) -> Option<V> {
        let kept = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        kept.get(key)
            .filter(|(at, _)| at == fingerprint)
            .map(|(_, value)| value.clone())
    }

    /// The result kept under `key` at whatever fingerprint, with that fingerprint.
    pub(super) fn latest(&self, key: &str) -> Option<(String, V)> {
        let kept = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        kept.get(key).cloned()
    }

    /// Keeps `value` under `key` at `fingerprint`.
    pub(super) fn put(&self, key: String, fingerprint: String, value: V) {
        let mut kept = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        if kept.len() >= KEPT && !kept.contains_key(&key) {
            kept.clear();
        }
        kept.insert(key, (fingerprint, value));
    }
}

/// What pay is worked out from, as one string: see the module doc.
pub(super) async fn pay_fingerprint(db: &Db) -> Result<String> {
    let newest_event = audit::latest(db, None, 1)
        .await?
        .first()
        .map_or(0, |e| e.id);
    Ok(format!("{}/{newest_event}", data_version(db).await?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_result_is_served_only_at_its_fingerprint_and_a_full_store_starts_again() {
        let kept: Kept<u32> = Kept::default();
        kept.put("pay/mira".into(), "7/3".into(), 1);
        assert_eq!(kept.get("pay/mira", "7/3"), Some(1));
        assert_eq!(kept.get("pay/mira", "7/4"), None, "a newer event");
        assert_eq!(kept.get("pay/ana", "7/3"), None, "another key");
        assert_eq!(kept.latest("pay/mira"), Some(("7/3".to_owned(), 1)));
        for i in 0..KEPT {
            kept.put(format!("k{i}"), "7/3".into(), 2);
        }
        assert_eq!(kept.get("pay/mira", "7/3"), None, "cleared when full");
    }
}
