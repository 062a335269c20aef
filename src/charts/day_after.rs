//! The day after's two charts: each team's planned finish beside its actual one, and the
//! minimum-wage top-up per worker, largest first.

use plotters::prelude::*;

use super::ChartError;

const SIZE_PX: (u32, u32) = (760, 320);
const PLANNED: RGBColor = RGBColor(20, 70, 200);
const ACTUAL: RGBColor = RGBColor(215, 25, 28);

/// A team's finishes, hours after midnight.
#[derive(Clone, Debug, PartialEq)]
pub struct Finish {
    /// The team leader.
    pub team_leader: String,
    /// When the plan said it would finish.
    pub planned_h: Option<f64>,
    /// Its last scan.
    pub actual_h: Option<f64>,
}

fn clock(h: f64) -> String {
    let minutes = (h * 60.0).round() as i64;
    format!("{}:{:02}", minutes / 60, minutes % 60)
}

/// Draws a pair of bars per team (planned in blue, actual in red) up to the clock time each
/// finished, as an SVG document: one `<rect>` per finish known, besides the background and
/// the legend's.
pub fn finish_svg(teams: &[Finish], start_h: f64) -> Result<String, ChartError> {
    let latest = teams
        .iter()
        .flat_map(|t| [t.planned_h, t.actual_h])
        .flatten()
        .fold(None, |a: Option<f64>, h| Some(a.map_or(h, |a| a.max(h))))
        .ok_or(ChartError::Empty("no team has a finish"))?;
    let bottom = start_h.min(latest).floor();
    let top = (latest + 0.5).ceil().max(bottom + 1.0);
    let labels: Vec<String> = teams.iter().map(|t| t.team_leader.clone()).collect();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption("Planned and actual finish per team", ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.5f64..(teams.len() as f64 - 0.5), bottom..top)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(teams.len())
            .x_label_formatter(&|x| super::category_label(&labels, *x))
            .y_label_formatter(&|h| clock(*h))
            .y_desc("finished at")
            .draw()?;
        for (series, colour, offset, label) in [
            (0, PLANNED, -0.2, "planned"),
            (1, ACTUAL, 0.2, "actual (last scan)"),
        ] {
            chart
                .draw_series(teams.iter().enumerate().filter_map(|(i, t)| {
                    let h = if series == 0 { t.planned_h } else { t.actual_h }?;
                    let x = i as f64 + offset;
                    Some(Rectangle::new(
                        [(x - 0.18, bottom), (x + 0.18, h)],
                        colour.mix(0.8).filled(),
                    ))
                }))?
                .label(label)
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 12, y + 5)], colour.filled())
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}

/// Draws the top-up of each worker who had one, largest first, as bars (pounds up), as an SVG
/// document: one `<rect>` per worker besides the background.
pub fn topup_svg(topups_pounds: &[f64]) -> Result<String, ChartError> {
    let mut bars: Vec<f64> = topups_pounds.iter().copied().filter(|p| *p > 0.0).collect();
    if bars.is_empty() {
        return Err(ChartError::Empty("nobody was topped up"));
    }
    bars.sort_by(|a, b| b.total_cmp(a));
    let top = bars[0] * 1.1;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!(
                    "Top-up per worker: {} of {} topped up",
                    bars.len(),
                    topups_pounds.len()
                ),
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.5f64..(bars.len() as f64 - 0.5), 0.0..top)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_desc("workers, largest top-up first")
            .x_label_formatter(&|_| String::new())
            .y_label_formatter(&|p| format!("£{p:.0}"))
            .y_desc("top-up")
            .draw()?;
        chart.draw_series(bars.iter().enumerate().map(|(i, &p)| {
            let x = i as f64;
            Rectangle::new([(x - 0.4, 0.0), (x + 0.4, p)], ACTUAL.mix(0.8).filled())
        }))?;
        root.present()?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_finish_chart_draws_each_known_finish_and_the_top_up_chart_each_topped_up_worker() {
        let teams = [
            Finish {
                team_leader: "Ana Horvat".into(),
                planned_h: Some(12.5),
                actual_h: Some(13.0),
            },
            Finish {
                team_leader: "Dimitar Stan".into(),
                planned_h: Some(11.0),
                actual_h: None,
            },
        ];
        let svg = finish_svg(&teams, 6.0).unwrap();
        // The background, three bars, the legend's two swatches, its box and its border.
        assert_eq!(svg.matches("<rect").count(), 1 + 3 + 2 + 2, "{svg}");
        assert!(svg.contains("Ana Horvat") && svg.contains("12:00"));
        let svg = topup_svg(&[0.0, 12.5, 3.0, 0.0]).unwrap();
        assert_eq!(svg.matches("<rect").count(), 1 + 2);
        assert!(svg.contains("2 of 4 topped up"));
        assert!(matches!(topup_svg(&[0.0]), Err(ChartError::Empty(_))));
        assert!(matches!(finish_svg(&[], 6.0), Err(ChartError::Empty(_))));
    }
}
