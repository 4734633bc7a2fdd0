//! Resampling a clip to the model's frame rate: positions by lerp, rotations
//! by slerp, between the two source frames around each output time.

use super::retarget::WorldPose;

/// Rates closer than this (relative) are treated as equal, so a file written
/// at 0.0333333 s per frame keeps all its frames at 30 fps.
const SAME_RATE: f64 = 1e-3;

/// Whether a clip of `source_frames` frames is kept frame for frame (too short, or the rates
/// are the same within [`SAME_RATE`]).
fn kept_as_is(source_frames: usize, from_fps: f64, to_fps: f64) -> bool {
    source_frames < 2 || ((from_fps - to_fps) / to_fps).abs() < SAME_RATE
}

/// How many frames [`resample`] makes of `source_frames` frames: known from the header alone,
/// so import can refuse a clip that would pass the frame limit before it allocates any.
pub fn output_len(source_frames: usize, from_fps: f64, to_fps: f64) -> usize {
    if kept_as_is(source_frames, from_fps, to_fps) {
        return source_frames;
    }
    // A small tolerance keeps the last frame when the span is a whole number of output frames.
    ((source_frames - 1) as f64 / (from_fps / to_fps) + 1e-4).floor() as usize + 1
}

/// `frames` sampled at `from_fps`, resampled at `to_fps` over the same span.
pub fn resample(frames: &[WorldPose], from_fps: f64, to_fps: f64) -> Vec<WorldPose> {
    if kept_as_is(frames.len(), from_fps, to_fps) {
        return frames.to_vec();
    }
    let last = frames.len() - 1;
    let ratio = from_fps / to_fps;
    (0..output_len(frames.len(), from_fps, to_fps))
        .map(|k| {
            let u = k as f64 * ratio;
            let i = (u.floor() as usize).min(last);
            let f = (u - i as f64) as f32;
            if i == last || f < 1e-6 {
                return frames[i];
            }
            let (a, b) = (&frames[i], &frames[i + 1]);
            WorldPose {
                positions: std::array::from_fn(|j| a.positions[j].lerp(b.positions[j], f)),
                rotations: std::array::from_fn(|j| a.rotations[j].slerp(b.rotations[j], f)),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Quat, Vec3};

    fn pose(x: f32, angle: f32) -> WorldPose {
        WorldPose { positions: [Vec3::new(x, 0.0, 0.0); 21], rotations: [Quat::from_rotation_y(angle); 21] }
    }

    #[test]
    fn downsamples_and_interpolates() {
        let frames: Vec<WorldPose> = (0..9).map(|i| pose(i as f32, 0.1 * i as f32)).collect();
        let out = resample(&frames, 120.0, 30.0);
        assert_eq!(out.len(), 3);
        assert_eq!(out[2].positions[0].x, 8.0);
        let up = resample(&frames[..2], 10.0, 30.0);
        assert_eq!(up.len(), 4);
        assert!((up[1].positions[5].x - 1.0 / 3.0).abs() < 1e-5);
        assert!(up[1].rotations[3].abs_diff_eq(Quat::from_rotation_y(0.1 / 3.0), 1e-5));
        assert_eq!(resample(&frames, 30.00003, 30.0).len(), 9);
    }
}
