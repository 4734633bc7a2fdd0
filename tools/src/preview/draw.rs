//! Drawing primitives and the colours every preview shares, so the sheet, the
//! GIF, the top-down plot and the docs figures read as one family.

use tiny_skia::{Color, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

use cinecam::error::{Error, Result};

/// An opaque sRGB colour; opaque so that anti-aliased edges only ever blend
/// between palette colours, which keeps the GIF's nearest-colour palette exact.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    pub fn color(self) -> Color {
        Color::from_rgba8(self.0, self.1, self.2, 255)
    }
}

/// Colours of a view through the camera (a dark viewfinder).
pub mod viewfinder {
    use super::Rgb;
    pub const BACKGROUND: Rgb = Rgb(28, 30, 36);
    pub const THIRDS: Rgb = Rgb(84, 88, 102);
    /// The keep-in-frame guard's safe area (`cinecam::keep_in_frame`).
    pub const SAFE_AREA: Rgb = Rgb(46, 108, 92);
    pub const TARGET: Rgb = Rgb(255, 176, 0);
    /// The headroom line: the row of the top of the head (`cinecam::shot_size::crown`).
    pub const HEADROOM: Rgb = Rgb(200, 120, 255);
    pub const BONE_MIDDLE: Rgb = Rgb(235, 235, 240);
    pub const BONE_LEFT: Rgb = Rgb(90, 190, 255);
    pub const BONE_RIGHT: Rgb = Rgb(130, 225, 110);
    pub const BODY_CENTRE: Rgb = Rgb(255, 40, 90);
    pub const LABEL_BACK: Rgb = Rgb(0, 0, 0);
    pub const LABEL_TEXT: Rgb = Rgb(255, 255, 255);
    /// Every colour a view uses: the animated GIF's global palette.
    pub const PALETTE: [Rgb; 11] = [BACKGROUND, THIRDS, SAFE_AREA, TARGET, HEADROOM, BONE_MIDDLE, BONE_LEFT, BONE_RIGHT, BODY_CENTRE, LABEL_BACK, LABEL_TEXT];
}

/// Colours of sheets and charts around the views.
pub mod page {
    use super::Rgb;
    /// Behind and between the views of a sheet.
    pub const SHEET: Rgb = Rgb(12, 12, 16);
    pub const SHEET_TEXT: Rgb = Rgb(225, 225, 230);
    /// Background of plots and charts (light, for docs pages).
    pub const PAPER: Rgb = Rgb(255, 255, 255);
    pub const INK: Rgb = Rgb(30, 30, 36);
    pub const GRID: Rgb = Rgb(228, 228, 234);
    pub const MUTED: Rgb = Rgb(120, 120, 130);
}

/// Okabe–Ito colours (distinguishable with colour-vision deficiencies), one per series or camera.
pub const SERIES: [Rgb; 6] = [Rgb(0, 114, 178), Rgb(213, 94, 0), Rgb(0, 158, 115), Rgb(204, 121, 167), Rgb(230, 159, 0), Rgb(86, 180, 233)];

pub fn series_colour(i: usize) -> Rgb {
    SERIES[i % SERIES.len()]
}

/// A blank pixmap; sizes come from callers' options, so a bad one is an error, not a panic.
pub fn canvas(width: u32, height: u32, colour: Rgb) -> Result<Pixmap> {
    let mut p = Pixmap::new(width, height).ok_or_else(|| Error::invalid(format!("a {width} x {height} pixel picture cannot be allocated")))?;
    p.fill(colour.color());
    Ok(p)
}

fn paint(colour: Rgb) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(colour.color());
    p
}

/// Fills an axis-aligned rectangle; integer coordinates give crisp, exactly placed pixels.
pub fn fill_rect(pixmap: &mut Pixmap, x: f32, y: f32, w: f32, h: f32, colour: Rgb) {
    if let Some(r) = Rect::from_xywh(x, y, w, h) {
        pixmap.fill_rect(r, &paint(colour), Transform::identity(), None);
    }
}

/// A vertical line `width` pixels wide covering the pixel column that contains `x`.
pub fn vline(pixmap: &mut Pixmap, x: f32, y0: f32, y1: f32, width: f32, colour: Rgb) {
    fill_rect(pixmap, (x - width / 2.0).round(), y0, width, y1 - y0, colour);
}

/// A horizontal line `width` pixels wide covering the pixel row that contains `y`.
pub fn hline(pixmap: &mut Pixmap, y: f32, x0: f32, x1: f32, width: f32, colour: Rgb) {
    fill_rect(pixmap, x0, (y - width / 2.0).round(), x1 - x0, width, colour);
}

/// An anti-aliased polyline with round caps and joins.
pub fn polyline(pixmap: &mut Pixmap, points: &[(f32, f32)], width: f32, colour: Rgb) {
    let mut pb = PathBuilder::new();
    let Some((first, rest)) = points.split_first() else { return };
    pb.move_to(first.0, first.1);
    for p in rest {
        pb.line_to(p.0, p.1);
    }
    if rest.is_empty() {
        pb.line_to(first.0, first.1);
    }
    if let Some(path) = pb.finish() {
        let stroke = Stroke { width, line_cap: LineCap::Round, line_join: LineJoin::Round, ..Stroke::default() };
        pixmap.stroke_path(&path, &paint(colour), &stroke, Transform::identity(), None);
    }
}

pub fn disc(pixmap: &mut Pixmap, x: f32, y: f32, radius: f32, colour: Rgb) {
    if let Some(path) = PathBuilder::from_circle(x, y, radius) {
        pixmap.fill_path(&path, &paint(colour), tiny_skia::FillRule::Winding, Transform::identity(), None);
    }
}

pub fn ring(pixmap: &mut Pixmap, x: f32, y: f32, radius: f32, width: f32, colour: Rgb) {
    if let Some(path) = PathBuilder::from_circle(x, y, radius) {
        let stroke = Stroke { width, ..Stroke::default() };
        pixmap.stroke_path(&path, &paint(colour), &stroke, Transform::identity(), None);
    }
}
