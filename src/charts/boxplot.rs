//! Box plots of one metric per method over a season's days, like the paper's Figs. 3–7: the
//! box from the first to the third quartile, the median across it, whiskers to the furthest
//! day within 1.5 × the box's height, and days beyond as small circles.

use plotters::prelude::*;

use super::ChartError;
use crate::planning::quartiles;

const SIZE_PX: (u32, u32) = (420, 300);
const BOX: RGBColor = RGBColor(160, 190, 235);
const INK: RGBColor = RGBColor(20, 40, 90);

/// One box: a label under it and the values it summarises.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxGroup {
    /// What the box stands for (a method's name).
    pub label: String,
    /// The values (one per day); non-finite ones are left out.
    pub values: Vec<f64>,
}

/// The five numbers a box is drawn from, and the values outside its whiskers.
#[derive(Clone, Debug, PartialEq)]
struct BoxShape {
    q1: f64,
    median: f64,
    q3: f64,
    low: f64,
    high: f64,
    outliers: Vec<f64>,
}

fn shape(values: &[f64]) -> Option<BoxShape> {
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let q = quartiles(&finite)?;
    let reach = 1.5 * (q.q3 - q.q1);
    let inside = |v: &&f64| **v >= q.q1 - reach && **v <= q.q3 + reach;
    let low = finite.iter().filter(inside).copied().fold(q.q1, f64::min);
    let high = finite.iter().filter(inside).copied().fold(q.q3, f64::max);
    Some(BoxShape {
        q1: q.q1,
        median: q.median,
        q3: q.q3,
        low,
        high,
        outliers: finite.iter().filter(|v| !inside(v)).copied().collect(),
    })
}

/// Draws one box per group with values, titled `title`, the axis described by `y_desc`, as
/// an SVG document. Every box is one `<rect>` (the only ones besides the background).
pub fn box_plot_svg(title: &str, y_desc: &str, groups: &[BoxGroup]) -> Result<String, ChartError> {
    let boxes: Vec<(&str, BoxShape)> = groups
        .iter()
        .filter_map(|g| Some((g.label.as_str(), shape(&g.values)?)))
        .collect();
    if boxes.is_empty() {
        return Err(ChartError::Empty("no values for any box"));
    }
    let lowest = boxes
        .iter()
        .flat_map(|(_, b)| b.outliers.iter().copied().chain([b.low]))
        .fold(f64::INFINITY, f64::min);
    let highest = boxes
        .iter()
        .flat_map(|(_, b)| b.outliers.iter().copied().chain([b.high]))
        .fold(f64::NEG_INFINITY, f64::max);
    let pad = ((highest - lowest) * 0.08)
        .max(highest.abs() * 0.02)
        .max(1e-6);
    let (bottom, top) = (lowest - pad, highest + pad);
    let count = boxes.len() as f64;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(24)
            .y_label_area_size(56)
            .build_cartesian_2d(0.0..count, bottom..top)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .disable_x_axis()
            .y_desc(y_desc)
            .y_labels(6)
            .draw()?;
        for (i, (label, b)) in boxes.iter().enumerate() {
            let centre = i as f64 + 0.5;
            let (left, right) = (centre - 0.3, centre + 0.3);
            chart.draw_series(std::iter::once(Rectangle::new(
                [(left, b.q1), (right, b.q3)],
                BOX.filled(),
            )))?;
            let lines = [
                vec![
                    (left, b.q1),
                    (right, b.q1),
                    (right, b.q3),
                    (left, b.q3),
                    (left, b.q1),
                ],
                vec![(left, b.median), (right, b.median)],
                vec![(centre, b.q3), (centre, b.high)],
                vec![(centre, b.q1), (centre, b.low)],
                vec![(centre - 0.12, b.high), (centre + 0.12, b.high)],
                vec![(centre - 0.12, b.low), (centre + 0.12, b.low)],
            ];
            chart.draw_series(
                lines
                    .into_iter()
                    .map(|points| PathElement::new(points, INK.stroke_width(1))),
            )?;
            chart.draw_series(
                b.outliers
                    .iter()
                    .map(|&v| Circle::new((centre, v), 2, INK.stroke_width(1))),
            )?;
            let (x, y) = chart.backend_coord(&(centre, bottom));
            root.draw(&Text::new(
                label.to_string(),
                (x - 4 * label.chars().count() as i32, y + 6),
                ("sans-serif", 13).into_font(),
            ))?;
        }
        root.present()?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn group(label: &str, values: &[f64]) -> BoxGroup {
        BoxGroup {
            label: label.into(),
            values: values.to_vec(),
        }
    }

    #[test]
    fn one_box_is_drawn_per_method_with_values_and_its_label_under_it() {
        let svg = box_plot_svg(
            "Execution time",
            "min",
            &[
                group("actual", &[10.0, 12.0, 11.0, 13.0]),
                group("rr0", &[9.0, 9.5, 10.0]),
                group("rr3", &[]),
            ],
        )
        .unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        // The background and one box per method with values; the empty one is left out.
        assert_eq!(svg.matches("<rect").count(), 3);
        assert!(svg.contains("actual\n</text>") && svg.contains("rr0\n</text>"));
        assert!(!svg.contains("rr3\n</text>"));
        assert_eq!(svg.matches("<circle").count(), 0);
    }

    #[test]
    fn a_value_far_outside_the_box_is_drawn_as_an_outlier() {
        let svg = box_plot_svg("t", "y", &[group("a", &[1.0, 2.0, 2.0, 3.0, 2.5, 40.0])]).unwrap();
        assert_eq!(svg.matches("<circle").count(), 1);
        let b = shape(&[1.0, 2.0, 2.0, 3.0, 2.5, 40.0]).unwrap();
        assert_eq!((b.low, b.high, b.outliers), (1.0, 3.0, vec![40.0]));
    }

    #[test]
    fn nothing_to_draw_is_refused() {
        assert!(matches!(
            box_plot_svg("t", "y", &[group("a", &[f64::NAN])]),
            Err(ChartError::Empty(_))
        ));
    }
}
