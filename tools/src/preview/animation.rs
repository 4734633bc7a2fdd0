//! The whole shot as an animated GIF, subsampled to about `gif_fps`: motion
//! (shake, drift, re-framing) is what a still sheet cannot show.

use gif::{DisposalMethod, Encoder, Frame, Repeat};
use tiny_skia::Pixmap;

use super::draw::{Rgb, viewfinder};
use super::view::{render_view, view_size};
use super::{PreviewOptions, check_cameras};
use cinecam::error::{Error, Result};
use cinecam::placement::Placement;
use cinecam::scene::Scene;

/// Palette index meaning "unchanged since the previous frame": runs of it
/// compress to almost nothing, so a mostly still shot stays small.
const UNCHANGED: u8 = viewfinder::PALETTE.len() as u8;

/// Most GIF frames a shot gets (a minute at 15 fps); longer shots are shown time-lapsed.
pub const MAX_GIF_FRAMES: usize = 900;

/// Scene frames per GIF frame, and the GIF frame delay in hundredths of a
/// second, for a shot of `frames` frames: about `gif_fps`, and never more
/// than [`MAX_GIF_FRAMES`] GIF frames.
pub fn gif_timing(frames: usize, scene_fps: f32, gif_fps: f32) -> (usize, u16) {
    let step = ((scene_fps / gif_fps).round() as usize).max(frames.div_ceil(MAX_GIF_FRAMES)).max(1);
    let delay = (100.0 * step as f32 / scene_fps).round().clamp(1.0, u16::MAX as f32);
    (step, delay as u16)
}

fn nearest(c: Rgb) -> u8 {
    let d = |p: &Rgb| {
        let (dr, dg, db) = (p.0 as i32 - c.0 as i32, p.1 as i32 - c.1 as i32, p.2 as i32 - c.2 as i32);
        dr * dr + dg * dg + db * db
    };
    (0..viewfinder::PALETTE.len()).min_by_key(|i| d(&viewfinder::PALETTE[*i])).unwrap_or(0) as u8
}

/// Palette indices of an opaque view; anti-aliased edges snap to the nearer colour.
fn indexed(p: &Pixmap) -> Vec<u8> {
    let mut last = (Rgb(0, 0, 0), nearest(Rgb(0, 0, 0)));
    p.pixels()
        .iter()
        .map(|px| {
            let c = Rgb(px.red(), px.green(), px.blue());
            if c != last.0 {
                last = (c, nearest(c));
            }
            last.1
        })
        .collect()
}

fn gif_error(e: gif::EncodingError) -> Error {
    Error::invalid(format!("GIF encoding failed: {e}"))
}

/// The shot `cameras` (one per scene frame) as a looping GIF of views, one GIF
/// frame every [`gif_timing`] scene frames, with the views' fixed palette.
pub fn animated_gif(scene: &Scene, cameras: &[Placement], options: &PreviewOptions) -> Result<Vec<u8>> {
    check_cameras(scene, "cameras", cameras)?;
    let (w, h) = view_size(&scene.intrinsics, options)?;
    let side = |v: u32| u16::try_from(v).map_err(|_| Error::invalid(format!("a GIF side is at most 65535 px, got {v}")));
    let (w16, h16) = (side(w)?, side(h)?);
    let mut palette: Vec<u8> = viewfinder::PALETTE.iter().flat_map(|c| [c.0, c.1, c.2]).collect();
    palette.extend([0, 0, 0]); // the UNCHANGED slot; never shown
    let mut encoder = Encoder::new(Vec::new(), w16, h16, &palette).map_err(gif_error)?;
    encoder.set_repeat(Repeat::Infinite).map_err(gif_error)?;
    let (step, delay) = gif_timing(scene.frames.len(), scene.fps, options.gif_fps);
    let mut previous: Option<Vec<u8>> = None;
    for t in (0..scene.frames.len()).step_by(step) {
        let pixels = indexed(&render_view(scene.focused_pose(t), &cameras[t], &scene.intrinsics, t, options)?);
        let mut frame = match &previous {
            None => Frame::from_indexed_pixels(w16, h16, pixels.clone(), None),
            Some(prev) => {
                let delta: Vec<u8> = pixels.iter().zip(prev).map(|(a, b)| if a == b { UNCHANGED } else { *a }).collect();
                Frame::from_indexed_pixels(w16, h16, delta, Some(UNCHANGED))
            }
        };
        frame.delay = delay;
        frame.dispose = DisposalMethod::Keep;
        encoder.write_frame(&frame).map_err(gif_error)?;
        previous = Some(pixels);
    }
    encoder.into_inner().map_err(gif_error)
}
