//! Cutting clips into fixed-length training windows (T = 150 frames, 5 s at 30 fps).

use cinecam::pose::Pose;

pub const WINDOW_FRAMES: usize = 150;

/// Every full window of `window` frames, starting every `stride` frames.
/// A clip shorter than a window gives none (windows are never padded);
/// `window` or `stride` of 0 gives none.
pub fn windows(frames: &[Pose], window: usize, stride: usize) -> Vec<&[Pose]> {
    if window == 0 || stride == 0 || frames.len() < window {
        return Vec::new();
    }
    (0..=frames.len() - window)
        .step_by(stride)
        .map(|s| &frames[s..s + window])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use cinecam::placement::Placement;

    fn clip(n: usize) -> Vec<Pose> {
        (0..n)
            .map(|i| {
                let mut p = Pose {
                    joints: [Placement::default(); 21],
                };
                p.joints[0].position.x = i as f32;
                p
            })
            .collect()
    }

    fn starts(w: &[&[Pose]]) -> Vec<usize> {
        w.iter()
            .map(|s| s[0].joints[0].position.x as usize)
            .collect()
    }

    #[test]
    fn windows_cover_the_clip_with_the_stride() {
        let c = clip(400);
        let w = windows(&c, 150, 50);
        assert_eq!(starts(&w), vec![0, 50, 100, 150, 200, 250]);
        assert!(w.iter().all(|s| s.len() == 150));
    }

    #[test]
    fn edge_cases() {
        assert!(
            windows(&clip(149), 150, 10).is_empty(),
            "shorter than a window"
        );
        assert_eq!(starts(&windows(&clip(150), 150, 10)), vec![0], "exact fit");
        assert_eq!(
            starts(&windows(&clip(500), 150, 200)),
            vec![0, 200],
            "stride > window leaves gaps"
        );
        assert_eq!(starts(&windows(&clip(300), 150, 150)), vec![0, 150]);
        assert!(windows(&clip(300), 0, 10).is_empty());
        assert!(windows(&clip(300), 150, 0).is_empty());
        assert!(windows(&[], 150, 1).is_empty());
    }
}
