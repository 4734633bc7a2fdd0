// Tests of cinecam.hpp's networks (adjustor ψ, generator G, generator_stream) against the real
// library on untrained weight files. Usage: test_networks SCENE.json G.safetensors PSI.safetensors
#include "cinecam.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>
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

/// The status and message of what `f` throws (CINECAM_STATUS_OK if nothing).
template <class F>
static std::pair<cinecam_status, std::string> failure_of(F&& f) {
    try {
        f();
    } catch (const cinecam::error& e) {
        return {e.status(), e.what()};
    }
    return {CINECAM_STATUS_OK, ""};
}

static bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

static bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

int main(int argc, char** argv) {
    if (argc != 4) return 2;
    std::stringstream text;
    text << std::ifstream(argv[1], std::ios::binary).rdbuf();
    const std::string g_path = argv[2], psi_path = argv[3];
    const cinecam::scene scene(text.str());
    const cinecam_intrinsics intr = scene.intrinsics();
    const std::vector<float> frames = scene.frames();
    const std::size_t T = scene.frame_count();
    const std::vector<float> pose0(frames.begin(), frames.begin() + CINECAM_POSE_FLOATS);

    // Defaults: not available in a build without trained weights (or a working model if embedded).
    auto dflt = failure_of([] { cinecam::generator::load_default(); });
    CHECK(dflt.first == CINECAM_STATUS_OK || (dflt.first == CINECAM_STATUS_NOT_AVAILABLE && contains(dflt.second, "no trained")));
    dflt = failure_of([] { cinecam::adjustor::load_default(); });
    CHECK(dflt.first == CINECAM_STATUS_OK || (dflt.first == CINECAM_STATUS_NOT_AVAILABLE && contains(dflt.second, "no trained")));

    // Loading from a path and from bytes; metadata.
    const cinecam::generator g = cinecam::generator::from_file(g_path);
    const cinecam::adjustor psi = cinecam::adjustor::from_file(psi_path);
    std::ifstream gin(g_path, std::ios::binary);
    const std::vector<std::uint8_t> g_bytes((std::istreambuf_iterator<char>(gin)), std::istreambuf_iterator<char>());
    const cinecam::generator g2 = cinecam::generator::from_bytes(g_bytes);
    CHECK(contains(g.metadata_json(), "\"model\":\"g\"") && contains(g.metadata_json(), "\"trained\":false"));
    CHECK(contains(psi.metadata_json(), "\"model\":\"psi\""));

    // Generate: shape, determinism, seeds, emotions, the adjust flag.
    const std::vector<float> a = g.generate(intr, frames, 1.5f, scene.camera(), 42);
    CHECK(a.size() == T * 6 && std::all_of(a.begin(), a.end(), [](float v) { return std::isfinite(v); }));
    CHECK(same_bits(a, g.generate(intr, frames, 1.5f, scene.camera(), 42)));
    CHECK(same_bits(a, g2.generate(intr, frames, 1.5f, scene.camera(), 42)));
    CHECK(!same_bits(a, g.generate(intr, frames, 1.5f, scene.camera(), 43)));
    const std::vector<float> per_frame(T, 1.5f);
    const std::vector<float> b = g.generate(intr, frames, per_frame, scene.camera(), 42);
    float worst = 0;
    for (std::size_t k = 0; k < a.size(); k++) worst = std::max(worst, std::fabs(a[k] - b[k]));
    CHECK(worst <= 1e-5f);
    const cinecam::placement exact_start = cinecam::exact_adjustor().adjust(intr, scene.camera(), pose0);
    CHECK(same_bits(a, g.generate(intr, frames, 1.5f, exact_start, 42, false)));
    const cinecam::placement psi_start = psi.adjust(intr, scene.camera(), pose0);
    CHECK(same_bits(g.generate(intr, frames, 1.5f, scene.camera(), 42, true, &psi),
                    g.generate(intr, frames, 1.5f, psi_start, 42, false)));
    cinecam_adjust_report report;
    psi.adjust(intr, scene.camera(), pose0, &report);
    CHECK(report.method == CINECAM_ADJUST_METHOD_NETWORK);
    const std::vector<float> two_cams = [&] {
        const cinecam::placement c0 = scene.camera();
        std::vector<float> c(c0.begin(), c0.end());
        c.insert(c.end(), c0.begin(), c0.end());
        return c;
    }();
    const std::vector<float> psi_batch = psi.adjust_batch(intr, two_cams, std::vector<float>(frames.begin(), frames.begin() + 2 * CINECAM_POSE_FLOATS));
    CHECK(psi_batch.size() == 12 && std::equal(psi_start.begin(), psi_start.end(), psi_batch.begin()));

    // Batch over threads = shot by shot with seed + k.
    std::vector<float> motion(frames);
    motion.insert(motion.end(), frames.begin(), frames.end());
    const std::vector<float> emotions{0.7f, 2.0f};
    const std::vector<float> batch = g.generate_batch(intr, T, motion, emotions, two_cams, 7, true, nullptr, 2);
    CHECK(batch.size() == 2 * T * 6);
    CHECK(same_bits(std::vector<float>(batch.begin(), batch.begin() + T * 6), g.generate(intr, frames, 0.7f, scene.camera(), 7)));
    CHECK(same_bits(std::vector<float>(batch.begin() + T * 6, batch.end()), g.generate(intr, frames, 2.0f, scene.camera(), 8)));

    // Streaming = generate within 1e-4, and the stream outlives its generator.
    std::vector<float> expected;
    cinecam::generator_stream stream = [&] {
        cinecam::generator local = cinecam::generator::from_file(g_path);
        expected = local.generate(intr, frames, 1.2f, exact_start, 9, false);
        return local.stream(exact_start, 1.2f, 9);
    }();  // `local` is destroyed here
    worst = 0;
    cinecam::placement first{};
    for (std::size_t t = 0; t < T; t++) {
        const cinecam::placement c = stream.push(frames.data() + t * CINECAM_POSE_FLOATS, CINECAM_POSE_FLOATS);
        if (t == 0) first = c;
        for (int q = 0; q < 6; q++) worst = std::max(worst, std::fabs(c[q] - expected[t * 6 + q]));
    }
    CHECK(worst <= 1e-4f);
    stream.reset();
    CHECK(stream.push(pose0) == first);
    cinecam::generator_stream moved(std::move(stream));
    CHECK(stream.get() == nullptr && moved.get() != nullptr);

    // Errors carry the native status and message.
    auto f = failure_of([&] { g.generate(intr, frames, 0.0f, scene.camera()); });
    CHECK(f.first == CINECAM_STATUS_INVALID_ARGUMENT && contains(f.second, "emotion[0]"));
    f = failure_of([&] { g.generate(intr, frames, std::vector<float>{1.0f, 1.0f}, scene.camera()); });
    CHECK(f.first == CINECAM_STATUS_INVALID_LENGTH && contains(f.second, "emotion"));
    f = failure_of([&] { g.generate(intr, frames.data(), 125, &emotions[0], 1, scene.camera()); });
    CHECK(f.first == CINECAM_STATUS_INVALID_LENGTH && contains(f.second, "motion"));
    f = failure_of([&] { g.generate_batch(intr, T, motion, emotions, std::vector<float>(6)); });
    CHECK(f.first == CINECAM_STATUS_INVALID_LENGTH && contains(f.second, "cameras"));
    f = failure_of([&] { moved.push(frames.data(), 125); });
    CHECK(f.first == CINECAM_STATUS_INVALID_LENGTH);
    f = failure_of([&] { cinecam::generator::from_file(psi_path); });
    CHECK(f.first == CINECAM_STATUS_PARSE_ERROR && contains(f.second, "expected \"g\""));
    f = failure_of([&] { cinecam::adjustor::from_file(g_path); });
    CHECK(f.first == CINECAM_STATUS_PARSE_ERROR);
    f = failure_of([] { cinecam::generator::from_file("/no/such/file"); });
    CHECK(f.first == CINECAM_STATUS_INVALID_ARGUMENT && contains(f.second, "/no/such/file"));
    f = failure_of([] { cinecam::generator::from_bytes(std::vector<std::uint8_t>{1, 2}); });
    CHECK(f.first == CINECAM_STATUS_PARSE_ERROR);
    f = failure_of([&] { g.stream(exact_start, -1.0f); });
    CHECK(f.first == CINECAM_STATUS_INVALID_ARGUMENT);

    // Whole shots: BVH import (bindings/testdata/walk.bvh, and a real take where ../shared/mocap has one),
    // the director on arrays, and scenes shot whole by G and by the director.
    {
        const char* repo_env = std::getenv("CINECAM_REPO");
        const std::string repo = repo_env ? repo_env : ".";
        const cinecam::scene walk = cinecam::scene::load_bvh(repo + "/bindings/testdata/walk.bvh");
        CHECK(walk.frame_count() == 40 && walk.fps() == 30.0f);
        std::stringstream bvh_text;
        bvh_text << std::ifstream(repo + "/bindings/testdata/walk.bvh", std::ios::binary).rdbuf();
        const std::string bvh = bvh_text.str();
        CHECK(cinecam::scene::from_bvh(bvh).frames() == walk.frames());
        const std::size_t at60 = cinecam::scene::from_bvh(reinterpret_cast<const std::uint8_t*>(bvh.data()), bvh.size(), 60.0f).frame_count();
        CHECK(at60 >= 77 && at60 <= 79);
        auto bad = failure_of([] { cinecam::scene::from_bvh(std::string_view("HIERARCHY\nROOT")); });
        CHECK(bad.first == CINECAM_STATUS_PARSE_ERROR && contains(bad.second, "line"));
        bad = failure_of([] { cinecam::scene::load_bvh("/no/such/file.bvh"); });
        CHECK(bad.first == CINECAM_STATUS_INVALID_ARGUMENT && contains(bad.second, "/no/such/file.bvh"));

        const std::vector<float> wf = walk.frames();
        const auto d1 = cinecam::direct(walk.intrinsics(), wf, 1.4f, walk.camera(), 1, 7);
        const auto d2 = cinecam::direct(walk.intrinsics(), wf, 1.4f, walk.camera(), 1, 7);
        const auto d3 = cinecam::direct(walk.intrinsics(), wf, 1.4f, walk.camera(), 1, 8);
        CHECK(d1.size() == 40 * 6 && same_bits(d1, d2) && !same_bits(d1, d3));
        const std::vector<float> per_frame(40, 1.4f);
        CHECK(same_bits(d1, cinecam::direct(walk.intrinsics(), wf.data(), wf.size(), per_frame.data(), per_frame.size(), walk.camera(), 1, 7)));
        bad = failure_of([&] { cinecam::direct(walk.intrinsics(), wf, 1.0f, walk.camera(), 9); });
        CHECK(bad.first == CINECAM_STATUS_INVALID_ARGUMENT && contains(bad.second, "style is 9"));

        for (const cinecam::scene* s : {&scene, &walk}) {
            const auto by_g = s->generate(g, &psi, 3);
            CHECK(by_g.size() == s->frame_count() * 6 && same_bits(by_g, s->generate(g, &psi, 3)));
            CHECK(s->generate(g).size() == s->frame_count() * 6);
            const auto by_director = s->direct(nullptr, 0, 3);
            CHECK(by_director.size() == s->frame_count() * 6 && same_bits(by_director, s->direct(nullptr, 0, 3)));
            CHECK(s->direct(&psi, 5, 1).size() == s->frame_count() * 6);
            CHECK(std::all_of(by_g.begin(), by_g.end(), [](float v) { return std::isfinite(v); }));
        }
        bad = failure_of([&] { scene.direct(nullptr, 6); });
        CHECK(bad.first == CINECAM_STATUS_INVALID_ARGUMENT);

        std::ifstream real(repo + "/../shared/mocap/cmu/07/07_01.bvh");
        if (real) {
            const cinecam::scene take = cinecam::scene::load_bvh(repo + "/../shared/mocap/cmu/07/07_01.bvh");
            CHECK(take.frame_count() > 30 && take.direct(nullptr, 1, 1).size() == take.frame_count() * 6);
        } else {
            std::printf("skipping the real BVH: ../shared/mocap not present\n");
        }
    }

    // G live: at 60 fps (every other push at the model times) within 1 cm / 0.1° of the 30 fps stream.
    {
        cinecam::generator_live_stream at30 = g.live_stream(scene.camera(), 1.2f, 4);
        cinecam::generator_live_stream at60(g, scene.camera(), 1.2f, 4);
        CHECK(std::fabs(at30.latency() - 1.0 / 30.0) < 1e-15);
        float worst_pos = 0, worst_angle = 0;
        for (std::size_t t = 0; t < std::min<std::size_t>(T, 90); t++) {
            const float* p = frames.data() + t * CINECAM_POSE_FLOATS;
            const auto a = at30.push(p, CINECAM_POSE_FLOATS, 1.0f / 30.0f);
            if (t > 0) at60.push(p - CINECAM_POSE_FLOATS, CINECAM_POSE_FLOATS, 1.0f / 60.0f);
            const auto b = at60.push(p, CINECAM_POSE_FLOATS, 1.0f / 60.0f);
            for (int k = 0; k < 3; k++) worst_pos = std::max(worst_pos, std::fabs(a[k] - b[k]));
            for (int k = 3; k < 6; k++) worst_angle = std::max(worst_angle, std::fabs(a[k] - b[k]));
        }
        CHECK(worst_pos < 0.01f && worst_angle < 0.1f);
        auto bad = failure_of([&] { at60.push(frames.data(), CINECAM_POSE_FLOATS, NAN); });
        CHECK(bad.first == CINECAM_STATUS_NON_FINITE);
        bad = failure_of([&] { at60.push(frames.data(), CINECAM_POSE_FLOATS, -1.0f); });
        CHECK(bad.first == CINECAM_STATUS_INVALID_ARGUMENT);
        at30.reset();
        std::vector<cinecam::placement> replay;
        for (int t = 0; t < 20; t++) replay.push_back(at30.push(frames.data() + t * CINECAM_POSE_FLOATS, CINECAM_POSE_FLOATS, 1.0f / 30.0f));
        at30.reset();
        bool same = true;
        for (int t = 0; t < 20; t++) same = same && at30.push(frames.data() + t * CINECAM_POSE_FLOATS, CINECAM_POSE_FLOATS, 1.0f / 30.0f) == replay[t];
        CHECK(same);
        const cinecam::placement cam = scene.camera();
        at30.reset(&cam);
        bad = failure_of([&] { cinecam::generator_live_stream(g, scene.camera(), -1.0f); });
        CHECK(bad.first == CINECAM_STATUS_INVALID_ARGUMENT);
    }

    // Threads share one generator (and ψ) bit for bit, each with its own error messages.
    std::vector<std::vector<float>> shots;
    for (int s = 0; s < 4; s++) shots.push_back(g.generate(intr, frames, 0.5f + 0.8f * s, scene.camera(), s, true, s % 2 ? nullptr : &psi));
    std::atomic<int> mismatches{0}, wrong_messages{0};
    std::vector<std::thread> threads;
    for (int k = 0; k < 6; k++)
        threads.emplace_back([&, k] {
            for (int round = 0; round < 3; round++)
                for (int s0 = 0; s0 < 4; s0++) {
                    const int s = (s0 + k) % 4;
                    if (!same_bits(shots[s], g.generate(intr, frames, 0.5f + 0.8f * s, scene.camera(), s, true, s % 2 ? nullptr : &psi)))
                        mismatches++;
                    const auto e = failure_of([&] { g.generate(intr, frames, std::vector<float>(k + 2, 1.0f), scene.camera()); });
                    if (!contains(e.second, ("got " + std::to_string(k + 2)).c_str())) wrong_messages++;
                }
        });
    for (auto& t : threads) t.join();
    CHECK(mismatches == 0);
    CHECK(wrong_messages == 0);

    std::printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
