//! A season's fleet sizing: above, the cost per kg against the fleet size (the recommended
//! fleet in red); below, the days that would not be picked by their picked-by time.

use plotters::prelude::*;

use super::ChartError;
use crate::team::fleet::FleetReport;

const SIZE_PX: (u32, u32) = (800, 480);
const COST: RGBColor = RGBColor(20, 70, 200);
const CHOSEN: RGBColor = RGBColor(215, 25, 28);
const LATE: RGBColor = RGBColor(120, 120, 120);

/// Draws `report` as an SVG document.
pub fn fleet_svg(report: &FleetReport) -> Result<String, ChartError> {
    let rows = &report.rows;
    if rows.is_empty() {
        return Err(ChartError::Empty("a fleet sizing without fleets"));
    }
    let most = rows.iter().map(|r| r.robots).max().unwrap_or(0) as f64;
    let span = (most.max(1.0) * 0.05).max(0.5);
    let x_range = (-span)..(most + span);
    let per_kg: Vec<f64> = rows.iter().map(|r| r.per_kg_pence / 100.0).collect();
    let (lo, hi) = per_kg
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    let pad = ((hi - lo) * 0.15).max(0.01);
    let late_most = rows.iter().map(|r| r.late_days.len()).max().unwrap_or(0) as f64;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE)?;
        let (top, bottom) = root.split_vertically(300);
        let mut cost = ChartBuilder::on(&top)
            .caption(
                format!(
                    "The season {} to {}: cost per kg by fleet size",
                    report.from, report.to
                ),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(x_range.clone(), (lo - pad)..(hi + pad))?;
        cost.configure_mesh()
            .y_desc("£ per kg")
            .y_label_formatter(&|v| format!("{v:.2}"))
            .x_label_formatter(&|x| format!("{x:.0}"))
            .draw()?;
        cost.draw_series(LineSeries::new(
            rows.iter().zip(&per_kg).map(|(r, &c)| (r.robots as f64, c)),
            COST.stroke_width(2),
        ))?;
        cost.draw_series(rows.iter().zip(&per_kg).enumerate().map(|(i, (r, &c))| {
            let colour = if i == report.recommended {
                CHOSEN
            } else {
                COST
            };
            Circle::new((r.robots as f64, c), 5, colour.filled())
        }))?;
        let mut late = ChartBuilder::on(&bottom)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x_range, 0.0..(late_most * 1.15).max(1.0))?;
        late.configure_mesh()
            .x_desc("robots hired for the season")
            .y_desc("late days")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .draw()?;
        let width = (most.max(1.0) / rows.len() as f64 * 0.3).max(0.2);
        late.draw_series(rows.iter().map(|r| {
            let x = r.robots as f64;
            Rectangle::new(
                [(x - width, 0.0), (x + width, r.late_days.len() as f64)],
                LATE.mix(0.8).filled(),
            )
        }))?;
        root.present()?;
    }
    Ok(svg)
}
