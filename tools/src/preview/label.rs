//! Text and legends: the font's glyphs laid out with the drawing primitives.

use tiny_skia::Pixmap;

use super::draw::{Rgb, disc, fill_rect, hline};
use super::font::{self, Direction};

/// Text reading rightwards from its top-left corner.
pub fn text(pixmap: &mut Pixmap, x: f32, y: f32, s: &str, scale: u32, colour: Rgb) {
    font::draw_text(pixmap, x, y, s, scale, colour, Direction::Right);
}

/// How a legend entry's swatch looks: a line sample, a dot or a filled block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Swatch {
    Line,
    Dot,
    Block,
}

/// One legend entry: label, colour and swatch.
pub type LegendEntry<'a> = (&'a str, Rgb, Swatch);

/// Top-left corners of legend entries laid out left to right from (left, top),
/// wrapping to a new row when an entry would pass `right`.
fn legend_positions(entries: &[LegendEntry], scale: u32, left: f32, top: f32, right: f32) -> Vec<(f32, f32)> {
    let h = font::text_height(scale) as f32;
    let (mut x, mut y) = (left, top);
    let mut out = Vec::with_capacity(entries.len());
    for (label, _, _) in entries {
        let width = 2.5 * h + font::text_width(label, scale) as f32;
        if x > left && x + width > right {
            x = left;
            y += legend_row_height(scale);
        }
        out.push((x, y));
        x += width + 1.5 * h;
    }
    out
}

fn legend_row_height(scale: u32) -> f32 {
    font::text_height(scale) as f32 * 1.8
}

/// Height a legend takes when wrapped to `width`, so layouts can reserve room for it.
pub fn legend_height(entries: &[LegendEntry], scale: u32, width: f32) -> f32 {
    let rows = legend_positions(entries, scale, 0.0, 0.0, width).last().map_or(0.0, |p| (p.1 / legend_row_height(scale)).round() + 1.0);
    rows * legend_row_height(scale)
}

/// Draws a wrapped legend with its top-left at (left, top); labels in `ink`.
pub fn legend(pixmap: &mut Pixmap, entries: &[LegendEntry], scale: u32, left: f32, top: f32, right: f32, ink: Rgb) {
    let h = font::text_height(scale) as f32;
    for ((label, colour, swatch), (x, y)) in entries.iter().zip(legend_positions(entries, scale, left, top, right)) {
        match swatch {
            Swatch::Line => hline(pixmap, y + h / 2.0, x, x + 2.0 * h, (h / 4.0).max(2.0).round(), *colour),
            Swatch::Dot => disc(pixmap, x + h, y + h / 2.0, h / 2.5, *colour),
            Swatch::Block => fill_rect(pixmap, x + h / 2.0, y, h, h, *colour),
        }
        text(pixmap, x + 2.5 * h, y, label, scale, ink);
    }
}
