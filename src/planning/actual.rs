//! The teams the farm deployed, recovered from a day's check-ins (§4.1.1, §4.3 "Actual").

use std::collections::{BTreeMap, BTreeSet};

use chrono::NaiveDate;
use importers::CheckIn;
use serde::Serialize;

use super::smoothing::gap;
use super::{Allocation, TeamWork};

/// Metrics of the actual teams measured on the clock rather than with the model.
///
/// A team's observed time runs from the first to the last check-in on its fields. It misses
/// the picking of the day's first trays (begun before any check-in, §3.1), so it runs a little
/// short of the true working time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ObservedMetrics {
    /// The first check-in of the day to the last, over every team's fields, in seconds (§4.2).
    pub execution_time_s: f64,
    /// Σ over teams of team size × the team's observed time, in seconds.
    pub staff_time_s: f64,
    /// The longest minus the shortest observed team time, over teams with check-ins.
    pub max_min_ept_s: f64,
}

/// The farm's own teams on a date.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ActualTeams {
    /// Who was in which team, aligned with the day's teams.
    pub allocation: Allocation,
    /// Each team's observed time (first to last check-in on its fields), if it checked in.
    pub observed_ept_s: Vec<Option<f64>>,
    /// The day's observed metrics.
    pub observed: ObservedMetrics,
    /// Workers who checked in only on fields outside the day's teams, so belong to no team.
    pub unmatched_workers: Vec<String>,
}

/// One worker's check-ins on one field on one date, aggregated: all that the actual teams
/// need of them (`db::field_days` stores these, so a replay reads no check-in).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldDay {
    /// The worker.
    pub worker_id: String,
    /// The field.
    pub field_id: String,
    /// Trays the worker checked in on the field that date.
    pub trays: u32,
    /// The first check-in's time, seconds since midnight.
    pub first_time_s: u32,
    /// The last check-in's time, seconds since midnight.
    pub last_time_s: u32,
}

/// The check-ins of `date` aggregated per worker and field, sorted by worker then field
/// (check-ins of other dates are ignored).
pub fn field_days(date: NaiveDate, check_ins: &[CheckIn]) -> Vec<FieldDay> {
    let mut days: BTreeMap<(&str, &str), FieldDay> = BTreeMap::new();
    for check_in in check_ins.iter().filter(|c| c.date == date) {
        let day = days
            .entry((&check_in.worker_id, &check_in.field_id))
            .or_insert_with(|| FieldDay {
                worker_id: check_in.worker_id.clone(),
                field_id: check_in.field_id.clone(),
                trays: 0,
                first_time_s: check_in.time_s,
                last_time_s: check_in.time_s,
            });
        day.trays += 1;
        day.first_time_s = day.first_time_s.min(check_in.time_s);
        day.last_time_s = day.last_time_s.max(check_in.time_s);
    }
    days.into_values().collect()
}

/// Recovers the day's teams from its check-ins: a worker belongs to the team on whose fields
/// they checked in the most trays that date (ties: the team of their earliest such check-in,
/// then the earlier team), since a worker is in one team a day but may help another briefly.
/// Check-ins of other dates are ignored.
pub fn actual_teams(date: NaiveDate, teams: &[TeamWork], check_ins: &[CheckIn]) -> ActualTeams {
    actual_teams_of(teams, &field_days(date, check_ins))
}

/// [`actual_teams`] from the day's check-ins aggregated per worker and field (`days`, all of
/// one date): the same teams, without the check-ins themselves.
pub fn actual_teams_of(teams: &[TeamWork], days: &[FieldDay]) -> ActualTeams {
    let team_of_field: BTreeMap<&str, usize> = teams
        .iter()
        .enumerate()
        .flat_map(|(t, team)| team.fields.iter().map(move |f| (f.field_id.as_str(), t)))
        .collect();
    // Per worker and team: (trays, earliest time); per team: (first, last) time.
    let mut tallies: BTreeMap<&str, BTreeMap<usize, (usize, u32)>> = BTreeMap::new();
    let mut spans: Vec<Option<(u32, u32)>> = vec![None; teams.len()];
    let mut unmatched: BTreeSet<&str> = BTreeSet::new();
    for day in days {
        let Some(&team) = team_of_field.get(day.field_id.as_str()) else {
            unmatched.insert(&day.worker_id);
            continue;
        };
        let tally = tallies
            .entry(&day.worker_id)
            .or_default()
            .entry(team)
            .or_insert((0, day.first_time_s));
        tally.0 += day.trays as usize;
        tally.1 = tally.1.min(day.first_time_s);
        let span = spans[team].get_or_insert((day.first_time_s, day.last_time_s));
        *span = (span.0.min(day.first_time_s), span.1.max(day.last_time_s));
    }
    let mut members = vec![Vec::new(); teams.len()];
    for (worker, per_team) in &tallies {
        unmatched.remove(worker);
        if let Some((&team, _)) = per_team
            .iter()
            .max_by(|(ta, (na, ea)), (tb, (nb, eb))| na.cmp(nb).then(eb.cmp(ea)).then(tb.cmp(ta)))
        {
            members[team].push((*worker).to_owned());
        }
    }
    let observed_ept_s: Vec<Option<f64>> = spans
        .iter()
        .map(|span| span.map(|(first, last)| f64::from(last - first)))
        .collect();
    ActualTeams {
        observed: observed_metrics(&spans, &observed_ept_s, &members),
        allocation: Allocation { members },
        observed_ept_s,
        unmatched_workers: unmatched.into_iter().map(str::to_owned).collect(),
    }
}

fn observed_metrics(
    spans: &[Option<(u32, u32)>],
    times: &[Option<f64>],
    members: &[Vec<String>],
) -> ObservedMetrics {
    let first = spans.iter().flatten().map(|s| s.0).min();
    let last = spans.iter().flatten().map(|s| s.1).max();
    let known = times.iter().flatten().copied();
    let longest = known.clone().fold(f64::NEG_INFINITY, f64::max);
    let shortest = known.fold(f64::INFINITY, f64::min);
    ObservedMetrics {
        execution_time_s: match (first, last) {
            (Some(first), Some(last)) => f64::from(last - first),
            _ => 0.0,
        },
        staff_time_s: members
            .iter()
            .zip(times)
            .map(|(m, time)| m.len() as f64 * time.unwrap_or(0.0))
            .sum(),
        max_min_ept_s: if longest.is_finite() {
            gap(longest, shortest)
        } else {
            0.0
        },
    }
}

#[cfg(test)]
mod tests {
    use importers::Fruit;

    use super::*;
    use crate::planning::FieldWork;

    fn date() -> NaiveDate {
        NaiveDate::from_ymd_opt(2021, 6, 1).unwrap()
    }

    fn team(leader: &str, fields: &[&str]) -> TeamWork {
        TeamWork {
            team_leader: leader.into(),
            fields: fields
                .iter()
                .map(|f| FieldWork {
                    field_id: (*f).into(),
                    fruit: Fruit::Strawberry,
                    estimated_yield_g: 10_000,
                })
                .collect(),
        }
    }

    fn tray(worker: &str, field: &str, time_s: u32) -> CheckIn {
        CheckIn {
            worker_id: worker.into(),
            field_id: field.into(),
            date: date(),
            time_s,
            weight_g: 4_000,
        }
    }

    #[test]
    fn workers_join_the_team_where_they_checked_in_most_and_times_come_from_the_clock() {
        let teams = [team("Ana", &["F1", "F2"]), team("Ben", &["F3"])];
        let mut check_ins = vec![
            tray("w1", "F1", 28_000),
            tray("w1", "F2", 30_000),
            tray("w1", "F3", 29_000),
            tray("w2", "F3", 27_000),
            tray("w2", "F3", 33_000),
            tray("w3", "F9", 31_000),
        ];
        check_ins.push(CheckIn {
            date: date().succ_opt().unwrap(),
            ..tray("w4", "F1", 1)
        });
        let actual = actual_teams(date(), &teams, &check_ins);
        // w1: two trays for Ana, one for Ben → Ana. w2: Ben. w3 picked only F9 (no team).
        assert_eq!(
            actual.allocation.members,
            vec![vec!["w1".to_string()], vec!["w2".to_string()]]
        );
        assert_eq!(actual.unmatched_workers, vec!["w3".to_string()]);
        // Ana's fields: 28 000–30 000 → 2 000 s. Ben's: 27 000–33 000 → 6 000 s.
        assert_eq!(actual.observed_ept_s, vec![Some(2_000.0), Some(6_000.0)]);
        assert_eq!(
            actual.observed,
            ObservedMetrics {
                execution_time_s: 6_000.0,
                staff_time_s: 8_000.0,
                max_min_ept_s: 4_000.0,
            }
        );
    }

    #[test]
    fn a_tie_in_trays_goes_to_the_team_of_the_earliest_check_in() {
        let teams = [team("Ana", &["F1"]), team("Ben", &["F3"])];
        let check_ins = [tray("w1", "F1", 30_000), tray("w1", "F3", 29_000)];
        let actual = actual_teams(date(), &teams, &check_ins);
        assert_eq!(
            actual.allocation.members,
            vec![Vec::<String>::new(), vec!["w1".to_string()]]
        );
    }
}
