//! Line and grouped bar charts for the figures in docs/img (f_amp against E
//! per family, distances per method, ...), drawn like the previews so the docs
//! need no plotting toolchain. Save one with [`super::save_png`].

use tiny_skia::Pixmap;

use super::draw::{self, page, series_colour};
use super::label::{self, LegendEntry, Swatch};
use super::font::{self, Direction};

/// Smallest and largest accepted picture side; sizes outside are clamped.
const MIN_SIDE: u32 = 160;
const MAX_SIDE: u32 = 4096;

/// A 1-2-5 step near `raw` (e.g. 0.37 → 0.5), for axis ticks and grids.
pub fn nice_step(raw: f32) -> f32 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let magnitude = 10f32.powf(raw.log10().floor());
    let f = raw / magnitude;
    let nice = if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * magnitude
}

/// `v` with as many decimals as a 1-2-5 tick `step` needs (step 0.5 → "1.5", step 2 → "4").
pub fn format_tick(v: f32, step: f32) -> String {
    let decimals = (-(step.abs().log10() + 1e-4).floor()).clamp(0.0, 6.0) as usize;
    let v = if v.abs() < step.abs() * 1e-3 { 0.0 } else { v };
    format!("{v:.decimals$}")
}

/// A value range widened to whole ticks: (low, high, step).
fn nice_range(lo: f32, hi: f32) -> (f32, f32, f32) {
    let (lo, hi) = if lo.is_finite() && hi.is_finite() && lo <= hi { (lo, hi) } else { (0.0, 1.0) };
    let (lo, hi) = if hi - lo < 1e-6 * hi.abs().max(1.0) { (lo - 0.5 * lo.abs().max(1.0), hi + 0.5 * hi.abs().max(1.0)) } else { (lo, hi) };
    let step = nice_step((hi - lo) / 5.0);
    ((lo / step).floor() * step, (hi / step).ceil() * step, step)
}

fn text_scale(width: u32) -> u32 {
    if width >= 480 { 2 } else { 1 }
}

/// The plotting area of a chart and its value axes.
struct Axes {
    /// left, top, width, height in pixels.
    rect: (f32, f32, f32, f32),
    y: (f32, f32, f32),
    scale: u32,
}

impl Axes {
    /// Lays out title, legend, y label and tick labels around the plotting area and draws
    /// them; `right_pad` keeps room for a tick label centred on the right edge.
    fn draw(p: &mut Pixmap, title: &str, x_label: &str, y_label: &str, legend: &[LegendEntry], y: (f32, f32, f32), right_pad: f32) -> Axes {
        let ts = text_scale(p.width());
        let th = font::text_height(ts) as f32;
        let (w, h) = (p.width() as f32, p.height() as f32);
        let margin = 4.0 * ts as f32 + 4.0;
        label::text(p, margin, margin, title, ts, page::INK);
        let legend_top = margin + th * 1.8;
        label::legend(p, legend, ts, margin, legend_top, w - margin, page::INK);
        let top = legend_top + label::legend_height(legend, ts, w - 2.0 * margin) + th;
        let ticks: Vec<f32> = (0..).map(|i| y.0 + i as f32 * y.2).take_while(|v| *v <= y.1 + y.2 * 1e-3).collect();
        let tick_w = ticks.iter().map(|v| font::text_width(&format_tick(*v, y.2), ts)).max().unwrap_or(0) as f32;
        let left = margin + th + 2.0 * th + tick_w;
        let bottom = h - margin - th - 1.5 * th - th - 6.0;
        let rect = (left, top, (w - margin - right_pad - left).max(1.0), (bottom - top).max(1.0));
        let axes = Axes { rect, y, scale: ts };
        for v in &ticks {
            let py = axes.y_px(*v);
            draw::hline(p, py, rect.0, rect.0 + rect.2, 1.0, page::GRID);
            let label = format_tick(*v, y.2);
            label::text(p, left - 6.0 - font::text_width(&label, ts) as f32, py - th / 2.0, &label, ts, page::INK);
        }
        draw::vline(p, rect.0, rect.1, rect.1 + rect.3, 1.0, page::INK);
        draw::hline(p, rect.1 + rect.3, rect.0, rect.0 + rect.2, 1.0, page::INK);
        let x_w = font::text_width(x_label, ts) as f32;
        label::text(p, rect.0 + rect.2 / 2.0 - x_w / 2.0, h - margin - th, x_label, ts, page::INK);
        let y_w = font::text_width(y_label, ts) as f32;
        font::draw_text(p, margin, rect.1 + rect.3 / 2.0 + y_w / 2.0, y_label, ts, page::INK, Direction::Up);
        axes
    }

    fn y_px(&self, v: f32) -> f32 {
        let (_, t, _, h) = self.rect;
        t + h - (v - self.y.0) / (self.y.1 - self.y.0) * h
    }

    /// Baseline for tick labels under the plotting area.
    fn below(&self) -> f32 {
        self.rect.1 + self.rect.3 + 6.0
    }
}

fn blank(width: u32, height: u32) -> Pixmap {
    let (w, h) = (width.clamp(MIN_SIDE, MAX_SIDE), height.clamp(MIN_SIDE, MAX_SIDE));
    draw::canvas(w, h, page::PAPER).expect("a side clamped to 160..=4096 always allocates")
}

fn bounds(values: impl Iterator<Item = f32>) -> (f32, f32) {
    values.filter(|v| v.is_finite()).fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)))
}

/// Several named (x, y) series on shared axes, with markers at the points.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<(String, Vec<(f32, f32)>)>,
}

impl LineChart {
    /// A `width` × `height` PNG-ready picture (each side clamped to 160..=4096); non-finite points are skipped.
    pub fn render(&self, width: u32, height: u32) -> Pixmap {
        let mut p = blank(width, height);
        let points = || self.series.iter().flat_map(|(_, s)| s.iter()).filter(|(x, y)| x.is_finite() && y.is_finite());
        let (ylo, yhi) = bounds(points().map(|p| p.1));
        let (xlo, xhi) = bounds(points().map(|p| p.0));
        let legend: Vec<LegendEntry> = self.series.iter().enumerate().map(|(i, (n, _))| (n.as_str(), series_colour(i), Swatch::Line)).collect();
        let x = nice_range(xlo, xhi);
        let ts = text_scale(p.width());
        let right_pad = font::text_width(&format_tick(x.1, x.2), ts) as f32 / 2.0;
        let axes = Axes::draw(&mut p, &self.title, &self.x_label, &self.y_label, &legend, nice_range(ylo, yhi), right_pad);
        let (l, t, w, h) = axes.rect;
        let x_px = |v: f32| l + (v - x.0) / (x.1 - x.0) * w;
        for v in (0..).map(|i| x.0 + i as f32 * x.2).take_while(|v| *v <= x.1 + x.2 * 1e-3) {
            let px = x_px(v);
            draw::vline(&mut p, px, t, t + h, 1.0, page::GRID);
            draw::vline(&mut p, px, t + h, t + h + 4.0, 1.0, page::INK);
            let label = format_tick(v, x.2);
            label::text(&mut p, px - font::text_width(&label, ts) as f32 / 2.0, axes.below(), &label, ts, page::INK);
        }
        draw::vline(&mut p, l, t, t + h, 1.0, page::INK);
        for (i, (_, s)) in self.series.iter().enumerate() {
            let pts: Vec<(f32, f32)> = s.iter().filter(|(a, b)| a.is_finite() && b.is_finite()).map(|(a, b)| (x_px(*a), axes.y_px(*b))).collect();
            let colour = series_colour(i);
            draw::polyline(&mut p, &pts, 1.0 + ts as f32, colour);
            for (px, py) in pts {
                draw::disc(&mut p, px, py, 1.5 + 1.5 * ts as f32, colour);
            }
        }
        p
    }
}

/// Grouped bars: for each group (e.g. an action family) one bar per series (e.g. a method).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BarChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub groups: Vec<String>,
    /// A name and one value per group; missing or non-finite values leave a gap.
    pub series: Vec<(String, Vec<f32>)>,
}

impl BarChart {
    /// A `width` × `height` PNG-ready picture (each side clamped to 160..=4096); bars rise from zero.
    pub fn render(&self, width: u32, height: u32) -> Pixmap {
        let mut p = blank(width, height);
        let (lo, hi) = bounds(self.series.iter().flat_map(|(_, v)| v.iter().copied()));
        let (lo, hi) = if lo.is_finite() { (lo.min(0.0), hi.max(0.0)) } else { (0.0, 1.0) };
        let legend: Vec<LegendEntry> = self.series.iter().enumerate().map(|(i, (n, _))| (n.as_str(), series_colour(i), Swatch::Block)).collect();
        let axes = Axes::draw(&mut p, &self.title, &self.x_label, &self.y_label, &legend, nice_range(lo, hi), 0.0);
        let (l, _, w, _) = axes.rect;
        let ts = axes.scale;
        let groups = self.groups.len().max(1) as f32;
        let group_w = w / groups;
        let bar_w = group_w * 0.8 / self.series.len().max(1) as f32;
        let zero = axes.y_px(0.0);
        for (g, name) in self.groups.iter().enumerate() {
            let gx = l + g as f32 * group_w;
            let fits = (group_w / (font::GLYPH_WIDTH * ts) as f32) as usize;
            let label: String = name.chars().take(fits.max(1)).collect();
            label::text(&mut p, gx + group_w / 2.0 - font::text_width(&label, ts) as f32 / 2.0, axes.below(), &label, ts, page::INK);
            for (i, (_, values)) in self.series.iter().enumerate() {
                let Some(v) = values.get(g).copied().filter(|v| v.is_finite()) else { continue };
                let x = gx + group_w * 0.1 + i as f32 * bar_w;
                let y = axes.y_px(v);
                draw::fill_rect(&mut p, x + 1.0, y.min(zero), (bar_w - 2.0).max(1.0), (y - zero).abs(), series_colour(i));
                let value = format!("{v:.3}");
                let value = value.trim_end_matches('0').trim_end_matches('.');
                if font::text_width(value, 1) as f32 <= bar_w {
                    let vy = if v >= 0.0 { y - font::GLYPH_HEIGHT as f32 - 3.0 } else { y + 3.0 };
                    label::text(&mut p, x + bar_w / 2.0 - font::text_width(value, 1) as f32 / 2.0, vy, value, 1, page::INK);
                }
            }
        }
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_one_two_five() {
        assert_eq!(nice_step(0.37), 0.5);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(nice_step(1.2), 2.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert!((nice_step(0.013) - 0.02).abs() < 1e-7);
        assert_eq!(nice_step(f32::NAN), 1.0);
        assert_eq!(nice_step(0.0), 1.0);
    }

    #[test]
    fn ticks_have_the_decimals_their_step_needs() {
        assert_eq!(format_tick(1.5, 0.5), "1.5");
        assert_eq!(format_tick(4.0, 2.0), "4");
        assert_eq!(format_tick(0.04, 0.02), "0.04");
        assert_eq!(format_tick(0.1, 0.1), "0.1");
        assert_eq!(format_tick(-1e-9, 0.1), "0.0", "no negative zero");
    }

    #[test]
    fn ranges_cover_the_data_in_whole_ticks() {
        assert_eq!(nice_range(0.003, 0.07), (0.0, 0.08, 0.02));
        let (lo, hi, step) = nice_range(3.0, 3.0);
        assert!(lo < 3.0 && hi > 3.0 && step > 0.0, "a flat series still gets a range");
        assert_eq!(nice_range(f32::INFINITY, f32::NEG_INFINITY), (0.0, 1.0, 0.2), "no data");
    }
}
