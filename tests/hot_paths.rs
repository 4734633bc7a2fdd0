//! The C ABI's hot paths allocate nothing once warm (docs/PERFORMANCE.md, "Allocation"):
//! after a first call of a given size on a handle or stream, generate, generate_batch,
//! adjust, adjust_batch, exact_adjust, exact_adjust_zoom, a G stream push and both live-stream
//! pushes make no heap allocation.
//! A counting global allocator counts every allocation this thread makes during a call.

use cinecam::ffi::cinecam_status::{self, *};
use cinecam::ffi::*;

mod counting {
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;

    pub struct Counting;

    thread_local! {
        static CALLS: Cell<usize> = const { Cell::new(0) };
    }

    fn count() {
        let _ = CALLS.try_with(|c| c.set(c.get() + 1));
    }

    // SAFETY: every method forwards to the system allocator unchanged.
    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, l: Layout) -> *mut u8 {
            count();
            unsafe { System.alloc(l) }
        }
        unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
            count();
            unsafe { System.alloc_zeroed(l) }
        }
        unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
            unsafe { System.dealloc(p, l) }
        }
        unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
            count();
            unsafe { System.realloc(p, l, n) }
        }
    }

    /// Allocations (alloc, alloc_zeroed, realloc) this thread made while running `f`.
    pub fn allocations<R>(f: impl FnOnce() -> R) -> (R, usize) {
        let before = CALLS.with(Cell::get);
        let r = f();
        (r, CALLS.with(Cell::get) - before)
    }
}

#[global_allocator]
static ALLOC: counting::Counting = counting::Counting;

struct Setup {
    intr: cinecam_intrinsics,
    camera: [f32; 6],
    motion: Vec<f32>,
    frames: usize,
    g: *mut cinecam_generator,
    psi: *mut cinecam_adjustor,
}

impl Drop for Setup {
    fn drop(&mut self) {
        unsafe {
            cinecam_generator_free(self.g);
            cinecam_adjustor_free(self.psi);
        }
    }
}

fn setup() -> Setup {
    let s = cinecam::Scene::from_json(include_str!("../examples/standing_talk.json")).unwrap();
    let frames = s.frames.len().min(90);
    let motion: Vec<f32> = s.frames[..frames].iter().flat_map(|p| p.to_flat()).collect();
    let mut intr = unsafe { std::mem::zeroed() };
    let (mut g, mut psi) = (std::ptr::null_mut(), std::ptr::null_mut());
    unsafe {
        assert_eq!(cinecam_intrinsics_default(&mut intr), CINECAM_STATUS_OK);
        assert_eq!(cinecam_generator_new_default(&mut g), CINECAM_STATUS_OK);
        assert_eq!(cinecam_adjustor_new_default(&mut psi), CINECAM_STATUS_OK);
    }
    Setup { intr, camera: s.camera.to_array(), motion, frames, g, psi }
}

/// Runs `call` three times (the first sizes the scratch) and asserts the later ones return
/// OK and allocate nothing.
fn assert_warm_call_allocates_nothing(what: &str, mut call: impl FnMut() -> cinecam_status) {
    assert_eq!(call(), CINECAM_STATUS_OK, "{what}: {}", message());
    for _ in 0..2 {
        let (status, n) = counting::allocations(&mut call);
        assert_eq!(status, CINECAM_STATUS_OK, "{what}: {}", message());
        assert_eq!(n, 0, "{what} allocated {n} times on a warm handle");
    }
}

fn message() -> String {
    unsafe { std::ffi::CStr::from_ptr(cinecam_last_error_message()) }.to_string_lossy().into_owned()
}

#[test]
fn generate_and_generate_batch_allocate_nothing_when_warm() {
    let s = setup();
    let mut out = vec![0.0f32; s.frames * 6];
    assert_warm_call_allocates_nothing("cinecam_generate", || unsafe {
        cinecam_generate(s.g, std::ptr::null(), &s.intr, s.motion.as_ptr(), s.motion.len(), [1.2f32].as_ptr(), 1, s.camera.as_ptr(), 6, 3, 0, out.as_mut_ptr(), out.len())
    });
    let curve: Vec<f32> = (0..s.frames).map(|t| 0.5 + t as f32 / s.frames as f32).collect();
    assert_warm_call_allocates_nothing("cinecam_generate with a per-frame curve and ψ", || unsafe {
        let flags = CINECAM_GENERATE_ADJUST;
        cinecam_generate(s.g, s.psi, &s.intr, s.motion.as_ptr(), s.motion.len(), curve.as_ptr(), curve.len(), s.camera.as_ptr(), 6, 3, flags, out.as_mut_ptr(), out.len())
    });
    let batch = 4;
    let motion: Vec<f32> = s.motion.iter().copied().cycle().take(batch * s.motion.len()).collect();
    let cameras: Vec<f32> = s.camera.iter().copied().cycle().take(batch * 6).collect();
    let emotions = [0.5f32, 1.0, 1.5, 2.0];
    let mut out = vec![0.0f32; batch * s.frames * 6];
    assert_warm_call_allocates_nothing("cinecam_generate_batch", || unsafe {
        cinecam_generate_batch(
            s.g, std::ptr::null(), &s.intr, batch, s.frames, motion.as_ptr(), motion.len(), emotions.as_ptr(), 4,
            cameras.as_ptr(), cameras.len(), 9, 0, 1, out.as_mut_ptr(), out.len(),
        )
    });
}

#[test]
fn adjust_and_adjust_batch_allocate_nothing_when_warm() {
    let s = setup();
    let mut cam = [0.0f32; 6];
    assert_warm_call_allocates_nothing("cinecam_adjust", || unsafe {
        cinecam_adjust(s.psi, &s.intr, s.camera.as_ptr(), 6, s.motion.as_ptr(), 126, cam.as_mut_ptr(), 6, std::ptr::null_mut())
    });
    let count = 16;
    let poses = &s.motion[..count * 126];
    let cameras: Vec<f32> = s.camera.iter().copied().cycle().take(count * 6).collect();
    let mut out = vec![0.0f32; count * 6];
    assert_warm_call_allocates_nothing("cinecam_adjust_batch", || unsafe {
        cinecam_adjust_batch(s.psi, &s.intr, count, cameras.as_ptr(), cameras.len(), poses.as_ptr(), poses.len(), out.as_mut_ptr(), out.len())
    });
}

#[test]
fn exact_adjust_and_exact_adjust_zoom_allocate_nothing_when_warm() {
    let s = setup();
    let mut a = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_exact_adjustor_new(std::ptr::null(), &mut a) }, CINECAM_STATUS_OK);
    let mut cam = [0.0f32; 6];
    assert_warm_call_allocates_nothing("cinecam_exact_adjust", || unsafe {
        cinecam_exact_adjust(a, &s.intr, s.camera.as_ptr(), 6, s.motion.as_ptr(), 126, cam.as_mut_ptr(), 6, std::ptr::null_mut())
    });
    // A trailing-cut close-up runs every stage (pan/tilt, roll, zoom with its dense walk, and without a
    // range translation and the partial turn); none allocates.
    let pose = cinecam::poses::build_pose(&cinecam::poses::PoseParams::neutral(cinecam::poses::PoseKind::Standing)).to_flat();
    let close_up = [-0.57f32, 1.71, -1.92, 8.0, 11.0, 0.0];
    let lens = cinecam_intrinsics { focal_length_mm: 85.0, ..s.intr };
    let mut focal = 0.0f32;
    let mut report: cinecam_adjust_report = unsafe { std::mem::zeroed() };
    assert_warm_call_allocates_nothing("cinecam_exact_adjust_zoom", || unsafe {
        cinecam_exact_adjust_zoom(a, &lens, close_up.as_ptr(), 6, pose.as_ptr(), 126, 18.0, 135.0, cam.as_mut_ptr(), 6, &mut focal, &mut report)
    });
    assert_eq!(report.method, CINECAM_ADJUST_METHOD_ZOOM);
    assert_warm_call_allocates_nothing("cinecam_exact_adjust (a partial result)", || unsafe {
        cinecam_exact_adjust(a, &lens, close_up.as_ptr(), 6, pose.as_ptr(), 126, cam.as_mut_ptr(), 6, &mut report)
    });
    assert_eq!(report.solved, 0);
    unsafe { cinecam_exact_adjustor_free(a) };
}

#[test]
fn stream_pushes_allocate_nothing_when_warm() {
    let s = setup();
    let mut cam = [0.0f32; 6];
    let pose = |t: usize| s.motion[t % s.frames * 126..][..126].as_ptr();
    unsafe {
        let mut st = std::ptr::null_mut();
        assert_eq!(cinecam_stream_new(s.g, s.camera.as_ptr(), 6, 1.0, 1, &mut st), CINECAM_STATUS_OK);
        let mut t = 0;
        assert_warm_call_allocates_nothing("cinecam_stream_push", || {
            t += 1;
            cinecam_stream_push(st, pose(t), 126, cam.as_mut_ptr(), 6)
        });
        cinecam_stream_free(st);

        let mut live = std::ptr::null_mut();
        assert_eq!(cinecam_generator_live_stream_new(s.g, s.camera.as_ptr(), 6, 1.0, 1, &mut live), CINECAM_STATUS_OK);
        for t in 0..4 {
            assert_eq!(cinecam_generator_live_stream_push(live, pose(t), 126, 1.0 / 30.0, cam.as_mut_ptr(), 6), CINECAM_STATUS_OK, "{}", message());
        }
        // A 144 fps game: most pushes interpolate, every fifth or so steps the model.
        assert_warm_call_allocates_nothing("cinecam_generator_live_stream_push", || {
            t += 1;
            cinecam_generator_live_stream_push(live, pose(t), 126, 1.0 / 144.0, cam.as_mut_ptr(), 6)
        });
        for _ in 0..10 {
            t += 1;
            let (status, n) = counting::allocations(|| cinecam_generator_live_stream_push(live, pose(t), 126, 1.0 / 30.0, cam.as_mut_ptr(), 6));
            assert_eq!((status, n), (CINECAM_STATUS_OK, 0), "a G live push with a model step (push {t}): {}", message());
        }
        cinecam_generator_live_stream_free(live);

        let mut director = std::ptr::null_mut();
        assert_eq!(cinecam_director_stream_new(&s.intr, s.camera.as_ptr(), 6, 1.0, 0, 1, 0.0, &mut director), CINECAM_STATUS_OK);
        for t in 0..4 {
            assert_eq!(cinecam_director_stream_push(director, pose(t), 126, 1.0 / 30.0, cam.as_mut_ptr(), 6), CINECAM_STATUS_OK);
        }
        for _ in 0..10 {
            t += 1;
            let (status, n) = counting::allocations(|| cinecam_director_stream_push(director, pose(t), 126, 1.0 / 30.0, cam.as_mut_ptr(), 6));
            assert_eq!((status, n), (CINECAM_STATUS_OK, 0), "a director live push with a model step: {}", message());
        }
        cinecam_director_stream_free(director);
    }
}
