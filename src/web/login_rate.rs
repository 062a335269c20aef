//! How often one client address may try to log in: a bucket of [`BURST`] attempts per
//! address, refilled at [`PER_MINUTE`] a minute, kept in this server's memory. Past it a
//! login is answered 429 with `Retry-After` before anything else is done: no database, no
//! hash. The lockouts (`db::users`) count failures per login; this counts every attempt
//! from one place, however many logins it tries. Together with the hash slots (the bound on
//! all addresses at once, `hashing`), a storm from one machine is turned away cheaply.

use std::collections::HashMap;
use std::net::IpAddr;
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Instant;

/// Attempts one address may make at once.
pub(super) const BURST: f64 = 30.0;
/// Attempts one address regains a minute.
pub(super) const PER_MINUTE: f64 = 30.0;
/// Addresses kept at most; past it the full buckets (those not limiting anyone) are dropped.
const ADDRESSES_KEPT: usize = 10_000;

/// The buckets of the addresses seen lately.
#[derive(Clone, Debug, Default)]
pub(super) struct LoginRate(Arc<Mutex<HashMap<IpAddr, Bucket>>>);

#[derive(Clone, Copy, Debug)]
struct Bucket {
    attempts: f64,
    at: Instant,
}

impl LoginRate {
    /// Takes one attempt for `address` at `now`: `None` when it may go on, else the whole
    /// seconds until it may try again.
    pub(super) fn take(&self, address: IpAddr, now: Instant) -> Option<u64> {
        let mut buckets = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        if buckets.len() >= ADDRESSES_KEPT && !buckets.contains_key(&address) {
            buckets.retain(|_, bucket| refilled(*bucket, now) < BURST);
        }
        let bucket = buckets.entry(address).or_insert(Bucket {
            attempts: BURST,
            at: now,
        });
        let attempts = refilled(*bucket, now);
        if attempts >= 1.0 {
            *bucket = Bucket {
                attempts: attempts - 1.0,
                at: now,
            };
            None
        } else {
            Some(((1.0 - attempts) * 60.0 / PER_MINUTE).ceil() as u64)
        }
    }
}

/// The attempts `bucket` holds at `now`.
fn refilled(bucket: Bucket, now: Instant) -> f64 {
    let minutes = now.saturating_duration_since(bucket.at).as_secs_f64() / 60.0;
    (bucket.attempts + minutes * PER_MINUTE).min(BURST)
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use super::*;

    #[test]
    fn an_address_gets_its_burst_then_one_attempt_every_two_seconds_and_others_are_untouched() {
        let rate = LoginRate::default();
        let (here, there) = (IpAddr::from([10, 0, 0, 1]), IpAddr::from([10, 0, 0, 2]));
        let start = Instant::now();
        for attempt in 0..30 {
            assert_eq!(rate.take(here, start), None, "attempt {attempt}");
        }
        assert_eq!(rate.take(here, start), Some(2));
        assert_eq!(
            rate.take(there, start),
            None,
            "another address has its own bucket"
        );
        assert_eq!(rate.take(here, start + Duration::from_secs(1)), Some(1));
        assert_eq!(rate.take(here, start + Duration::from_secs(2)), None);
        assert_eq!(rate.take(here, start + Duration::from_secs(2)), Some(2));
    }
}
