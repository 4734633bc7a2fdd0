//! One frame seen through the camera at preview resolution: what an operator's
//! monitor would show, reduced to what the composition rules look at
//! (skeleton, thirds grid, Algorithm 1's target line, the body centre).

use tiny_skia::Pixmap;

use super::draw::{self, Rgb, viewfinder};
use super::label;
use super::font;
use super::{MAX_CELL_SIDE, PreviewOptions};
use cinecam::composition::{self, LineAxis};
use cinecam::error::Result;
use cinecam::intrinsics::Intrinsics;
use cinecam::keep_in_frame::GuardOptions;
use cinecam::placement::Placement;
use cinecam::projection::Camera;
use cinecam::pose::Pose;
use cinecam::skeleton::{JOINT_COUNT, JOINT_NAMES, Joint, PARENTS};

/// Radius of the head drawn around the Head joint, metres.
const HEAD_RADIUS_M: f32 = 0.11;

/// Size in pixels of one view: `cell_width` wide and the height following the frame's aspect,
/// or, for a frame so tall that would pass MAX_CELL_SIDE, MAX_CELL_SIDE high and as wide as the
/// aspect gives (at least 1 px): every frame the intrinsics accept can be previewed.
pub fn view_size(intrinsics: &Intrinsics, options: &PreviewOptions) -> Result<(u32, u32)> {
    options.validate()?;
    intrinsics.validate()?;
    let aspect = intrinsics.height_px as f64 / intrinsics.width_px as f64;
    let h = (options.cell_width as f64 * aspect).round();
    if h > MAX_CELL_SIDE as f64 {
        let w = (MAX_CELL_SIDE as f64 / aspect).round().max(1.0);
        return Ok((w as u32, MAX_CELL_SIDE));
    }
    Ok((options.cell_width, h.max(1.0) as u32))
}

/// Maps full-resolution pixels (u, v) to view pixels; u and v scale separately
/// so the thirds land exactly at a third of the view despite rounding.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewScale {
    pub x: f32,
    pub y: f32,
}

impl ViewScale {
    /// The scale of views of `size` (from [`view_size`]).
    pub fn new(intrinsics: &Intrinsics, size: (u32, u32)) -> Self {
        ViewScale { x: size.0 as f32 / intrinsics.width_px as f32, y: size.1 as f32 / intrinsics.height_px as f32 }
    }
    pub fn apply(&self, uv: glam::Vec2) -> (f32, f32) {
        (uv.x * self.x, uv.y * self.y)
    }
}

fn limb_colour(joint: usize) -> Rgb {
    let name = JOINT_NAMES[joint];
    if name.starts_with("Left") {
        viewfinder::BONE_LEFT
    } else if name.starts_with("Right") {
        viewfinder::BONE_RIGHT
    } else {
        viewfinder::BONE_MIDDLE
    }
}

/// Renders frame `frame` of a shot: `pose` seen through `camera`. Joints off
/// frame are not drawn; a bone is drawn (clipped at the frame edge) when both
/// of its joints are in front of the near clip.
pub fn render_view(pose: &Pose, camera: &Placement, intrinsics: &Intrinsics, frame: usize, options: &PreviewOptions) -> Result<Pixmap> {
    let (w, h) = view_size(intrinsics, options)?;
    let (wf, hf) = (w as f32, h as f32);
    let scale = ViewScale::new(intrinsics, (w, h));
    // Line widths and text grow with the view so large previews stay legible.
    let unit = (wf / 160.0).max(1.0).round();
    let mut p = draw::canvas(w, h, viewfinder::BACKGROUND)?;

    for f in [1.0 / 3.0, 2.0 / 3.0] {
        draw::vline(&mut p, wf * f, 0.0, hf, 1.0, viewfinder::THIRDS);
        draw::hline(&mut p, hf * f, 0.0, wf, 1.0, viewfinder::THIRDS);
    }
    // The safe area the keep-in-frame guard holds the head and body centre in.
    let margin = GuardOptions::default().margin;
    for f in [margin, 1.0 - margin] {
        draw::vline(&mut p, wf * f, hf * margin, hf * (1.0 - margin), 1.0, viewfinder::SAFE_AREA);
        draw::hline(&mut p, hf * f, wf * margin, wf * (1.0 - margin), 1.0, viewfinder::SAFE_AREA);
    }
    let c = composition::evaluate(pose, camera, intrinsics, &options.composition);
    for line in &c.lines[..c.line_count] {
        match line.axis {
            LineAxis::U => draw::vline(&mut p, line.value * scale.x, 0.0, hf, unit, viewfinder::TARGET),
            LineAxis::V => draw::hline(&mut p, line.value * scale.y, 0.0, wf, unit, viewfinder::TARGET),
        }
    }

    // The headroom line: the row of the top of the head, across the head, so the room above it
    // (and a crown cut by the frame) shows at a glance.
    let crown = Camera::new(camera, intrinsics).project(cinecam::shot_size::crown(pose));
    if crown.depth > intrinsics.near_clip_m && (0.0..=intrinsics.height_px as f32).contains(&crown.uv.y) {
        let (x, y) = scale.apply(crown.uv);
        draw::hline(&mut p, y, x - 0.06 * wf, x + 0.06 * wf, unit, viewfinder::HEADROOM);
    }
    let in_front = |j: usize| c.projected[j].depth > intrinsics.near_clip_m;
    for (j, parent) in PARENTS.iter().enumerate() {
        let Some(parent) = *parent else { continue };
        if in_front(j) && in_front(parent) {
            let a = scale.apply(c.projected[parent].uv);
            let b = scale.apply(c.projected[j].uv);
            draw::polyline(&mut p, &[a, b], unit, limb_colour(j));
        }
    }
    for j in (0..JOINT_COUNT).filter(|j| c.visible[*j]) {
        let (x, y) = scale.apply(c.projected[j].uv);
        draw::disc(&mut p, x, y, unit * 0.9, viewfinder::BONE_MIDDLE);
    }
    let head = Joint::Head.index();
    if c.visible[head] {
        let (x, y) = scale.apply(c.projected[head].uv);
        let r = intrinsics.focal_length_px() * HEAD_RADIUS_M / c.projected[head].depth * scale.x;
        draw::ring(&mut p, x, y, r, unit, viewfinder::BONE_MIDDLE);
    }
    if let Some(centre) = c.body_centre {
        let (x, y) = scale.apply(centre);
        let r = 2.0 * unit;
        draw::disc(&mut p, x, y, r + unit, viewfinder::BACKGROUND);
        draw::disc(&mut p, x, y, r, viewfinder::BODY_CENTRE);
    }

    let mut label = format!("{frame}");
    if c.body_centre.is_none() {
        label.push_str("  no joint on frame");
    }
    let ts = unit as u32;
    let pad = ts as f32 * 2.0;
    draw::fill_rect(&mut p, 0.0, 0.0, font::text_width(&label, ts) as f32 + 2.0 * pad, font::text_height(ts) as f32 + 2.0 * pad, viewfinder::LABEL_BACK);
    label::text(&mut p, pad, pad, &label, ts, viewfinder::LABEL_TEXT);
    Ok(p)
}
