//! Rendered pages kept in memory by the plan version they show, so that a page opened by
//! many people at once (the plan page of 600 workers, a team leader's page) is one small
//! read of the version instead of a full load and render each time.
//!
//! Correctness rests on the plan's `version` column (migration 0007), which a trigger bumps
//! on every change of the plan, its teams, members, fields, absences or runner splits: a
//! page is served from memory only for the exact version it was rendered from, and only to
//! the same user (the page names who is signed in). Callers read the version *before* they
//! load what they render, so that a change racing with a render can only make the stored
//! page newer than its version, never older.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, PoisonError};

use axum::body::Bytes;

use crate::db::users::User;
use crate::i18n::Lang;

/// Pages kept at most; when full, the cache starts again empty (it refills on demand).
const KEPT_PAGES: usize = 256;

/// What a cached page is: a page kind (e.g. `"plan"`), the plan id and a number the kind
/// chooses (a team's position; 0 for the whole plan).
pub(super) type PageKey = (&'static str, i64, i64);

/// Rendered pages by what they show and who they were rendered for.
#[derive(Clone, Debug, Default)]
pub(super) struct PageCache(Arc<Mutex<HashMap<Kept, Entry>>>);

/// A kept page: what it shows, whom it was rendered for (their id) and in which language.
type Kept = (PageKey, i64, &'static str);

#[derive(Debug)]
struct Entry {
    version: i64,
    user: User,
    html: Bytes,
}

impl PageCache {
    /// The page rendered for `user` in `lang` from this `version`, if it is kept.
    pub(super) fn get(&self, key: PageKey, user: &User, lang: Lang, version: i64) -> Option<Bytes> {
        self.lock()
            .get(&(key, user.id, lang.code()))
            .filter(|entry| entry.version == version && entry.user == *user)
            .map(|entry| entry.html.clone())
    }

    /// Keeps the page rendered for `user` in `lang` from `version`, replacing any older one.
    pub(super) fn insert(&self, key: PageKey, user: &User, lang: Lang, version: i64, html: Bytes) {
        let mut pages = self.lock();
        if pages.len() >= KEPT_PAGES {
            pages.clear();
        }
        pages.insert(
            (key, user.id, lang.code()),
            Entry {
                version,
                user: user.clone(),
                html,
            },
        );
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<Kept, Entry>> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner)
    }
}
