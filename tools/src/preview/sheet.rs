//! Contact sheets: every k-th frame of a shot side by side, so a whole shot's
//! framing can be judged at a glance, and one row per trajectory to compare
//! systems (director, Burelli, Yu, G) on the same scene.

use tiny_skia::{Pixmap, PixmapPaint, Transform};

use super::draw::{self, page, viewfinder};
use super::label::{self, LegendEntry, Swatch};
use super::view::{render_view, view_size};
use super::{PreviewOptions, check_cameras, font};
use cinecam::composition;
use cinecam::error::{Error, Result};
use cinecam::placement::Placement;
use cinecam::scene::Scene;

/// Where the views of a sheet go: a header (title and legend), then rows of
/// cells (each row optionally under a label strip), all separated by a gutter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SheetLayout {
    pub cell: (u32, u32),
    pub columns: u32,
    pub rows: u32,
    pub width: u32,
    pub header: u32,
    pub row_label: u32,
    pub gutter: u32,
}

/// A rendered sheet and where its views are, so callers can annotate or check them.
pub struct Sheet {
    pub image: Pixmap,
    pub layout: SheetLayout,
    /// Scene frame shown in each column (`side_by_side`) or each cell in reading order (`contact_sheet`).
    pub frames: Vec<usize>,
}

const LEGEND: [LegendEntry<'static>; 7] = [
    ("target third (Algorithm 1)", viewfinder::TARGET, Swatch::Line),
    ("thirds", viewfinder::THIRDS, Swatch::Line),
    ("safe area (keep-in-frame guard)", viewfinder::SAFE_AREA, Swatch::Line),
    ("headroom line (top of the head)", viewfinder::HEADROOM, Swatch::Line),
    ("body centre", viewfinder::BODY_CENTRE, Swatch::Dot),
    ("left limbs", viewfinder::BONE_LEFT, Swatch::Line),
    ("right limbs", viewfinder::BONE_RIGHT, Swatch::Line),
];

impl SheetLayout {
    /// Cells of `cell` size in `columns` × `rows`; the sheet is widened if `title` needs it.
    pub fn new(cell: (u32, u32), columns: usize, rows: usize, row_labels: bool, title: &str) -> Self {
        let ts = text_scale(cell.0);
        let line = font::text_height(ts) + 2 * ts;
        let gutter = 3 * ts;
        let columns = columns.max(1) as u32;
        let width = (gutter + columns * (cell.0 + gutter)).max(font::text_width(title, ts) + 2 * gutter);
        let legend = label::legend_height(&LEGEND, ts, (width - 2 * gutter) as f32).ceil() as u32;
        SheetLayout {
            cell,
            columns,
            rows: rows as u32,
            width,
            header: gutter + line + ts + legend + gutter,
            row_label: if row_labels { line + ts } else { 0 },
            gutter,
        }
    }

    pub fn size(&self) -> (u32, u32) {
        (self.width, self.header + self.rows * (self.row_label + self.cell.1 + self.gutter))
    }

    /// Top-left pixel of the cell in `row`, `col`.
    pub fn origin(&self, row: usize, col: usize) -> (u32, u32) {
        let (cw, ch) = self.cell;
        let (row, col) = (row as u32, col as u32);
        (self.gutter + col * (cw + self.gutter), self.header + row * (self.row_label + ch + self.gutter) + self.row_label)
    }
}

/// Text scale for a sheet whose views are `cell_width` wide.
fn text_scale(cell_width: u32) -> u32 {
    (cell_width / 160).max(1)
}

/// Most views one sheet row or sheet holds; more would be a picture too big to look at.
const MAX_VIEWS: usize = 400;

fn sampled(frames: usize, every_k: usize) -> Result<Vec<usize>> {
    if every_k == 0 {
        return Err(Error::invalid("every_k is 0; expected a frame step of 1 or more"));
    }
    let n = frames.div_ceil(every_k);
    if n > MAX_VIEWS {
        return Err(Error::invalid(format!("every_k = {every_k} gives {n} views of {frames} frames; at most {MAX_VIEWS} fit a sheet")));
    }
    Ok((0..frames).step_by(every_k).collect())
}

/// Mean RoTSft and how often the body centre is on frame, for titles and row labels.
fn summary(scene: &Scene, cameras: &[Placement], options: &PreviewOptions) -> String {
    let (mut sum, mut n) = (0.0f64, 0usize);
    for (pose, cam) in scene.frames.iter().zip(cameras) {
        if let Some(d) = composition::evaluate(pose, cam, &scene.intrinsics, &options.composition).rotsft_px {
            sum += d as f64;
            n += 1;
        }
    }
    let on = 100.0 * n as f64 / cameras.len().max(1) as f64;
    match n {
        0 => "actor never on frame".to_string(),
        _ => format!("mean RoTSft {:.0} px, body centre on frame {on:.0}%", sum / n as f64),
    }
}

fn header(p: &mut Pixmap, layout: &SheetLayout, title: &str) {
    let ts = text_scale(layout.cell.0);
    let g = layout.gutter as f32;
    label::text(p, g, g, title, ts, page::SHEET_TEXT);
    let top = g + (font::text_height(ts) + 3 * ts) as f32;
    label::legend(p, &LEGEND, ts, g, top, layout.width as f32 - g, page::SHEET_TEXT);
}

fn paste(p: &mut Pixmap, cell: &Pixmap, at: (u32, u32)) {
    p.draw_pixmap(at.0 as i32, at.1 as i32, cell.as_ref(), &PixmapPaint::default(), Transform::identity(), None);
}

/// Every `every_k`-th frame of the shot `cameras` (one camera per scene frame)
/// through the camera, `options.columns` to a row, titled with the scene,
/// `name` and the shot's mean RoTSft.
pub fn contact_sheet(scene: &Scene, name: &str, cameras: &[Placement], every_k: usize, options: &PreviewOptions) -> Result<Sheet> {
    options.validate()?;
    check_cameras(scene, name, cameras)?;
    let frames = sampled(scene.frames.len(), every_k)?;
    let title = format!("{} - {name} - every {every_k} frames of {} - {}", scene.name, scene.frames.len(), summary(scene, cameras, options));
    let columns = options.columns.min(frames.len());
    let layout = SheetLayout::new(view_size(&scene.intrinsics, options)?, columns, frames.len().div_ceil(columns), false, &title);
    let (w, h) = layout.size();
    let mut p = draw::canvas(w, h, page::SHEET)?;
    header(&mut p, &layout, &title);
    for (i, &t) in frames.iter().enumerate() {
        let cell = render_view(scene.focused_pose(t), &cameras[t], &scene.intrinsics, t, options)?;
        paste(&mut p, &cell, layout.origin(i / columns, i % columns));
    }
    Ok(Sheet { image: p, layout, frames })
}

/// One labelled contact-sheet row per trajectory, the same frames in every
/// column, so systems can be compared shot for shot.
pub fn side_by_side(scene: &Scene, trajectories: &[(&str, &[Placement])], every_k: usize, options: &PreviewOptions) -> Result<Sheet> {
    options.validate()?;
    if trajectories.is_empty() {
        return Err(Error::invalid("side_by_side: expected at least one trajectory, got none"));
    }
    for (name, cameras) in trajectories {
        check_cameras(scene, name, cameras)?;
    }
    let frames = sampled(scene.frames.len(), every_k)?;
    let title = format!("{} - every {every_k} frames of {}", scene.name, scene.frames.len());
    let layout = SheetLayout::new(view_size(&scene.intrinsics, options)?, frames.len(), trajectories.len(), true, &title);
    let (w, h) = layout.size();
    let mut p = draw::canvas(w, h, page::SHEET)?;
    header(&mut p, &layout, &title);
    let ts = text_scale(layout.cell.0);
    for (row, (name, cameras)) in trajectories.iter().enumerate() {
        let (x, y) = layout.origin(row, 0);
        let label = format!("{name}: {}", summary(scene, cameras, options));
        label::text(&mut p, x as f32, (y - layout.row_label) as f32 + ts as f32, &label, ts, page::SHEET_TEXT);
        for (col, &t) in frames.iter().enumerate() {
            let cell = render_view(scene.focused_pose(t), &cameras[t], &scene.intrinsics, t, options)?;
            paste(&mut p, &cell, layout.origin(row, col));
        }
    }
    Ok(Sheet { image: p, layout, frames })
}
