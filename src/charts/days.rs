//! Charts over the season's dates: a worker's picking speed per day (one series per fruit,
//! the modelled speed as a dashed line) and the kilograms picked per day.

use chrono::NaiveDate;
use plotters::prelude::*;

use super::ChartError;

const SIZE_PX: (u32, u32) = (760, 300);
const BARS: RGBColor = RGBColor(179, 38, 46);
/// One colour per fruit series, in order.
const SERIES: [RGBColor; 4] = [
    RGBColor(215, 25, 28),
    RGBColor(118, 42, 131),
    RGBColor(20, 70, 200),
    RGBColor(0, 120, 60),
];

/// One fruit's speeds on the days they were measured.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedSeries {
    /// The series' name (the fruit).
    pub name: String,
    /// (date, measured speed in g/s), in date order.
    pub days: Vec<(NaiveDate, f64)>,
    /// The model's speed for the pair, drawn across the dates.
    pub modelled_g_per_s: f64,
}

/// The x range of day numbers covering `dates` (with half a day either side), its first date.
fn day_range(dates: impl Iterator<Item = NaiveDate>) -> Option<(NaiveDate, f64)> {
    let (first, last) = dates.fold(None, |span: Option<(NaiveDate, NaiveDate)>, d| {
        Some(span.map_or((d, d), |(a, b)| (a.min(d), b.max(d))))
    })?;
    Some((first, (last - first).num_days() as f64))
}

fn day_number(first: NaiveDate, date: NaiveDate) -> f64 {
    (date - first).num_days() as f64
}

fn date_label(first: NaiveDate, day: f64) -> String {
    (first + chrono::Duration::days(day.round() as i64))
        .format("%d %b")
        .to_string()
}

/// A chart with day numbers across (labelled with their dates) and values up.
type DayChart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Draws an SVG document titled `title` over the days `first`..`first + span` and the values
/// 0..`top`, the axis described by `y_desc`; `draw` adds the data and says whether it labelled
/// series for a legend.
fn over_days(
    title: &str,
    y_desc: &str,
    (first, span): (NaiveDate, f64),
    top: f64,
    draw: impl FnOnce(&mut DayChart<'_, '_>) -> Result<bool, ChartError>,
) -> Result<String, ChartError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.5..span + 0.5, 0.0..top)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(8)
            .x_label_formatter(&|day| date_label(first, *day))
            .y_desc(y_desc)
            .draw()?;
        let labelled = draw(&mut chart)?;
        if labelled {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.3))
                .position(SeriesLabelPosition::LowerRight)
                .draw()?;
        }
        root.present()?;
    }
    Ok(svg)
}

/// Draws each series' speeds per day as points joined by a line, and its modelled speed as a
/// dashed line, as an SVG document: one `<circle>` per measured day.
pub fn speed_days_svg(series: &[SpeedSeries]) -> Result<String, ChartError> {
    let (first, span) = day_range(series.iter().flat_map(|s| s.days.iter().map(|d| d.0)))
        .ok_or(ChartError::Empty("no measured days"))?;
    let highest = series
        .iter()
        .flat_map(|s| s.days.iter().map(|d| d.1).chain([s.modelled_g_per_s]))
        .fold(0.0f64, f64::max);
    let top = highest * 1.1 + 0.1;
    over_days(
        "Picking speed per day",
        "speed (g/s)",
        (first, span),
        top,
        |chart| {
            for (s, colour) in series.iter().zip(SERIES.iter().cycle()) {
                let points: Vec<(f64, f64)> = s
                    .days
                    .iter()
                    .map(|(date, speed)| (day_number(first, *date), *speed))
                    .collect();
                chart
                    .draw_series(LineSeries::new(points.clone(), colour.stroke_width(1)))?
                    .label(s.name.clone())
                    .legend(move |(x, y)| {
                        PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2))
                    });
                chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, colour.filled())))?;
                chart.draw_series(DashedLineSeries::new(
                    [(-0.5, s.modelled_g_per_s), (span + 0.5, s.modelled_g_per_s)],
                    6,
                    4,
                    colour.stroke_width(1),
                ))?;
            }
            Ok(true)
        },
    )
}

/// Draws the kilograms picked per date as bars, as an SVG document: one bar (`<rect>`) per
/// date besides the background.
pub fn daily_kg_svg(days: &[(NaiveDate, f64)]) -> Result<String, ChartError> {
    let range = day_range(days.iter().map(|d| d.0)).ok_or(ChartError::Empty("no picking days"))?;
    let top = days.iter().map(|d| d.1).fold(0.0f64, f64::max) * 1.1 + 1.0;
    over_days("Fruit picked per day", "kg", range, top, |chart| {
        chart.draw_series(days.iter().map(|(date, kg)| {
            let x = day_number(range.0, *date);
            Rectangle::new([(x - 0.35, 0.0), (x + 0.35, *kg)], BARS.filled())
        }))?;
        Ok(false)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn date(day: u32) -> NaiveDate {
        NaiveDate::from_ymd_opt(2026, 5, day).unwrap()
    }

    #[test]
    fn the_speed_chart_has_a_point_per_measured_day_and_a_legend_entry_per_fruit() {
        let series = [
            SpeedSeries {
                name: "strawberry".into(),
                days: vec![(date(4), 3.0), (date(5), 3.4), (date(7), 2.9)],
                modelled_g_per_s: 3.1,
            },
            SpeedSeries {
                name: "cherry".into(),
                days: vec![(date(6), 1.5)],
                modelled_g_per_s: 1.6,
            },
        ];
        let svg = speed_days_svg(&series).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<circle").count(), 4);
        assert!(svg.contains("strawberry\n</text>") && svg.contains("cherry\n</text>"));
        assert!(svg.contains("04 May"), "dates label the axis");
    }

    #[test]
    fn the_daily_chart_has_one_bar_per_date() {
        let svg = daily_kg_svg(&[(date(4), 900.0), (date(5), 1200.0), (date(9), 50.0)]).unwrap();
        assert_eq!(svg.matches("<rect").count(), 1 + 3);
        assert!(matches!(daily_kg_svg(&[]), Err(ChartError::Empty(_))));
        assert!(matches!(speed_days_svg(&[]), Err(ChartError::Empty(_))));
    }
}
