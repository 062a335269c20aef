//! Where a kind's columns are in one file, and turning a row of cells into a record.

use chrono::NaiveDate;

use crate::Record;
use crate::cell::Cells;
use crate::error::FileProblem;
use crate::forms::DateForms;
use crate::header::{Column, Header};
use crate::kind::Kind;
use crate::options::{ReadOptions, WeightUnit};
use crate::read_as::UnitSource;
use crate::records::{
    CheckIn, FieldRecord, LONGEST_SPELL_S, TimesheetSpell, WorkerListEntry, YieldEstimate,
};
use crate::value::find_iso_week;
use crate::value::{self, Conventions};

/// The columns of one kind of file, by position.
#[derive(Clone, Debug)]
pub(crate) enum Layout {
    CheckIns {
        worker: usize,
        field: usize,
        weight: usize,
        unit: WeightUnit,
        when: When,
    },
    YieldEstimates {
        date: usize,
        field: usize,
        estimate: usize,
        unit: WeightUnit,
        team_leader: Option<usize>,
    },
    Workers {
        worker: usize,
        name: Option<usize>,
        available: Option<usize>,
        week: Option<usize>,
        /// The week for rows whose week cell is empty or absent.
        default_week: Option<NaiveDate>,
    },
    Fields {
        id: usize,
        name: Option<usize>,
        fruit: usize,
        team_leader: Option<usize>,
        rows: usize,
        row_length: usize,
        row_spacing: usize,
        stations: Option<usize>,
    },
    Timesheets {
        worker: usize,
        date: usize,
        clock_in: usize,
        clock_out: usize,
        break_min: Option<usize>,
    },
}

/// Where a check-in's date and time come from.
#[derive(Clone, Copy, Debug)]
pub(crate) enum When {
    /// Separate `Date` and `Time` columns.
    Split { date: usize, time: usize },
    /// One `Timestamp` column.
    Timestamp(usize),
}

/// Collects the columns a layout needs, noting those missing.
struct Needs<'h> {
    header: &'h Header,
    missing: Vec<&'static str>,
}

impl Needs<'_> {
    fn required(&mut self, column: Column) -> usize {
        self.header.index(column).unwrap_or_else(|| {
            self.missing.push(column.title());
            0
        })
    }

    fn finish(self, layout: Layout) -> Result<Layout, FileProblem> {
        if self.missing.is_empty() {
            Ok(layout)
        } else {
            Err(FileProblem::MissingColumns {
                missing: self.missing,
                found: self.header.names.clone(),
            })
        }
    }
}

impl Layout {
    /// The layout of `kind` in a file with `header`. The worker list's week comes from
    /// a `Week` column, else `options.week_start`, else the file name
    /// (`workers_week_2021-W18.csv`); with none of these the file cannot be read.
    pub(crate) fn new(
        kind: Kind,
        header: &Header,
        options: &ReadOptions,
        file_name: &str,
    ) -> Result<Layout, FileProblem> {
        let mut needs = Needs {
            header,
            missing: Vec::new(),
        };
        let optional = |column| header.index(column);
        // Only check-ins and yield estimates read a unit; the others ignore it.
        let unit = weight_unit(kind, header, options).map_or(WeightUnit::Grams, |(unit, _)| unit);
        let layout = match kind {
            Kind::CheckIns => {
                let worker = needs.required(Column::WorkerId);
                let field = needs.required(Column::FieldId);
                let weight = needs.required(Column::Weight);
                let when = match (
                    optional(Column::Date),
                    optional(Column::Time),
                    optional(Column::Timestamp),
                ) {
                    (Some(date), Some(time), _) => When::Split { date, time },
                    (_, _, Some(stamp)) => When::Timestamp(stamp),
                    (Some(_), None, None) => {
                        needs.required(Column::Time);
                        When::Timestamp(0)
                    }
                    (None, _, None) => {
                        needs.required(Column::Date);
                        When::Timestamp(0)
                    }
                };
                Layout::CheckIns {
                    worker,
                    field,
                    weight,
                    unit,
                    when,
                }
            }
            Kind::YieldEstimates => Layout::YieldEstimates {
                date: needs.required(Column::Date),
                field: needs.required(Column::FieldId),
                estimate: needs.required(Column::EstimatedYield),
                unit,
                team_leader: optional(Column::TeamLeader),
            },
            Kind::Workers => {
                let worker = needs.required(Column::WorkerId);
                let week = optional(Column::Week);
                let default_week = options
                    .week_start
                    .map(value::monday_of)
                    .or_else(|| find_iso_week(file_name));
                if needs.missing.is_empty() && week.is_none() && default_week.is_none() {
                    return Err(FileProblem::NoWeek);
                }
                Layout::Workers {
                    worker,
                    name: optional(Column::Name),
                    available: optional(Column::Available),
                    week,
                    default_week,
                }
            }
            Kind::Fields => Layout::Fields {
                id: needs.required(Column::FieldId),
                name: optional(Column::Name),
                fruit: needs.required(Column::Fruit),
                team_leader: optional(Column::TeamLeader),
                rows: needs.required(Column::Rows),
                row_length: needs.required(Column::RowLength),
                row_spacing: needs.required(Column::RowSpacing),
                stations: optional(Column::Stations),
            },
            Kind::Timesheets => Layout::Timesheets {
                worker: needs.required(Column::WorkerId),
                date: needs.required(Column::Date),
                clock_in: needs.required(Column::ClockIn),
                clock_out: needs.required(Column::ClockOut),
                break_min: optional(Column::BreakMinutes),
            },
        };
        needs.finish(layout)
    }

    /// The record a row holds, or every problem with it joined by `; `. The forms of the
    /// dates read are noted in `date_forms`.
    pub(crate) fn record(
        &self,
        cells: &impl Cells,
        conventions: &Conventions,
        date_forms: &mut DateForms,
    ) -> Result<Record, String> {
        let mut problems = Problems::default();
        let p = &mut problems;
        let mut dated = |column: usize| {
            if let Some(form) = value::date_form(&cells.cell(column), conventions) {
                date_forms.note(form);
            }
        };
        let record = match *self {
            Layout::CheckIns {
                worker,
                field,
                weight,
                unit,
                when,
            } => {
                let worker_id = p.take(value::id(&cells.cell(worker), "worker id"));
                let field_id = p.take(value::id(&cells.cell(field), "field id"));
                let weight_g = p.take(value::weight_g(&cells.cell(weight), unit, conventions));
                let when = match when {
                    When::Split { date, time } => {
                        let day = p.take(value::date(&cells.cell(date), conventions));
                        if day.is_some() {
                            dated(date);
                        }
                        let time = p.take(value::time(&cells.cell(time)));
                        day.zip(time)
                    }
                    When::Timestamp(stamp) => {
                        let when = p.take(value::timestamp(&cells.cell(stamp), conventions));
                        if when.is_some() {
                            dated(stamp);
                        }
                        when
                    }
                };
                (|| {
                    let (date, time_s) = when?;
                    Some(Record::CheckIn(CheckIn {
                        worker_id: worker_id?,
                        field_id: field_id?,
                        date,
                        time_s,
                        weight_g: weight_g?,
                    }))
                })()
            }
            Layout::YieldEstimates {
                date,
                field,
                estimate,
                unit,
                team_leader,
            } => {
                let day = p.take(value::date(&cells.cell(date), conventions));
                if day.is_some() {
                    dated(date);
                }
                let field_id = p.take(value::id(&cells.cell(field), "field id"));
                let estimate = p.take(value::yield_g(&cells.cell(estimate), unit, conventions));
                (|| {
                    Some(Record::YieldEstimate(YieldEstimate {
                        date: day?,
                        field_id: field_id?,
                        estimated_yield_g: estimate?,
                        team_leader: text(cells, team_leader),
                    }))
                })()
            }
            Layout::Workers {
                worker,
                name,
                available,
                week,
                default_week,
            } => {
                let worker_id = p.take(value::id(&cells.cell(worker), "worker id"));
                let is_available = match available {
                    Some(column) => p.take(value::available(&cells.cell(column))),
                    // A list without an availability column lists those expected.
                    None => Some(true),
                };
                let week = match week
                    .map(|column| (column, value::week(&cells.cell(column), conventions)))
                {
                    Some((_, Err(reason))) => p.take(Err(reason)),
                    Some((column, Ok(Some(week)))) => {
                        dated(column);
                        Some(week)
                    }
                    _ => default_week.or_else(|| p.take(Err("no week".to_owned()))),
                };
                (|| {
                    Some(Record::Worker(WorkerListEntry {
                        worker_id: worker_id?,
                        name: text(cells, name),
                        available: is_available?,
                        week_start: week?,
                    }))
                })()
            }
            Layout::Fields {
                id,
                name,
                fruit,
                team_leader,
                rows,
                row_length,
                row_spacing,
                stations,
            } => {
                let id = p.take(value::id(&cells.cell(id), "field id"));
                let fruit = p.take(value::fruit(&cells.cell(fruit)));
                let rows = p.take(value::positive_count(&cells.cell(rows), "rows"));
                let row_length_m = p.take(value::positive_metres(
                    &cells.cell(row_length),
                    "row length",
                ));
                let row_spacing_m = p.take(value::positive_metres(
                    &cells.cell(row_spacing),
                    "row spacing",
                ));
                let stations = match stations {
                    Some(column) => p.take(value::stations(&cells.cell(column))),
                    None => Some(Vec::new()),
                };
                (|| {
                    Some(Record::Field(FieldRecord {
                        id: id?,
                        name: text(cells, name),
                        fruit: fruit?,
                        team_leader: text(cells, team_leader),
                        rows: rows?,
                        row_length_m: row_length_m?,
                        row_spacing_m: row_spacing_m?,
                        stations: stations?,
                    }))
                })()
            }
            Layout::Timesheets {
                worker,
                date,
                clock_in,
                clock_out,
                break_min,
            } => {
                let worker_id = p.take(value::id(&cells.cell(worker), "worker id"));
                let day = p.take(value::date(&cells.cell(date), conventions));
                if day.is_some() {
                    dated(date);
                }
                let clock_in_s = p
                    .take(value::time(&cells.cell(clock_in)).map_err(|e| format!("clock-in: {e}")));
                let clock_out_s = p.take(match cells.cell(clock_out) {
                    crate::cell::Cell::Empty => Err(
                        "no clock-out (forgotten?): the day's hours are estimated from the scans"
                            .to_owned(),
                    ),
                    cell => value::time(&cell).map_err(|e| format!("clock-out: {e}")),
                });
                let break_min = match break_min {
                    Some(column) => p.take(value::minutes(&cells.cell(column), "break")),
                    None => Some(0),
                };
                if let (Some(clock_in_s), Some(clock_out_s), Some(break_min)) =
                    (clock_in_s, clock_out_s, break_min)
                {
                    p.take(spell_problem(clock_in_s, clock_out_s, break_min).map_or(Ok(()), Err));
                }
                (|| {
                    Some(Record::Timesheet(TimesheetSpell {
                        worker_id: worker_id?,
                        date: day?,
                        clock_in_s: clock_in_s?,
                        clock_out_s: clock_out_s?,
                        break_min: break_min?,
                    }))
                })()
            }
        };
        match record {
            Some(record) if problems.0.is_empty() => Ok(record),
            _ => Err(problems.0.join("; ")),
        }
    }
}

/// The unit of the weight (check-ins) or yield (estimates) column and where it came from:
/// the header's unit wins, then `options.weight_unit`, then grams for trays and kilograms
/// for yields. `None` for kinds without weights.
pub(crate) fn weight_unit(
    kind: Kind,
    header: &Header,
    options: &ReadOptions,
) -> Option<(WeightUnit, UnitSource)> {
    let (column, default) = match kind {
        Kind::CheckIns => (Column::Weight, WeightUnit::Grams),
        Kind::YieldEstimates => (Column::EstimatedYield, WeightUnit::Kilograms),
        Kind::Workers | Kind::Fields | Kind::Timesheets => return None,
    };
    Some(match (header.unit(column), options.weight_unit) {
        (Some(unit), _) => (unit, UnitSource::Header),
        (None, Some(unit)) => (unit, UnitSource::Given),
        (None, None) => (default, UnitSource::Default),
    })
}

/// What is wrong with a spell clocked in at `clock_in_s`, out at `clock_out_s`, with
/// `break_min` unpaid minutes: out before in (a night shift is two spells, one a day), longer
/// than [`LONGEST_SPELL_S`], or a break as long as the spell.
fn spell_problem(clock_in_s: u32, clock_out_s: u32, break_min: u32) -> Option<String> {
    let clock = |s: u32| format!("{}:{:02}", s / 3600, s / 60 % 60);
    if clock_out_s <= clock_in_s {
        Some(format!(
            "clock-out {} is not after clock-in {}",
            clock(clock_out_s),
            clock(clock_in_s)
        ))
    } else if clock_out_s - clock_in_s > LONGEST_SPELL_S {
        Some(format!(
            "a spell from {} to {} is longer than 16 hours",
            clock(clock_in_s),
            clock(clock_out_s)
        ))
    } else if break_min * 60 >= clock_out_s - clock_in_s {
        Some(format!(
            "a break of {break_min} min is as long as the spell from {} to {}",
            clock(clock_in_s),
            clock(clock_out_s)
        ))
    } else {
        None
    }
}

fn text(cells: &impl Cells, column: Option<usize>) -> Option<String> {
    column.and_then(|c| value::optional_text(&cells.cell(c)))
}

/// The reasons a row is rejected, in column order.
#[derive(Default)]
struct Problems(Vec<String>);

impl Problems {
    fn take<T>(&mut self, result: Result<T, String>) -> Option<T> {
        result.map_err(|reason| self.0.push(reason)).ok()
    }
}
