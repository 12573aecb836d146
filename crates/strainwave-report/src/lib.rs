//! Plots for strainwave results, as SVG text, and the tables of the results pages as
//! HTML or Markdown ([`page`]); no files: the caller writes them.
//!
//! One generic x–y line plot covers what the commands draw: ball loads around the
//! bearing, the deformed flexspline over the cam (with equal axes), pressures and
//! study curves. The layout is checked against the frame without a font at hand, by
//! an estimate of the text's width ([`text_width_px`]): a title wider than the plot
//! is wrapped onto more lines, the legend goes where it covers the fewest data, and
//! an axis whose values are all integers (tooth counts, ball counts, torques in whole
//! N·m) has ticks at integers only.

pub mod page;

use std::ops::Range;

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// The title's font size, in plotters' units (the SVG's `font-size` is this / 1.24).
pub const TITLE_FONT: f64 = 18.0;

/// The plot's margin around the chart, px.
const MARGIN: u32 = 12;

/// An estimate of the width, in px, of `text` in a sans-serif font of plotters'
/// `size`: 0.55 em a character, over the widths DejaVu Sans gives mixed titles and
/// legends (0.49–0.54 em, measured with rsvg-convert; Arial and Helvetica are
/// narrower). Plotters' own estimate, 0.7 em a byte, is far off for η, ·, ₀.
pub fn text_width_px(text: &str, size: f64) -> f64 {
    text.chars().count() as f64 * 0.55 * size / 1.24
}

/// `text` broken at spaces into lines of at most `width` px at plotters' font `size`
/// ([`text_width_px`]); a word wider than a line stays whole on its own line.
pub fn wrap(text: &str, width: f64, size: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(line) if text_width_px(&format!("{line} {word}"), size) <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    if lines.is_empty() {
        lines.push(String::new());
    }
    lines
}

/// Whether `x` is an integer (to rounding).
fn is_integer(x: f64) -> bool {
    x.is_finite() && (x - x.round()).abs() <= 1e-9 * x.abs().max(1.0)
}

/// Integer ticks over `range`, at most `max` of them, a step of 1, 2 or 5 × 10^k.
fn integer_ticks(range: &Range<f64>, max: usize) -> Vec<f64> {
    let (lo, hi) = (range.start.ceil(), range.end.floor());
    if !range.start.is_finite() || !range.end.is_finite() || hi < lo || max == 0 {
        return Vec::new();
    }
    let mut step = 1.0;
    'search: loop {
        for m in [1.0, 2.0, 5.0] {
            if ((hi - lo) / (step * m)).floor() + 1.0 <= max as f64 {
                step *= m;
                break 'search;
            }
        }
        step *= 10.0;
    }
    let first = (lo / step).ceil() * step;
    (0..)
        .map(|i| first + i as f64 * step)
        .take_while(|x| *x <= hi)
        .collect()
}

/// An axis of f64 values with plotters' own ticks, or, if `integral`, its integer
/// ticks only (plotters' where they are integers, else every few integers).
struct Axis {
    inner: RangedCoordf64,
    integral: bool,
}

impl Axis {
    fn new(range: Range<f64>, integral: bool) -> Self {
        Axis {
            inner: range.into(),
            integral,
        }
    }
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        let (max, light) = (hint.max_num_points(), hint.weight().allow_light_points());
        let points = self.inner.key_points(hint);
        if !self.integral {
            return points;
        }
        let integers: Vec<f64> = points
            .into_iter()
            .filter(|x| is_integer(*x))
            .map(f64::round)
            .collect();
        if integers.len() >= 2 || light {
            integers
        } else {
            integer_ticks(&self.inner.range(), max)
        }
    }

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }
}

impl ValueFormatter<f64> for Axis {
    fn format(value: &f64) -> String {
        RangedCoordf64::format(value)
    }

    /// Plotters' tick label, or on an integral axis the integer (no "-0").
    fn format_ext(&self, value: &f64) -> String {
        if self.integral {
            format!("{}", value.round() as i64)
        } else {
            Self::format(value)
        }
    }
}

/// Where a legend box of `size` (px) goes in a plotting area of `area` (px), among
/// plotters' corner, side and centre places, so that it covers the fewest of the
/// `samples` (px, relative to the area): the first of the fewest in the order upper
/// right, upper left, lower right, lower left, middle right, middle left, upper
/// middle, lower middle.
fn legend_place(size: (i32, i32), area: (i32, i32), samples: &[(i32, i32)]) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let places = [
        UpperRight,
        UpperLeft,
        LowerRight,
        LowerLeft,
        MiddleRight,
        MiddleLeft,
        UpperMiddle,
        LowerMiddle,
    ];
    let (w, h) = size;
    let corner = |p: &SeriesLabelPosition| {
        let x = match p {
            UpperLeft | MiddleLeft | LowerLeft => 5,
            UpperMiddle | MiddleMiddle | LowerMiddle => (area.0 - w) / 2,
            _ => area.0 - w - 5,
        };
        let y = match p {
            UpperLeft | UpperMiddle | UpperRight => 5,
            MiddleLeft | MiddleMiddle | MiddleRight => (area.1 - h) / 2,
            _ => area.1 - h - 5,
        };
        (x, y)
    };
    // A marker's radius and a line's half width around the box.
    let pad = 4;
    let covered = |p: &SeriesLabelPosition| {
        let (x, y) = corner(p);
        samples
            .iter()
            .filter(|(sx, sy)| {
                (x - pad..=x + w + pad).contains(sx) && (y - pad..=y + h + pad).contains(sy)
            })
            .count()
    };
    let mut best = (usize::MAX, MiddleRight);
    for p in places {
        let n = covered(&p);
        if n < best.0 {
            best = (n, p);
        }
    }
    best.1
}

/// Points along the polyline through `pixels` about every 2 px (each vertex too).
fn along(pixels: &[(i32, i32)]) -> Vec<(i32, i32)> {
    let mut out: Vec<(i32, i32)> = pixels.to_vec();
    for w in pixels.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
        let n = (dx.hypot(dy) / 2.0).ceil().min(2000.0) as i32;
        for k in 1..n {
            let t = f64::from(k) / f64::from(n);
            out.push((a.0 + (t * dx).round() as i32, a.1 + (t * dy).round() as i32));
        }
    }
    out
}

/// A plotting failure (plotters' drawing errors, as text).
#[derive(Debug, thiserror::Error)]
#[error("cannot draw the plot `{title}`: {message}")]
pub struct PlotError {
    /// Plot title.
    pub title: String,
    /// What the drawing backend said.
    pub message: String,
}

/// `area` less the plot's margin, with `title` centred on top, on as many lines as
/// its width needs ([`wrap`]); returns the area below the title.
fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
) -> Result<DrawingArea<DB, plotters::coord::Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut area = area.margin(MARGIN, MARGIN, MARGIN, MARGIN);
    let width = f64::from(area.dim_in_pixel().0);
    for line in wrap(title, width, TITLE_FONT) {
        area = area.titled(&line, ("sans-serif", TITLE_FONT))?;
    }
    Ok(area)
}

/// One named curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
    /// Draw markers at the points as well as the line.
    pub markers: bool,
}

impl Series {
    /// A line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            markers: false,
        }
    }

    /// A line with markers.
    pub fn marked(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            markers: true,
        }
    }
}

/// Plot settings.
#[derive(Debug, Clone)]
pub struct Plot {
    /// Title.
    pub title: String,
    /// x axis label.
    pub x_label: String,
    /// y axis label.
    pub y_label: String,
    /// Same scale on both axes (shapes).
    pub equal_axes: bool,
    /// Size in pixels.
    pub size: (u32, u32),
    /// A shaded horizontal band behind the curves: (legend label, y low, y high).
    pub band: Option<(String, f64, f64)>,
}

impl Plot {
    /// A 720 × 480 plot.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Plot {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            equal_axes: false,
            size: (720, 480),
            band: None,
        }
    }

    /// A shaded band from `lo` to `hi` in y across the plot, named in the legend (a
    /// measured range to compare the curves with).
    pub fn band(mut self, label: impl Into<String>, lo: f64, hi: f64) -> Self {
        self.band = Some((label.into(), lo.min(hi), lo.max(hi)));
        self
    }

    /// Same scale on both axes, square canvas.
    pub fn equal(mut self) -> Self {
        self.equal_axes = true;
        self.size = (640, 640);
        self
    }

    /// Renders the series as SVG text.
    pub fn svg(&self, series: &[Series]) -> Result<String, PlotError> {
        let fail = |e: &dyn std::fmt::Display| PlotError {
            title: self.title.clone(),
            message: e.to_string(),
        };
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for (x, y) in series.iter().flat_map(|s| s.points.iter()) {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(*x);
                x1 = x1.max(*x);
                y0 = y0.min(*y);
                y1 = y1.max(*y);
            }
        }
        if !(x0.is_finite() && y0.is_finite()) {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        if let Some((_, lo, hi)) = &self.band {
            (y0, y1) = (y0.min(*lo), y1.max(*hi));
        }
        let pad = |a: f64, b: f64| {
            let d = if b > a {
                (b - a) * 0.05
            } else {
                a.abs().max(1.0) * 0.05
            };
            (a - d, b + d)
        };
        let ((mut x0, mut x1), (mut y0, mut y1)) = (pad(x0, x1), pad(y0, y1));
        if self.equal_axes {
            let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
            let half = ((x1 - x0).max(y1 - y0)) / 2.0;
            (x0, x1, y0, y1) = (cx - half, cx + half, cy - half, cy + half);
        }
        let finite = || {
            series
                .iter()
                .flat_map(|s| s.points.iter())
                .filter(|(x, y)| x.is_finite() && y.is_finite())
        };
        let any = finite().next().is_some();
        let x_integral = any && finite().all(|(x, _)| is_integer(*x));
        let y_integral = any
            && finite().all(|(_, y)| is_integer(*y))
            && self
                .band
                .as_ref()
                .is_none_or(|(_, lo, hi)| is_integer(*lo) && is_integer(*hi));
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, self.size).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fail(&e))?;
            let area = titled(&root, &self.title).map_err(|e| fail(&e))?;
            let mut chart = ChartBuilder::on(&area)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(Axis::new(x0..x1, x_integral), Axis::new(y0..y1, y_integral))
                .map_err(|e| fail(&e))?;
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .draw()
                .map_err(|e| fail(&e))?;
            let mut labels: Vec<&str> = Vec::new();
            if let Some((label, lo, hi)) = &self.band {
                let shade = RGBColor(120, 120, 120).mix(0.18);
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(x0, *lo), (x1, *hi)],
                        shade.filled(),
                    )))
                    .map_err(|e| fail(&e))?
                    .label(label.clone())
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 5), (x + 16, y + 5)], shade.filled())
                    });
                labels.push(label);
            }
            let base = chart.plotting_area().get_base_pixel();
            let mut samples: Vec<(i32, i32)> = Vec::new();
            for (i, s) in series.iter().enumerate() {
                let color = Palette99::pick(i).to_rgba();
                let pts: Vec<(f64, f64)> = s
                    .points
                    .iter()
                    .copied()
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .collect();
                let pixels: Vec<(i32, i32)> = pts
                    .iter()
                    .map(|p| {
                        let (x, y) = chart.backend_coord(p);
                        (x - base.0, y - base.1)
                    })
                    .collect();
                samples.extend(along(&pixels));
                chart
                    .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                    .map_err(|e| fail(&e))?
                    .label(s.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
                    });
                labels.push(&s.label);
                if s.markers {
                    chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                        .map_err(|e| fail(&e))?;
                }
            }
            if series.len() > 1 || self.band.is_some() {
                // The box as plotters sizes it: its default 12-point font, 30 px for
                // the symbol and a margin of 10 px.
                let font: TextStyle = ("sans-serif", 12).into_font().into();
                let mut text = MultiLineText::<(i32, i32), &str>::new((0, 0), &font);
                for l in labels {
                    text.push_line(l);
                }
                let (w, h) = text.estimate_dimension().map_err(|e| fail(&e))?;
                let (aw, ah) = chart.plotting_area().dim_in_pixel();
                let place = legend_place((w + 50, h + 20), (aw as i32, ah as i32), &samples);
                chart
                    .configure_series_labels()
                    .position(place)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| fail(&e))?;
            }
            root.present().map_err(|e| fail(&e))?;
        }
        Ok(out)
    }
}

/// A heat map: rectangular cells coloured by value (white at zero, through yellow and
/// red to black at the largest value), with a colour scale along the right edge.
#[derive(Debug, Clone)]
pub struct HeatCell {
    /// Cell extent in x (low, high).
    pub x: (f64, f64),
    /// Cell extent in y (low, high).
    pub y: (f64, f64),
    /// Value (≥ 0 is coloured; the scale runs from 0 to the largest value).
    pub value: f64,
}

fn heat_colour(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    // White → yellow → red → dark red.
    let (r, g, b) = if t < 0.33 {
        let u = t / 0.33;
        (255.0, 255.0, 255.0 * (1.0 - u))
    } else if t < 0.66 {
        let u = (t - 0.33) / 0.33;
        (255.0, 255.0 * (1.0 - u), 0.0)
    } else {
        let u = (t - 0.66) / 0.34;
        (255.0 * (1.0 - 0.6 * u), 0.0, 0.0)
    };
    RGBColor(r as u8, g as u8, b as u8)
}

impl Plot {
    /// Renders a heat map of `cells` as SVG text; `value_label` names the colour scale.
    pub fn heat_svg(&self, cells: &[HeatCell], value_label: &str) -> Result<String, PlotError> {
        let fail = |e: &dyn std::fmt::Display| PlotError {
            title: self.title.clone(),
            message: e.to_string(),
        };
        let finite: Vec<&HeatCell> = cells
            .iter()
            .filter(|c| c.value.is_finite() && c.x.0.is_finite() && c.x.1.is_finite())
            .filter(|c| c.y.0.is_finite() && c.y.1.is_finite())
            .collect();
        let fold = |f: &dyn Fn(&HeatCell) -> f64, min: bool| {
            finite.iter().map(|c| f(c)).fold(
                if min {
                    f64::INFINITY
                } else {
                    f64::NEG_INFINITY
                },
                |a, b| if min { a.min(b) } else { a.max(b) },
            )
        };
        let (mut x0, mut x1) = (fold(&|c| c.x.0, true), fold(&|c| c.x.1, false));
        let (mut y0, mut y1) = (fold(&|c| c.y.0, true), fold(&|c| c.y.1, false));
        if !(x0 < x1 && y0 < y1) {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        let vmax = fold(&|c| c.value, false).max(f64::MIN_POSITIVE);
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, self.size).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fail(&e))?;
            let (main, legend) = root.split_horizontally(self.size.0 - 110);
            let main = titled(&main, &self.title).map_err(|e| fail(&e))?;
            let mut chart = ChartBuilder::on(&main)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| fail(&e))?;
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .disable_mesh()
                .draw()
                .map_err(|e| fail(&e))?;
            chart
                .draw_series(finite.iter().map(|c| {
                    Rectangle::new(
                        [(c.x.0, c.y.0), (c.x.1, c.y.1)],
                        heat_colour(c.value / vmax).filled(),
                    )
                }))
                .map_err(|e| fail(&e))?;
            let mut bar = ChartBuilder::on(&legend)
                .margin_top(40)
                .margin_bottom(52)
                .margin_right(8)
                .y_label_area_size(56)
                .caption(value_label, ("sans-serif", 12))
                .build_cartesian_2d(0.0..1.0, 0.0..vmax)
                .map_err(|e| fail(&e))?;
            bar.configure_mesh()
                .disable_x_axis()
                .disable_mesh()
                .draw()
                .map_err(|e| fail(&e))?;
            bar.draw_series((0..64).map(|i| {
                let (a, b) = (vmax * i as f64 / 64.0, vmax * (i + 1) as f64 / 64.0);
                Rectangle::new(
                    [(0.0, a), (1.0, b)],
                    heat_colour((i as f64 + 0.5) / 64.0).filled(),
                )
            }))
            .map_err(|e| fail(&e))?;
            root.present().map_err(|e| fail(&e))?;
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_an_svg_with_title_and_labels() {
        let s = Plot::new("Ball loads", "angle, deg", "load, N")
            .svg(&[
                Series::marked("paper-1", vec![(0.0, 1.0), (90.0, 3.0)]),
                Series::line("b", vec![(0.0, 2.0)]),
            ])
            .unwrap();
        assert!(s.starts_with("<svg"));
        assert!(s.contains("Ball loads") && s.contains("angle, deg") && s.contains("paper-1"));
    }

    #[test]
    fn a_band_is_shaded_named_and_kept_in_view() {
        // Curves at 0.1–0.3 and a band at 0.80–0.85: the y axis reaches the band, which
        // is labelled in the legend even with one curve.
        let s = Plot::new("eta", "torque", "eta_H")
            .band("measured", 0.85, 0.80)
            .svg(&[Series::marked("model", vec![(100.0, 0.1), (800.0, 0.3)])])
            .unwrap();
        assert!(s.contains("measured") && s.contains("model"));
        // Tick labels are text lines of their own: the band's 0.8 is on the axis.
        assert!(s.contains("\n0.8\n"), "{s}");
        let bare = Plot::new("eta", "torque", "eta_H")
            .svg(&[Series::marked("model", vec![(100.0, 0.1), (800.0, 0.3)])])
            .unwrap();
        assert!(!bare.contains("\n0.8\n"), "the bare plot stops near 0.3");
        assert!(s.matches("<rect").count() > bare.matches("<rect").count());
    }

    #[test]
    fn heat_map_colours_cells_by_value() {
        let cells = vec![
            HeatCell {
                x: (0.0, 1.0),
                y: (0.0, 1.0),
                value: 0.0,
            },
            HeatCell {
                x: (1.0, 2.0),
                y: (0.0, 1.0),
                value: 5.0,
            },
        ];
        let s = Plot::new("q map", "tooth angle, deg", "z, mm")
            .heat_svg(&cells, "q, N/mm")
            .unwrap();
        assert!(s.contains("q map") && s.contains("q, N/mm"));
        // The largest value is drawn dark red, zero white.
        assert!(s.contains("#660000"), "the largest cell is not dark red");
        assert_eq!(heat_colour(0.0), RGBColor(255, 255, 255));
        assert_eq!(heat_colour(1.0), RGBColor(102, 0, 0));
    }

    /// The text lines of an SVG (plotters writes each text's content on a line of its
    /// own) with their font size, for the title's lines.
    fn texts(svg: &str) -> Vec<(f64, String)> {
        let lines: Vec<&str> = svg.lines().collect();
        lines
            .windows(2)
            .filter_map(|w| {
                let size = w[0].split("font-size=\"").nth(1)?.split('"').next()?;
                Some((size.parse().ok()?, w[1].to_string()))
            })
            .collect()
    }

    #[test]
    fn a_long_title_is_wrapped_to_the_frame() {
        let title = "Figure 2: η_H of drive 1 against load, X_b = 3.99, 3.97, 3.95 (printed) and 4.306 (effective, calibrated)";
        let s = Plot::new(title, "x", "y")
            .svg(&[Series::line("a", vec![(0.0, 1.0), (1.0, 2.0)])])
            .unwrap();
        let size = TITLE_FONT / 1.24;
        let lines: Vec<String> = texts(&s)
            .into_iter()
            .filter(|(f, _)| (f - size).abs() < 1e-9)
            .map(|(_, t)| t)
            .collect();
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert_eq!(lines.join(" "), title);
        for l in &lines {
            assert!(text_width_px(l, TITLE_FONT) <= 720.0 - 2.0 * 12.0, "{l}");
        }
        // The estimate is not below what DejaVu Sans draws (740 px for this title).
        assert!(text_width_px(title, TITLE_FONT) >= 740.0);
        // A short title stays on one line.
        assert_eq!(wrap("Figure 3", 696.0, TITLE_FONT), vec!["Figure 3"]);
    }

    #[test]
    fn an_integral_axis_has_integer_ticks_only() {
        // Tooth counts 196 … 198: plotters alone would tick every 0.2.
        let s = Plot::new("teeth", "Z_g", "η")
            .svg(&[Series::marked(
                "a",
                vec![(196.0, 0.5), (197.0, 0.55), (198.0, 0.6)],
            )])
            .unwrap();
        for t in ["\n196\n", "\n197\n", "\n198\n"] {
            assert!(s.contains(t), "{t}");
        }
        assert!(!s.contains("196.5") && !s.contains("196.0"), "{s}");
        // The y axis, not integral, keeps its decimals.
        assert!(s.contains("\n0.5\n"));
        // Torques in whole N·m: 200, not 200.0.
        let t = Plot::new("load", "M_c, N·m", "η")
            .svg(&[Series::marked("a", vec![(100.0, 0.1), (1600.0, 0.3)])])
            .unwrap();
        assert!(t.contains("\n200\n") && !t.contains("200.0"), "{t}");
        assert_eq!(integer_ticks(&(0.2..0.8), 10), Vec::<f64>::new());
        assert_eq!(integer_ticks(&(-0.5..2.5), 10), vec![0.0, 1.0, 2.0]);
        assert_eq!(integer_ticks(&(0.0..100.0), 5), vec![0.0, 50.0, 100.0]);
    }

    #[test]
    fn the_legend_goes_where_it_covers_no_curve() {
        // Two curves along the top: the legend box goes below them.
        let s = Plot::new("t", "x", "y")
            .svg(&[
                Series::line("one", vec![(0.0, 1.0), (10.0, 1.0)]),
                Series::line("two", vec![(0.0, 0.0), (10.0, 0.9)]),
            ])
            .unwrap();
        assert!(s.contains("one") && s.contains("two"));
        let area = (600, 400);
        let top: Vec<(i32, i32)> = along(&[(0, 10), (600, 10)]);
        assert!(matches!(
            legend_place((120, 50), area, &top),
            SeriesLabelPosition::LowerRight
        ));
        let rising = along(&[(0, 400), (600, 0)]);
        assert!(matches!(
            legend_place((120, 50), area, &rising),
            SeriesLabelPosition::UpperLeft
        ));
        assert!(matches!(
            legend_place((120, 50), area, &[]),
            SeriesLabelPosition::UpperRight
        ));
    }

    #[test]
    fn empty_or_non_finite_data_still_draws() {
        let s = Plot::new("t", "x", "y")
            .equal()
            .svg(&[Series::line("nan", vec![(f64::NAN, 1.0)])])
            .unwrap();
        assert!(s.contains("</svg>"));
    }
}
