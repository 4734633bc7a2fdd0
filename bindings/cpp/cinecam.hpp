// cinecam.hpp: header-only C++17 RAII wrapper over include/cinecam.h.
//
// Errors are exceptions (cinecam::error, carrying the status and the library's message):
// every call either does its job or throws, and the native message is thread-local, so it is
// captured right after the failing call. Handles are move-only and free themselves.
// Buffers are passed as pointer + size (std::vector overloads are provided); sizes are in elements.
#ifndef CINECAM_HPP
#define CINECAM_HPP

// MSVC reports its language level in _MSVC_LANG (its __cplusplus stays 199711L without /Zc:__cplusplus).
#if (defined(_MSVC_LANG) ? _MSVC_LANG : __cplusplus) < 201703L
#error "cinecam.hpp needs C++17 (std::string_view): compile with -std=c++17 (MSVC: /std:c++17), or use the C header cinecam.h"
#endif

#include "cinecam.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cinecam {

using placement = std::array<float, CINECAM_PLACEMENT_FLOATS>;

/// A failed cinecam call.
class error : public std::runtime_error {
public:
    error(cinecam_status status, const std::string& message)
        : std::runtime_error(message), status_(status) {}
    cinecam_status status() const noexcept { return status_; }

private:
    cinecam_status status_;
};

namespace detail {
inline void check(cinecam_status status) {
    if (status != CINECAM_STATUS_OK) throw error(status, cinecam_last_error_message());
}
struct adjustor_deleter {
    void operator()(cinecam_exact_adjustor* p) const noexcept { cinecam_exact_adjustor_free(p); }
};
struct scene_deleter {
    void operator()(cinecam_scene* p) const noexcept { cinecam_scene_free(p); }
};
}  // namespace detail

inline std::string_view version() { return cinecam_version(); }

/// The ABI version of the loaded library (this header is CINECAM_ABI_VERSION).
inline std::uint32_t abi_version() noexcept { return cinecam_abi_version(); }

/// Throws error(CINECAM_STATUS_ABI_MISMATCH) unless the loaded library matches this header.
inline void check_abi() { detail::check(cinecam_check_abi(CINECAM_ABI_VERSION)); }

inline cinecam_intrinsics default_intrinsics() {
    cinecam_intrinsics i;
    detail::check(cinecam_intrinsics_default(&i));
    return i;
}

/// Vertical and horizontal field of view, degrees.
inline std::array<float, 2> field_of_view(const cinecam_intrinsics& intrinsics) {
    std::array<float, 2> fov{};
    detail::check(cinecam_intrinsics_fov(&intrinsics, &fov[0], &fov[1]));
    return fov;
}

inline cinecam_adjust_options default_adjust_options() {
    cinecam_adjust_options o;
    detail::check(cinecam_adjust_options_default(&o));
    return o;
}

/// Writes 42 floats (u, v per joint) to out_uv and 21 on-frame flags to out_visible.
inline void project_pose(const cinecam_intrinsics& intrinsics, const placement& camera, const float* pose,
                         std::size_t pose_len, float* out_uv, std::size_t out_uv_len, std::uint8_t* out_visible,
                         std::size_t out_visible_len) {
    detail::check(cinecam_project_pose(&intrinsics, camera.data(), camera.size(), pose, pose_len, out_uv, out_uv_len,
                                       out_visible, out_visible_len));
}

/// `options` may be null for the defaults.
inline cinecam_composition evaluate_composition(const cinecam_intrinsics& intrinsics, const placement& camera,
                                                const float* pose, std::size_t pose_len,
                                                const cinecam_adjust_options* options = nullptr) {
    cinecam_composition c;
    detail::check(cinecam_evaluate_composition(&intrinsics, camera.data(), camera.size(), pose, pose_len, options, &c));
    return c;
}

/// The exact rule-of-thirds adjuster; immutable, so one may be shared by many threads.
class exact_adjustor {
public:
    /// `options` may be null for the defaults.
    explicit exact_adjustor(const cinecam_adjust_options* options = nullptr) {
        cinecam_exact_adjustor* raw = nullptr;
        detail::check(cinecam_exact_adjustor_new(options, &raw));
        handle_.reset(raw);
    }

    /// Adjusts `camera` for one pose (126 floats); `report` may be null.
    placement adjust(const cinecam_intrinsics& intrinsics, const placement& camera, const float* pose,
                     std::size_t pose_len, cinecam_adjust_report* report = nullptr) const {
        placement out{};
        detail::check(cinecam_exact_adjust(handle_.get(), &intrinsics, camera.data(), camera.size(), pose, pose_len,
                                           out.data(), out.size(), report));
        return out;
    }

    placement adjust(const cinecam_intrinsics& intrinsics, const placement& camera, const std::vector<float>& pose,
                     cinecam_adjust_report* report = nullptr) const {
        return adjust(intrinsics, camera, pose.data(), pose.size(), report);
    }

    /// What `adjust_zoom` and `adjust_shot` return: the camera and the focal length (mm) to give it.
    struct zoomed {
        placement camera;
        float focal_length_mm;
    };

    /// As `adjust`, and when pan/tilt and roll cannot keep every joint's visibility the adjuster may
    /// zoom: the focal length in [`focal_min_mm`, `focal_max_mm`] (1 <= min <= max <= 2000) nearest
    /// `intrinsics.focal_length_mm`, tried before any dolly/truck/crane. `focal_length_mm` is the
    /// intrinsics' own unless it zoomed (then `report->method` is CINECAM_ADJUST_METHOD_ZOOM).
    /// `report` may be null. Example: `auto z = adjustor.adjust_zoom(intr, c0, pose, 18, 135);`
    zoomed adjust_zoom(const cinecam_intrinsics& intrinsics, const placement& camera, const float* pose,
                       std::size_t pose_len, float focal_min_mm, float focal_max_mm,
                       cinecam_adjust_report* report = nullptr) const {
        zoomed out{};
        detail::check(cinecam_exact_adjust_zoom(handle_.get(), &intrinsics, camera.data(), camera.size(), pose, pose_len,
                                                focal_min_mm, focal_max_mm, out.camera.data(), out.camera.size(),
                                                &out.focal_length_mm, report));
        return out;
    }

    zoomed adjust_zoom(const cinecam_intrinsics& intrinsics, const placement& camera, const std::vector<float>& pose,
                       float focal_min_mm, float focal_max_mm, cinecam_adjust_report* report = nullptr) const {
        return adjust_zoom(intrinsics, camera, pose.data(), pose.size(), focal_min_mm, focal_max_mm, report);
    }

    /// What `cinecam shoot` and `cinecam adjust --shot` do to a rough camera: `cinecam::frame_shot` to
    /// shot `size` (CINECAM_SHOT_*) by a dolly, then `adjust` onto a third, a few passes (the adjustment's
    /// pan moves the rows of a tilted camera, so each pass sizes again from the adjusted camera). The focal
    /// length is kept (`focal_length_mm` is the intrinsics' own); CINECAM_SHOT_KEEP is `adjust`. `report`
    /// (the last adjustment's) may be null. A size that is not CINECAM_SHOT_* or a shot no camera can make
    /// from here throws error(CINECAM_STATUS_INVALID_ARGUMENT) saying what to change.
    /// Example: `auto s = adjustor.adjust_shot(intr, c0, pose, CINECAM_SHOT_MEDIUM_CLOSE);`
    zoomed adjust_shot(const cinecam_intrinsics& intrinsics, const placement& camera, const float* pose,
                       std::size_t pose_len, std::uint32_t size, cinecam_adjust_report* report = nullptr) const {
        return adjust_shot_within(intrinsics, camera, pose, pose_len, size, nullptr, report);
    }

    zoomed adjust_shot(const cinecam_intrinsics& intrinsics, const placement& camera, const std::vector<float>& pose,
                       std::uint32_t size, cinecam_adjust_report* report = nullptr) const {
        return adjust_shot(intrinsics, camera, pose.data(), pose.size(), size, report);
    }

    /// As above, and both the sizing and the adjustment may zoom within [`focal_min_mm`, `focal_max_mm`]
    /// (1 <= min <= max <= 2000): the sizing zooms first and dollies for what the range cannot reach, the
    /// adjustment as `adjust_zoom`; CINECAM_SHOT_KEEP is `adjust_zoom`. Give the camera the returned
    /// focal_length_mm. Example: `auto s = adjustor.adjust_shot(intr, c0, pose, CINECAM_SHOT_CLOSE_UP, 18, 135);`
    zoomed adjust_shot(const cinecam_intrinsics& intrinsics, const placement& camera, const float* pose,
                       std::size_t pose_len, std::uint32_t size, float focal_min_mm, float focal_max_mm,
                       cinecam_adjust_report* report = nullptr) const {
        const float range[2] = {focal_min_mm, focal_max_mm};
        return adjust_shot_within(intrinsics, camera, pose, pose_len, size, range, report);
    }

    zoomed adjust_shot(const cinecam_intrinsics& intrinsics, const placement& camera, const std::vector<float>& pose,
                       std::uint32_t size, float focal_min_mm, float focal_max_mm,
                       cinecam_adjust_report* report = nullptr) const {
        return adjust_shot(intrinsics, camera, pose.data(), pose.size(), size, focal_min_mm, focal_max_mm, report);
    }

    const cinecam_exact_adjustor* get() const noexcept { return handle_.get(); }

private:
    // `focal_range_mm`: null (dolly only) or 2 floats [min, max].
    zoomed adjust_shot_within(const cinecam_intrinsics& intrinsics, const placement& camera, const float* pose,
                              std::size_t pose_len, std::uint32_t size, const float* focal_range_mm,
                              cinecam_adjust_report* report) const {
        zoomed out{};
        detail::check(cinecam_exact_adjust_shot(handle_.get(), &intrinsics, camera.data(), camera.size(), pose, pose_len,
                                                size, focal_range_mm, out.camera.data(), out.camera.size(),
                                                &out.focal_length_mm, report));
        return out;
    }

    std::unique_ptr<cinecam_exact_adjustor, detail::adjustor_deleter> handle_;
};

class adjustor;
class generator;

/// A parsed scene (docs/SCENE_FORMAT.md).
class scene {
public:
    /// Parses UTF-8 scene JSON; throws error(CINECAM_STATUS_PARSE_ERROR) naming the place.
    explicit scene(std::string_view json) {
        cinecam_scene* raw = nullptr;
        detail::check(cinecam_scene_from_json(json.data(), json.size(), &raw));
        handle_.reset(raw);
        detail::check(cinecam_scene_get_info(raw, &info_));
    }

    std::size_t frame_count() const noexcept { return info_.frame_count; }
    float fps() const noexcept { return info_.fps; }
    float emotion() const noexcept { return info_.emotion; }
    const cinecam_intrinsics& intrinsics() const noexcept { return info_.intrinsics; }
    placement camera() const {
        placement c;
        for (std::size_t i = 0; i < c.size(); i++) c[i] = info_.camera[i];
        return c;
    }

    /// The actor's motion, frame_count × 126 floats.
    std::vector<float> frames() const {
        std::vector<float> out(frame_count() * CINECAM_POSE_FLOATS);
        detail::check(cinecam_scene_get_frames(handle_.get(), out.data(), out.size()));
        return out;
    }

    /// Trajectory JSON for `cameras` (frame_count × 6 floats), with per-frame composition metrics.
    std::string trajectory_json(const float* cameras, std::size_t cameras_len) const {
        std::size_t needed = 0;
        cinecam_status s = cinecam_trajectory_to_json(handle_.get(), cameras, cameras_len, nullptr, 0, &needed);
        if (s != CINECAM_STATUS_BUFFER_TOO_SMALL) detail::check(s);
        std::string json(needed + 1, '\0');
        detail::check(cinecam_trajectory_to_json(handle_.get(), cameras, cameras_len, json.data(), json.size(), &needed));
        json.resize(needed);
        return json;
    }

    std::string trajectory_json(const std::vector<float>& cameras) const {
        return trajectory_json(cameras.data(), cameras.size());
    }

    /// A scene from BVH bytes (Unity, Mixamo, CMU, Daz, Bandai or LAFAN1 rigs), retargeted to the 21 joints,
    /// resampled to `fps`, the floor at y = 0, with a rough full-shot camera; a malformed file throws
    /// error(CINECAM_STATUS_PARSE_ERROR) naming the line.
    static scene from_bvh(const std::uint8_t* bytes, std::size_t len, float fps = 30.0f) {
        cinecam_scene* raw = nullptr;
        detail::check(cinecam_scene_from_bvh(bytes, len, fps, &raw));
        return scene(raw, adopt{});
    }
    /// from_bvh on BVH text.
    static scene from_bvh(std::string_view bvh, float fps = 30.0f) {
        return from_bvh(reinterpret_cast<const std::uint8_t*>(bvh.data()), bvh.size(), fps);
    }
    /// from_bvh on a .bvh file; an unreadable file throws error(CINECAM_STATUS_INVALID_ARGUMENT).
    static scene load_bvh(const std::string& path, float fps = 30.0f) {
        std::ifstream file(path, std::ios::binary);
        if (!file) throw error(CINECAM_STATUS_INVALID_ARGUMENT, "cannot read " + path);
        std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        return from_bvh(std::string_view(bytes), fps);
    }

    /// Shoots the whole screenplay with G (segments continue or cut to a placement adjusted by `psi`, or the
    /// exact adjuster when null; one shot when there are none); returns frame_count × 6 floats.
    std::vector<float> generate(const generator& g, const adjustor* psi = nullptr, std::uint64_t seed = 0) const;
    /// As generate() with the reference director in `style` (0 steady .. 5 crane) instead of G.
    std::vector<float> direct(const adjustor* psi = nullptr, std::uint32_t style = 0, std::uint64_t seed = 0) const;

    const cinecam_scene* get() const noexcept { return handle_.get(); }

private:
    struct adopt {};
    scene(cinecam_scene* raw, adopt) : handle_(raw) { detail::check(cinecam_scene_get_info(raw, &info_)); }
    std::unique_ptr<cinecam_scene, detail::scene_deleter> handle_;
    cinecam_scene_info info_{};
};

// --- networks (ψ, G, streams) ------------------------------------------------------------------
// adjustor (ψ) and generator (G) are immutable once loaded: share one across threads; the same
// inputs and seed give bit-identical cameras. A generator_stream belongs to one thread and keeps
// working after its generator is destroyed (the weights are shared). The trained defaults may be
// missing from a build: load_default() then throws error(CINECAM_STATUS_NOT_AVAILABLE).

namespace detail {
struct network_adjustor_deleter {
    void operator()(cinecam_adjustor* p) const noexcept { cinecam_adjustor_free(p); }
};
struct generator_deleter {
    void operator()(cinecam_generator* p) const noexcept { cinecam_generator_free(p); }
};
struct stream_deleter {
    void operator()(cinecam_stream* p) const noexcept { cinecam_stream_free(p); }
};
/// Reads a string with the size-query convention (call with no buffer, then fill).
template <class F>
std::string sized_string(F&& call) {
    std::size_t needed = 0;
    cinecam_status s = call(nullptr, 0, &needed);
    if (s != CINECAM_STATUS_BUFFER_TOO_SMALL) check(s);
    std::string text(needed + 1, '\0');
    check(call(text.data(), text.size(), &needed));
    text.resize(needed);
    return text;
}
}  // namespace detail

/// The aesthetic adjustor network ψ: C0* = ψ(M0, C0).
class adjustor {
public:
    /// The trained ψ compiled into the library; throws error(CINECAM_STATUS_NOT_AVAILABLE) if the build has none.
    static adjustor load_default() {
        cinecam_adjustor* raw = nullptr;
        detail::check(cinecam_adjustor_new_default(&raw));
        return adjustor(raw);
    }
    /// ψ from a weight file (safetensors); error(CINECAM_STATUS_PARSE_ERROR) names what is wrong with it.
    static adjustor from_file(const std::string& path) {
        cinecam_adjustor* raw = nullptr;
        detail::check(cinecam_adjustor_new_from_file(path.c_str(), &raw));
        return adjustor(raw);
    }
    static adjustor from_bytes(const std::uint8_t* bytes, std::size_t len) {
        cinecam_adjustor* raw = nullptr;
        detail::check(cinecam_adjustor_new_from_bytes(bytes, len, &raw));
        return adjustor(raw);
    }
    static adjustor from_bytes(const std::vector<std::uint8_t>& bytes) { return from_bytes(bytes.data(), bytes.size()); }

    /// The weight file's metadata (architecture, provenance, "trained") as JSON.
    std::string metadata_json() const {
        return detail::sized_string([&](char* b, std::size_t n, std::size_t* out) {
            return cinecam_adjustor_metadata_json(handle_.get(), b, n, out);
        });
    }

    /// ψ's adjustment of `camera` for one pose (126 floats); `report` may be null (its method is
    /// CINECAM_ADJUST_METHOD_NETWORK).
    placement adjust(const cinecam_intrinsics& intrinsics, const placement& camera, const float* pose,
                     std::size_t pose_len, cinecam_adjust_report* report = nullptr) const {
        placement out{};
        detail::check(cinecam_adjust(handle_.get(), &intrinsics, camera.data(), camera.size(), pose, pose_len,
                                     out.data(), out.size(), report));
        return out;
    }
    placement adjust(const cinecam_intrinsics& intrinsics, const placement& camera, const std::vector<float>& pose,
                     cinecam_adjust_report* report = nullptr) const {
        return adjust(intrinsics, camera, pose.data(), pose.size(), report);
    }

    /// ψ over N pairs: `cameras` N × 6, `poses` N × 126; returns N × 6 floats.
    std::vector<float> adjust_batch(const cinecam_intrinsics& intrinsics, const std::vector<float>& cameras,
                                    const std::vector<float>& poses) const {
        const std::size_t count = cameras.size() / CINECAM_PLACEMENT_FLOATS;
        std::vector<float> out(count * CINECAM_PLACEMENT_FLOATS);
        detail::check(cinecam_adjust_batch(handle_.get(), &intrinsics, count, cameras.data(), cameras.size(),
                                           poses.data(), poses.size(), out.data(), out.size()));
        return out;
    }

    const cinecam_adjustor* get() const noexcept { return handle_.get(); }

private:
    explicit adjustor(cinecam_adjustor* raw) : handle_(raw) {}
    std::unique_ptr<cinecam_adjustor, detail::network_adjustor_deleter> handle_;
};

class generator_stream;
class generator_live_stream;

/// The trajectory generator network G: C' = G(M, E, C0*).
class generator {
public:
    /// The trained G compiled into the library; throws error(CINECAM_STATUS_NOT_AVAILABLE) if the build has none.
    static generator load_default() {
        cinecam_generator* raw = nullptr;
        detail::check(cinecam_generator_new_default(&raw));
        return generator(raw);
    }
    /// G from a weight file (safetensors); error(CINECAM_STATUS_PARSE_ERROR) names what is wrong (e.g. a ψ file).
    static generator from_file(const std::string& path) {
        cinecam_generator* raw = nullptr;
        detail::check(cinecam_generator_new_from_file(path.c_str(), &raw));
        return generator(raw);
    }
    static generator from_bytes(const std::uint8_t* bytes, std::size_t len) {
        cinecam_generator* raw = nullptr;
        detail::check(cinecam_generator_new_from_bytes(bytes, len, &raw));
        return generator(raw);
    }
    static generator from_bytes(const std::vector<std::uint8_t>& bytes) { return from_bytes(bytes.data(), bytes.size()); }

    /// A new generator with these weights and the recurrent ones stored at `precision`
    /// (CINECAM_PRECISION_BF16: half the recurrent weights' bytes, within 5e-3 of f32; speed in docs/KERNELS.md); this one is unchanged.
    generator with_precision(std::uint32_t precision) const {
        cinecam_generator* raw = nullptr;
        detail::check(cinecam_generator_with_precision(handle_.get(), precision, &raw));
        return generator(raw);
    }

    std::string metadata_json() const {
        return detail::sized_string([&](char* b, std::size_t n, std::size_t* out) {
            return cinecam_generator_metadata_json(handle_.get(), b, n, out);
        });
    }

    /// A camera per frame of `motion` (T × 126 floats) under `emotion` (1 value or T values) from
    /// `camera`; returns T × 6 floats. With `adjust` the start camera is first moved onto a third by
    /// `psi` or, when it is null, by the exact adjuster.
    std::vector<float> generate(const cinecam_intrinsics& intrinsics, const float* motion, std::size_t motion_len,
                                const float* emotion, std::size_t emotion_len, const placement& camera,
                                std::uint64_t seed = 0, bool adjust = true, const adjustor* psi = nullptr) const {
        std::vector<float> out(motion_len / CINECAM_POSE_FLOATS * CINECAM_PLACEMENT_FLOATS);
        detail::check(cinecam_generate(handle_.get(), psi ? psi->get() : nullptr, &intrinsics, motion, motion_len,
                                       emotion, emotion_len, camera.data(), camera.size(), seed,
                                       adjust ? CINECAM_GENERATE_ADJUST : 0u, out.data(), out.size()));
        return out;
    }
    /// One emotion for the whole shot.
    std::vector<float> generate(const cinecam_intrinsics& intrinsics, const std::vector<float>& motion, float emotion,
                                const placement& camera, std::uint64_t seed = 0, bool adjust = true,
                                const adjustor* psi = nullptr) const {
        return generate(intrinsics, motion.data(), motion.size(), &emotion, 1, camera, seed, adjust, psi);
    }
    /// One emotion per frame (or a single value).
    std::vector<float> generate(const cinecam_intrinsics& intrinsics, const std::vector<float>& motion,
                                const std::vector<float>& emotion, const placement& camera, std::uint64_t seed = 0,
                                bool adjust = true, const adjustor* psi = nullptr) const {
        return generate(intrinsics, motion.data(), motion.size(), emotion.data(), emotion.size(), camera, seed, adjust, psi);
    }

    /// emotions.size() shots of `frames` frames: `motion` batch × frames × 126, `cameras` batch × 6;
    /// returns batch × frames × 6. Shot k equals generate() with seed + k. `threads` 0 or 1: this thread.
    std::vector<float> generate_batch(const cinecam_intrinsics& intrinsics, std::size_t frames,
                                      const std::vector<float>& motion, const std::vector<float>& emotions,
                                      const std::vector<float>& cameras, std::uint64_t seed = 0, bool adjust = true,
                                      const adjustor* psi = nullptr, std::uint32_t threads = 1) const {
        const std::size_t batch = emotions.size();
        std::vector<float> out(batch * frames * CINECAM_PLACEMENT_FLOATS);
        detail::check(cinecam_generate_batch(handle_.get(), psi ? psi->get() : nullptr, &intrinsics, batch, frames,
                                             motion.data(), motion.size(), emotions.data(), emotions.size(),
                                             cameras.data(), cameras.size(), seed, adjust ? CINECAM_GENERATE_ADJUST : 0u,
                                             threads, out.data(), out.size()));
        return out;
    }

    /// G live at any host frame rate from `camera` (already adjusted); see generator_live_stream.
    generator_live_stream live_stream(const placement& camera, float emotion, std::uint64_t seed = 0) const;

    /// A frame-by-frame stream from `start` (already adjusted); see generator_stream.
    generator_stream stream(const placement& start, float emotion, std::uint64_t seed = 0) const;

    const cinecam_generator* get() const noexcept { return handle_.get(); }

private:
    explicit generator(cinecam_generator* raw) : handle_(raw) {}
    std::unique_ptr<cinecam_generator, detail::generator_deleter> handle_;
};

/// G one frame at a time for a live game: push one pose per model frame (30 fps), get that frame's
/// camera, equal (within 1e-4) to generator::generate on the same frames, emotion and seed with
/// adjust off. Outlives its generator. One thread at a time.
class generator_stream {
public:
    generator_stream(const generator& g, const placement& start, float emotion, std::uint64_t seed = 0) {
        cinecam_stream* raw = nullptr;
        detail::check(cinecam_stream_new(g.get(), start.data(), start.size(), emotion, seed, &raw));
        handle_.reset(raw);
    }

    /// The camera for the next pose (126 floats).
    placement push(const float* pose, std::size_t pose_len) {
        placement out{};
        detail::check(cinecam_stream_push(handle_.get(), pose, pose_len, out.data(), out.size()));
        return out;
    }
    placement push(const std::vector<float>& pose) { return push(pose.data(), pose.size()); }

    /// Starts over: the next pose is frame 0 of a new shot.
    void reset() { detail::check(cinecam_stream_reset(handle_.get())); }

    cinecam_stream* get() const noexcept { return handle_.get(); }

private:
    std::unique_ptr<cinecam_stream, detail::stream_deleter> handle_;
};

inline generator_stream generator::stream(const placement& start, float emotion, std::uint64_t seed) const {
    return generator_stream(*this, start, emotion, seed);
}

inline std::vector<float> scene::generate(const generator& g, const adjustor* psi, std::uint64_t seed) const {
    std::vector<float> out(frame_count() * CINECAM_PLACEMENT_FLOATS);
    detail::check(cinecam_scene_generate(g.get(), psi ? psi->get() : nullptr, handle_.get(), seed, out.data(), out.size()));
    return out;
}

inline std::vector<float> scene::direct(const adjustor* psi, std::uint32_t style, std::uint64_t seed) const {
    std::vector<float> out(frame_count() * CINECAM_PLACEMENT_FLOATS);
    detail::check(cinecam_scene_direct(psi ? psi->get() : nullptr, handle_.get(), style, seed, out.data(), out.size()));
    return out;
}

/// The reference director on raw arrays: a camera per frame of `motion` (T × 126 floats) under `emotion`
/// (1 or T values) from `camera`, used as given, in `style` (0 steady .. 5 crane); returns T × 6 floats.
/// Deterministic for a seed.
inline std::vector<float> direct(const cinecam_intrinsics& intrinsics, const float* motion, std::size_t motion_len,
                                 const float* emotion, std::size_t emotion_len, const placement& camera,
                                 std::uint32_t style = 0, std::uint64_t seed = 0) {
    std::vector<float> out(motion_len / CINECAM_POSE_FLOATS * CINECAM_PLACEMENT_FLOATS);
    detail::check(cinecam_direct(&intrinsics, motion, motion_len, emotion, emotion_len, camera.data(), camera.size(), style, seed,
                                 out.data(), out.size()));
    return out;
}
/// One emotion for the whole shot.
inline std::vector<float> direct(const cinecam_intrinsics& intrinsics, const std::vector<float>& motion, float emotion,
                                 const placement& camera, std::uint32_t style = 0, std::uint64_t seed = 0) {
    return direct(intrinsics, motion.data(), motion.size(), &emotion, 1, camera, style, seed);
}

// --- keep-in-frame guard ----------------------------------------------------------------------

inline cinecam_keep_in_frame_options default_keep_in_frame_options() {
    cinecam_keep_in_frame_options o{};
    detail::check(cinecam_keep_in_frame_options_default(&o));
    return o;
}

/// What the guard did to one camera: pan (positive right) and tilt (positive up), degrees.
struct keep_in_frame_turn {
    placement camera;
    float pan_deg;
    float tilt_deg;
};

/// The keep-in-frame guard on one camera (e.g. each camera a live stream returns): the smallest
/// pan/tilt that keeps the head and body centre of `pose` (126 floats) in the safe area.
inline keep_in_frame_turn keep_in_frame(const cinecam_intrinsics& intrinsics, const float* pose, std::size_t pose_len,
                                        const placement& camera, const cinecam_keep_in_frame_options* options = nullptr) {
    keep_in_frame_turn t{};
    float pan_tilt[2] = {0.0f, 0.0f};
    detail::check(cinecam_keep_in_frame(&intrinsics, options, pose, pose_len, camera.data(), camera.size(), t.camera.data(),
                                        t.camera.size(), pan_tilt));
    t.pan_deg = pan_tilt[0];
    t.tilt_deg = pan_tilt[1];
    return t;
}

/// The guard on a whole trajectory in place: `cameras` (T × 6 floats) for the frames of `motion`
/// (T × 126 floats), from any source. Throws, leaving the cameras as they were, on refused input.
inline cinecam_keep_in_frame_report keep_in_frame(const cinecam_intrinsics& intrinsics, const std::vector<float>& motion,
                                                  std::vector<float>& cameras,
                                                  const cinecam_keep_in_frame_options* options = nullptr) {
    cinecam_keep_in_frame_report report{};
    detail::check(cinecam_keep_in_frame_trajectory(&intrinsics, options, motion.data(), motion.size(), cameras.data(),
                                                   cameras.size(), &report));
    return report;
}

// --- shot sizes -------------------------------------------------------------------------------
// Sizes are the C constants CINECAM_SHOT_KEEP (0) and CINECAM_SHOT_LONG (1) .. CINECAM_SHOT_CLOSE_UP (6).

/// The size's name as scenes and the CLI write it ("long" .. "close-up", "keep" for 0).
/// Throws error(CINECAM_STATUS_INVALID_ARGUMENT) for a value that is not a size.
inline std::string_view shot_size_name(std::uint32_t size) {
    static constexpr std::string_view names[] = {"keep", "long", "full", "medium-long", "medium", "medium-close", "close-up"};
    if (size >= std::size(names)) throw error(CINECAM_STATUS_INVALID_ARGUMENT, "size is " + std::to_string(size) + "; expected CINECAM_SHOT_KEEP (0) or a CINECAM_SHOT_* size from 1 (long) to 6 (close-up)");
    return names[size];
}

/// The CINECAM_SHOT_* size named `name` ("medium-close", "keep"). Throws
/// error(CINECAM_STATUS_INVALID_ARGUMENT) naming an unknown one.
inline std::uint32_t shot_size_from_name(std::string_view name) {
    for (std::uint32_t s = CINECAM_SHOT_KEEP; s <= CINECAM_SHOT_CLOSE_UP; s++) {
        if (shot_size_name(s) == name) return s;
    }
    throw error(CINECAM_STATUS_INVALID_ARGUMENT, "unknown shot '" + std::string(name) + "'; expected long, full, medium-long, medium, medium-close, close-up or keep");
}

/// A camera framed to a shot size: the camera, the focal length to give it (mm) and what it shows.
struct framed_shot {
    placement camera;
    float focal_length_mm;
    cinecam_framing framing;
};

namespace detail {
inline framed_shot frame_shot(const cinecam_intrinsics& intrinsics, const float* pose, std::size_t pose_len,
                              const placement& camera, std::uint32_t size, const float* focal_range_mm) {
    framed_shot f{};
    detail::check(cinecam_frame_shot(&intrinsics, pose, pose_len, camera.data(), camera.size(), size, focal_range_mm,
                                     f.camera.data(), f.camera.size(), &f.focal_length_mm, &f.framing));
    return f;
}
}  // namespace detail

/// Frames `camera` to shot `size` (CINECAM_SHOT_*) for `pose` (126 floats) by a dolly: moves it along its
/// line and tilts it so the frame's edges fall where the size puts them, never on a joint line; its pan
/// keeps the actor where `camera` had it horizontally (run an adjuster after it for the thirds). The focal
/// length is kept; CINECAM_SHOT_KEEP returns the camera as given. A shot no camera can make from here
/// throws error(CINECAM_STATUS_INVALID_ARGUMENT) saying what to change.
inline framed_shot frame_shot(const cinecam_intrinsics& intrinsics, const float* pose, std::size_t pose_len,
                              const placement& camera, std::uint32_t size) {
    return detail::frame_shot(intrinsics, pose, pose_len, camera, size, nullptr);
}

/// As above, zooming first within [focal_min_mm, focal_max_mm] (1 <= min <= max <= 2000) and dollying for
/// what the range cannot reach. Give the camera the returned focal_length_mm.
inline framed_shot frame_shot(const cinecam_intrinsics& intrinsics, const float* pose, std::size_t pose_len,
                              const placement& camera, std::uint32_t size, float focal_min_mm, float focal_max_mm) {
    const float range[2] = {focal_min_mm, focal_max_mm};
    return detail::frame_shot(intrinsics, pose, pose_len, camera, size, range);
}

/// What `camera` shows of `pose` (126 floats): the shot size, headroom, lead room and any joint-line cut.
inline cinecam_framing measure_framing(const cinecam_intrinsics& intrinsics, const float* pose, std::size_t pose_len,
                                       const placement& camera) {
    cinecam_framing f{};
    detail::check(cinecam_measure_framing(&intrinsics, pose, pose_len, camera.data(), camera.size(), &f));
    return f;
}
// --- end networks ---

// --- live loop (docs/LIVE.md) -----------------------------------------------------------------

namespace detail {
struct trajectory_deleter {
    void operator()(cinecam_trajectory* p) const noexcept { cinecam_trajectory_free(p); }
};
struct director_stream_deleter {
    void operator()(cinecam_director_stream* p) const noexcept { cinecam_director_stream_free(p); }
};
}  // namespace detail

/// One baked keyframe: time, camera and the six slopes per second (AnimationCurve tangents).
using baked_key = std::array<float, CINECAM_BAKED_KEY_FLOATS>;

/// A camera trajectory evaluated at any time: the same bits for the same time in any order.
/// Immutable, so one may be shared by many threads.
class trajectory {
public:
    /// `cameras` holds T × 6 floats, one camera every 1/fps seconds.
    trajectory(const float* cameras, std::size_t cameras_len, float fps) {
        cinecam_trajectory* raw = nullptr;
        detail::check(cinecam_trajectory_new(cameras, cameras_len, fps, &raw));
        handle_.reset(raw);
    }

    trajectory(const std::vector<float>& cameras, float fps) : trajectory(cameras.data(), cameras.size(), fps) {}

    /// Seconds from the first camera to the last.
    double duration() const {
        double d = 0;
        detail::check(cinecam_trajectory_duration(handle_.get(), &d));
        return d;
    }

    /// The camera at `time_s` seconds; held at the ends outside [0, duration].
    placement sample(double time_s) const {
        placement out{};
        detail::check(cinecam_trajectory_sample(handle_.get(), time_s, out.data(), out.size()));
        return out;
    }

    /// Keys sampled at `rate_hz`, keeping only those per-channel Hermite curves through the others
    /// cannot reproduce within the tolerances.
    std::vector<baked_key> bake(float rate_hz, float pos_tol_m = 0.001f, float angle_tol_deg = 0.05f) const {
        std::size_t count = 0;
        cinecam_status s = cinecam_trajectory_bake(handle_.get(), rate_hz, pos_tol_m, angle_tol_deg, nullptr, 0, &count);
        if (s != CINECAM_STATUS_BUFFER_TOO_SMALL) detail::check(s);
        std::vector<baked_key> keys(count);
        detail::check(cinecam_trajectory_bake(handle_.get(), rate_hz, pos_tol_m, angle_tol_deg, keys.empty() ? nullptr : keys[0].data(),
                                              keys.size() * CINECAM_BAKED_KEY_FLOATS, &count));
        return keys;
    }

    const cinecam_trajectory* get() const noexcept { return handle_.get(); }

private:
    std::unique_ptr<cinecam_trajectory, detail::trajectory_deleter> handle_;
};

/// The reference director in a game loop at any frame rate. Feed it from one thread.
class director_stream {
public:
    /// `style`: 0 steady, 1 handheld, 2 push-in, 3 lateral-track, 4 orbit-drift, 5 crane;
    /// `duration_s`: the shot's expected length for the push-in/orbit/crane ease (0 for 5 s).
    director_stream(const cinecam_intrinsics& intrinsics, const placement& camera, float emotion, std::uint32_t style = 0,
                    std::uint64_t seed = 0, float duration_s = 0.0f) {
        cinecam_director_stream* raw = nullptr;
        detail::check(cinecam_director_stream_new(&intrinsics, camera.data(), camera.size(), emotion, style, seed, duration_s, &raw));
        handle_.reset(raw);
    }

    /// The camera for this host frame: the pose (126 floats) and the seconds since the previous push.
    placement push(const float* pose, std::size_t pose_len, float dt_s) {
        placement out{};
        detail::check(cinecam_director_stream_push(handle_.get(), pose, pose_len, dt_s, out.data(), out.size()));
        return out;
    }

    placement push(const std::vector<float>& pose, float dt_s) { return push(pose.data(), pose.size(), dt_s); }

    /// A cut: the next push starts a new shot from `camera`, or (null) from the creation camera.
    void reset(const placement* camera = nullptr) {
        detail::check(cinecam_director_stream_reset(handle_.get(), camera ? camera->data() : nullptr, camera ? camera->size() : 0));
    }

    /// Seconds between a push and the director's time of the camera it returns (1/30 s).
    double latency() const {
        double l = 0;
        detail::check(cinecam_director_stream_latency(handle_.get(), &l));
        return l;
    }

    const cinecam_director_stream* get() const noexcept { return handle_.get(); }

private:
    std::unique_ptr<cinecam_director_stream, detail::director_stream_deleter> handle_;
};

namespace detail {
struct generator_live_stream_deleter {
    void operator()(cinecam_generator_live_stream* p) const noexcept { cinecam_generator_live_stream_free(p); }
};
}  // namespace detail

/// G in a game loop at any frame rate, as director_stream is the director. Outlives its generator
/// (the weights are shared). Feed it from one thread.
class generator_live_stream {
public:
    /// `camera`: the start camera (adjust it onto a third first for the best framing).
    generator_live_stream(const generator& g, const placement& camera, float emotion, std::uint64_t seed = 0) {
        cinecam_generator_live_stream* raw = nullptr;
        detail::check(cinecam_generator_live_stream_new(g.get(), camera.data(), camera.size(), emotion, seed, &raw));
        handle_.reset(raw);
    }

    /// The camera for this host frame: the pose (126 floats) and the seconds since the previous push.
    placement push(const float* pose, std::size_t pose_len, float dt_s) {
        placement out{};
        detail::check(cinecam_generator_live_stream_push(handle_.get(), pose, pose_len, dt_s, out.data(), out.size()));
        return out;
    }

    placement push(const std::vector<float>& pose, float dt_s) { return push(pose.data(), pose.size(), dt_s); }

    /// A cut: the next push starts a new shot from `camera`, or (null) from the creation camera.
    void reset(const placement* camera = nullptr) {
        detail::check(cinecam_generator_live_stream_reset(handle_.get(), camera ? camera->data() : nullptr, camera ? camera->size() : 0));
    }

    /// Seconds between a push and G's time of the camera it returns (1/30 s).
    double latency() const {
        double l = 0;
        detail::check(cinecam_generator_live_stream_latency(handle_.get(), &l));
        return l;
    }

    const cinecam_generator_live_stream* get() const noexcept { return handle_.get(); }

private:
    std::unique_ptr<cinecam_generator_live_stream, detail::generator_live_stream_deleter> handle_;
};

inline generator_live_stream generator::live_stream(const placement& camera, float emotion, std::uint64_t seed) const {
    return generator_live_stream(*this, camera, emotion, seed);
}
// --- end live loop ---

}  // namespace cinecam

#endif  // CINECAM_HPP
