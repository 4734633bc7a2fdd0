// Tests of cinecam.hpp against the real library.
// Usage: test_cinecam EXAMPLE_SCENE.json [CLOSE_UP_SCENE.json, default bindings/testdata/close_up.json]
#include "cinecam.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

static int passed = 0, failed = 0;

#define CHECK(cond)                                                              \
    do {                                                                         \
        if (cond) {                                                              \
            passed++;                                                            \
        } else {                                                                 \
            failed++;                                                            \
            std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                        \
    } while (0)

template <class F>
static cinecam_status status_of(F&& f) {
    try {
        f();
    } catch (const cinecam::error& e) {
        return e.status();
    }
    return CINECAM_STATUS_OK;
}

int main(int argc, char** argv) {
    if (argc != 2 && argc != 3) return 2;
    std::ifstream in(argv[1], std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();

    cinecam::check_abi();
    CHECK(cinecam::version().substr(0, 2) == "0.");
    CHECK(cinecam::abi_version() == CINECAM_ABI_VERSION);
    const cinecam_intrinsics intr = cinecam::default_intrinsics();
    CHECK(std::fabs(cinecam::field_of_view(intr)[0] - 32.27f) < 0.01f);
    cinecam_intrinsics bad = intr;
    bad.focal_length_mm = 0;
    try {
        cinecam::field_of_view(bad);
        CHECK(false);
    } catch (const cinecam::error& e) {
        CHECK(e.status() == CINECAM_STATUS_INVALID_ARGUMENT && std::strstr(e.what(), "focal_length_mm") != nullptr);
    }

    const cinecam::scene scene(text.str());
    CHECK(scene.frame_count() == 150 && scene.fps() == 30.0f);
    const std::vector<float> frames = scene.frames();
    CHECK(frames.size() == 150u * CINECAM_POSE_FLOATS);
    CHECK(status_of([] { cinecam::scene s("{\"format\": "); }) == CINECAM_STATUS_PARSE_ERROR);

    float uv[42];
    std::uint8_t visible[21];
    cinecam::project_pose(intr, scene.camera(), frames.data(), CINECAM_POSE_FLOATS, uv, 42, visible, 21);
    const cinecam_composition before = cinecam::evaluate_composition(intr, scene.camera(), frames.data(), CINECAM_POSE_FLOATS);
    unsigned on = 0;
    for (auto v : visible) on += v;
    CHECK(before.visible_count == on && before.has_body_centre == 1);

    cinecam_adjust_options options = cinecam::default_adjust_options();
    cinecam::exact_adjustor first(&options);
    cinecam::exact_adjustor adjustor(std::move(first));  // move-only handle
    CHECK(first.get() == nullptr && adjustor.get() != nullptr);
    cinecam_adjust_report report;
    const std::vector<float> pose(frames.begin(), frames.begin() + CINECAM_POSE_FLOATS);
    const cinecam::placement after = adjustor.adjust(scene.intrinsics(), scene.camera(), pose, &report);
    CHECK(report.solved == 1 && report.rotsft_after_px < before.rotsft_px);
    CHECK(cinecam::evaluate_composition(intr, after, pose.data(), pose.size()).rotsft_px <= 1.0f);
    CHECK(status_of([&] { adjustor.adjust(intr, {0, 1, 50, 0, 0, 0}, pose); }) == CINECAM_STATUS_NO_JOINT_ON_FRAME);
    CHECK(status_of([&] { adjustor.adjust(intr, scene.camera(), pose.data(), 125); }) == CINECAM_STATUS_INVALID_LENGTH);
    options.body_sigma_m = -1;
    CHECK(status_of([&] { cinecam::exact_adjustor a(&options); }) == CINECAM_STATUS_INVALID_ARGUMENT);

    // Zoom: a scene pan/tilt solves keeps its lens; a trailing-cut close-up (85 mm) needs a longer one.
    {
        const auto same = adjustor.adjust_zoom(scene.intrinsics(), scene.camera(), pose, 18.0f, 135.0f, &report);
        CHECK(same.camera == after && same.focal_length_mm == scene.intrinsics().focal_length_mm && report.method == 1);
        std::ifstream close_in(argc == 3 ? argv[2] : "bindings/testdata/close_up.json", std::ios::binary);
        std::stringstream close_text;
        close_text << close_in.rdbuf();
        const cinecam::scene close_up(close_text.str());
        const std::vector<float> c_frames = close_up.frames();
        const std::vector<float> c_pose(c_frames.begin(), c_frames.begin() + CINECAM_POSE_FLOATS);
        cinecam_adjust_report zr;
        const auto z = adjustor.adjust_zoom(close_up.intrinsics(), close_up.camera(), c_pose, 18.0f, 135.0f, &zr);
        CHECK(zr.method == CINECAM_ADJUST_METHOD_ZOOM && zr.solved == 1 && zr.adjdis_m == 0.0f);
        CHECK(z.focal_length_mm > 85.0f && z.focal_length_mm <= 135.0f);
        cinecam_intrinsics zoomed_lens = close_up.intrinsics();
        zoomed_lens.focal_length_mm = z.focal_length_mm;
        const cinecam_composition c0 = cinecam::evaluate_composition(close_up.intrinsics(), close_up.camera(), c_pose.data(), c_pose.size());
        const cinecam_composition c1 = cinecam::evaluate_composition(zoomed_lens, z.camera, c_pose.data(), c_pose.size());
        CHECK(std::memcmp(c0.visible, c1.visible, sizeof c0.visible) == 0 && c1.rotsft_px <= 0.5f);
        adjustor.adjust(close_up.intrinsics(), close_up.camera(), c_pose, &zr);
        CHECK(zr.solved == 0 && zr.method == 4);
        try {
            adjustor.adjust_zoom(intr, scene.camera(), pose, 135.0f, 18.0f);
            CHECK(false);
        } catch (const cinecam::error& e) {
            CHECK(e.status() == CINECAM_STATUS_INVALID_ARGUMENT && std::strstr(e.what(), "min is larger than max") != nullptr);
        }
    }

    std::vector<float> cameras;
    for (std::size_t t = 0; t < scene.frame_count(); t++) cameras.insert(cameras.end(), after.begin(), after.end());
    const std::string json = scene.trajectory_json(cameras);
    CHECK(json.front() == '{' && json.back() == '}' && json.find("\"cinecam-trajectory\"") != std::string::npos);
    CHECK(status_of([&] { scene.trajectory_json(after.data(), after.size()); }) == CINECAM_STATUS_INVALID_LENGTH);

    // Live loop: a trajectory samples the same bits in any order; the stream lags one step.
    {
        std::vector<float> cams;
        for (int t = 0; t < 30; t++) {
            const float c[6] = {0.1f * t, 1.6f, 0.0f, 150.0f + 2.0f * t, 5.0f, 0.0f};
            cams.insert(cams.end(), c, c + 6);
        }
        cinecam::trajectory traj(cams, 30.0f);
        CHECK(std::fabs(traj.duration() - 29.0 / 30.0) < 1e-12);
        const cinecam::placement later = traj.sample(0.7), mid = traj.sample(0.5);
        CHECK(traj.sample(0.7) == later && std::fabs(mid[3] - 180.0f) < 0.01f);
        const auto keys = traj.bake(60.0f);
        CHECK(keys.size() >= 2 && keys.size() < 30);
        CHECK(status_of([&] { traj.sample(std::nan("")); }) == CINECAM_STATUS_NON_FINITE);

        cinecam::scene walk(text.str());
        cinecam::director_stream stream(walk.intrinsics(), walk.camera(), 1.0f);
        CHECK(std::fabs(stream.latency() - 1.0 / 30.0) < 1e-12);
        const std::vector<float> frames = walk.frames();
        const cinecam::placement first = stream.push(frames.data(), CINECAM_POSE_FLOATS, 1.0f / 60.0f);
        CHECK(status_of([&] { stream.push(frames.data(), CINECAM_POSE_FLOATS, -1.0f); }) == CINECAM_STATUS_INVALID_ARGUMENT);
        stream.reset();
        CHECK(stream.push(frames.data(), CINECAM_POSE_FLOATS, 1.0f / 60.0f) == first);
    }

    {   // The keep-in-frame guard: a camera turned 40 degrees off the actor is turned back, a framed one is left.
        cinecam::placement lost = scene.camera();
        lost[3] += 40.0f;
        const auto turn = cinecam::keep_in_frame(intr, pose.data(), pose.size(), lost);
        CHECK(turn.pan_deg < -5.0f && turn.camera[0] == lost[0] && turn.camera[3] < lost[3] - 5.0f);
        CHECK(cinecam::keep_in_frame(intr, pose.data(), pose.size(), scene.camera()).camera == scene.camera());
        std::vector<float> motion(pose.begin(), pose.end()), cameras(lost.begin(), lost.end());
        const cinecam_keep_in_frame_report report = cinecam::keep_in_frame(intr, motion, cameras);
        CHECK(report.frames == 1 && report.corrected_frames == 1 && std::equal(cameras.begin(), cameras.end(), turn.camera.begin()));
        cinecam_keep_in_frame_options wide = cinecam::default_keep_in_frame_options();
        wide.margin = 0.6f;
        CHECK(status_of([&] { cinecam::keep_in_frame(intr, pose.data(), pose.size(), lost, &wide); }) == CINECAM_STATUS_INVALID_ARGUMENT);
    }

    {   // Shot sizes: every size framed from the rough camera measures back as that size, never cut at a
        // joint line, each nearer than the wider one; keep leaves the camera; a focal range zooms.
        const auto head_distance = [&](const cinecam::placement& c) {  // to the Head joint (pose index 4)
            return std::hypot(c[0] - pose[24], c[1] - pose[25], c[2] - pose[26]);
        };
        const cinecam_intrinsics lens = scene.intrinsics();
        float last = 1e9f;
        for (std::uint32_t size = CINECAM_SHOT_LONG; size <= CINECAM_SHOT_CLOSE_UP; size++) {
            const cinecam::framed_shot shot = cinecam::frame_shot(lens, pose.data(), pose.size(), scene.camera(), size);
            const cinecam_framing measured = cinecam::measure_framing(lens, pose.data(), pose.size(), shot.camera);
            CHECK(shot.framing.size == size && measured.size == size && shot.focal_length_mm == lens.focal_length_mm);
            CHECK(measured.has_headroom == shot.framing.has_headroom && measured.headroom == shot.framing.headroom &&
                  measured.has_lead_room == shot.framing.has_lead_room && measured.lead_room == shot.framing.lead_room &&
                  measured.cut_at_joint == shot.framing.cut_at_joint);  // field by field: the padding is not written
            CHECK(shot.framing.cut_at_joint == -1 && shot.framing.has_headroom == 1);
            CHECK(head_distance(shot.camera) < last);
            last = head_distance(shot.camera);
            CHECK(cinecam::shot_size_from_name(cinecam::shot_size_name(size)) == size);
        }
        const cinecam::framed_shot kept = cinecam::frame_shot(lens, pose.data(), pose.size(), scene.camera(), CINECAM_SHOT_KEEP, 18.0f, 135.0f);
        CHECK(kept.camera == scene.camera() && kept.focal_length_mm == lens.focal_length_mm);
        CHECK(kept.framing.size == cinecam::measure_framing(lens, pose.data(), pose.size(), scene.camera()).size);
        const auto dollied = cinecam::frame_shot(lens, pose.data(), pose.size(), scene.camera(), CINECAM_SHOT_CLOSE_UP);
        const auto zoomed = cinecam::frame_shot(lens, pose.data(), pose.size(), scene.camera(), CINECAM_SHOT_CLOSE_UP, 18.0f, 135.0f);
        CHECK(zoomed.focal_length_mm > lens.focal_length_mm && zoomed.focal_length_mm <= 135.0f && zoomed.framing.size == CINECAM_SHOT_CLOSE_UP);
        CHECK(head_distance(zoomed.camera) > head_distance(dollied.camera));
        cinecam_intrinsics zoom_lens = lens;
        zoom_lens.focal_length_mm = zoomed.focal_length_mm;
        CHECK(cinecam::measure_framing(zoom_lens, pose.data(), pose.size(), zoomed.camera).size == CINECAM_SHOT_CLOSE_UP);
        try {
            cinecam::frame_shot(lens, pose.data(), pose.size(), scene.camera(), 9);
            CHECK(false);
        } catch (const cinecam::error& e) {
            CHECK(e.status() == CINECAM_STATUS_INVALID_ARGUMENT && std::strstr(e.what(), "size is 9") != nullptr);
        }
        try {
            cinecam::shot_size_from_name("extreme-close-up");
            CHECK(false);
        } catch (const cinecam::error& e) {
            CHECK(e.status() == CINECAM_STATUS_INVALID_ARGUMENT && std::strstr(e.what(), "unknown shot 'extreme-close-up'") != nullptr);
        }
        CHECK(cinecam::shot_size_from_name("medium-close") == CINECAM_SHOT_MEDIUM_CLOSE);
        CHECK(status_of([&] { cinecam::frame_shot(lens, pose.data(), pose.size(), scene.camera(), CINECAM_SHOT_CLOSE_UP, 135.0f, 18.0f); }) ==
              CINECAM_STATUS_INVALID_ARGUMENT);
        CHECK(status_of([&] { cinecam::measure_framing(lens, pose.data(), 125, scene.camera()); }) == CINECAM_STATUS_INVALID_LENGTH);
    }

    {   // adjust_shot: frame to a size, then onto a third, a few passes. Every size, with and without a focal
        // range, measures back as that size with the lens returned, never cut at a joint line, solved on a
        // third; keep is adjust (adjust_zoom with a range); a close-up from far away with a long enough range
        // only zooms, the camera where it was.
        const cinecam_intrinsics lens = scene.intrinsics();
        for (std::uint32_t size = CINECAM_SHOT_LONG; size <= CINECAM_SHOT_CLOSE_UP; size++) {
            for (const bool zoom : {false, true}) {
                cinecam_adjust_report r{};
                const auto s = zoom ? adjustor.adjust_shot(lens, scene.camera(), pose, size, 18.0f, 135.0f, &r)
                                    : adjustor.adjust_shot(lens, scene.camera(), pose.data(), pose.size(), size, &r);
                CHECK(zoom ? (s.focal_length_mm >= 18.0f && s.focal_length_mm <= 135.0f) : s.focal_length_mm == lens.focal_length_mm);
                cinecam_intrinsics shot_lens = lens;
                shot_lens.focal_length_mm = s.focal_length_mm;
                const cinecam_framing f = cinecam::measure_framing(shot_lens, pose.data(), pose.size(), s.camera);
                CHECK(f.size == size && f.cut_at_joint == -1);
                CHECK(r.solved == 1 && r.rotsft_after_px >= 0.0f && r.rotsft_after_px <= 1.0f);
                CHECK(cinecam::evaluate_composition(shot_lens, s.camera, pose.data(), pose.size()).rotsft_px <= 1.0f);
            }
        }
        cinecam_adjust_report kr{}, ar{};
        const auto kept = adjustor.adjust_shot(lens, scene.camera(), pose, CINECAM_SHOT_KEEP, &kr);
        const cinecam::placement adjusted = adjustor.adjust(lens, scene.camera(), pose, &ar);
        CHECK(kept.camera == adjusted && kept.focal_length_mm == lens.focal_length_mm);
        CHECK(kr.rotsft_before_px == ar.rotsft_before_px && kr.rotsft_after_px == ar.rotsft_after_px && kr.adjdis_m == ar.adjdis_m &&
              kr.visacc_pct == ar.visacc_pct && kr.aesthetic_loss == ar.aesthetic_loss && kr.method == ar.method &&
              kr.solved == ar.solved);  // field by field: the padding is not written
        const auto kept_zoom = adjustor.adjust_shot(lens, scene.camera(), pose, CINECAM_SHOT_KEEP, 18.0f, 135.0f);
        const auto zoom = adjustor.adjust_zoom(lens, scene.camera(), pose, 18.0f, 135.0f);
        CHECK(kept_zoom.camera == zoom.camera && kept_zoom.focal_length_mm == zoom.focal_length_mm);

        const auto head_distance = [&](const cinecam::placement& c) {  // to the Head joint (pose index 4)
            return std::hypot(c[0] - pose[24], c[1] - pose[25], c[2] - pose[26]);
        };
        const auto dollied = adjustor.adjust_shot(lens, scene.camera(), pose, CINECAM_SHOT_CLOSE_UP);
        CHECK(dollied.focal_length_mm == lens.focal_length_mm && head_distance(dollied.camera) < 0.5f * head_distance(scene.camera()));
        cinecam_adjust_report zr{};
        const auto far = adjustor.adjust_shot(lens, scene.camera(), pose, CINECAM_SHOT_CLOSE_UP, 18.0f, 300.0f, &zr);
        CHECK(far.focal_length_mm > lens.focal_length_mm && far.focal_length_mm <= 300.0f && zr.solved == 1 && zr.adjdis_m < 1e-4f);
        for (int k = 0; k < 3; k++) CHECK(std::fabs(far.camera[k] - scene.camera()[k]) < 1e-5f);
        cinecam_intrinsics far_lens = lens;
        far_lens.focal_length_mm = far.focal_length_mm;
        CHECK(cinecam::measure_framing(far_lens, pose.data(), pose.size(), far.camera).size == CINECAM_SHOT_CLOSE_UP);

        try {
            adjustor.adjust_shot(lens, scene.camera(), pose, 9);
            CHECK(false);
        } catch (const cinecam::error& e) {
            CHECK(e.status() == CINECAM_STATUS_INVALID_ARGUMENT && std::strstr(e.what(), "size is 9") != nullptr);
        }
        try {
            adjustor.adjust_shot(lens, scene.camera(), pose, CINECAM_SHOT_CLOSE_UP, 135.0f, 18.0f);
            CHECK(false);
        } catch (const cinecam::error& e) {
            CHECK(e.status() == CINECAM_STATUS_INVALID_ARGUMENT && std::strstr(e.what(), "min is larger than max") != nullptr);
        }
        cinecam_intrinsics wide = lens;
        wide.focal_length_mm = 10.0f;  // a close-up would need the camera nearer than the near clip + 0.15 m
        try {
            adjustor.adjust_shot(wide, scene.camera(), pose, CINECAM_SHOT_CLOSE_UP);
            CHECK(false);
        } catch (const cinecam::error& e) {
            CHECK(e.status() == CINECAM_STATUS_INVALID_ARGUMENT && std::strstr(e.what(), "give a focal range") != nullptr);
        }
        CHECK(status_of([&] { adjustor.adjust_shot(lens, scene.camera(), pose.data(), 125, CINECAM_SHOT_FULL); }) == CINECAM_STATUS_INVALID_LENGTH);
    }

    std::printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
