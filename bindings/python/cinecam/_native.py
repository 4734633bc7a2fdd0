"""Raw ctypes layer: a verbatim mirror of include/cinecam.h, checked by tests/test_drift.py.

Rules (keep them when adding a function): ``const char *`` -> c_char_p, ``char *`` ->
POINTER(c_char), other pointers -> POINTER(type); opaque handles are empty Structures;
``enum cinecam_status`` results go through ``errcheck`` so a failure raises CinecamError on the
calling thread right after the call (the native message is thread-local).
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
from ctypes import POINTER, Structure, c_char, c_char_p, c_float, c_int, c_size_t, c_uint8, c_uint32
from ctypes import c_uint64  # networks (ψ, G, streams)
from ctypes import c_double  # live loop (times in seconds)
from ctypes import c_int32  # shot sizes (cinecam_framing.cut_at_joint)
from pathlib import Path
from typing import Any, Callable, Dict, List, Tuple

CINECAM_VERSION_MAJOR = 0
CINECAM_VERSION_MINOR = 1
CINECAM_VERSION_PATCH = 0
CINECAM_ABI_VERSION = 1
CINECAM_JOINT_COUNT = 21
CINECAM_POSE_FLOATS = 126
CINECAM_PLACEMENT_FLOATS = 6
#: cinecam_adjust_report.method when cinecam_exact_adjust_zoom changed the focal length.
CINECAM_ADJUST_METHOD_ZOOM = 6

#: enum cinecam_status, name -> value.
cinecam_status: Dict[str, int] = {
    "CINECAM_STATUS_OK": 0,
    "CINECAM_STATUS_NULL_POINTER": 1,
    "CINECAM_STATUS_INVALID_LENGTH": 2,
    "CINECAM_STATUS_INVALID_ARGUMENT": 3,
    "CINECAM_STATUS_NON_FINITE": 4,
    "CINECAM_STATUS_PARSE_ERROR": 5,
    "CINECAM_STATUS_NO_JOINT_ON_FRAME": 6,
    "CINECAM_STATUS_BUFFER_TOO_SMALL": 7,
    "CINECAM_STATUS_ABI_MISMATCH": 8,
    "CINECAM_STATUS_NOT_AVAILABLE": 9,
    "CINECAM_STATUS_INTERNAL_ERROR": 10,
}
ENUMS: Dict[str, Dict[str, int]] = {"cinecam_status": cinecam_status}


class cinecam_exact_adjustor(Structure):
    """Opaque."""


class cinecam_scene(Structure):
    """Opaque."""


class cinecam_intrinsics(Structure):
    _fields_ = [
        ("focal_length_mm", c_float),
        ("sensor_width_mm", c_float),
        ("sensor_height_mm", c_float),
        ("width_px", c_uint32),
        ("height_px", c_uint32),
        ("gate_fit", c_uint32),
        ("near_clip_m", c_float),
    ]


class cinecam_adjust_options(Structure):
    _fields_ = [
        ("body_sigma_m", c_float),
        ("lie_threshold_m", c_float),
        ("max_translation_m", c_float),
        ("tolerance_px", c_float),
        ("clearance_m", c_float),
    ]


class cinecam_composition(Structure):
    _fields_ = [
        ("body_centre_px", c_float * 2),
        ("candidates_px", c_float * 4),
        ("rotsft_px", c_float),
        ("relative_angle_deg", c_float),
        ("head_pelvis_height_m", c_float),
        ("visible_count", c_uint32),
        ("visible", c_uint8 * 21),
        ("has_body_centre", c_uint8),
        ("standing", c_uint8),
        ("shot_side", c_uint8),
    ]


class cinecam_adjust_report(Structure):
    _fields_ = [
        ("rotsft_before_px", c_float),
        ("rotsft_after_px", c_float),
        ("adjdis_m", c_float),
        ("visacc_pct", c_float),
        ("aesthetic_loss", c_float),
        ("method", c_uint32),
        ("solved", c_uint8),
    ]


class cinecam_scene_info(Structure):
    _fields_ = [
        ("frame_count", c_size_t),
        ("fps", c_float),
        ("emotion", c_float),
        ("camera", c_float * 6),
        ("intrinsics", cinecam_intrinsics),
    ]


OPAQUE: Tuple[type, ...] = (cinecam_exact_adjustor, cinecam_scene)
STRUCTS = (cinecam_intrinsics, cinecam_adjust_options, cinecam_composition, cinecam_adjust_report, cinecam_scene_info)

_f32p = POINTER(c_float)
_STATUS = c_int  # C enums are int-sized; marks functions whose result errcheck inspects

#: name -> (restype, argtypes), in header order.
FUNCTIONS: Dict[str, Tuple[Any, List[Any]]] = {
    "cinecam_version": (c_char_p, []),
    "cinecam_abi_version": (c_uint32, []),
    "cinecam_check_abi": (_STATUS, [c_uint32]),
    "cinecam_last_error_message": (c_char_p, []),
    "cinecam_intrinsics_default": (_STATUS, [POINTER(cinecam_intrinsics)]),
    "cinecam_intrinsics_fov": (_STATUS, [POINTER(cinecam_intrinsics), _f32p, _f32p]),
    "cinecam_adjust_options_default": (_STATUS, [POINTER(cinecam_adjust_options)]),
    "cinecam_project_pose": (
        _STATUS,
        [POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, _f32p, c_size_t, POINTER(c_uint8), c_size_t],
    ),
    "cinecam_evaluate_composition": (
        _STATUS,
        [POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, POINTER(cinecam_adjust_options),
         POINTER(cinecam_composition)],
    ),
    "cinecam_exact_adjustor_new": (_STATUS, [POINTER(cinecam_adjust_options), POINTER(POINTER(cinecam_exact_adjustor))]),
    "cinecam_exact_adjustor_free": (None, [POINTER(cinecam_exact_adjustor)]),
    "cinecam_exact_adjust": (
        _STATUS,
        [POINTER(cinecam_exact_adjustor), POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, _f32p,
         c_size_t, POINTER(cinecam_adjust_report)],
    ),
    "cinecam_exact_adjust_zoom": (
        _STATUS,
        [POINTER(cinecam_exact_adjustor), POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, c_float,
         c_float, _f32p, c_size_t, _f32p, POINTER(cinecam_adjust_report)],
    ),
    "cinecam_scene_from_json": (_STATUS, [c_char_p, c_size_t, POINTER(POINTER(cinecam_scene))]),
    "cinecam_scene_free": (None, [POINTER(cinecam_scene)]),
    "cinecam_scene_get_info": (_STATUS, [POINTER(cinecam_scene), POINTER(cinecam_scene_info)]),
    "cinecam_scene_get_frames": (_STATUS, [POINTER(cinecam_scene), _f32p, c_size_t]),
    "cinecam_trajectory_to_json": (
        _STATUS,
        [POINTER(cinecam_scene), _f32p, c_size_t, POINTER(c_char), c_size_t, POINTER(c_size_t)],
    ),
}


# --- networks (ψ, G, streams) ------------------------------------------------------------------
CINECAM_PRECISION_F32 = 0
CINECAM_PRECISION_BF16 = 1
CINECAM_GENERATE_ADJUST = 1
CINECAM_ADJUST_METHOD_NETWORK = 5


class cinecam_adjustor(Structure):
    """Opaque: the network ψ."""


class cinecam_generator(Structure):
    """Opaque: the network G."""


class cinecam_stream(Structure):
    """Opaque: G frame by frame."""


OPAQUE = OPAQUE + (cinecam_adjustor, cinecam_generator, cinecam_stream)

FUNCTIONS.update({
    "cinecam_adjustor_new_default": (_STATUS, [POINTER(POINTER(cinecam_adjustor))]),
    "cinecam_adjustor_new_from_bytes": (_STATUS, [POINTER(c_uint8), c_size_t, POINTER(POINTER(cinecam_adjustor))]),
    "cinecam_adjustor_new_from_file": (_STATUS, [c_char_p, POINTER(POINTER(cinecam_adjustor))]),
    "cinecam_adjustor_free": (None, [POINTER(cinecam_adjustor)]),
    "cinecam_adjustor_metadata_json": (_STATUS, [POINTER(cinecam_adjustor), POINTER(c_char), c_size_t, POINTER(c_size_t)]),
    "cinecam_adjust": (
        _STATUS,
        [POINTER(cinecam_adjustor), POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, _f32p, c_size_t,
         POINTER(cinecam_adjust_report)],
    ),
    "cinecam_adjust_batch": (
        _STATUS,
        [POINTER(cinecam_adjustor), POINTER(cinecam_intrinsics), c_size_t, _f32p, c_size_t, _f32p, c_size_t, _f32p, c_size_t],
    ),
    "cinecam_generator_new_default": (_STATUS, [POINTER(POINTER(cinecam_generator))]),
    "cinecam_generator_new_from_bytes": (_STATUS, [POINTER(c_uint8), c_size_t, POINTER(POINTER(cinecam_generator))]),
    "cinecam_generator_new_from_file": (_STATUS, [c_char_p, POINTER(POINTER(cinecam_generator))]),
    "cinecam_generator_free": (None, [POINTER(cinecam_generator)]),
    "cinecam_generator_with_precision": (_STATUS, [POINTER(cinecam_generator), c_uint32, POINTER(POINTER(cinecam_generator))]),
    "cinecam_generator_metadata_json": (_STATUS, [POINTER(cinecam_generator), POINTER(c_char), c_size_t, POINTER(c_size_t)]),
    "cinecam_generate": (
        _STATUS,
        [POINTER(cinecam_generator), POINTER(cinecam_adjustor), POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p,
         c_size_t, _f32p, c_size_t, c_uint64, c_uint32, _f32p, c_size_t],
    ),
    "cinecam_generate_batch": (
        _STATUS,
        [POINTER(cinecam_generator), POINTER(cinecam_adjustor), POINTER(cinecam_intrinsics), c_size_t, c_size_t, _f32p,
         c_size_t, _f32p, c_size_t, _f32p, c_size_t, c_uint64, c_uint32, c_uint32, _f32p, c_size_t],
    ),
    "cinecam_stream_new": (
        _STATUS, [POINTER(cinecam_generator), _f32p, c_size_t, c_float, c_uint64, POINTER(POINTER(cinecam_stream))],
    ),
    "cinecam_stream_push": (_STATUS, [POINTER(cinecam_stream), _f32p, c_size_t, _f32p, c_size_t]),
    "cinecam_stream_reset": (_STATUS, [POINTER(cinecam_stream)]),
    "cinecam_stream_free": (None, [POINTER(cinecam_stream)]),
})
# --- end networks ---


def _library_names() -> List[str]:
    if sys.platform == "win32":
        return ["cinecam.dll"]
    if sys.platform == "darwin":
        return ["libcinecam.dylib"]
    return ["libcinecam.so"]


def find_library() -> str:
    """Where the cdylib is: $CINECAM_LIBRARY, else next to this package (a wheel bundles it
    there), else the system's search path (LD_LIBRARY_PATH, ldconfig, PATH on Windows)."""
    explicit = os.environ.get("CINECAM_LIBRARY")
    if explicit:
        if not Path(explicit).is_file():
            raise OSError(f"CINECAM_LIBRARY={explicit} is not a file")
        return explicit
    here = Path(__file__).resolve().parent
    for name in _library_names():
        if (here / name).is_file():
            return str(here / name)
    found = ctypes.util.find_library("cinecam")
    return found or _library_names()[0]


def load(errcheck: Callable[[int, Any, Tuple[Any, ...]], Any]) -> ctypes.CDLL:
    """Loads the library and declares every function; ``errcheck`` handles status results."""
    path = find_library()
    try:
        lib = ctypes.CDLL(path)
    except OSError as e:
        raise OSError(
            f"cannot load the cinecam library ({path}): {e}. Build it with `cargo build --release` "
            "and set CINECAM_LIBRARY to target/release/libcinecam.so (or .dylib/.dll), "
            "or install a wheel that bundles it (docs/BINDINGS.md)"
        ) from e
    for name, (restype, argtypes) in FUNCTIONS.items():
        fn = getattr(lib, name)
        fn.restype = restype
        fn.argtypes = argtypes
        if restype is _STATUS:
            fn.errcheck = errcheck
    return lib


# --- live loop (trajectories, director streams) -------------------------------------------------
CINECAM_BAKED_KEY_FLOATS = 13


class cinecam_trajectory(Structure):
    """Opaque: a camera trajectory sampled by time."""


class cinecam_director_stream(Structure):
    """Opaque: the director driven by host frames."""


OPAQUE = OPAQUE + (cinecam_trajectory, cinecam_director_stream)

FUNCTIONS.update({
    "cinecam_trajectory_new": (_STATUS, [_f32p, c_size_t, c_float, POINTER(POINTER(cinecam_trajectory))]),
    "cinecam_trajectory_free": (None, [POINTER(cinecam_trajectory)]),
    "cinecam_trajectory_duration": (_STATUS, [POINTER(cinecam_trajectory), POINTER(c_double)]),
    "cinecam_trajectory_sample": (_STATUS, [POINTER(cinecam_trajectory), c_double, _f32p, c_size_t]),
    "cinecam_trajectory_bake": (
        _STATUS, [POINTER(cinecam_trajectory), c_float, c_float, c_float, _f32p, c_size_t, POINTER(c_size_t)],
    ),
    "cinecam_director_stream_new": (
        _STATUS,
        [POINTER(cinecam_intrinsics), _f32p, c_size_t, c_float, c_uint32, c_uint64, c_float,
         POINTER(POINTER(cinecam_director_stream))],
    ),
    "cinecam_director_stream_free": (None, [POINTER(cinecam_director_stream)]),
    "cinecam_director_stream_push": (
        _STATUS, [POINTER(cinecam_director_stream), _f32p, c_size_t, c_float, _f32p, c_size_t],
    ),
    "cinecam_director_stream_reset": (_STATUS, [POINTER(cinecam_director_stream), _f32p, c_size_t]),
    "cinecam_director_stream_latency": (_STATUS, [POINTER(cinecam_director_stream), POINTER(c_double)]),
})
# --- end live loop ---


# --- whole shots (BVH import, the director on arrays, a scene's screenplay) ----------------------
FUNCTIONS.update({
    "cinecam_scene_from_bvh": (_STATUS, [POINTER(c_uint8), c_size_t, c_float, POINTER(POINTER(cinecam_scene))]),
    "cinecam_direct": (
        _STATUS,
        [POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, _f32p, c_size_t, c_uint32, c_uint64,
         _f32p, c_size_t],
    ),
    "cinecam_scene_generate": (
        _STATUS, [POINTER(cinecam_generator), POINTER(cinecam_adjustor), POINTER(cinecam_scene), c_uint64, _f32p, c_size_t],
    ),
    "cinecam_scene_direct": (
        _STATUS, [POINTER(cinecam_adjustor), POINTER(cinecam_scene), c_uint32, c_uint64, _f32p, c_size_t],
    ),
})
# --- end whole shots ---


# --- live loop: G streams -----------------------------------------------------------------------
class cinecam_generator_live_stream(Structure):
    """Opaque: G driven by host frames."""


OPAQUE = OPAQUE + (cinecam_generator_live_stream,)

FUNCTIONS.update({
    "cinecam_generator_live_stream_new": (
        _STATUS,
        [POINTER(cinecam_generator), _f32p, c_size_t, c_float, c_uint64, POINTER(POINTER(cinecam_generator_live_stream))],
    ),
    "cinecam_generator_live_stream_free": (None, [POINTER(cinecam_generator_live_stream)]),
    "cinecam_generator_live_stream_push": (
        _STATUS, [POINTER(cinecam_generator_live_stream), _f32p, c_size_t, c_float, _f32p, c_size_t],
    ),
    "cinecam_generator_live_stream_reset": (_STATUS, [POINTER(cinecam_generator_live_stream), _f32p, c_size_t]),
    "cinecam_generator_live_stream_latency": (_STATUS, [POINTER(cinecam_generator_live_stream), POINTER(c_double)]),
})
# --- end live loop: G streams ---


# --- keep-in-frame guard ------------------------------------------------------------------------
class cinecam_keep_in_frame_options(Structure):
    _fields_ = [("margin", c_float), ("knee", c_float)]


class cinecam_keep_in_frame_report(Structure):
    _fields_ = [("frames", c_uint32), ("corrected_frames", c_uint32), ("largest_correction_deg", c_float)]


FUNCTIONS.update({
    "cinecam_keep_in_frame_options_default": (_STATUS, [POINTER(cinecam_keep_in_frame_options)]),
    "cinecam_keep_in_frame": (
        _STATUS,
        [POINTER(cinecam_intrinsics), POINTER(cinecam_keep_in_frame_options), _f32p, c_size_t, _f32p, c_size_t,
         _f32p, c_size_t, _f32p],
    ),
    "cinecam_keep_in_frame_trajectory": (
        _STATUS,
        [POINTER(cinecam_intrinsics), POINTER(cinecam_keep_in_frame_options), _f32p, c_size_t, _f32p, c_size_t,
         POINTER(cinecam_keep_in_frame_report)],
    ),
})
# --- end keep-in-frame guard ---


# --- shot sizes ---------------------------------------------------------------------------------
CINECAM_SHOT_KEEP = 0
CINECAM_SHOT_LONG = 1
CINECAM_SHOT_FULL = 2
CINECAM_SHOT_MEDIUM_LONG = 3
CINECAM_SHOT_MEDIUM = 4
CINECAM_SHOT_MEDIUM_CLOSE = 5
CINECAM_SHOT_CLOSE_UP = 6


class cinecam_framing(Structure):
    _fields_ = [
        ("size", c_uint32),
        ("has_headroom", c_uint8),
        ("headroom", c_float),
        ("has_lead_room", c_uint8),
        ("lead_room", c_float),
        ("cut_at_joint", c_int32),
    ]


FUNCTIONS.update({
    "cinecam_frame_shot": (
        _STATUS,
        [POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, c_uint32, _f32p, _f32p, c_size_t, _f32p,
         POINTER(cinecam_framing)],
    ),
    "cinecam_measure_framing": (
        _STATUS, [POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, POINTER(cinecam_framing)],
    ),
    "cinecam_exact_adjust_shot": (
        _STATUS,
        [POINTER(cinecam_exact_adjustor), POINTER(cinecam_intrinsics), _f32p, c_size_t, _f32p, c_size_t, c_uint32, _f32p,
         _f32p, c_size_t, _f32p, POINTER(cinecam_adjust_report)],
    ),
})
# --- end shot sizes ---
