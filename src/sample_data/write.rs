//! Writes a [`Season`] as the files a farm sends, plus `truth/`. Every number is written
//! with a fixed format and every list in a fixed order, so the same season gives the same
//! bytes.

use std::fmt::Write as _;
use std::fs::{self, File};
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use chrono::{Datelike, Days, NaiveDate};
use importers::Fruit;
use rust_xlsxwriter::{DocProperties, ExcelDateTime, Format, Workbook, XlsxError};
use serde::Serialize;

use super::season::{Day, Season, TrayScan};

/// What a written file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FileKind {
    /// `fields.csv`, the field map.
    Fields,
    /// `checkins_YYYY-MM-DD.csv`, one nightly export per picking day, and
    /// `checkins_YYYY-MM-DD_morning.csv`, the season's last day's morning push
    /// ([`MORNING_PUSH_UNTIL_S`]).
    CheckIns,
    /// `checkins.xlsx`, the first weeks again as one workbook.
    CheckInsXlsx,
    /// `yields_YYYY-MM-DD.csv`, the evening sheet for that picking date.
    YieldEstimates,
    /// `workers_week_YYYY-Www.csv`, the weekly list.
    WorkerList,
    /// `timesheet_YYYY-MM-DD.csv`, the time clock's export of that day.
    Timesheets,
    /// A file under `truth/`.
    Truth,
}

/// One file written.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct WrittenFile {
    /// The path relative to the output folder, with `/` separators.
    pub path: String,
    /// What it holds.
    pub kind: FileKind,
    /// Data rows (header excluded).
    pub rows: usize,
    /// Size in bytes.
    pub bytes: u64,
}

/// Everything [`write_season`] wrote.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct WriteSummary {
    /// The files, in the order written.
    pub files: Vec<WrittenFile>,
}

impl WriteSummary {
    /// Data rows over all files of a kind.
    pub fn rows(&self, kind: FileKind) -> usize {
        self.files
            .iter()
            .filter(|f| f.kind == kind)
            .map(|f| f.rows)
            .sum()
    }

    /// Number of files of a kind.
    pub fn count(&self, kind: FileKind) -> usize {
        self.files.iter().filter(|f| f.kind == kind).count()
    }

    /// Total size of everything written, bytes.
    pub fn bytes(&self) -> u64 {
        self.files.iter().map(|f| f.bytes).sum()
    }
}

/// Why a season could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// A file or folder could not be created or written.
    #[error("{path}: {source}")]
    Io {
        /// The file concerned.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The XLSX writer failed.
    #[error("{path}: {source}")]
    Xlsx {
        /// The workbook concerned.
        path: PathBuf,
        /// What the XLSX writer said.
        source: XlsxError,
    },
    /// More check-ins in the XLSX weeks than a worksheet holds.
    #[error(
        "checkins.xlsx would need {rows} rows, more than a worksheet's {max}: use fewer --xlsx-weeks"
    )]
    XlsxTooLarge {
        /// Rows needed, header included.
        rows: usize,
        /// Rows a worksheet holds.
        max: usize,
    },
}

/// The morning push of the season's last day (`checkins_YYYY-MM-DD_morning.csv`) holds the
/// check-ins scanned up to and including this time, seconds since midnight (10:00:00): the
/// packhouse pushes what has been scanned by mid-morning, so that the demo's day can be shown
/// under way. Its rows are the full day's first rows, byte for byte, so importing the full
/// day's file afterwards counts them as duplicates and stores only the rest.
pub const MORNING_PUSH_UNTIL_S: u32 = 10 * 3600;

/// Rows in one worksheet.
const XLSX_MAX_ROWS: usize = 1_048_576;

/// The truth folder's own description of its files.
const TRUTH_README: &str = "\
# truth/: the latent values behind this season (not part of what a farm sends)

- workers.csv: WorkerID, Name, HomeTeamLeader, SecondTeamLeader (blank: none), StartDate
  (first day employed), LeaveDate (last day employed; blank: stays to the end),
  StrawberryGrowing (tabletop|ground; blank: picks no strawberries), NoShowRate, TrayBiasG.
- speeds.csv: WorkerID, Fruit, SpeedGPerS: the latent picking speed, the long-run rate at
  which the worker's check-ins accumulate while picking. A fruit the worker never picks has
  no row. Daily speeds vary mean-1 around it.
- fields.csv: FieldID, Fruit, Growing (tabletop|ground; blank for other fruits),
  TeamLeader, AreaM2.
- yields.csv: Date, FieldID, TeamLeader, EstimatedYieldKg (the evening sheet),
  ActualYieldG (ripe fruit there), PickedG (checked in; the actual yield up to tray
  rounding unless the team was missing or the day closed at 20:00).
- attendance.csv: Date, WorkerID, Expected (on the week's list as available), Came (yes|no):
  one row per worker expected or employed that day.
- teams.csv: Date, TeamLeader, Fields (picking order), Workers, StartTime, EndTime: the
  teams deployed; lists are ';'-separated.
";

/// How many files [`write_season`] writes for `season` (for a progress bar).
pub fn file_count(season: &Season) -> usize {
    let xlsx = usize::from(!xlsx_days(season).is_empty());
    let morning = usize::from(!season.days.is_empty());
    1 + 3 * season.days.len() + morning + season.weekly_lists.len() + xlsx + 7
}

/// Writes `season` into `dir` (created if missing), calling `on_file` after each file.
/// Files of the same name are replaced; nothing else in `dir` is touched.
pub fn write_season(
    season: &Season,
    dir: &Path,
    on_file: &mut dyn FnMut(&WrittenFile),
) -> Result<WriteSummary, WriteError> {
    let xlsx_days = xlsx_days(season);
    let xlsx_rows = 1 + xlsx_days.iter().map(|d| d.check_ins.len()).sum::<usize>();
    if xlsx_rows > XLSX_MAX_ROWS {
        return Err(WriteError::XlsxTooLarge {
            rows: xlsx_rows,
            max: XLSX_MAX_ROWS,
        });
    }
    let truth = dir.join("truth");
    fs::create_dir_all(&truth).map_err(|source| WriteError::Io {
        path: truth.clone(),
        source,
    })?;
    let mut out = Output {
        dir,
        summary: WriteSummary::default(),
        on_file,
    };
    out.csv("fields.csv", FileKind::Fields, |w| fields_csv(season, w))?;
    let last_date = season.days.last().map(|day| day.date);
    for day in &season.days {
        let date = iso(day.date);
        out.csv(&format!("checkins_{date}.csv"), FileKind::CheckIns, |w| {
            check_ins_csv(season, day, &day.check_ins, w)
        })?;
        if Some(day.date) == last_date {
            let morning: Vec<TrayScan> = day
                .check_ins
                .iter()
                .filter(|scan| scan.time_s <= MORNING_PUSH_UNTIL_S)
                .copied()
                .collect();
            out.csv(
                &format!("checkins_{date}_morning.csv"),
                FileKind::CheckIns,
                |w| check_ins_csv(season, day, &morning, w),
            )?;
        }
        out.csv(
            &format!("yields_{date}.csv"),
            FileKind::YieldEstimates,
            |w| yields_csv(day, w),
        )?;
        let first_day = day.date == season.days[0].date;
        out.csv(
            &format!("timesheet_{date}.csv"),
            FileKind::Timesheets,
            |w| timesheet_csv(season, day, first_day, w),
        )?;
    }
    for list in &season.weekly_lists {
        let name = format!(
            "workers_week_{}-W{:02}.csv",
            list.week.year(),
            list.week.week()
        );
        out.csv(&name, FileKind::WorkerList, |w| {
            w.write_record(["WorkerID", "Name", "Available"])?;
            for entry in &list.entries {
                let name = entry.name.as_deref().unwrap_or("");
                w.write_record([entry.worker_id.as_str(), name, yes_no(entry.available)])?;
            }
            Ok(list.entries.len())
        })?;
    }
    if !xlsx_days.is_empty() {
        out.xlsx(season, xlsx_days)?;
    }
    out.text("truth/README.md", TRUTH_README)?;
    let truth: [(&str, TruthWriter); 6] = [
        ("truth/workers.csv", truth_workers),
        ("truth/speeds.csv", truth_speeds),
        ("truth/fields.csv", truth_fields),
        ("truth/yields.csv", truth_yields),
        ("truth/attendance.csv", truth_attendance),
        ("truth/teams.csv", truth_teams),
    ];
    for (path, write) in truth {
        out.csv(path, FileKind::Truth, |w| write(season, w))?;
    }
    Ok(out.summary)
}

/// Writes one truth file's rows, returning how many.
type TruthWriter = fn(&Season, &mut CsvWriter) -> csv::Result<usize>;

/// The days of the first `xlsx_weeks` weeks (7 calendar days each from the first day).
fn xlsx_days(season: &Season) -> &[Day] {
    let Some(first) = season.days.first() else {
        return &[];
    };
    let end = first.date + Days::new(7 * season.params.xlsx_weeks as u64);
    let n = season.days.iter().take_while(|d| d.date < end).count();
    &season.days[..n]
}

type CsvWriter = csv::Writer<BufWriter<File>>;

struct Output<'a> {
    dir: &'a Path,
    summary: WriteSummary,
    on_file: &'a mut dyn FnMut(&WrittenFile),
}

impl Output<'_> {
    fn csv(
        &mut self,
        name: &str,
        kind: FileKind,
        body: impl FnOnce(&mut CsvWriter) -> csv::Result<usize>,
    ) -> Result<(), WriteError> {
        let path = self.dir.join(name);
        let io = |source| WriteError::Io {
            path: path.clone(),
            source,
        };
        let file = File::create(&path).map_err(io)?;
        let mut writer =
            csv::WriterBuilder::new().from_writer(BufWriter::with_capacity(1 << 16, file));
        let rows = body(&mut writer).map_err(|e| io(e.into()))?;
        let file = writer
            .into_inner()
            .map_err(|e| io(e.into_error()))?
            .into_inner()
            .map_err(|e| io(e.into_error()))?;
        let bytes = file.metadata().map_err(io)?.len();
        self.done(name, kind, rows, bytes);
        Ok(())
    }

    fn text(&mut self, name: &str, text: &str) -> Result<(), WriteError> {
        let path = self.dir.join(name);
        fs::write(&path, text).map_err(|source| WriteError::Io { path, source })?;
        self.done(name, FileKind::Truth, 0, text.len() as u64);
        Ok(())
    }

    fn xlsx(&mut self, season: &Season, days: &[Day]) -> Result<(), WriteError> {
        let name = "checkins.xlsx";
        let path = self.dir.join(name);
        let xlsx = |source| WriteError::Xlsx {
            path: path.clone(),
            source,
        };
        let rows = check_ins_xlsx(season, days, &path).map_err(xlsx)?;
        let bytes = fs::metadata(&path)
            .map_err(|source| WriteError::Io {
                path: path.clone(),
                source,
            })?
            .len();
        self.done(name, FileKind::CheckInsXlsx, rows, bytes);
        Ok(())
    }

    fn done(&mut self, name: &str, kind: FileKind, rows: usize, bytes: u64) {
        let file = WrittenFile {
            path: name.to_owned(),
            kind,
            rows,
            bytes,
        };
        (self.on_file)(&file);
        self.summary.files.push(file);
    }
}

fn iso(date: NaiveDate) -> String {
    date.format("%Y-%m-%d").to_string()
}

fn yes_no(value: bool) -> &'static str {
    if value { "yes" } else { "no" }
}

/// `HH:MM:SS` from seconds since midnight.
fn clock(buf: &mut String, seconds: u32) -> &str {
    buf.clear();
    let _ = write!(
        buf,
        "{:02}:{:02}:{:02}",
        seconds / 3600,
        seconds / 60 % 60,
        seconds % 60
    );
    buf
}

fn number(buf: &mut String, value: impl std::fmt::Display) -> &str {
    buf.clear();
    let _ = write!(buf, "{value}");
    buf
}

fn fields_csv(season: &Season, w: &mut CsvWriter) -> csv::Result<usize> {
    w.write_record([
        "FieldID",
        "Name",
        "Fruit",
        "TeamLeader",
        "Rows",
        "RowLengthM",
        "RowSpacingM",
        "Stations",
    ])?;
    for field in &season.fields {
        let r = &field.record;
        let stations = r
            .stations
            .iter()
            .map(|(x, y)| format!("{x:.1}:{y:.1}"))
            .collect::<Vec<_>>()
            .join(";");
        w.write_record([
            r.id.as_str(),
            r.name.as_deref().unwrap_or(""),
            r.fruit.as_str(),
            r.team_leader.as_deref().unwrap_or(""),
            &r.rows.to_string(),
            &format!("{:.1}", r.row_length_m),
            &format!("{:.1}", r.row_spacing_m),
            &stations,
        ])?;
    }
    Ok(season.fields.len())
}

/// A check-in export of `day` holding `scans` (all of the day's, or its morning's).
fn check_ins_csv(
    season: &Season,
    day: &Day,
    scans: &[TrayScan],
    w: &mut CsvWriter,
) -> csv::Result<usize> {
    w.write_record(["WorkerID", "FieldID", "Weight", "Date", "Time"])?;
    let date = iso(day.date);
    let (mut weight, mut time) = (String::new(), String::new());
    for scan in scans {
        w.write_record([
            season.workers[scan.worker as usize].id.as_str(),
            season.fields[scan.field as usize].record.id.as_str(),
            number(&mut weight, scan.weight_g),
            &date,
            clock(&mut time, scan.time_s),
        ])?;
    }
    Ok(scans.len())
}

/// Every `n`-th worker (by index, from the 14th) has no timesheet: the time clock lost them,
/// so their hours are estimated from the scans.
const NO_TIMESHEET_EVERY: usize = 20;

/// Every `n`-th worker (from the 4th) clocks out for lunch: two spells a day.
const TWO_SPELLS_EVERY: usize = 7;

/// The time clock's export of `day`, consistent with its scans: each worker who scanned clocks
/// in 10 minutes before their team starts and out 10 minutes after their last tray, with 30
/// unpaid minutes on a day over 6 hours (a break, or a clock-out and -in for lunch). A few
/// workers have no timesheet, and on the season's first day the first worker of the first team
/// forgot to clock out (an empty `Out`).
fn timesheet_csv(
    season: &Season,
    day: &Day,
    first_day: bool,
    w: &mut CsvWriter,
) -> csv::Result<usize> {
    w.write_record(["WorkerID", "Name", "Date", "In", "Out", "BreakMin"])?;
    let date = iso(day.date);
    let mut last_scan = vec![None; season.workers.len()];
    for scan in &day.check_ins {
        let last = &mut last_scan[scan.worker as usize];
        *last = Some(last.map_or(scan.time_s, |t: u32| t.max(scan.time_s)));
    }
    let minute_down = |s: u32| s / 60 * 60;
    let minute_up = |s: u32| s.div_ceil(60) * 60;
    let (mut clock_in, mut clock_out) = (String::new(), String::new());
    let mut rows = 0;
    let mut forgot = first_day;
    for team in &day.teams {
        for &worker in &team.workers {
            let Some(last) = last_scan[worker] else {
                continue;
            };
            if worker % NO_TIMESHEET_EVERY == 13 {
                continue;
            }
            let id = season.workers[worker].id.as_str();
            let name = season.workers[worker].name.as_str();
            let start_s = minute_down(team.start_s.saturating_sub(600));
            let end_s = minute_up(last + 600).min(86_340);
            if forgot {
                forgot = false;
                w.write_record([id, name, &date, clock(&mut clock_in, start_s), "", "0"])?;
                rows += 1;
                continue;
            }
            let long = end_s - start_s > 6 * 3600;
            if long && worker % TWO_SPELLS_EVERY == 3 {
                let lunch_s = minute_down(start_s + (end_s - start_s) / 2);
                w.write_record([
                    id,
                    name,
                    &date,
                    clock(&mut clock_in, start_s),
                    clock(&mut clock_out, lunch_s),
                    "0",
                ])?;
                w.write_record([
                    id,
                    name,
                    &date,
                    clock(&mut clock_in, lunch_s + 1800),
                    clock(&mut clock_out, end_s),
                    "0",
                ])?;
                rows += 2;
            } else {
                let break_min = if long { "30" } else { "0" };
                w.write_record([
                    id,
                    name,
                    &date,
                    clock(&mut clock_in, start_s),
                    clock(&mut clock_out, end_s),
                    break_min,
                ])?;
                rows += 1;
            }
        }
    }
    Ok(rows)
}

fn check_ins_xlsx(season: &Season, days: &[Day], path: &Path) -> Result<usize, XlsxError> {
    let mut workbook = Workbook::new();
    // A fixed creation time (the season's first day) keeps the file the same run to run.
    let created = ExcelDateTime::from_ymd(
        days[0].date.year() as u16,
        days[0].date.month() as u8,
        days[0].date.day() as u8,
    )?;
    workbook.set_properties(&DocProperties::new().set_creation_datetime(&created));
    let sheet = workbook.add_worksheet();
    sheet.set_name("Checkins")?;
    let date_format = Format::new().set_num_format("yyyy-mm-dd");
    let time_format = Format::new().set_num_format("hh:mm:ss");
    for (col, header) in ["WorkerID", "FieldID", "Weight", "Date", "Time"]
        .iter()
        .enumerate()
    {
        sheet.write_string(0, col as u16, *header)?;
    }
    let mut row = 1u32;
    for day in days {
        let date = ExcelDateTime::from_ymd(
            day.date.year() as u16,
            day.date.month() as u8,
            day.date.day() as u8,
        )?;
        for scan in &day.check_ins {
            let time = ExcelDateTime::from_hms(
                (scan.time_s / 3600) as u16,
                (scan.time_s / 60 % 60) as u8,
                scan.time_s % 60,
            )?;
            sheet.write_string(row, 0, &season.workers[scan.worker as usize].id)?;
            sheet.write_string(row, 1, &season.fields[scan.field as usize].record.id)?;
            sheet.write_number(row, 2, scan.weight_g)?;
            sheet.write_datetime_with_format(row, 3, &date, &date_format)?;
            sheet.write_datetime_with_format(row, 4, &time, &time_format)?;
            row += 1;
        }
    }
    workbook.save(path)?;
    Ok(row as usize - 1)
}

fn yields_csv(day: &Day, w: &mut CsvWriter) -> csv::Result<usize> {
    w.write_record(["Date", "FieldID", "EstimatedYieldKg", "TeamLeader"])?;
    let date = iso(day.date);
    for y in &day.yields {
        let e = &y.estimate;
        w.write_record([
            date.as_str(),
            e.field_id.as_str(),
            &(e.estimated_yield_g / 1000).to_string(),
            e.team_leader.as_deref().unwrap_or(""),
        ])?;
    }
    Ok(day.yields.len())
}

fn truth_workers(season: &Season, w: &mut CsvWriter) -> csv::Result<usize> {
    w.write_record([
        "WorkerID",
        "Name",
        "HomeTeamLeader",
        "SecondTeamLeader",
        "StartDate",
        "LeaveDate",
        "StrawberryGrowing",
        "NoShowRate",
        "TrayBiasG",
    ])?;
    let date_of = |day: usize| iso(season.days[day].date);
    for worker in &season.workers {
        w.write_record([
            worker.id.as_str(),
            &worker.name,
            &season.team_leaders[worker.home_leader],
            worker
                .second_leader
                .map_or("", |l| season.team_leaders[l].as_str()),
            &date_of(worker.start_day),
            &worker.leave_day.map(date_of).unwrap_or_default(),
            worker.strawberry_growing.map_or("", |g| g.as_str()),
            &format!("{:.4}", worker.no_show_rate),
            &format!("{:.1}", worker.tray_bias_g),
        ])?;
    }
    Ok(season.workers.len())
}

fn truth_speeds(season: &Season, w: &mut CsvWriter) -> csv::Result<usize> {
    w.write_record(["WorkerID", "Fruit", "SpeedGPerS"])?;
    let mut rows = 0;
    for worker in &season.workers {
        for fruit in Fruit::ALL {
            if let Some(speed) = worker.speed_g_per_s[fruit.index()] {
                w.write_record([worker.id.as_str(), fruit.as_str(), &format!("{speed:.4}")])?;
                rows += 1;
            }
        }
    }
    Ok(rows)
}

fn truth_fields(season: &Season, w: &mut CsvWriter) -> csv::Result<usize> {
    w.write_record(["FieldID", "Fruit", "Growing", "TeamLeader", "AreaM2"])?;
    for field in &season.fields {
        w.write_record([
            field.record.id.as_str(),
            field.record.fruit.as_str(),
            field.crop.growing().map_or("", |g| g.as_str()),
            &season.team_leaders[field.team_leader],
            &format!("{:.1}", field.area_m2()),
        ])?;
    }
    Ok(season.fields.len())
}

fn truth_yields(season: &Season, w: &mut CsvWriter) -> csv::Result<usize> {
    w.write_record([
        "Date",
        "FieldID",
        "TeamLeader",
        "EstimatedYieldKg",
        "ActualYieldG",
        "PickedG",
    ])?;
    let mut rows = 0;
    for day in &season.days {
        let date = iso(day.date);
        for y in &day.yields {
            let e = &y.estimate;
            w.write_record([
                date.as_str(),
                e.field_id.as_str(),
                e.team_leader.as_deref().unwrap_or(""),
                &(e.estimated_yield_g / 1000).to_string(),
                &y.actual_yield_g.to_string(),
                &y.picked_g.to_string(),
            ])?;
            rows += 1;
        }
    }
    Ok(rows)
}

fn truth_attendance(season: &Season, w: &mut CsvWriter) -> csv::Result<usize> {
    w.write_record(["Date", "WorkerID", "Expected", "Came"])?;
    let mut rows = 0;
    for day in &season.days {
        let date = iso(day.date);
        for a in &day.attendance {
            w.write_record([
                date.as_str(),
                season.workers[a.worker].id.as_str(),
                yes_no(a.expected),
                yes_no(a.came),
            ])?;
            rows += 1;
        }
    }
    Ok(rows)
}

fn truth_teams(season: &Season, w: &mut CsvWriter) -> csv::Result<usize> {
    w.write_record([
        "Date",
        "TeamLeader",
        "Fields",
        "Workers",
        "StartTime",
        "EndTime",
    ])?;
    let (mut start, mut end) = (String::new(), String::new());
    let mut rows = 0;
    for day in &season.days {
        let date = iso(day.date);
        for team in &day.teams {
            let fields: Vec<&str> = team
                .fields
                .iter()
                .map(|&f| season.fields[f].record.id.as_str())
                .collect();
            let workers: Vec<&str> = team
                .workers
                .iter()
                .map(|&x| season.workers[x].id.as_str())
                .collect();
            w.write_record([
                date.as_str(),
                &season.team_leaders[team.team_leader],
                &fields.join(";"),
                &workers.join(";"),
                clock(&mut start, team.start_s),
                clock(&mut end, team.end_s),
            ])?;
            rows += 1;
        }
    }
    Ok(rows)
}
