//! A planned team's transport options side by side: crew trays per hour of each (self-
//! transport, the runner split, each robot count) with its 95 % interval, the best in red.

use plotters::prelude::*;

use super::ChartError;
use crate::team::transport::Comparison;

const SIZE_PX: (u32, u32) = (800, 420);
const MEAN: RGBColor = RGBColor(20, 70, 200);
const BEST: RGBColor = RGBColor(215, 25, 28);

/// Draws `comparison` as an SVG document: one bar per option, crew trays per hour up, the
/// 95 % interval of the mean as a whisker, the option that finishes first in red.
pub fn transport_comparison_svg(comparison: &Comparison) -> Result<String, ChartError> {
    let rows = &comparison.rows;
    let best = comparison
        .best()
        .ok_or(ChartError::Empty("a comparison without options"))?;
    let highest = rows
        .iter()
        .map(|r| r.trays_per_hour_ci95[1].max(r.trays_per_hour))
        .fold(0.0f64, f64::max);
    let top = (highest * 1.15).max(1.0);
    let labels: Vec<String> = rows.iter().map(|r| r.transport.label()).collect();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("Crew trays per hour on field {}", comparison.field_id),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.5f64..(rows.len() as f64 - 0.5), 0.0..top)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(rows.len())
            .x_label_formatter(&|x| super::category_label(&labels, *x))
            .y_desc("crew trays per hour")
            .draw()?;
        for (i, row) in rows.iter().enumerate() {
            let x = i as f64;
            let colour = if row.transport == best.transport {
                BEST
            } else {
                MEAN
            };
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x - 0.3, 0.0), (x + 0.3, row.trays_per_hour)],
                colour.mix(0.75).filled(),
            )))?;
            let [lo, hi] = row.trays_per_hour_ci95;
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(x, lo), (x, hi)],
                BLACK.stroke_width(2),
            )))?;
        }
        root.present()?;
    }
    Ok(svg)
}
