//! SVG figures: time histories in stacked panels, and transmissibility on log axes.

use std::path::Path;

use plotters::coord::combinators::IntoLogRange;
use plotters::prelude::*;

use crate::master::Traces;
use crate::output::sci;

pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

pub struct Panel {
    pub y_label: String,
    pub series: Vec<Series>,
}

/// A run's drawn outputs as stacked panels, one output each.
pub fn traces(traces: &Traces) -> Vec<Panel> {
    traces
        .names
        .iter()
        .zip(&traces.points)
        .map(|(name, points)| Panel { y_label: name.clone(), series: vec![Series { label: name.clone(), points: points.clone() }] })
        .collect()
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { lo.abs().max(1e-12) };
    (lo - pad, hi + pad)
}

fn failed(path: &Path, e: impl std::fmt::Display) -> String {
    format!("cannot draw {}: {e}", path.display())
}

/// A tick label with three significant digits; ticks within roundoff of zero read 0.
fn tick(v: f64, span: f64) -> String {
    if v.abs() < 1e-9 * span { "0".into() } else { sci(v, 2) }
}

/// Panels stacked vertically over a common time axis.
pub fn time_histories(path: &Path, title: &str, panels: &[Panel]) -> Result<(), String> {
    let root = SVGBackend::new(path, (900, 260 * panels.len() as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failed(path, e))?;
    let root = root.titled(title, ("sans-serif", 20)).map_err(|e| failed(path, e))?;
    let (t0, t1) = range(panels.iter().flat_map(|p| p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0))));
    for (area, panel) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
        let (y0, y1) = range(panel.series.iter().flat_map(|s| s.points.iter().map(|q| q.1)));
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(32)
            .y_label_area_size(80)
            .build_cartesian_2d(t0.max(0.0)..t1, y0..y1)
            .map_err(|e| failed(path, e))?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(panel.y_label.as_str())
            .y_label_formatter(&|v| tick(*v, y1 - y0))
            .draw()
            .map_err(|e| failed(path, e))?;
        for (k, s) in panel.series.iter().enumerate() {
            let color = COLORS[k % COLORS.len()];
            chart
                .draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(1)))
                .map_err(|e| failed(path, e))?
                .label(s.label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| failed(path, e))?;
    }
    root.present().map_err(|e| failed(path, e))
}

/// `|G|` over frequency on log–log axes, with vertical markers at given frequencies.
pub fn transmissibility(path: &Path, title: &str, x_label: &str, series: &[Series], markers: &[(f64, String)]) -> Result<(), String> {
    let root = SVGBackend::new(path, (900, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failed(path, e))?;
    let xs = series.iter().flat_map(|s| s.points.iter().map(|q| q.0)).filter(|x| *x > 0.0);
    let (x0, x1) = xs.fold((f64::INFINITY, 0.0_f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
    let positive = series.iter().flat_map(|s| s.points.iter().map(|q| q.1)).filter(|v| *v > 0.0);
    let (lo, hi) = positive.fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let (y0, y1) = (lo.max(hi * 1e-6) / 2.0, hi * 2.0);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
        .map_err(|e| failed(path, e))?;
    chart.configure_mesh().x_desc(x_label).y_desc("|G(iω)|").y_label_formatter(&|v| sci(*v, 0)).draw().map_err(|e| failed(path, e))?;
    for (k, s) in series.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        chart
            .draw_series(LineSeries::new(s.points.iter().copied().filter(|p| p.1 > 0.0), color.stroke_width(2)))
            .map_err(|e| failed(path, e))?
            .label(s.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
    }
    for (k, (x, label)) in markers.iter().enumerate() {
        let style = BLACK.mix(0.6).stroke_width(1);
        chart.draw_series(LineSeries::new([(*x, y0), (*x, y1)], style)).map_err(|e| failed(path, e))?;
        // Staggered, so that labels of close frequencies do not overlap.
        let height = y1 / 1.5 / 1.8_f64.powi(k as i32 % 2);
        chart.draw_series([Text::new(label.clone(), (*x, height), ("sans-serif", 13))]).map_err(|e| failed(path, e))?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::LowerLeft)
        .draw()
        .map_err(|e| failed(path, e))?;
    root.present().map_err(|e| failed(path, e))
}

/// The shape of a mode at a car's corners: body point and wheel displacement at each.
pub struct CornerShape {
    pub title: String,
    pub corners: Vec<String>,
    pub body: Vec<f64>,
    pub wheel: Vec<f64>,
}

/// One panel per mode: the body above each corner and the wheel below it, corner by corner,
/// normalized to the mode's largest displacement.
pub fn corner_modes(path: &Path, title: &str, shapes: &[CornerShape]) -> Result<(), String> {
    let columns = 4.min(shapes.len()).max(1);
    let rows = shapes.len().div_ceil(columns);
    let root = SVGBackend::new(path, (260 * columns as u32, 220 * rows as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failed(path, e))?;
    let root = root.titled(title, ("sans-serif", 18)).map_err(|e| failed(path, e))?;
    for (area, shape) in root.split_evenly((rows, columns)).iter().zip(shapes) {
        let n = shape.corners.len();
        let largest = shape.body.iter().chain(&shape.wheel).fold(0.0_f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
        let mut chart = ChartBuilder::on(area)
            .caption(shape.title.as_str(), ("sans-serif", 14))
            .margin(8)
            .x_label_area_size(24)
            .y_label_area_size(32)
            .build_cartesian_2d(-0.5..(n as f64 - 0.5), -1.1..1.1)
            .map_err(|e| failed(path, e))?;
        let labels = shape.corners.clone();
        chart
            .configure_mesh()
            .x_labels(n)
            .x_label_formatter(&|x| labels.get(x.round() as usize).cloned().unwrap_or_default())
            .y_labels(5)
            .draw()
            .map_err(|e| failed(path, e))?;
        for (k, (values, label)) in [(&shape.body, "body"), (&shape.wheel, "wheel")].into_iter().enumerate() {
            let color = COLORS[k];
            let points: Vec<(f64, f64)> = values.iter().enumerate().map(|(i, v)| (i as f64, v / largest)).collect();
            chart
                .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))
                .map_err(|e| failed(path, e))?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2)));
            chart.draw_series(points.into_iter().map(|p| Circle::new(p, 3, color.filled()))).map_err(|e| failed(path, e))?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| failed(path, e))?;
    }
    root.present().map_err(|e| failed(path, e))
}

/// Lines on linear axes.
pub fn lines(path: &Path, title: &str, x_label: &str, y_label: &str, series: &[Series]) -> Result<(), String> {
    let root = SVGBackend::new(path, (900, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failed(path, e))?;
    let (x0, x1) = range(series.iter().flat_map(|s| s.points.iter().map(|q| q.0)));
    let (_, y1) = range(series.iter().flat_map(|s| s.points.iter().map(|q| q.1)));
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, 0.0..y1)
        .map_err(|e| failed(path, e))?;
    chart.configure_mesh().x_desc(x_label).y_desc(y_label).draw().map_err(|e| failed(path, e))?;
    for (k, s) in series.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        chart
            .draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(2)))
            .map_err(|e| failed(path, e))?
            .label(s.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|e| failed(path, e))?;
    root.present().map_err(|e| failed(path, e))
}

/// A tick label in plain decimals, as many as ticks `span / 8` apart need to differ.
fn plain(v: f64, span: f64) -> String {
    let step = if span > 0.0 { span / 8.0 } else { v.abs().max(f64::MIN_POSITIVE) };
    let decimals = (-step.log10()).ceil().clamp(0.0, 12.0) as usize;
    let text = format!("{v:.decimals$}");
    // "-0.00" reads 0.
    if text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') { "0".into() } else { text }
}

/// The carpet plot of a sweep: comfort against road holding, each design a dot coloured by
/// its suspension travel (blue small to red large, the colour bar beside the axes, in mm), the
/// Pareto front of the objectives `weighed` ringed, and the legend under the axes, off the
/// data. Past 20 000 designs an even subsample is drawn (the front always whole), so the file
/// stays small.
pub fn carpet(path: &Path, title: &str, objectives: &[Option<[f64; 3]>], on_front: &[bool], weighed: &str) -> Result<(), String> {
    let finite: Vec<(usize, [f64; 3])> =
        objectives.iter().enumerate().filter_map(|(i, o)| o.filter(|o| o.iter().all(|v| v.is_finite())).map(|o| (i, o))).collect();
    let stride = finite.len().div_ceil(20_000).max(1);
    let drawn: Vec<&(usize, [f64; 3])> =
        finite.iter().enumerate().filter(|(k, (i, _))| k % stride == 0 || on_front[*i]).map(|(_, p)| p).collect();
    let (x0, x1) = range(finite.iter().map(|(_, o)| o[0]));
    let (y0, y1) = range(finite.iter().map(|(_, o)| o[1]));
    // The colour spans the travel itself (mm), unpadded, so the bar's ends are designs'.
    let (t0, t1) = finite.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, o)| (lo.min(1e3 * o[2]), hi.max(1e3 * o[2])));
    let (t0, t1) = if t0 < t1 {
        (t0, t1)
    } else if t0.is_finite() {
        (t0 - 0.5, t0 + 0.5)
    } else {
        (0.0, 1.0)
    };
    let colour = |t: f64| HSLColor(0.66 * (1.0 - ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)), 0.85, 0.45);
    let root = SVGBackend::new(path, (1000, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failed(path, e))?;
    let root = root.titled(title, ("sans-serif", 20)).map_err(|e| failed(path, e))?;
    let (left, bar_area) = root.split_horizontally(860);
    let (axes, legend) = left.split_vertically(640);
    let mut chart = ChartBuilder::on(&axes)
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| failed(path, e))?;
    chart
        .configure_mesh()
        .x_desc("comfort: Wk-weighted RMS acceleration (m/s²)")
        .y_desc("road holding: dynamic tire load RMS (N)")
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 15))
        .x_label_formatter(&|v| plain(*v, x1 - x0))
        .y_label_formatter(&|v| plain(*v, y1 - y0))
        .draw()
        .map_err(|e| failed(path, e))?;
    chart.draw_series(drawn.iter().map(|(_, o)| Circle::new((o[0], o[1]), 2, colour(1e3 * o[2]).filled()))).map_err(|e| failed(path, e))?;
    chart
        .draw_series(drawn.iter().filter(|(i, _)| on_front[*i]).map(|(_, o)| Circle::new((o[0], o[1]), 4, BLACK.stroke_width(1))))
        .map_err(|e| failed(path, e))?;
    // The legend, under the axes.
    let text = ("sans-serif", 15).into_font();
    let labels =
        ["a design, coloured by its suspension travel RMS (bar on the right)".to_string(), format!("on the Pareto front of {weighed}")];
    for (k, label) in labels.iter().enumerate() {
        let (x, y) = (110, 24 + 28 * k as i32);
        let marker = if k == 0 {
            Circle::new((x, y), 3, HSLColor(0.33, 0.85, 0.45).filled())
        } else {
            Circle::new((x, y), 4, BLACK.stroke_width(1))
        };
        legend.draw(&marker).map_err(|e| failed(path, e))?;
        legend.draw(&Text::new(label.as_str(), (x + 14, y - 8), text.clone())).map_err(|e| failed(path, e))?;
    }
    // The colour bar: the travel from blue to red.
    let mut bar = ChartBuilder::on(&bar_area.margin(16, 58, 8, 56))
        .y_label_area_size(0)
        .right_y_label_area_size(56)
        .build_cartesian_2d(0.0..1.0, t0..t1)
        .map_err(|e| failed(path, e))?;
    bar.configure_mesh()
        .disable_x_mesh()
        .disable_y_mesh()
        .disable_x_axis()
        .y_desc("suspension travel RMS (mm)")
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 15))
        .y_label_formatter(&|v| plain(*v, t1 - t0))
        .draw()
        .map_err(|e| failed(path, e))?;
    let slices = 100;
    bar.draw_series((0..slices).map(|k| {
        let (a, b) = (t0 + (t1 - t0) * k as f64 / slices as f64, t0 + (t1 - t0) * (k + 1) as f64 / slices as f64);
        Rectangle::new([(0.0, a), (1.0, b)], colour(0.5 * (a + b)).filled())
    }))
    .map_err(|e| failed(path, e))?;
    root.present().map_err(|e| failed(path, e))
}
