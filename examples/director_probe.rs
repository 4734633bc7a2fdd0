use cinecam::director::*;
use cinecam::eval::director::*;
fn main() {
    for name in cinecam::demo::DEMO_NAMES {
        let scene = cinecam::demo::demo_scene(name).unwrap();
        let adj = cinecam::ExactAdjuster::default().adjust(&scene.frames[0], &scene.camera, &scene.intrinsics).unwrap();
        for kind in StyleKind::ALL {
            let settings = DirectorSettings { style: Style::new(kind), seed: 1, ..Default::default() };
            let t = std::time::Instant::now();
            let shot = direct(&scene.frames, &Emotion::Constant(1.0), &adj.placement, &scene.intrinsics, &settings).unwrap();
            let el = t.elapsed();
            let st = framing_stats(&scene.frames, &shot.cameras, &shot.in_transition, &scene.intrinsics);
            let amp = amplitude_curve(|e| direct(&scene.frames, &Emotion::Constant(e), &adj.placement, &scene.intrinsics, &settings).unwrap().cameras);
            println!("{name:14} {:14} third {:.2} full {:.2} rot {:.1}px mind {:.2} minh {:.2} {:?} amp {:?} {}", kind.name(), st.on_third, st.fully_on_frame, st.mean_rotsft_px, st.min_distance_m, st.min_height_m, el, amp, strictly_increasing(&amp));
        }
    }
}
