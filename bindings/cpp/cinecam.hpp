// cinecam.hpp: header-only C++17 RAII wrapper over include/cinecam.h.
//
// Errors are exceptions (cinecam::error, carrying the status and the library's message):
// every call either does its job or throws, and the native message is thread-local, so it is
// captured right after the failing call. Handles are move-only and free themselves.
// Buffers are passed as pointer + size (std::vector overloads are provided); sizes are in elements.
#ifndef CINECAM_HPP
#define CINECAM_HPP

#include "cinecam.h"

#include <array>
#include <cstddef>
#include <cstdint>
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

    const cinecam_exact_adjustor* get() const noexcept { return handle_.get(); }

private:
    std::unique_ptr<cinecam_exact_adjustor, detail::adjustor_deleter> handle_;
};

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

    const cinecam_scene* get() const noexcept { return handle_.get(); }

private:
    std::unique_ptr<cinecam_scene, detail::scene_deleter> handle_;
    cinecam_scene_info info_{};
};

}  // namespace cinecam

#endif  // CINECAM_HPP
