//! Charts as SVG text, drawn with plotters: the simulated field (like the paper's Fig. 2),
//! execution time against runner share (Fig. 8), box plots of a season replay (Figs. 3–7), a
//! worker's speed per day, the kilograms picked per day, the day after's planned and actual
//! finishes and top-ups, non-productive time against robots
//! (Peng 2021 Fig. 14) and a planned team's transport options. Pure functions of the simulator's plain data;
//! the command line writes them to files and the web app can embed them as they are.

mod boxplot;
mod day_after;
mod days;
mod field;
mod fleet;
mod sweep;
mod today;
mod transport;
mod transport_comparison;

pub use boxplot::{BoxGroup, box_plot_svg};
pub use day_after::{Finish, finish_svg, topup_svg};
pub use days::{SpeedSeries, daily_kg_svg, speed_days_svg};
pub use field::field_svg;
pub use fleet::fleet_svg;
pub use sweep::sweep_svg;
pub use today::{PickedLine, today_svg};
pub use transport::{TransportLine, transport_svg};
pub use transport_comparison::transport_comparison_svg;

/// Why a chart could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum ChartError {
    /// There is nothing to draw (e.g. a sweep without points for the recommended strategy).
    #[error("nothing to draw: {0}")]
    Empty(&'static str),
    /// The drawing backend failed.
    #[error("cannot draw the chart: {0}")]
    Draw(String),
}

impl<E: std::error::Error + Send + Sync> From<plotters::drawing::DrawingAreaErrorKind<E>>
    for ChartError
{
    fn from(error: plotters::drawing::DrawingAreaErrorKind<E>) -> Self {
        ChartError::Draw(error.to_string())
    }
}

/// The label of category `x` on an axis of `labels` at 0, 1, 2…: empty between them.
fn category_label(labels: &[String], x: f64) -> String {
    let i = x.round();
    if (x - i).abs() < 0.01 && i >= 0.0 {
        labels.get(i as usize).cloned().unwrap_or_default()
    } else {
        String::new()
    }
}
