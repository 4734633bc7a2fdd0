//! Shot previews: pictures of a shot, because users would rather look than
//! read. A contact sheet of views through the camera, an animated GIF of the
//! whole shot, a top-down plot of the actor's and cameras' paths, a
//! side-by-side sheet comparing trajectories, and (in [`plot`]) the line and
//! bar charts the docs figures use. Everything is drawn with tiny-skia and a
//! built-in 5×7 bitmap font; docs/PREVIEW.md shows what each picture means.

mod animation;
mod draw;
mod font;
mod label;
pub mod plot;
mod sheet;
mod topdown;
mod view;

use std::path::{Path, PathBuf};

use tiny_skia::Pixmap;

use cinecam::composition::CompositionParams;
use cinecam::error::{Error, Result};
use cinecam::placement::Placement;
use cinecam::scene::Scene;

pub use animation::{MAX_GIF_FRAMES, animated_gif, gif_timing};
pub use draw::{Rgb, SERIES, page, viewfinder};
pub use sheet::{Sheet, SheetLayout, contact_sheet, side_by_side};
pub use topdown::{GroundMap, TOP_DOWN_SIZE, ground_map, top_down};
pub use view::{ViewScale, render_view, view_size};

/// Largest side of one view, in pixels.
pub const MAX_CELL_SIDE: u32 = 4096;

/// How previews are drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreviewOptions {
    /// Width of one view in pixels; its height follows the frame's aspect (320 → 180 at 16:9).
    pub cell_width: u32,
    /// Views per row of a contact sheet.
    pub columns: usize,
    /// Frame rate the GIF is subsampled to (a 30 fps shot at 15 → every 2nd frame).
    pub gif_fps: f32,
    /// Body-centre and stance parameters, as the director and metrics use them.
    pub composition: CompositionParams,
}

impl Default for PreviewOptions {
    fn default() -> Self {
        PreviewOptions { cell_width: 320, columns: 5, gif_fps: 15.0, composition: CompositionParams::default() }
    }
}

impl PreviewOptions {
    pub fn validate(&self) -> Result<()> {
        if !(32..=MAX_CELL_SIDE).contains(&self.cell_width) {
            return Err(Error::invalid(format!("preview cell_width is {}; expected 32..={MAX_CELL_SIDE} px", self.cell_width)));
        }
        if self.columns == 0 {
            return Err(Error::invalid("preview columns is 0; expected 1 or more"));
        }
        if !(self.gif_fps.is_finite() && self.gif_fps > 0.0) {
            return Err(Error::invalid(format!("preview gif_fps is {}; expected a frame rate > 0", self.gif_fps)));
        }
        Ok(())
    }
}

/// Fails unless `cameras` has one placement per scene frame.
fn check_cameras(scene: &Scene, name: &str, cameras: &[Placement]) -> Result<()> {
    if scene.frames.is_empty() {
        return Err(Error::length("scene: expected at least one frame, got 0"));
    }
    if cameras.len() != scene.frames.len() {
        return Err(Error::length(format!("{name}: expected one camera per scene frame ({}), got {}", scene.frames.len(), cameras.len())));
    }
    Ok(())
}

fn io_error(path: &Path, what: impl std::fmt::Display) -> Error {
    Error::invalid(format!("{}: {what}", path.display()))
}

/// Writes `pixmap` as a PNG; the error names the path.
pub fn save_png(pixmap: &Pixmap, path: &Path) -> Result<()> {
    let bytes = pixmap.encode_png().map_err(|e| io_error(path, format!("PNG encoding failed: {e}")))?;
    std::fs::write(path, bytes).map_err(|e| io_error(path, e))
}

/// A file-name-safe form of a trajectory name: letters, digits, '-' and '_'.
fn slug(name: &str) -> String {
    let s: String = name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' { c.to_ascii_lowercase() } else { '_' }).collect();
    if s.is_empty() { "trajectory".to_string() } else { s }
}

/// About this many views on a contact sheet, and per side-by-side row.
const SHEET_VIEWS: usize = 10;
const ROW_VIEWS: usize = 6;

/// Writes every preview of `scene` into `out_dir` (created if missing) and
/// returns the paths written, in order: for one trajectory `sheet.png`,
/// `shot.gif` and `topdown.png`; for several, `sheet_<name>.png` and
/// `shot_<name>.gif` per trajectory, `topdown.png` and `side_by_side.png`.
/// With no trajectory, the scene's own camera C0 held still is previewed.
pub fn write_previews(scene: &Scene, trajectories: &[(&str, &[Placement])], out_dir: &Path) -> Result<Vec<PathBuf>> {
    let held = vec![scene.camera; scene.frames.len()];
    let fallback = [("scene camera", held.as_slice())];
    let trajectories = if trajectories.is_empty() { &fallback[..] } else { trajectories };
    let names: Vec<String> = trajectories.iter().map(|(n, _)| slug(n)).collect();
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(Error::invalid(format!("trajectory names must differ in file names; \"{n}\" is used twice")));
        }
    }
    std::fs::create_dir_all(out_dir).map_err(|e| io_error(out_dir, e))?;
    let options = PreviewOptions::default();
    let frames = scene.frames.len();
    let several = trajectories.len() > 1;
    let mut written = Vec::new();
    for ((name, cameras), file) in trajectories.iter().zip(&names) {
        let suffix = if several { format!("_{file}") } else { String::new() };
        let sheet = contact_sheet(scene, name, cameras, frames.div_ceil(SHEET_VIEWS), &options)?;
        let path = out_dir.join(format!("sheet{suffix}.png"));
        save_png(&sheet.image, &path)?;
        written.push(path);
        let path = out_dir.join(format!("shot{suffix}.gif"));
        std::fs::write(&path, animated_gif(scene, cameras, &options)?).map_err(|e| io_error(&path, e))?;
        written.push(path);
    }
    let path = out_dir.join("topdown.png");
    save_png(&top_down(scene, trajectories)?, &path)?;
    written.push(path);
    if several {
        let path = out_dir.join("side_by_side.png");
        save_png(&side_by_side(scene, trajectories, frames.div_ceil(ROW_VIEWS), &options)?.image, &path)?;
        written.push(path);
    }
    Ok(written)
}
