//! Mean non-productive time per tray against the number of robots (Peng 2021 Ch. 2 Fig. 14):
//! one line per policy and fill ratio with its 95 % intervals as error bars, all-manual as a
//! level line.
//!
//! The robot axis is labelled in whole robots. The intervals are error bars with caps wider
//! than the markers: at 100 runs they span 1–3 s of a 150 s axis, and a shaded band that thin
//! could not be seen. The legend sits in the upper right, above every line: the lines fall as
//! robots are added, and the value axis is raised until the right part of the chart, the
//! all-manual line included, stays below the legend's box ([`LEGEND_CLEARANCE`]).

use plotters::prelude::*;

use super::ChartError;

const SIZE_PX: (u32, u32) = (800, 480);
const MANUAL: RGBColor = RGBColor(40, 40, 40);

/// The value axis reaches this many times the highest value in the right part of the chart
/// (the all-manual line and the points of the right [`LEGEND_WIDTH`] of the robot axis), so
/// that the legend's box in the upper right (≈ 30 % of the plot's height for five entries)
/// covers no line.
pub const LEGEND_CLEARANCE: f64 = 1.6;

/// The share of the robot axis the legend's box may cover, from the right.
const LEGEND_WIDTH: f64 = 0.45;

/// Half the width of an error bar's caps, in robots.
const CAP_HALF_WIDTH: f64 = 0.2;

/// One line of the chart: its label and (robots, mean s, 95 % interval) points.
#[derive(Clone, Debug, PartialEq)]
pub struct TransportLine {
    /// Legend text, e.g. "srpt FR = 0.8".
    pub label: String,
    /// (robots, mean non-productive time s, [lower, upper] of its 95 % interval).
    pub points: Vec<(usize, f64, [f64; 2])>,
}

/// Draws `lines` (robots across, seconds up) with their bands, and `manual` (all-manual mean
/// non-productive time) as a dashed level line, as an SVG document.
pub fn transport_svg(
    lines: &[TransportLine],
    manual: Option<f64>,
    title: &str,
) -> Result<String, ChartError> {
    let points = lines.iter().flat_map(|l| l.points.iter());
    let (mut x_lo, mut x_hi, mut y_hi) = (usize::MAX, 0usize, manual.unwrap_or(0.0));
    for &(robots, _, ci) in points {
        x_lo = x_lo.min(robots);
        x_hi = x_hi.max(robots);
        y_hi = y_hi.max(ci[1]);
    }
    if x_lo > x_hi {
        return Err(ChartError::Empty("no rows with robots"));
    }
    let x_range = (x_lo as f64 - 0.5)..(x_hi as f64 + 0.5);
    // The part of the chart under the legend: the right of the robot axis and the manual line.
    let right_from = x_hi as f64 - LEGEND_WIDTH * (x_range.end - x_range.start);
    let right_hi = lines
        .iter()
        .flat_map(|l| l.points.iter())
        .filter(|p| p.0 as f64 >= right_from)
        .map(|p| p.2[1])
        .fold(manual.unwrap_or(0.0), f64::max);
    let y_top = (y_hi * 1.08).max(right_hi * LEGEND_CLEARANCE).max(1.0);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x_range.clone(), 0.0..y_top)?;
        let whole = |x: &f64| {
            if (x - x.round()).abs() < 1e-6 {
                format!("{}", x.round())
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .x_labels(x_hi - x_lo + 2)
            .x_label_formatter(&whole)
            .y_label_formatter(&|y: &f64| format!("{y:.0}"))
            .x_desc("robots")
            .y_desc("mean non-productive time per tray (s), bars: 95 % interval")
            .draw()?;
        for (i, line) in lines.iter().enumerate() {
            let colour = Palette99::pick(i).to_rgba();
            let mut pts = line.points.clone();
            pts.sort_by_key(|p| p.0);
            chart
                .draw_series(LineSeries::new(
                    pts.iter().map(|p| (p.0 as f64, p.1)),
                    colour.stroke_width(2),
                ))?
                .label(line.label.clone())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], colour));
            // Each 95 % interval as a bar with caps: up, and across at either end.
            chart.draw_series(pts.iter().flat_map(|&(robots, _, [lo, hi])| {
                let x = robots as f64;
                let style = colour.stroke_width(2);
                [
                    PathElement::new([(x, lo), (x, hi)], style),
                    PathElement::new([(x - CAP_HALF_WIDTH, lo), (x + CAP_HALF_WIDTH, lo)], style),
                    PathElement::new([(x - CAP_HALF_WIDTH, hi), (x + CAP_HALF_WIDTH, hi)], style),
                ]
            }))?;
            chart.draw_series(
                pts.iter()
                    .map(|p| Circle::new((p.0 as f64, p.1), 2, colour.filled())),
            )?;
        }
        if let Some(level) = manual {
            let dashes: Vec<(f64, f64)> = {
                let (a, b) = (x_range.start, x_range.end);
                let step = (b - a) / 60.0;
                (0..60).map(|k| (a + k as f64 * step, level)).collect()
            };
            chart
                .draw_series(
                    dashes
                        .chunks(2)
                        .map(|pair| PathElement::new(pair.to_vec(), MANUAL.stroke_width(2))),
                )?
                .label(format!("all-manual ({level:.1} s)"))
                .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], MANUAL));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transport_chart_draws_one_marker_per_point_and_the_manual_level() {
        let lines = vec![
            TransportLine {
                label: "reactive (FR = 1)".into(),
                points: vec![(4, 60.0, [58.0, 62.0]), (8, 32.0, [31.0, 33.0])],
            },
            TransportLine {
                label: "srpt FR = 0.8".into(),
                points: vec![(4, 50.0, [48.0, 52.0]), (8, 9.0, [8.5, 9.5])],
            },
        ];
        let svg = transport_svg(&lines, Some(84.5), "test").unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<circle").count(), 4);
        assert!(svg.contains("all-manual (84.5 s)"));
        assert!(svg.contains("srpt FR = 0.8"));
    }

    /// Fig. 14's shape: four fill ratios over 4–14 robots (falling), all-manual at 84.4 s.
    fn fig14_like() -> Vec<TransportLine> {
        let robots = [4, 5, 6, 8, 10, 12, 14];
        [(0.8, 130.6), (0.9, 107.1), (0.95, 100.9), (1.0, 100.4)]
            .iter()
            .map(|&(fr, at4)| TransportLine {
                label: format!("srpt FR = {fr}"),
                points: robots
                    .iter()
                    .map(|&r| {
                        let mean = 8.0 + (at4 - 8.0) * (4.0 / r as f64).powi(3);
                        (r, mean, [mean - 1.0, mean + 1.0])
                    })
                    .collect(),
            })
            .collect()
    }

    /// The texts of the `<text>` elements of `svg`.
    fn texts(svg: &str) -> Vec<&str> {
        svg.split("<text")
            .skip(1)
            .filter_map(|t| t.split('>').nth(1)?.split('<').next())
            .map(str::trim)
            .collect()
    }

    #[test]
    fn the_robot_axis_is_labelled_in_whole_robots() {
        let svg = transport_svg(&fig14_like(), Some(84.4), "test").unwrap();
        let labels = texts(&svg);
        for robots in 4..=14 {
            assert!(
                labels.contains(&robots.to_string().as_str()),
                "{robots}: {labels:?}"
            );
        }
        assert!(
            !labels
                .iter()
                .any(|l| l.ends_with(".0") || l.ends_with(".5")),
            "{labels:?}"
        );
    }

    #[test]
    fn each_interval_is_an_error_bar_with_caps_wider_than_its_marker() {
        let lines = fig14_like();
        let svg = transport_svg(&lines, Some(84.4), "test").unwrap();
        let points: usize = lines.iter().map(|l| l.points.len()).sum();
        // Two-point polylines: (x0, y0, x1, y1) in pixels.
        let segments: Vec<[f64; 4]> = svg
            .split("<polyline")
            .skip(1)
            .filter_map(|p| {
                let coords: Vec<f64> = p
                    .split("points=\"")
                    .nth(1)?
                    .split('"')
                    .next()?
                    .split([' ', ','])
                    .filter_map(|n| n.parse().ok())
                    .collect();
                <[f64; 4]>::try_from(coords).ok()
            })
            .collect();
        // Caps: level segments wider than the legend's marks (18 px), so wider than a marker
        // (4 px), as (centre, height).
        let caps: Vec<(f64, f64)> = segments
            .iter()
            .filter(|s| s[1] == s[3] && (s[2] - s[0]).abs() > 20.0 && (s[2] - s[0]).abs() < 40.0)
            .map(|s| (f64::midpoint(s[0], s[2]), s[1]))
            .collect();
        // Bars: upright segments from one cap to another.
        let bars = segments
            .iter()
            .filter(|s| {
                s[0] == s[2] && caps.contains(&(s[0], s[1])) && caps.contains(&(s[0], s[3]))
            })
            .count();
        assert_eq!(caps.len(), 2 * points, "{segments:?}");
        assert_eq!(bars, points, "{segments:?}");
    }

    #[test]
    fn the_legend_stays_above_the_all_manual_line() {
        let svg = transport_svg(&fig14_like(), Some(84.4), "test").unwrap();
        // The legend's box is the rectangle drawn after the plot's; its bottom edge in pixels.
        let rect = svg.split("<rect").last().unwrap();
        let attr = |name: &str| -> f64 {
            rect.split(&format!(" {name}=\""))
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
                .parse()
                .unwrap()
        };
        let legend_bottom = attr("y") + attr("height");
        // The manual line's dashes: polylines in its colour, all at one height.
        let dash = svg
            .split("<polyline")
            .find(|p| p.contains("#282828"))
            .expect("the manual line");
        let y: f64 = dash
            .split("points=\"")
            .nth(1)
            .unwrap()
            .split(['"', ' '])
            .next()
            .unwrap()
            .split(',')
            .nth(1)
            .unwrap()
            .parse()
            .unwrap();
        assert!(
            legend_bottom < y,
            "legend to {legend_bottom} px, all-manual at {y} px"
        );
    }

    #[test]
    fn a_chart_without_robot_rows_is_refused() {
        assert!(matches!(
            transport_svg(&[], Some(84.5), "x"),
            Err(ChartError::Empty(_))
        ));
    }
}
