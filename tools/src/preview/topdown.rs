//! The shot seen from above: the actor's path (hips) and each camera's path on
//! the ground plane, with view-direction ticks, so blocking (where the camera
//! travels, which side it shoots from) can be read off one picture.

use glam::{Vec2, Vec3};
use tiny_skia::Pixmap;

use super::check_cameras;
use super::draw::{self, page, series_colour};
use super::label::{self, LegendEntry, Swatch};
use super::font::{self, Direction};
use super::plot::{format_tick, nice_step};
use cinecam::error::{Error, Result};
use cinecam::placement::Placement;
use cinecam::scene::Scene;
use cinecam::skeleton::Joint;

/// Size of the top-down picture, pixels.
pub const TOP_DOWN_SIZE: (u32, u32) = (800, 800);
const TEXT_SCALE: u32 = 2;
const MARGIN: f32 = 16.0;
/// Room left of and below the map for tick labels, axis names and the scale bar.
const AXIS_LEFT: f32 = 70.0;
const AXIS_BOTTOM: f32 = 64.0;
/// Length of a view-direction tick and of the field-of-view edges at the start, metres.
const TICK_M: f32 = 0.35;
const FOV_EDGE_M: f32 = 0.9;
/// About this many view-direction ticks per camera path.
const TICKS_PER_PATH: usize = 15;
/// Smallest extent shown, metres, so a still actor and camera are not blown up.
const MIN_SPAN_M: f32 = 2.0;

/// The ground plane X–Z mapped to pixels of the top-down picture: X to the
/// right, Z up (seen from above in the left-handed +Y-up world), one scale on
/// both axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundMap {
    /// Pixels per metre.
    pub px_per_m: f32,
    /// World X at the map's left edge and Z at its top edge, metres.
    pub x_left: f32,
    pub z_top: f32,
    /// The map's rectangle in the picture: left, top, width, height in pixels.
    pub rect: (f32, f32, f32, f32),
}

impl GroundMap {
    /// Fits the box `min..max` (X, Z) centred into `rect`, keeping metres square.
    fn fit(min: Vec2, max: Vec2, rect: (f32, f32, f32, f32)) -> Self {
        let span = (max - min).max(Vec2::splat(MIN_SPAN_M));
        let px_per_m = (rect.2 / span.x).min(rect.3 / span.y);
        let centre = (min + max) / 2.0;
        GroundMap { px_per_m, x_left: centre.x - rect.2 / 2.0 / px_per_m, z_top: centre.y + rect.3 / 2.0 / px_per_m, rect }
    }

    /// Pixel of the ground point (x, z).
    pub fn to_pixel(&self, x: f32, z: f32) -> (f32, f32) {
        (self.rect.0 + (x - self.x_left) * self.px_per_m, self.rect.1 + (self.z_top - z) * self.px_per_m)
    }

    fn at(&self, p: Vec3) -> (f32, f32) {
        self.to_pixel(p.x, p.z)
    }

    /// Grid spacing and scale-bar length, metres: a 1-2-5 step giving about eight grid lines.
    pub fn grid_step_m(&self) -> f32 {
        nice_step(self.rect.2.max(self.rect.3) / self.px_per_m / 8.0)
    }
}

/// Horizontal unit view direction of a camera, or `None` looking straight up or down.
fn heading(camera: &Placement) -> Option<Vec2> {
    let f = camera.forward();
    Vec2::new(f.x, f.z).try_normalize()
}

fn legend_entries<'a>(trajectories: &[(&'a str, &[Placement])]) -> Vec<LegendEntry<'a>> {
    let mut entries = vec![("actor (hips)", page::INK, Swatch::Line)];
    entries.extend(trajectories.iter().enumerate().map(|(i, (name, _))| (*name, series_colour(i), Swatch::Line)));
    entries
}

fn title_lines(scene: &Scene) -> [String; 2] {
    let every = scene.frames.len().div_ceil(TICKS_PER_PATH);
    [format!("{} - seen from above", scene.name), format!("dots: start; ticks: view every {every} frames; wedge: field of view")]
}

/// The map `top_down` draws on, for placing things on or checking the picture.
pub fn ground_map(scene: &Scene, trajectories: &[(&str, &[Placement])]) -> Result<GroundMap> {
    if trajectories.is_empty() {
        return Err(Error::invalid("top_down: expected at least one trajectory, got none"));
    }
    for (name, cameras) in trajectories {
        check_cameras(scene, name, cameras)?;
    }
    let (w, h) = (TOP_DOWN_SIZE.0 as f32, TOP_DOWN_SIZE.1 as f32);
    let line = font::text_height(TEXT_SCALE) as f32 * 1.8;
    let legend = label::legend_height(&legend_entries(trajectories), TEXT_SCALE, w - 2.0 * MARGIN);
    let top = MARGIN + 2.0 * line + legend + MARGIN / 2.0;
    let rect = (AXIS_LEFT, top, w - AXIS_LEFT - MARGIN, h - top - AXIS_BOTTOM);

    let mut points: Vec<Vec2> = scene.frames.iter().map(|p| p.position(Joint::Hips)).map(|p| Vec2::new(p.x, p.z)).collect();
    for (_, cameras) in trajectories {
        for c in cameras.iter() {
            let p = Vec2::new(c.position.x, c.position.z);
            points.push(p);
            if let Some(d) = heading(c) {
                points.push(p + d * FOV_EDGE_M);
            }
        }
    }
    let min = points.iter().fold(Vec2::splat(f32::INFINITY), |a, p| a.min(*p));
    let max = points.iter().fold(Vec2::splat(f32::NEG_INFINITY), |a, p| a.max(*p));
    if !(min.is_finite() && max.is_finite()) {
        return Err(Error::new(cinecam::error::ErrorKind::NonFinite, "top_down: a position is not finite"));
    }
    let pad = Vec2::splat(0.3);
    Ok(GroundMap::fit(min - pad, max + pad, rect))
}

fn draw_grid(p: &mut Pixmap, map: &GroundMap) {
    let (l, t, w, h) = map.rect;
    let step = map.grid_step_m();
    let ts = TEXT_SCALE;
    let th = font::text_height(ts) as f32;
    let first_x = (map.x_left / step).ceil() as i64;
    let last_x = ((map.x_left + w / map.px_per_m) / step).floor() as i64;
    for i in first_x..=last_x {
        let x = i as f32 * step;
        let (px, _) = map.to_pixel(x, 0.0);
        draw::vline(p, px, t, t + h, 1.0, page::GRID);
        let label = format_tick(x, step);
        label::text(p, px - font::text_width(&label, ts) as f32 / 2.0, t + h + 6.0, &label, ts, page::MUTED);
    }
    let z_bottom = map.z_top - h / map.px_per_m;
    for i in (z_bottom / step).ceil() as i64..=(map.z_top / step).floor() as i64 {
        let z = i as f32 * step;
        let (_, py) = map.to_pixel(0.0, z);
        draw::hline(p, py, l, l + w, 1.0, page::GRID);
        let label = format_tick(z, step);
        label::text(p, l - 6.0 - font::text_width(&label, ts) as f32, py - th / 2.0, &label, ts, page::MUTED);
    }
    for y in [t, t + h] {
        draw::hline(p, y, l, l + w, 1.0, page::MUTED);
    }
    for x in [l, l + w] {
        draw::vline(p, x, t, t + h, 1.0, page::MUTED);
    }

    let axis_y = t + h + 6.0 + th + 12.0;
    let x_name = "X (m)";
    label::text(p, l + w / 2.0 - font::text_width(x_name, ts) as f32 / 2.0, axis_y, x_name, ts, page::INK);
    let z_name = "Z (m)";
    font::draw_text(p, MARGIN, t + h / 2.0 + font::text_width(z_name, ts) as f32 / 2.0, z_name, ts, page::INK, Direction::Up);

    // Scale bar, bottom right, under the map.
    let bar = step * map.px_per_m;
    let (x1, y) = (l + w, axis_y + th / 2.0);
    draw::hline(p, y, x1 - bar, x1, 3.0, page::INK);
    draw::vline(p, x1 - bar, y - 5.0, y + 5.0, 2.0, page::INK);
    draw::vline(p, x1, y - 5.0, y + 5.0, 2.0, page::INK);
    let label = format!("{} m", format_tick(step, step));
    label::text(p, x1 - bar - 8.0 - font::text_width(&label, ts) as f32, axis_y, &label, ts, page::INK);
}

fn draw_camera_path(p: &mut Pixmap, map: &GroundMap, scene: &Scene, cameras: &[Placement], colour: draw::Rgb) {
    let path: Vec<(f32, f32)> = cameras.iter().map(|c| map.at(c.position)).collect();
    draw::polyline(p, &path, 2.0, colour);
    let every = cameras.len().div_ceil(TICKS_PER_PATH);
    for c in cameras.iter().step_by(every) {
        if let Some(d) = heading(c) {
            let tip = c.position + Vec3::new(d.x, 0.0, d.y) * TICK_M;
            draw::polyline(p, &[map.at(c.position), map.at(tip)], 1.5, colour);
        }
    }
    let start = &cameras[0];
    if let Some(d) = heading(start) {
        let half = (scene.intrinsics.horizontal_fov_deg() / 2.0).to_radians();
        for a in [-half, half] {
            let e = Vec2::from_angle(a).rotate(d) * FOV_EDGE_M;
            draw::polyline(p, &[map.at(start.position), map.at(start.position + Vec3::new(e.x, 0.0, e.y))], 1.0, colour);
        }
    }
    let (x, y) = map.at(start.position);
    draw::disc(p, x, y, 5.0, colour);
}

/// The actor's hips path and each named camera path on the ground plane, seen
/// from above, with a metre grid, a scale bar and a legend.
pub fn top_down(scene: &Scene, trajectories: &[(&str, &[Placement])]) -> Result<Pixmap> {
    let map = ground_map(scene, trajectories)?;
    let mut p = draw::canvas(TOP_DOWN_SIZE.0, TOP_DOWN_SIZE.1, page::PAPER)?;
    let w = TOP_DOWN_SIZE.0 as f32;
    let line = font::text_height(TEXT_SCALE) as f32 * 1.8;
    let [title, subtitle] = title_lines(scene);
    label::text(&mut p, MARGIN, MARGIN, &title, TEXT_SCALE, page::INK);
    label::text(&mut p, MARGIN, MARGIN + line, &subtitle, TEXT_SCALE, page::MUTED);
    label::legend(&mut p, &legend_entries(trajectories), TEXT_SCALE, MARGIN, MARGIN + 2.0 * line, w - MARGIN, page::INK);
    draw_grid(&mut p, &map);
    for (i, (_, cameras)) in trajectories.iter().enumerate() {
        draw_camera_path(&mut p, &map, scene, cameras, series_colour(i));
    }
    let hips: Vec<(f32, f32)> = scene.frames.iter().map(|f| map.at(f.position(Joint::Hips))).collect();
    draw::polyline(&mut p, &hips, 3.0, page::INK);
    let first = &scene.frames[0];
    let start = first.position(Joint::Hips);
    draw::polyline(&mut p, &[map.at(start), map.at(start + first.facing() * 0.5)], 2.0, page::INK);
    let (x, y) = map.at(start);
    draw::disc(&mut p, x, y, 6.0, page::INK);
    let end = hips[hips.len() - 1];
    draw::ring(&mut p, end.0, end.1, 6.0, 2.0, page::INK);
    Ok(p)
}
