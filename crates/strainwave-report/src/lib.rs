//! Plots for strainwave results, as SVG text (no files: the caller writes them).
//!
//! One generic x–y line plot covers what the commands draw: ball loads around the
//! bearing, the deformed flexspline over the cam (with equal axes), pressures and
//! study curves.

use plotters::prelude::*;

/// A plotting failure (plotters' drawing errors, as text).
#[derive(Debug, thiserror::Error)]
#[error("cannot draw the plot `{title}`: {message}")]
pub struct PlotError {
    /// Plot title.
    pub title: String,
    /// What the drawing backend said.
    pub message: String,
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
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, self.size).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fail(&e))?;
            let mut chart = ChartBuilder::on(&root)
                .caption(&self.title, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| fail(&e))?;
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .draw()
                .map_err(|e| fail(&e))?;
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
            }
            for (i, s) in series.iter().enumerate() {
                let color = Palette99::pick(i).to_rgba();
                let pts: Vec<(f64, f64)> = s
                    .points
                    .iter()
                    .copied()
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .collect();
                chart
                    .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                    .map_err(|e| fail(&e))?
                    .label(s.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
                    });
                if s.markers {
                    chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                        .map_err(|e| fail(&e))?;
                }
            }
            if series.len() > 1 || self.band.is_some() {
                chart
                    .configure_series_labels()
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
            let mut chart = ChartBuilder::on(&main)
                .caption(&self.title, ("sans-serif", 18))
                .margin(12)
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

    #[test]
    fn empty_or_non_finite_data_still_draws() {
        let s = Plot::new("t", "x", "y")
            .equal()
            .svg(&[Series::line("nan", vec![(f64::NAN, 1.0)])])
            .unwrap();
        assert!(s.contains("</svg>"));
    }
}
