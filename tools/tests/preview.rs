//! Shot previews: the pictures are checked pixel by pixel at places the
//! projection and composition maths predict.

use cinecam::composition::{self, CompositionParams};
use cinecam_tools::demo::demo_scene;
use cinecam::director::{DirectorSettings, Emotion, direct};
use cinecam::keep_in_frame::GuardOptions;
use cinecam::placement::Placement;
use cinecam::pose::Pose;
use cinecam::poses::{PoseKind, PoseParams, build_pose};
use cinecam_tools::preview::plot::{BarChart, LineChart};
use cinecam_tools::preview::{
    PreviewOptions, Rgb, SERIES, ViewScale, animated_gif, contact_sheet, gif_timing, ground_map, page, render_view, side_by_side, top_down, view_size,
    viewfinder, write_previews,
};
use cinecam::projection::Camera;
use cinecam::skeleton::Joint;
use cinecam::{ErrorKind, ExactAdjuster, Intrinsics, Scene};
use glam::Vec3;
use tiny_skia::Pixmap;

fn rgb(p: &Pixmap, x: f32, y: f32) -> Rgb {
    let c = p.pixel(x.floor() as u32, y.floor() as u32).expect("pixel inside the picture");
    Rgb(c.red(), c.green(), c.blue())
}

fn scene() -> Scene {
    demo_scene("standing_talk").unwrap()
}

fn directed(scene: &Scene) -> Vec<Placement> {
    let start = ExactAdjuster::default().adjust(&scene.frames[0], &scene.camera, &scene.intrinsics).unwrap().placement;
    direct(&scene.frames, &Emotion::Constant(1.5), &start, &scene.intrinsics, &DirectorSettings::default()).unwrap().cameras
}

fn view_scale(i: &Intrinsics, o: &PreviewOptions) -> ViewScale {
    ViewScale::new(i, view_size(i, o).unwrap())
}

#[test]
fn the_body_centre_dot_is_where_the_composition_says() {
    let s = scene();
    let o = PreviewOptions::default();
    let cameras = directed(&s);
    let scale = view_scale(&s.intrinsics, &o);
    for t in [0, 40, 149] {
        let c = composition::evaluate(&s.frames[t], &cameras[t], &s.intrinsics, &CompositionParams::default());
        let (x, y) = scale.apply(c.body_centre.expect("the director keeps the actor on frame"));
        let view = render_view(&s.frames[t], &cameras[t], &s.intrinsics, t, &o).unwrap();
        assert_eq!((view.width(), view.height()), (320, 180));
        assert_eq!(rgb(&view, x, y), viewfinder::BODY_CENTRE, "frame {t}: centre at ({x}, {y})");
    }
}

#[test]
fn thirds_lines_sit_at_a_third_and_the_target_is_highlighted() {
    // A camera on the actor's right looking away: nothing but the grid is drawn,
    // and Algorithm 1 (standing, right shot) targets u = W/3 only.
    let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
    let camera = Placement::new(Vec3::new(4.0, 1.2, 0.0), 90.0, 0.0, 0.0);
    let i = Intrinsics::default();
    let view = render_view(&pose, &camera, &i, 0, &PreviewOptions::default()).unwrap();
    let (w, h) = (view.width() as f32, view.height() as f32);
    assert_eq!(rgb(&view, w / 3.0, h / 2.0), viewfinder::TARGET);
    assert_eq!(rgb(&view, 2.0 * w / 3.0, h / 2.0), viewfinder::THIRDS);
    assert_eq!(rgb(&view, w / 2.0, h / 3.0), viewfinder::THIRDS);
    assert_eq!(rgb(&view, w / 2.0, 2.0 * h / 3.0), viewfinder::THIRDS);
    // The keep-in-frame guard's safe area: a rectangle 5 % inside every edge.
    let m = GuardOptions::default().margin;
    assert_eq!(rgb(&view, m * w, h / 2.0), viewfinder::SAFE_AREA);
    assert_eq!(rgb(&view, (1.0 - m) * w, h / 2.0), viewfinder::SAFE_AREA);
    assert_eq!(rgb(&view, 0.9 * w, m * h), viewfinder::SAFE_AREA, "right of the frame label");
    assert_eq!(rgb(&view, w / 2.0, (1.0 - m) * h), viewfinder::SAFE_AREA);
    let near = |v: f32, lines: &[f32]| lines.iter().any(|l| (v - l.floor()).abs() <= 1.0);
    for x in 0..view.width() {
        let on_line = rgb(&view, x as f32, h / 2.0) != viewfinder::BACKGROUND;
        assert!(!on_line || near(x as f32, &[m * w, w / 3.0, 2.0 * w / 3.0, (1.0 - m) * w]), "stray ink at x = {x}");
    }
    for y in 30..view.height() {
        let on_line = rgb(&view, w / 2.0, y as f32) != viewfinder::BACKGROUND;
        assert!(!on_line || near(y as f32, &[m * h, h / 3.0, 2.0 * h / 3.0, (1.0 - m) * h]), "stray ink at y = {y}");
    }
}

/// The standing pose seen from the front, with its left hand moved to a point
/// `depth` metres in front of the camera along a fixed ray.
fn pose_with_hand_at_depth(depth: f32) -> (Pose, Placement) {
    let mut pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
    let camera = Placement::looking_at(Vec3::new(0.0, 1.2, 3.0), Vec3::new(0.0, 1.2, 0.0));
    let ray = Vec3::new(0.4, 0.2, 1.0) * depth;
    pose.joints[Joint::LeftHand.index()].position = camera.position + camera.rotation() * ray;
    (pose, camera)
}

#[test]
fn a_joint_off_frame_is_not_drawn() {
    let i = Intrinsics::default();
    let o = PreviewOptions::default();
    let scale = view_scale(&i, &o);
    let hand = Joint::LeftHand.index();
    // Inside the near clip: it projects inside the frame but is off-frame.
    let (near_pose, camera) = pose_with_hand_at_depth(0.05);
    let projected = Camera::new(&camera, &i).project(near_pose.joints[hand].position);
    assert!(!projected.on_frame && projected.uv.x < 1920.0 && projected.uv.y > 0.0, "{projected:?}");
    let (x, y) = scale.apply(projected.uv);
    let view = render_view(&near_pose, &camera, &i, 0, &o).unwrap();
    assert_eq!(rgb(&view, x, y), viewfinder::BACKGROUND);
    // The same ray, 2 m out: on frame, and its joint dot is drawn there.
    let (far_pose, _) = pose_with_hand_at_depth(2.0);
    let far = Camera::new(&camera, &i).project(far_pose.joints[hand].position);
    assert!(far.on_frame && (far.uv - projected.uv).length() < 1e-2);
    let view = render_view(&far_pose, &camera, &i, 0, &o).unwrap();
    assert_eq!(rgb(&view, x, y), viewfinder::BONE_MIDDLE);
}

#[test]
fn the_contact_sheet_holds_every_kth_view_in_its_cell() {
    let s = scene();
    let o = PreviewOptions::default();
    let cameras = directed(&s);
    let sheet = contact_sheet(&s, "director", &cameras, 15, &o).unwrap();
    assert_eq!(sheet.frames, (0..150).step_by(15).collect::<Vec<_>>());
    assert_eq!((sheet.layout.columns, sheet.layout.rows), (5, 2));
    assert_eq!((sheet.image.width(), sheet.image.height()), sheet.layout.size());
    let scale = view_scale(&s.intrinsics, &o);
    for (i, &t) in sheet.frames.iter().enumerate() {
        let (ox, oy) = sheet.layout.origin(i / 5, i % 5);
        let view = render_view(&s.frames[t], &cameras[t], &s.intrinsics, t, &o).unwrap();
        for (y, x) in (0..view.height()).step_by(7).flat_map(|y| (0..view.width()).step_by(5).map(move |x| (y, x))) {
            assert_eq!(sheet.image.pixel(ox + x, oy + y), view.pixel(x, y), "cell {i} pixel ({x}, {y})");
        }
        let c = composition::evaluate(&s.frames[t], &cameras[t], &s.intrinsics, &o.composition);
        let (x, y) = scale.apply(c.body_centre.unwrap());
        assert_eq!(rgb(&sheet.image, ox as f32 + x, oy as f32 + y), viewfinder::BODY_CENTRE);
    }
}

#[test]
fn side_by_side_gives_each_trajectory_a_row_of_the_same_frames() {
    let s = scene();
    let o = PreviewOptions::default();
    let director = directed(&s);
    let still = vec![s.camera; s.frames.len()];
    let sheet = side_by_side(&s, &[("director", &director), ("rough C0", &still)], 30, &o).unwrap();
    assert_eq!(sheet.frames, vec![0, 30, 60, 90, 120]);
    assert_eq!((sheet.layout.columns, sheet.layout.rows), (5, 2));
    for (row, cameras) in [&director, &still].iter().enumerate() {
        for (col, &t) in sheet.frames.iter().enumerate() {
            let (ox, oy) = sheet.layout.origin(row, col);
            let view = render_view(&s.frames[t], &cameras[t], &s.intrinsics, t, &o).unwrap();
            let (x, y) = (view.width() / 2, view.height() - 5);
            assert_eq!(sheet.image.pixel(ox + x, oy + y), view.pixel(x, y), "row {row} column {col}");
        }
    }
}

#[test]
fn the_gif_decodes_with_one_frame_per_step() {
    let s = scene();
    let o = PreviewOptions::default();
    let cameras = directed(&s);
    let bytes = animated_gif(&s, &cameras, &o).unwrap();
    let (step, delay) = gif_timing(s.frames.len(), s.fps, o.gif_fps);
    assert_eq!((step, delay), (2, 7), "30 fps at about 15 fps");
    assert_eq!(gif_timing(108_000, 30.0, 15.0), (120, 400), "an hour is time-lapsed to at most MAX_GIF_FRAMES");
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(bytes.as_slice()).unwrap();
    assert_eq!((decoder.width(), decoder.height()), (320, 180));
    assert!(decoder.global_palette().unwrap().len() / 3 <= 16, "a small palette");
    let mut frames = 0;
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        assert_eq!(frame.delay, delay);
        if frames == 0 {
            // The first frame is complete: its body-centre pixel is the dot's colour.
            assert_eq!((frame.width, frame.height), (320, 180));
            let c = composition::evaluate(&s.frames[0], &cameras[0], &s.intrinsics, &o.composition);
            let (x, y) = view_scale(&s.intrinsics, &o).apply(c.body_centre.unwrap());
            let at = 4 * (y as usize * 320 + x as usize);
            let dot = viewfinder::BODY_CENTRE;
            assert_eq!(&frame.buffer[at..at + 4], &[dot.0, dot.1, dot.2, 255]);
        }
        frames += 1;
    }
    assert_eq!(frames, s.frames.len().div_ceil(step));
}

#[test]
fn the_top_down_plot_puts_the_actor_and_camera_where_the_scale_says() {
    let s = demo_scene("walking_past").unwrap();
    let cameras = directed(&s);
    let traj: [(&str, &[Placement]); 1] = [("director", &cameras)];
    let map = ground_map(&s, &traj).unwrap();
    let picture = top_down(&s, &traj).unwrap();
    // Metres are square and +Z is up.
    let (x0, y0) = map.to_pixel(0.0, 0.0);
    let (x1, _) = map.to_pixel(1.0, 0.0);
    let (_, y1) = map.to_pixel(0.0, 1.0);
    assert!((x1 - x0 - map.px_per_m).abs() < 1e-3 && (y0 - y1 - map.px_per_m).abs() < 1e-3);
    let hips = s.frames[0].position(Joint::Hips);
    let (x, y) = map.to_pixel(hips.x, hips.z);
    assert_eq!(rgb(&picture, x, y), page::INK, "actor start at ({x}, {y})");
    let (x, y) = map.to_pixel(cameras[0].position.x, cameras[0].position.z);
    assert_eq!(rgb(&picture, x, y), SERIES[0], "camera start");
    // The metre grid: the grid line nearest the middle is where the map puts it.
    let step = map.grid_step_m();
    let (l, t, w, _) = map.rect;
    let middle = ((map.x_left + w / 2.0 / map.px_per_m) / step).round() * step;
    let (gx, _) = map.to_pixel(middle, 0.0);
    assert!(gx > l && gx < l + w);
    assert_eq!(rgb(&picture, gx, t + 2.0), page::GRID);
    // The walk runs along +X: its end is to the right of its start.
    let end = s.frames.last().unwrap().position(Joint::Hips);
    assert!(map.to_pixel(end.x, end.z).0 > map.to_pixel(hips.x, hips.z).0 + 2.0 * map.px_per_m);
}

fn count(p: &Pixmap, colour: Rgb) -> usize {
    p.pixels().iter().filter(|c| Rgb(c.red(), c.green(), c.blue()) == colour).count()
}

/// Longest run of `colour` in any column, and in any row.
fn longest_runs(p: &Pixmap, colour: Rgb) -> (u32, u32) {
    let at = |x, y| rgb(p, x as f32, y as f32) == colour;
    let run = |n: u32, f: &dyn Fn(u32) -> bool| (0..n).fold((0u32, 0u32), |(best, cur), i| if f(i) { (best.max(cur + 1), cur + 1) } else { (best, 0) }).0;
    let col = (0..p.width()).map(|x| run(p.height(), &|y| at(x, y))).max().unwrap();
    let row = (0..p.height()).map(|y| run(p.width(), &|x| at(x, y))).max().unwrap();
    (col, row)
}

#[test]
fn a_line_chart_has_axes_and_its_series() {
    let chart = LineChart {
        title: "f_amp against E".into(),
        x_label: "E".into(),
        y_label: "f_amp".into(),
        series: vec![
            ("locomotion".into(), vec![(0.5, 0.1), (1.0, 0.2), (2.0, 0.5)]),
            ("gesture".into(), vec![(0.5, 0.05), (1.0, 0.12), (2.0, 0.3), (f32::NAN, 1.0)]),
        ],
    };
    let p = chart.render(640, 400);
    assert_eq!((p.width(), p.height()), (640, 400));
    let (col, row) = longest_runs(&p, page::INK);
    assert!(col > 200 && row > 400, "axes: longest ink column {col}, row {row}");
    assert!(count(&p, SERIES[0]) > 100 && count(&p, SERIES[1]) > 100);
}

#[test]
fn a_bar_chart_draws_taller_bars_for_larger_values() {
    let chart = BarChart {
        title: "spatial Hausdorff distance".into(),
        x_label: "family".into(),
        y_label: "metres".into(),
        groups: vec!["walk".into(), "talk".into()],
        series: vec![("director".into(), vec![1.0, 1.0]), ("Burelli".into(), vec![2.0, 2.0])],
    };
    let p = chart.render(480, 320);
    let (col, row) = longest_runs(&p, page::INK);
    assert!(col > 150 && row > 300, "axes: {col}, {row}");
    let (a, b) = (longest_runs(&p, SERIES[0]).0, longest_runs(&p, SERIES[1]).0);
    assert!(a > 20 && (b as f32 / a as f32 - 2.0).abs() < 0.1, "bar heights {a} and {b}");
}

#[test]
fn write_previews_writes_the_files_and_names_bad_paths() {
    let s = scene();
    let director = directed(&s);
    let still = vec![s.camera; s.frames.len()];
    let dir = std::env::temp_dir().join(format!("cinecam-preview-test-{}", std::process::id()));
    let one = write_previews(&s, &[("director", &director)], &dir.join("one")).unwrap();
    let names = |v: &[std::path::PathBuf]| v.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect::<Vec<_>>();
    assert_eq!(names(&one), ["sheet.png", "shot.gif", "topdown.png"]);
    let two = write_previews(&s, &[("director", &director), ("Yu et al.", &still)], &dir.join("two")).unwrap();
    assert_eq!(names(&two), ["sheet_director.png", "shot_director.gif", "sheet_yu_et_al_.png", "shot_yu_et_al_.gif", "topdown.png", "side_by_side.png"]);
    for p in one.iter().chain(&two).filter(|p| p.extension().unwrap() == "png") {
        assert!(Pixmap::load_png(p).unwrap().width() > 300, "{}", p.display());
    }
    let none = write_previews(&s, &[], &dir.join("none")).unwrap();
    assert_eq!(names(&none), ["sheet.png", "shot.gif", "topdown.png"], "the scene camera held still");

    let blocker = dir.join("a file");
    std::fs::write(&blocker, b"not a folder").unwrap();
    let e = write_previews(&s, &[("director", &director)], &blocker).unwrap_err();
    assert!(e.message.contains("a file"), "{}", e.message);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_is_refused_with_a_message() {
    let s = scene();
    let o = PreviewOptions::default();
    let short = vec![s.camera; 10];
    let e = contact_sheet(&s, "director", &short, 15, &o).err().unwrap();
    assert_eq!(e.kind, ErrorKind::InvalidLength);
    assert!(e.message.starts_with("director: expected one camera per scene frame (150), got 10"), "{}", e.message);
    let still = vec![s.camera; s.frames.len()];
    assert_eq!(contact_sheet(&s, "c", &still, 0, &o).err().unwrap().kind, ErrorKind::InvalidArgument);
    let tiny = PreviewOptions { cell_width: 4, ..o };
    assert!(animated_gif(&s, &still, &tiny).unwrap_err().message.contains("cell_width"));
    assert!(top_down(&s, &[]).is_err());
    let twice = write_previews(&s, &[("a b", &still), ("a_b", &still)], &std::env::temp_dir()).unwrap_err();
    assert!(twice.message.contains("a_b"), "{}", twice.message);
}
