//! Imports every clip in `../shared/mocap` and checks the result is a
//! plausible body: rigid bones, feet on the floor when planted, hips at a
//! standing height. Skips with a notice when the shared folder is absent.

use std::path::{Path, PathBuf};
use std::time::Instant;

use cinecam::Pose;
use glam::{DMat3, DVec3, Vec3};
use cinecam::bvh::{ImportOptions, ImportedClip, import_bvh};
use cinecam::skeleton::{JOINT_COUNT, JOINT_NAMES, Joint, PARENTS};

fn mocap_dir() -> Option<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/mocap");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("NOTICE: {} is absent; skipping the shared-mocap import sweep", dir.display());
        None
    }
}

fn bvh_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            bvh_files(&p, out);
        } else if p.extension().is_some_and(|e| e.eq_ignore_ascii_case("bvh")) {
            out.push(p);
        }
    }
}

const FEET: [Joint; 4] = [Joint::LeftFoot, Joint::LeftToes, Joint::RightFoot, Joint::RightToes];

/// The lowest foot or toe joint of a pose.
fn lowest_foot(p: &Pose) -> Joint {
    FEET.into_iter().min_by(|a, b| p.position(*a).y.total_cmp(&p.position(*b).y)).unwrap_or(Joint::LeftFoot)
}

/// A frame is *planted* when its lowest foot joint stays within 2 cm of its
/// place over the surrounding ±3 frames (0.2 s at 30 fps; a jump's apex moves
/// 5 cm in that time) and the body is upright (head at least 40 cm above the
/// hips): standing, stepping or shifting weight, not jumping, falling or lying.
fn planted(frames: &[Pose], t: usize) -> bool {
    if t < 3 || t + 3 >= frames.len() {
        return false;
    }
    let j = lowest_foot(&frames[t]);
    let here = frames[t].position(j);
    let still = frames[t - 3..=t + 3].iter().all(|p| (p.position(j) - here).length() < 0.02);
    still && frames[t].head_pelvis_height() > 0.4
}

/// A planted frame whose supporting leg is nearly straight (hip-ankle at least
/// 90% of thigh + shin): the frames where the hips' height is a standing height.
fn standing(p: &Pose) -> bool {
    let (hip, knee, ankle) = match lowest_foot(p) {
        Joint::LeftFoot | Joint::LeftToes => (Joint::LeftUpperLeg, Joint::LeftLowerLeg, Joint::LeftFoot),
        _ => (Joint::RightUpperLeg, Joint::RightLowerLeg, Joint::RightFoot),
    };
    let (h, k, a) = (p.position(hip), p.position(knee), p.position(ankle));
    (a - h).length() >= 0.9 * ((k - h).length() + (a - k).length())
}

/// The clip's floor: the plane `y = a·x + b·z + c` through the planted feet
/// (least squares, refitted once without points over 5 cm off). Capture floors
/// are not quite level (the CMU walks rise about 2% along their path), so the
/// plane may tilt, but by at most 3%; otherwise it is taken level.
fn ground_plane(points: &[Vec3]) -> DVec3 {
    let fit = |pts: &[&Vec3]| {
        let mut m = DMat3::ZERO;
        let mut r = DVec3::ZERO;
        for p in pts {
            let v = DVec3::new(f64::from(p.x), f64::from(p.z), 1.0);
            m += DMat3::from_cols(v * v.x, v * v.y, v * v.z);
            r += v * f64::from(p.y);
        }
        let plane = if m.determinant().abs() > 1e-9 { m.inverse() * r } else { DVec3::ZERO };
        if plane.x.hypot(plane.y) <= 0.03 && plane.is_finite() {
            plane
        } else {
            let mut ys: Vec<f64> = pts.iter().map(|p| f64::from(p.y)).collect();
            ys.sort_by(f64::total_cmp);
            DVec3::new(0.0, 0.0, ys.get(ys.len() / 2).copied().unwrap_or(0.0))
        }
    };
    let all: Vec<&Vec3> = points.iter().collect();
    let first = fit(&all);
    let close: Vec<&Vec3> = points.iter().filter(|p| height(**p, first).abs() < 0.05).collect();
    if close.len() >= 3 { fit(&close) } else { first }
}

fn height(p: Vec3, plane: DVec3) -> f64 {
    f64::from(p.y) - (plane.x * f64::from(p.x) + plane.y * f64::from(p.z) + plane.z)
}

/// CMU subject 03 walks over uneven terrain (steps), so it has no single floor.
fn uneven_ground(path: &Path) -> bool {
    path.parent().and_then(|d| d.file_name()).is_some_and(|d| d == "03")
}

#[derive(Default)]
struct Summary {
    clips: usize,
    frames: usize,
    bytes: usize,
    tposes: usize,
    glitches: usize,
    planted: usize,
    off_floor: usize,
    standing: usize,
    failures: Vec<String>,
}

fn check(path: &Path, clip: &ImportedClip, s: &mut Summary) {
    let name = path.display();
    let f = &clip.frames;
    // Bone lengths constant within 1 mm.
    for j in 1..JOINT_COUNT {
        let parent = PARENTS[j].unwrap_or(0);
        let (lo, hi) = f.iter().fold((f32::INFINITY, 0.0f32), |(lo, hi), p| {
            let l = (p.joints[j].position - p.joints[parent].position).length();
            (lo.min(l), hi.max(l))
        });
        if hi - lo > 1e-3 {
            s.failures.push(format!("{name}: bone {} varies by {:.1} mm", JOINT_NAMES[j], (hi - lo) * 1e3));
        }
    }
    // Feet on the floor: at least 90% of planted frames within 5 cm of the
    // ground plane (the rest: stepping onto something, as in CMU 16_02).
    let planted_frames: Vec<usize> = (0..f.len()).filter(|t| planted(f, *t)).collect();
    let feet: Vec<Vec3> = planted_frames.iter().map(|t| f[*t].position(lowest_foot(&f[*t]))).collect();
    let plane = ground_plane(&feet);
    let on_floor = feet.iter().filter(|p| height(**p, plane).abs() <= 0.05).count();
    s.planted += feet.len();
    s.off_floor += feet.len() - on_floor;
    if uneven_ground(path) {
        eprintln!("NOTICE: {name} is captured on uneven ground; floor check skipped");
    } else if (on_floor as f64) < 0.9 * feet.len() as f64 {
        s.failures.push(format!("{name}: only {on_floor} of {} planted frames have a foot on the floor", feet.len()));
    }
    // Standing hips height, measured above the supporting foot: 0.7-1.2 m.
    for t in planted_frames.iter().filter(|t| standing(&f[**t])) {
        s.standing += 1;
        let h = f[*t].position(Joint::Hips).y - f[*t].position(lowest_foot(&f[*t])).y;
        if !(0.7..=1.2).contains(&h) {
            s.failures.push(format!("{name}: frame {t}: standing hips height {h:.2} m"));
            break;
        }
    }
    s.clips += 1;
    s.frames += f.len();
    s.tposes += usize::from(clip.dropped_tpose);
    s.glitches += clip.repaired_glitches.len();
}

fn sweep(sub: &str, expected_clips: usize) {
    let Some(dir) = mocap_dir() else { return };
    let mut files = Vec::new();
    bvh_files(&dir.join(sub), &mut files);
    let mut s = Summary::default();
    let start = Instant::now();
    for path in &files {
        let text = std::fs::read(path).unwrap_or_default();
        s.bytes += text.len();
        match import_bvh(&text, &ImportOptions::default()) {
            Ok(clip) => check(path, &clip, &mut s),
            Err(e) => s.failures.push(format!("{}: {e}", path.display())),
        }
    }
    eprintln!(
        "{sub}: {} clips, {:.1} MB, {} frames at 30 fps ({} planted, {} of them off the floor, {} standing), {} T-poses dropped, \
         {} glitches repaired, {:.1} s",
        s.clips,
        s.bytes as f64 / 1e6,
        s.frames,
        s.planted,
        s.off_floor,
        s.standing,
        s.tposes,
        s.glitches,
        start.elapsed().as_secs_f64()
    );
    assert!(s.failures.is_empty(), "{} problems:\n{}", s.failures.len(), s.failures.join("\n"));
    assert_eq!(files.len(), expected_clips, "clip count of {sub} (see shared/mocap/README.md)");
}

#[test]
fn every_bandai_clip_imports_as_a_plausible_body() {
    sweep("bandai-1", 174);
}

#[test]
fn every_cmu_clip_imports_as_a_plausible_body() {
    sweep("cmu", 58);
}
