//! The day as it goes: kilograms picked against the time of day per field, each beside the
//! plan's line for it (issue 31).

use plotters::prelude::*;

use super::ChartError;

const SIZE_PX: (u32, u32) = (760, 360);

/// One field's line: (hours after midnight, kg picked by then), and the plan's.
#[derive(Clone, Debug, PartialEq)]
pub struct PickedLine {
    /// The field.
    pub field_id: String,
    /// Kilograms picked by each moment, in time order.
    pub picked: Vec<(f64, f64)>,
    /// The plan's straight line from the picking start to the field's planned end.
    pub planned: Option<[(f64, f64); 2]>,
}

fn clock(h: f64) -> String {
    let minutes = (h * 60.0).round() as i64;
    format!("{}:{:02}", minutes / 60, minutes % 60)
}

/// Draws each field's picked kilograms as a solid line and the plan's as a dashed one of the
/// same colour, up to `at_h` (a grey upright line marks it), as an SVG document: one
/// `<polyline>` per line drawn.
pub fn today_svg(lines: &[PickedLine], at_h: f64) -> Result<String, ChartError> {
    let points = lines
        .iter()
        .flat_map(|l| l.picked.iter().chain(l.planned.iter().flatten()));
    let (mut first, mut last, mut top) = (at_h, at_h, 0.0f64);
    let mut any = false;
    for &(h, kg) in points {
        any = true;
        first = first.min(h);
        last = last.max(h);
        top = top.max(kg);
    }
    if !any || lines.iter().all(|l| l.picked.len() < 2) {
        return Err(ChartError::Empty("no tray scanned yet"));
    }
    let (left, right) = (first.floor(), (last + 0.25).ceil().max(first.floor() + 1.0));
    let top = (top * 1.1).max(1.0);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Kilograms picked per field, and the plan (dashed)",
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(left..right, 0.0..top)?;
        chart
            .configure_mesh()
            .x_label_formatter(&|h| clock(*h))
            .y_label_formatter(&|kg| format!("{kg:.0}"))
            .x_desc("time of day")
            .y_desc("kg picked")
            .draw()?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(at_h, 0.0), (at_h, top)],
            BLACK.mix(0.3),
        )))?;
        for (i, line) in lines.iter().enumerate() {
            let colour = Palette99::pick(i).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    line.picked.iter().copied(),
                    colour.stroke_width(2),
                ))?
                .label(line.field_id.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], colour));
            if let Some(planned) = line.planned {
                chart.draw_series(DashedLineSeries::new(planned, 6, 4, colour.stroke_width(1)))?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_field_has_its_picked_line_and_the_plans() {
        let lines = [
            PickedLine {
                field_id: "F01".into(),
                picked: vec![(6.0, 0.0), (7.0, 40.0), (8.0, 90.0)],
                planned: Some([(6.0, 0.0), (10.0, 200.0)]),
            },
            PickedLine {
                field_id: "F02".into(),
                picked: vec![(6.0, 0.0), (7.5, 20.0)],
                planned: None,
            },
        ];
        let svg = today_svg(&lines, 8.0).expect("chart");
        assert!(
            svg.contains("F01") && svg.contains("F02"),
            "the legend names the fields"
        );
        assert!(svg.contains("10:00"), "the axis reaches the plan's end");
        assert!(svg.matches("<polyline").count() >= 3, "{svg}");
        let empty = [PickedLine {
            field_id: "F01".into(),
            picked: vec![(6.0, 0.0)],
            planned: Some([(6.0, 0.0), (10.0, 200.0)]),
        }];
        assert!(today_svg(&empty, 6.0).is_err(), "no tray: no chart");
    }
}
