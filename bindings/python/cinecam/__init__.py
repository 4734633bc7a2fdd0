"""cinecam: an automatic virtual cinematographer (ctypes bindings over the C ABI).

Conventions are Unity's (docs/CONVENTIONS.md): left-handed, +Y up, metres, degrees; a placement
is ``[x, y, z, yaw, pitch, roll]``; a pose is 21 joints x 6 floats in HumanBodyBones order.
Arrays of any dtype and layout are accepted and converted to contiguous float32; shapes are
checked before the library is called. Failures raise :class:`CinecamError`.
"""
from __future__ import annotations

import ctypes
import enum
import json
import os
from ctypes import POINTER, byref, c_char, c_float, c_size_t, c_uint8
from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _native as _n

#: This package's version; the loaded library's is :func:`version` (a test keeps them equal).
__version__ = "0.1.0"

__all__ = [
    "AdjustMethod", "AdjustOptions", "AdjustReport", "CinecamError", "Composition", "ExactAdjustor", "GateFit",
    "Intrinsics", "Scene", "ShotSide", "Status", "abi_version", "check_abi", "evaluate_composition",
    "project_pose", "version", "JOINT_COUNT", "POSE_FLOATS", "PLACEMENT_FLOATS",
]

JOINT_COUNT = _n.CINECAM_JOINT_COUNT
POSE_FLOATS = _n.CINECAM_POSE_FLOATS
PLACEMENT_FLOATS = _n.CINECAM_PLACEMENT_FLOATS

ArrayLike = npt.ArrayLike


class Status(enum.IntEnum):
    """Mirrors ``cinecam_status`` (checked against the header by the drift test)."""

    OK = 0
    NULL_POINTER = 1
    INVALID_LENGTH = 2
    INVALID_ARGUMENT = 3
    NON_FINITE = 4
    PARSE_ERROR = 5
    NO_JOINT_ON_FRAME = 6
    BUFFER_TOO_SMALL = 7
    ABI_MISMATCH = 8
    NOT_AVAILABLE = 9
    INTERNAL_ERROR = 10


class CinecamError(Exception):
    """A failed library call: ``status`` (:class:`Status`) and the library's ``native_message``."""

    def __init__(self, status: Status, native_message: str) -> None:
        super().__init__(f"{status.name}: {native_message}")
        self.status = status
        self.native_message = native_message


def _errcheck(result: int, func: Any, args: Tuple[Any, ...]) -> int:
    if result != Status.OK:
        message = _lib.cinecam_last_error_message().decode("utf-8", "replace")
        raise CinecamError(Status(result), message)
    return result


_lib = _n.load(_errcheck)


class GateFit(enum.IntEnum):
    VERTICAL = 0
    HORIZONTAL = 1
    FILL = 2
    OVERSCAN = 3


class ShotSide(enum.IntEnum):
    FRONT = 0
    RIGHT = 1
    BACK = 2
    LEFT = 3


class AdjustMethod(enum.IntEnum):
    UNCHANGED = 0
    PAN_TILT = 1
    PAN_TILT_ROLL = 2
    MOVE_AND_PAN_TILT = 3
    PARTIAL = 4  # turned part of the way, or the start camera itself
    NETWORK = _n.CINECAM_ADJUST_METHOD_NETWORK  # ψ (Adjustor.adjust)
    ZOOM = _n.CINECAM_ADJUST_METHOD_ZOOM  # a focal length from the range (ExactAdjustor.adjust_zoom)


def version() -> str:
    """The library version, e.g. ``"0.1.0"``."""
    raw: bytes = _lib.cinecam_version()
    return raw.decode()


def abi_version() -> int:
    """The ABI version of the loaded library."""
    return int(_lib.cinecam_abi_version())


def check_abi() -> None:
    """Raises ``CinecamError(ABI_MISMATCH)`` unless the library has the ABI these bindings were written for."""
    _lib.cinecam_check_abi(_n.CINECAM_ABI_VERSION)


def _floats(value: ArrayLike, shapes: Tuple[Tuple[int, ...], ...], name: str) -> np.ndarray:
    """Contiguous float32 copy (or view) of ``value``, which must have one of ``shapes`` (-1: any length ≥ 1)."""
    a = np.ascontiguousarray(np.asarray(value, dtype=np.float32))
    for shape in shapes:
        if a.ndim == len(shape) and all(s in (-1, d) for s, d in zip(shape, a.shape)) and a.size > 0:
            return a
    want = " or ".join("(" + ", ".join("T" if s == -1 else str(s) for s in sh) + ")" for sh in shapes)
    raise ValueError(f"{name}: expected shape {want}, got {a.shape}")


def _ptr(a: np.ndarray) -> Any:
    return a.ctypes.data_as(POINTER(c_float))


_CAMERA = ((PLACEMENT_FLOATS,),)
_POSE = ((JOINT_COUNT, 6), (POSE_FLOATS,))


_DEFAULT = _n.cinecam_intrinsics()
_lib.cinecam_intrinsics_default(byref(_DEFAULT))  # field defaults come from the library, not a copy


@dataclass
class Intrinsics:
    """Like Unity's physical camera; the defaults are the library's (35 mm, 36x24 mm, 1920x1080, horizontal)."""

    focal_length_mm: float = _DEFAULT.focal_length_mm
    sensor_width_mm: float = _DEFAULT.sensor_width_mm
    sensor_height_mm: float = _DEFAULT.sensor_height_mm
    width_px: int = _DEFAULT.width_px
    height_px: int = _DEFAULT.height_px
    gate_fit: GateFit = GateFit(_DEFAULT.gate_fit)
    near_clip_m: float = _DEFAULT.near_clip_m

    @classmethod
    def default(cls) -> "Intrinsics":
        n = _n.cinecam_intrinsics()
        _lib.cinecam_intrinsics_default(byref(n))
        return cls._from_native(n)

    @classmethod
    def _from_native(cls, n: _n.cinecam_intrinsics) -> "Intrinsics":
        return cls(n.focal_length_mm, n.sensor_width_mm, n.sensor_height_mm, n.width_px, n.height_px,
                   GateFit(n.gate_fit), n.near_clip_m)

    def _native(self) -> _n.cinecam_intrinsics:
        return _n.cinecam_intrinsics(self.focal_length_mm, self.sensor_width_mm, self.sensor_height_mm,
                                     self.width_px, self.height_px, int(self.gate_fit), self.near_clip_m)

    def fov(self) -> Tuple[float, float]:
        """(vertical, horizontal) field of view in degrees; Unity's ``Camera.fieldOfView`` is the vertical one."""
        v, h = c_float(), c_float()
        _lib.cinecam_intrinsics_fov(byref(self._native()), byref(v), byref(h))
        return v.value, h.value


@dataclass
class AdjustOptions:
    """Options of the composition analysis and the exact adjuster (see the C header for each)."""

    body_sigma_m: float
    lie_threshold_m: float
    max_translation_m: float
    tolerance_px: float
    clearance_m: float

    @classmethod
    def default(cls) -> "AdjustOptions":
        n = _n.cinecam_adjust_options()
        _lib.cinecam_adjust_options_default(byref(n))
        return cls(n.body_sigma_m, n.lie_threshold_m, n.max_translation_m, n.tolerance_px, n.clearance_m)

    def _native(self) -> _n.cinecam_adjust_options:
        return _n.cinecam_adjust_options(self.body_sigma_m, self.lie_threshold_m, self.max_translation_m,
                                         self.tolerance_px, self.clearance_m)


def _options_ptr(options: Optional[AdjustOptions]) -> Any:
    return None if options is None else byref(options._native())


@dataclass
class Composition:
    """The composition of one pose from one camera; ``body_centre_px``/``rotsft_px`` are None off frame."""

    body_centre_px: Optional[np.ndarray]
    candidates_px: np.ndarray
    rotsft_px: Optional[float]
    relative_angle_deg: float
    head_pelvis_height_m: float
    visible: np.ndarray
    standing: bool
    shot_side: ShotSide


@dataclass
class AdjustReport:
    """What an adjustment achieved (the paper's Table I metrics); RoTSft is -1 with no joint on frame."""

    rotsft_before_px: float
    rotsft_after_px: float
    adjdis_m: float
    visacc_pct: float
    aesthetic_loss: float
    method: AdjustMethod
    solved: bool


def _report(r: Any) -> AdjustReport:
    return AdjustReport(r.rotsft_before_px, r.rotsft_after_px, r.adjdis_m, r.visacc_pct, r.aesthetic_loss,
                        AdjustMethod(r.method), bool(r.solved))


def project_pose(intrinsics: Intrinsics, camera: ArrayLike, pose: ArrayLike) -> Tuple[np.ndarray, np.ndarray]:
    """Projects a pose: returns ``uv`` (21, 2) pixels (u right, v down) and ``visible`` (21,) bool."""
    c, p = _floats(camera, _CAMERA, "camera"), _floats(pose, _POSE, "pose")
    uv = np.zeros((JOINT_COUNT, 2), np.float32)
    vis = np.zeros(JOINT_COUNT, np.uint8)
    _lib.cinecam_project_pose(byref(intrinsics._native()), _ptr(c), c.size, _ptr(p), p.size, _ptr(uv), uv.size,
                              vis.ctypes.data_as(POINTER(c_uint8)), vis.size)
    return uv, vis.astype(bool)


def evaluate_composition(intrinsics: Intrinsics, camera: ArrayLike, pose: ArrayLike,
                         options: Optional[AdjustOptions] = None) -> Composition:
    """Body centre, visibility, shot side and Algorithm 1's candidates for one pose and camera."""
    c, p = _floats(camera, _CAMERA, "camera"), _floats(pose, _POSE, "pose")
    out = _n.cinecam_composition()
    _lib.cinecam_evaluate_composition(byref(intrinsics._native()), _ptr(c), c.size, _ptr(p), p.size,
                                      _options_ptr(options), byref(out))
    has_centre = bool(out.has_body_centre)
    return Composition(
        body_centre_px=np.array(out.body_centre_px, np.float32) if has_centre else None,
        candidates_px=np.array(out.candidates_px, np.float32),
        rotsft_px=out.rotsft_px if has_centre else None,
        relative_angle_deg=out.relative_angle_deg,
        head_pelvis_height_m=out.head_pelvis_height_m,
        visible=np.array(out.visible, bool),
        standing=bool(out.standing),
        shot_side=ShotSide(out.shot_side),
    )


class _Handle:
    """Owns one native pointer; closed by ``close()``, ``with`` or, failing those, the garbage collector.
    Do not close a handle while another thread is using it."""

    _free: Any = None

    def __init__(self, ptr: Any) -> None:
        self._ptr = ptr

    @property
    def closed(self) -> bool:
        return self._ptr is None

    def _live(self) -> Any:
        if self._ptr is None:
            raise ValueError(f"{type(self).__name__} is closed")
        return self._ptr

    def close(self) -> None:
        ptr, self._ptr = getattr(self, "_ptr", None), None
        if ptr:
            type(self)._free(ptr)

    def __enter__(self) -> Any:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __del__(self) -> None:
        self.close()


class ExactAdjustor(_Handle):
    """The exact rule-of-thirds adjuster. Immutable once made, so one may be shared by many threads."""

    _free = _lib.cinecam_exact_adjustor_free

    def __init__(self, options: Optional[AdjustOptions] = None) -> None:
        ptr = POINTER(_n.cinecam_exact_adjustor)()
        _lib.cinecam_exact_adjustor_new(_options_ptr(options), byref(ptr))
        super().__init__(ptr)

    def adjust(self, intrinsics: Intrinsics, camera: ArrayLike, pose: ArrayLike) -> Tuple[np.ndarray, AdjustReport]:
        """Moves ``camera`` (6,) as little as possible so the actor's body centre in ``pose`` ((21, 6) or
        (126,)) lies on its rule-of-thirds line with every joint's visibility kept.
        Returns the adjusted camera (6,) float32 and the report."""
        c, p = _floats(camera, _CAMERA, "camera"), _floats(pose, _POSE, "pose")
        out = np.zeros(PLACEMENT_FLOATS, np.float32)
        r = _n.cinecam_adjust_report()
        _lib.cinecam_exact_adjust(self._live(), byref(intrinsics._native()), _ptr(c), c.size, _ptr(p), p.size,
                                  _ptr(out), out.size, byref(r))
        return out, _report(r)

    def adjust_zoom(self, intrinsics: Intrinsics, camera: ArrayLike, pose: ArrayLike,
                    focal_range_mm: Tuple[float, float]) -> Tuple[np.ndarray, float, AdjustReport]:
        """As :meth:`adjust`, and when pan/tilt and roll cannot keep every joint's visibility the adjuster may
        zoom: the focal length in ``focal_range_mm = (min, max)`` (1 <= min <= max <= 2000) nearest
        ``intrinsics.focal_length_mm``, tried before any dolly, truck or crane. Returns the adjusted camera
        (6,) float32, its focal length in mm (``intrinsics.focal_length_mm`` unless it zoomed, and then the
        report's method is :attr:`AdjustMethod.ZOOM`) and the report. Give the camera that focal length.

        Example::

            camera, focal_mm, report = adjustor.adjust_zoom(Intrinsics(focal_length_mm=85), c0, pose, (18, 135))
        """
        lo, hi = (float(v) for v in focal_range_mm)
        c, p = _floats(camera, _CAMERA, "camera"), _floats(pose, _POSE, "pose")
        out = np.zeros(PLACEMENT_FLOATS, np.float32)
        focal = c_float()
        r = _n.cinecam_adjust_report()
        _lib.cinecam_exact_adjust_zoom(self._live(), byref(intrinsics._native()), _ptr(c), c.size, _ptr(p), p.size,
                                       lo, hi, _ptr(out), out.size, byref(focal), byref(r))
        return out, float(focal.value), _report(r)

    def adjust_shot(self, intrinsics: Intrinsics, camera: ArrayLike, pose: ArrayLike, size: Union[str, int],
                    focal_range_mm: Optional[Tuple[float, float]] = None) -> Tuple[np.ndarray, float, AdjustReport]:
        """What ``cinecam shoot`` and ``cinecam adjust --shot`` do to a rough camera: :func:`frame_shot` to shot
        ``size`` (a :class:`ShotSize`, its value, or its name such as ``"medium-close"``), then the thirds
        adjustment of :meth:`adjust`, a few passes (the adjustment's pan moves the rows of a tilted camera, so
        each pass sizes again from the adjusted camera). With ``focal_range_mm = (min, max)`` (1 <= min <= max
        <= 2000) both the sizing and the adjustment may zoom within it, as :meth:`adjust_zoom`; without, the
        focal length is kept. ``"keep"`` is :meth:`adjust` (or :meth:`adjust_zoom` with a range). Returns the
        camera (6,) float32, its focal length in mm (give the camera that focal length) and the last
        adjustment's report. An unknown size raises ``ValueError`` naming it; a shot no camera can make from
        here raises ``CinecamError(INVALID_ARGUMENT)`` saying what to change, as does a bad range.

        Example::

            camera, focal_mm, report = adjustor.adjust_shot(intr, c0, pose, "medium-close", focal_range_mm=(18, 135))
        """
        code = int(ShotSize.parse(size))
        c, p = _floats(camera, _CAMERA, "camera"), _floats(pose, _POSE, "pose")
        rng = _focal_range(focal_range_mm)
        out, focal, r = np.zeros(PLACEMENT_FLOATS, np.float32), c_float(), _n.cinecam_adjust_report()
        _lib.cinecam_exact_adjust_shot(self._live(), byref(intrinsics._native()), _ptr(c), c.size, _ptr(p), p.size, code,
                                       None if rng is None else _ptr(rng), _ptr(out), out.size, byref(focal), byref(r))
        return out, float(focal.value), _report(r)


class Scene(_Handle):
    """A parsed scene (docs/SCENE_FORMAT.md). Use :meth:`from_json` or :meth:`load`."""

    _free = _lib.cinecam_scene_free

    def __init__(self, json: Union[str, bytes]) -> None:
        data = json.encode("utf-8") if isinstance(json, str) else bytes(json)
        ptr = POINTER(_n.cinecam_scene)()
        _lib.cinecam_scene_from_json(data, len(data), byref(ptr))
        self._adopt_ptr(ptr)

    def _adopt_ptr(self, ptr: Any) -> None:
        _Handle.__init__(self, ptr)
        info = _n.cinecam_scene_info()
        _lib.cinecam_scene_get_info(ptr, byref(info))
        self.frame_count: int = int(info.frame_count)
        self.fps: float = info.fps
        self.emotion: float = info.emotion
        #: The rough initial camera C0, (6,) float32.
        self.camera: np.ndarray = np.array(info.camera, np.float32)
        self.intrinsics: Intrinsics = Intrinsics._from_native(info.intrinsics)

    @classmethod
    def from_json(cls, json: Union[str, bytes]) -> "Scene":
        """Parses scene JSON; raises ``CinecamError(PARSE_ERROR)`` naming the place and the reason."""
        return cls(json)

    @classmethod
    def load(cls, path: Union[str, "os.PathLike[str]"]) -> "Scene":
        with open(path, "rb") as f:
            return cls(f.read())

    @classmethod
    def from_bvh(cls, bvh: Union[bytes, bytearray, memoryview, str, "os.PathLike[str]"], fps: float = 30.0) -> "Scene":
        """A scene from a BVH file (Unity, Mixamo, CMU, Daz, Bandai or LAFAN1 rigs): ``bvh`` is the file's
        bytes, its path, or its text (a ``str`` starting with ``HIERARCHY``). The motion is retargeted to the
        21 joints, resampled to ``fps``, put on the floor at y = 0, with a rough full-shot camera. A malformed
        file raises ``CinecamError(PARSE_ERROR)`` naming the line."""
        if isinstance(bvh, (bytes, bytearray, memoryview)):
            data = bytes(bvh)
        elif isinstance(bvh, str) and bvh.lstrip().startswith("HIERARCHY"):
            data = bvh.encode("utf-8")
        else:
            with open(bvh, "rb") as f:
                data = f.read()
        buf = (c_uint8 * max(len(data), 1)).from_buffer_copy(data or b"\0")
        ptr = POINTER(_n.cinecam_scene)()
        _lib.cinecam_scene_from_bvh(buf, len(data), float(fps), byref(ptr))
        self = cls.__new__(cls)
        self._adopt_ptr(ptr)
        return self

    def generate(self, generator: "Generator", adjustor: Optional["Adjustor"] = None, seed: int = 0) -> np.ndarray:
        """Shoots the scene's whole screenplay with G: each segment continues from the last camera or cuts
        to a freshly adjusted placement (by ``adjustor``, ψ, or the exact adjuster when None); one shot when
        it has none. Returns (frame_count, 6) float32."""
        if not isinstance(generator, Generator):
            raise TypeError(f"generator: expected a cinecam.Generator, got {type(generator).__name__}")
        out = np.zeros((self.frame_count, PLACEMENT_FLOATS), np.float32)
        _lib.cinecam_scene_generate(generator._live(), _adjustor_ptr(adjustor), self._live(), int(seed),
                                    _ptr(out), out.size)
        return out

    def direct(self, adjustor: Optional["Adjustor"] = None, style: Optional["DirectorStyle"] = None, seed: int = 0) -> np.ndarray:
        """As :meth:`generate`, shot by the reference director in ``style`` (default steady) instead of G."""
        code = DirectorStyle.STEADY if style is None else style
        out = np.zeros((self.frame_count, PLACEMENT_FLOATS), np.float32)
        _lib.cinecam_scene_direct(_adjustor_ptr(adjustor), self._live(), int(code), int(seed), _ptr(out), out.size)
        return out

    def frames(self) -> np.ndarray:
        """The actor's motion, (frame_count, 21, 6) float32."""
        out = np.zeros((self.frame_count, JOINT_COUNT, 6), np.float32)
        _lib.cinecam_scene_get_frames(self._live(), _ptr(out), out.size)
        return out

    def trajectory_json(self, cameras: ArrayLike) -> str:
        """Trajectory JSON for ``cameras`` (frame_count, 6), with per-frame composition metrics."""
        c = _floats(cameras, ((self.frame_count, PLACEMENT_FLOATS),), "cameras")
        needed = c_size_t()
        try:
            _lib.cinecam_trajectory_to_json(self._live(), _ptr(c), c.size, None, 0, byref(needed))
        except CinecamError as e:
            if e.status != Status.BUFFER_TOO_SMALL:
                raise
        buffer = ctypes.create_string_buffer(needed.value + 1)
        _lib.cinecam_trajectory_to_json(self._live(), _ptr(c), c.size, ctypes.cast(buffer, POINTER(c_char)),
                                        len(buffer), byref(needed))
        return buffer.raw[: needed.value].decode("utf-8")


# --- networks (ψ, G, streams) ------------------------------------------------------------------
# Adjustor (ψ) and Generator (G) are immutable once loaded: share one across threads (the GIL is
# released during each call; the same inputs and seed give bit-identical cameras). A Stream belongs
# to one thread. The trained defaults may be missing from a build: ``default()`` then raises
# ``CinecamError(NOT_AVAILABLE)``; load a weight file (docs/MODELS.md) instead.

__all__ += ["Adjustor", "Generator", "Stream", "GENERATE_ADJUST", "Precision"]

GENERATE_ADJUST = _n.CINECAM_GENERATE_ADJUST


class Precision(enum.IntEnum):
    """How G stores its GRU's recurrent weights (:meth:`Generator.with_precision`)."""

    F32 = _n.CINECAM_PRECISION_F32
    BF16 = _n.CINECAM_PRECISION_BF16
_MOTION = ((-1, JOINT_COUNT, 6), (-1, POSE_FLOATS))


def _path_bytes(path: Union[str, "os.PathLike[str]"]) -> bytes:
    return os.fsencode(os.fspath(path))


def _metadata(fn: Any, ptr: Any) -> Dict[str, Any]:
    needed = c_size_t()
    try:
        fn(ptr, None, 0, byref(needed))
    except CinecamError as e:
        if e.status != Status.BUFFER_TOO_SMALL:
            raise
    buffer = ctypes.create_string_buffer(needed.value + 1)
    fn(ptr, ctypes.cast(buffer, POINTER(c_char)), len(buffer), byref(needed))
    metadata: Dict[str, Any] = json.loads(buffer.raw[: needed.value].decode("utf-8"))
    return metadata


def _weights(data: Union[bytes, bytearray, memoryview]) -> Tuple[Any, int, Any]:
    buf = (ctypes.c_uint8 * len(data)).from_buffer_copy(bytes(data)) if len(data) else None
    return buf, len(data), ctypes.cast(buf, POINTER(c_uint8)) if buf is not None else None


class _Network(_Handle):
    """A network loaded from a weight file (``Cls(path)``), its bytes (:meth:`from_bytes`) or the trained
    default compiled into the library (:meth:`default`); subclasses name their native functions."""

    _native_type: Any = None
    _new_from_file: Any = None
    _new_from_bytes: Any = None
    _new_default: Any = None
    _metadata_json: Any = None

    def __init__(self, path: Union[str, "os.PathLike[str]"]) -> None:
        ptr = POINTER(self._native_type)()
        type(self)._new_from_file(_path_bytes(path), byref(ptr))
        super().__init__(ptr)

    @classmethod
    def _adopt(cls, ptr: Any) -> Any:
        self = cls.__new__(cls)
        _Handle.__init__(self, ptr)
        return self

    @classmethod
    def from_bytes(cls, data: Union[bytes, bytearray, memoryview]) -> Any:
        """The network from the bytes of a weight file."""
        _, n, p = _weights(data)
        ptr = POINTER(cls._native_type)()
        cls._new_from_bytes(p, n, byref(ptr))
        return cls._adopt(ptr)

    @classmethod
    def default(cls) -> Any:
        """The trained network compiled into the library; ``CinecamError(NOT_AVAILABLE)`` if this build has none."""
        ptr = POINTER(cls._native_type)()
        cls._new_default(byref(ptr))
        return cls._adopt(ptr)

    @property
    def metadata(self) -> Dict[str, Any]:
        """The weight file's metadata (``model``, ``sizes``, ``trained``, ``provenance``, ...)."""
        return _metadata(type(self)._metadata_json, self._live())


class Adjustor(_Network):
    """The aesthetic adjustor network ψ: ``Adjustor(path)`` loads a weight file; see also
    :meth:`from_bytes` and :meth:`default`."""

    _free = _lib.cinecam_adjustor_free
    _native_type = _n.cinecam_adjustor
    _new_from_file = _lib.cinecam_adjustor_new_from_file
    _new_from_bytes = _lib.cinecam_adjustor_new_from_bytes
    _new_default = _lib.cinecam_adjustor_new_default
    _metadata_json = _lib.cinecam_adjustor_metadata_json

    def adjust(self, intrinsics: Intrinsics, camera: ArrayLike, pose: ArrayLike) -> Tuple[np.ndarray, AdjustReport]:
        """C0* = ψ(M0, C0) for ``camera`` (6,) and ``pose`` ((21, 6) or (126,)); the report's method is NETWORK."""
        c, p = _floats(camera, _CAMERA, "camera"), _floats(pose, _POSE, "pose")
        out = np.zeros(PLACEMENT_FLOATS, np.float32)
        r = _n.cinecam_adjust_report()
        _lib.cinecam_adjust(self._live(), byref(intrinsics._native()), _ptr(c), c.size, _ptr(p), p.size,
                            _ptr(out), out.size, byref(r))
        return out, AdjustReport(r.rotsft_before_px, r.rotsft_after_px, r.adjdis_m, r.visacc_pct,
                                 r.aesthetic_loss, AdjustMethod(r.method), bool(r.solved))

    def adjust_batch(self, intrinsics: Intrinsics, cameras: ArrayLike, poses: ArrayLike) -> np.ndarray:
        """ψ over N pairs: ``cameras`` (N, 6), ``poses`` (N, 21, 6) or (N, 126); returns (N, 6)."""
        c = _floats(cameras, ((-1, PLACEMENT_FLOATS),), "cameras")
        p = _floats(poses, _MOTION, "poses")
        if p.shape[0] != c.shape[0]:
            raise ValueError(f"poses: expected {c.shape[0]} poses (one per camera), got {p.shape[0]}")
        out = np.zeros_like(c)
        _lib.cinecam_adjust_batch(self._live(), byref(intrinsics._native()), c.shape[0], _ptr(c), c.size,
                                  _ptr(p), p.size, _ptr(out), out.size)
        return out


def _adjustor_ptr(adjustor: Optional[Adjustor]) -> Any:
    if adjustor is None:
        return None
    if not isinstance(adjustor, Adjustor):
        raise TypeError(f"adjustor: expected a cinecam.Adjustor or None, got {type(adjustor).__name__}")
    return adjustor._live()


class Generator(_Network):
    """The trajectory generator network G: ``Generator(path)`` loads a weight file; see also
    :meth:`from_bytes` and :meth:`default`."""

    _free = _lib.cinecam_generator_free
    _native_type = _n.cinecam_generator
    _new_from_file = _lib.cinecam_generator_new_from_file
    _new_from_bytes = _lib.cinecam_generator_new_from_bytes
    _new_default = _lib.cinecam_generator_new_default
    _metadata_json = _lib.cinecam_generator_metadata_json

    def generate(self, motion: ArrayLike, emotion: Union[float, ArrayLike], camera: ArrayLike, seed: int = 0,
                 adjust: bool = True, adjustor: Optional[Adjustor] = None,
                 intrinsics: Optional[Intrinsics] = None) -> np.ndarray:
        """C' = G(M, E, C0*): a camera per frame of ``motion`` ((T, 21, 6) or (T, 126)) under ``emotion``
        (a float for the shot or (T,) per frame) from ``camera`` (6,); returns (T, 6) float32.
        With ``adjust`` the start camera is first moved onto a third by ``adjustor`` (ψ) or, when it is
        None, by the exact adjuster. ``intrinsics`` defaults to :class:`Intrinsics`\\ ()."""
        m = _floats(motion, _MOTION, "motion")
        frames = m.shape[0]
        if np.ndim(emotion) == 0:
            e = np.array([emotion], np.float32)
        else:
            e = np.ascontiguousarray(np.asarray(emotion, dtype=np.float32))
            if e.shape not in ((frames,), (1,)):
                raise ValueError(f"emotion: expected a float or shape ({frames},), got {e.shape}")
        c = _floats(camera, _CAMERA, "camera")
        out = np.zeros((frames, PLACEMENT_FLOATS), np.float32)
        _lib.cinecam_generate(self._live(), _adjustor_ptr(adjustor), byref((intrinsics or Intrinsics())._native()),
                              _ptr(m), m.size, _ptr(e), e.size, _ptr(c), c.size, int(seed),
                              GENERATE_ADJUST if adjust else 0, _ptr(out), out.size)
        return out

    def generate_batch(self, motion: ArrayLike, emotions: Union[float, ArrayLike], cameras: ArrayLike, seed: int = 0,
                       adjust: bool = True, adjustor: Optional[Adjustor] = None,
                       intrinsics: Optional[Intrinsics] = None, threads: int = 1) -> np.ndarray:
        """B shots of T frames: ``motion`` (B, T, 21, 6) or (B, T, 126), ``emotions`` (B,) (or one float for
        all), ``cameras`` (B, 6); returns (B, T, 6). Shot k equals :meth:`generate` with ``seed + k``.
        ``threads`` (0 or 1: the calling thread) splits the batch over native threads."""
        m = _floats(motion, ((-1, -1, JOINT_COUNT, 6), (-1, -1, POSE_FLOATS)), "motion")
        batch, frames = m.shape[0], m.shape[1]
        e = np.ascontiguousarray(np.broadcast_to(np.asarray(emotions, np.float32), (batch,))) if np.ndim(emotions) == 0 \
            else np.ascontiguousarray(np.asarray(emotions, dtype=np.float32))
        if e.shape != (batch,):
            raise ValueError(f"emotions: expected shape ({batch},), got {e.shape}")
        c = _floats(cameras, ((batch, PLACEMENT_FLOATS),), "cameras")
        if threads < 0:
            raise ValueError(f"threads: expected >= 0, got {threads}")
        out = np.zeros((batch, frames, PLACEMENT_FLOATS), np.float32)
        _lib.cinecam_generate_batch(self._live(), _adjustor_ptr(adjustor), byref((intrinsics or Intrinsics())._native()),
                                    batch, frames, _ptr(m), m.size, _ptr(e), e.size, _ptr(c), c.size, int(seed),
                                    GENERATE_ADJUST if adjust else 0, int(threads), _ptr(out), out.size)
        return out

    def with_precision(self, precision: Precision) -> "Generator":
        """A new Generator with these weights and the recurrent ones stored at ``precision``
        (``Precision.BF16``: half the recurrent weights' bytes, within 5e-3 of f32; speed in docs/KERNELS.md); this one is unchanged."""
        ptr = POINTER(_n.cinecam_generator)()
        _lib.cinecam_generator_with_precision(self._live(), int(Precision(precision)), byref(ptr))
        copy: Generator = Generator._adopt(ptr)
        return copy

    def stream(self, camera: ArrayLike, emotion: float, seed: int = 0) -> "Stream":
        """A frame-by-frame :class:`Stream` from ``camera`` (6,), already adjusted."""
        return Stream(self, camera, emotion, seed)

    def live_stream(self, camera: ArrayLike, emotion: float = 1.0, seed: int = 0) -> "GeneratorLiveStream":
        """G live at any host frame rate from ``camera`` (6,), already adjusted; see :class:`GeneratorLiveStream`."""
        return GeneratorLiveStream(self, camera, emotion, seed)


class Stream(_Handle):
    """G one frame at a time for a live game: :meth:`push` one pose per model frame (30 fps), get that
    frame's camera, equal (within 1e-4) to :meth:`Generator.generate` on the same frames, emotion and
    seed with ``adjust=False``. Keeps working after its generator is closed (the weights are shared).
    One thread at a time."""

    _free = _lib.cinecam_stream_free

    def __init__(self, generator: Generator, camera: ArrayLike, emotion: float, seed: int = 0) -> None:
        c = _floats(camera, _CAMERA, "camera")
        ptr = POINTER(_n.cinecam_stream)()
        _lib.cinecam_stream_new(generator._live(), _ptr(c), c.size, float(emotion), int(seed), byref(ptr))
        super().__init__(ptr)

    def push(self, pose: ArrayLike) -> np.ndarray:
        """The camera (6,) for the next pose ((21, 6) or (126,))."""
        p = _floats(pose, _POSE, "pose")
        out = np.zeros(PLACEMENT_FLOATS, np.float32)
        _lib.cinecam_stream_push(self._live(), _ptr(p), p.size, _ptr(out), out.size)
        return out

    def reset(self) -> None:
        """Starts over: the next pose is frame 0 of a new shot."""
        _lib.cinecam_stream_reset(self._live())
# --- end networks ---


# --- live loop (docs/LIVE.md) ---
class DirectorStyle(enum.IntEnum):
    """The director's artist styles, in the order the C ABI takes them."""

    STEADY = 0
    HANDHELD = 1
    PUSH_IN = 2
    LATERAL_TRACK = 3
    ORBIT_DRIFT = 4
    CRANE = 5


#: Floats per baked key: time, x, y, z, yaw, pitch, roll, then the six slopes per second.
BAKED_KEY_FLOATS = _n.CINECAM_BAKED_KEY_FLOATS


class Trajectory(_Handle):
    """Cameras ``(T, 6)`` at ``fps`` as a function of time: the same bits for the same time in any order
    (scrubbing, reverse playback). Immutable, so one may be shared by many threads."""

    _free = _lib.cinecam_trajectory_free

    def __init__(self, cameras: ArrayLike, fps: float) -> None:
        c = _floats(cameras, ((-1, PLACEMENT_FLOATS),), "cameras")
        ptr = POINTER(_n.cinecam_trajectory)()
        _lib.cinecam_trajectory_new(_ptr(c), c.size, float(fps), byref(ptr))
        super().__init__(ptr)

    @property
    def duration(self) -> float:
        """Seconds from the first camera to the last."""
        d = ctypes.c_double()
        _lib.cinecam_trajectory_duration(self._live(), byref(d))
        return d.value

    def sample(self, time_s: float) -> np.ndarray:
        """The camera (6,) at ``time_s`` seconds; held at the ends outside [0, duration]."""
        out = np.zeros(PLACEMENT_FLOATS, np.float32)
        _lib.cinecam_trajectory_sample(self._live(), float(time_s), _ptr(out), out.size)
        return out

    def bake(self, rate_hz: float, pos_tol_m: float = 0.001, angle_tol_deg: float = 0.05) -> np.ndarray:
        """Keys ``(K, BAKED_KEY_FLOATS)`` sampled at ``rate_hz``, keeping only those that per-channel Hermite
        curves through the others cannot reproduce within the tolerances."""
        count = c_size_t()
        try:
            _lib.cinecam_trajectory_bake(self._live(), rate_hz, pos_tol_m, angle_tol_deg, None, 0, byref(count))
        except CinecamError as e:
            if e.status != Status.BUFFER_TOO_SMALL:
                raise
        keys = np.zeros((count.value, BAKED_KEY_FLOATS), np.float32)
        _lib.cinecam_trajectory_bake(self._live(), rate_hz, pos_tol_m, angle_tol_deg, _ptr(keys), keys.size, byref(count))
        return keys


class _LiveStream(_Handle):
    """What the director's and G's live streams share: the same push, cut and latency calls, one native
    family each (``_push``, ``_reset``, ``_latency``). Feed a stream from one thread."""

    _push: Any = None
    _reset: Any = None
    _latency: Any = None

    def push(self, pose: ArrayLike, dt: float) -> np.ndarray:
        """The camera (6,) for this host frame: ``pose`` ((21, 6) or (126,)) and the seconds since the previous
        push. ``dt == 0`` returns the last camera; a gap over 0.5 s restarts the stream's camera model from it."""
        p = _floats(pose, _POSE, "pose")
        out = np.zeros(PLACEMENT_FLOATS, np.float32)
        type(self)._push(self._live(), _ptr(p), p.size, float(dt), _ptr(out), out.size)
        return out

    def reset(self, camera: Optional[ArrayLike] = None) -> None:
        """A cut: the next push starts a new shot from ``camera`` (6,), or from the camera the stream was made with."""
        if camera is None:
            type(self)._reset(self._live(), None, 0)
        else:
            c = _floats(camera, _CAMERA, "camera")
            type(self)._reset(self._live(), _ptr(c), c.size)

    @property
    def latency(self) -> float:
        """Seconds between a push and the model time of the camera it returns (one step, 1/30 s)."""
        s = ctypes.c_double()
        type(self)._latency(self._live(), byref(s))
        return s.value


class DirectorStream(_LiveStream):
    """The reference director in a game loop at any frame rate: :meth:`push` each frame's pose and ``dt``
    and get the camera for that frame, :attr:`latency` seconds behind. Feed it from one thread."""

    _free = _lib.cinecam_director_stream_free
    _push = _lib.cinecam_director_stream_push
    _reset = _lib.cinecam_director_stream_reset
    _latency = _lib.cinecam_director_stream_latency

    def __init__(self, intrinsics: Intrinsics, camera: ArrayLike, emotion: float = 1.0,
                 style: DirectorStyle = DirectorStyle.STEADY, seed: int = 0, duration_s: float = 0.0) -> None:
        """``camera`` (6,) is the start camera; ``duration_s`` the shot's expected length for the
        push-in/orbit/crane ease (0 for 5 s)."""
        c = _floats(camera, _CAMERA, "camera")
        ptr = POINTER(_n.cinecam_director_stream)()
        _lib.cinecam_director_stream_new(byref(intrinsics._native()), _ptr(c), c.size, float(emotion), int(style),
                                         int(seed), float(duration_s), byref(ptr))
        super().__init__(ptr)


class GeneratorLiveStream(_LiveStream):
    """G in a game loop at any frame rate, as :class:`DirectorStream` is the director: :meth:`push` each
    frame's pose and ``dt`` and get the camera for that frame, :attr:`latency` seconds behind. Keeps working
    after its generator is closed (the weights are shared). Feed it from one thread."""

    _free = _lib.cinecam_generator_live_stream_free
    _push = _lib.cinecam_generator_live_stream_push
    _reset = _lib.cinecam_generator_live_stream_reset
    _latency = _lib.cinecam_generator_live_stream_latency

    def __init__(self, generator: Generator, camera: ArrayLike, emotion: float = 1.0, seed: int = 0) -> None:
        """``camera`` (6,) is the start camera (adjust it onto a third first for the best framing)."""
        if not isinstance(generator, Generator):
            raise TypeError(f"generator: expected a cinecam.Generator, got {type(generator).__name__}")
        c = _floats(camera, _CAMERA, "camera")
        ptr = POINTER(_n.cinecam_generator_live_stream)()
        _lib.cinecam_generator_live_stream_new(generator._live(), _ptr(c), c.size, float(emotion), int(seed), byref(ptr))
        super().__init__(ptr)


def direct(motion: ArrayLike, emotion: Union[float, ArrayLike], camera: ArrayLike,
           style: DirectorStyle = DirectorStyle.STEADY, seed: int = 0,
           intrinsics: Optional[Intrinsics] = None) -> np.ndarray:
    """The reference director: a camera per frame of ``motion`` ((T, 21, 6) or (T, 126)) under ``emotion``
    (a float, or (T,) per frame) from ``camera`` (6,), used as given; returns (T, 6) float32.
    Deterministic for a seed. ``intrinsics`` defaults to :class:`Intrinsics`\\ ()."""
    m = _floats(motion, _MOTION, "motion")
    frames = m.shape[0]
    if np.ndim(emotion) == 0:
        e = np.array([emotion], np.float32)
    else:
        e = np.ascontiguousarray(np.asarray(emotion, dtype=np.float32))
        if e.shape not in ((frames,), (1,)):
            raise ValueError(f"emotion: expected a float or shape ({frames},), got {e.shape}")
    c = _floats(camera, _CAMERA, "camera")
    out = np.zeros((frames, PLACEMENT_FLOATS), np.float32)
    _lib.cinecam_direct(byref((intrinsics or Intrinsics())._native()), _ptr(m), m.size, _ptr(e), e.size,
                        _ptr(c), c.size, int(style), int(seed), _ptr(out), out.size)
    return out


def load_bvh(path: Union[str, "os.PathLike[str]"], fps: float = 30.0) -> Scene:
    """:meth:`Scene.from_bvh` on a file."""
    with open(path, "rb") as f:
        return Scene.from_bvh(f.read(), fps)


__all__ += ["BAKED_KEY_FLOATS", "DirectorStream", "DirectorStyle", "GeneratorLiveStream", "Trajectory", "direct", "load_bvh"]
# --- end live loop ---


# --- keep-in-frame guard ------------------------------------------------------------------------
@dataclass(frozen=True)
class KeepInFrameReport:
    """What :func:`keep_in_frame_trajectory` did: frames, frames it turned, the largest turn (degrees)."""
    frames: int
    corrected_frames: int
    largest_correction_deg: float


def _guard_options(margin: Optional[float], knee: Optional[float]) -> Any:
    """NULL (the library's defaults) unless the caller overrides one of them."""
    if margin is None and knee is None:
        return None
    o = _n.cinecam_keep_in_frame_options()
    _lib.cinecam_keep_in_frame_options_default(byref(o))
    if margin is not None:
        o.margin = margin
    if knee is not None:
        o.knee = knee
    return byref(o)


def keep_in_frame(pose: ArrayLike, camera: ArrayLike, intrinsics: Optional[Intrinsics] = None,
                  margin: Optional[float] = None, knee: Optional[float] = None) -> Tuple[np.ndarray, Tuple[float, float]]:
    """The keep-in-frame guard on one camera (e.g. each camera a live stream returns): turns ``camera``
    (6,) by the smallest pan/tilt that keeps the head and body centre of ``pose`` in the safe area
    (``margin`` from each edge, default 0.05 of the frame; a soft ``knee``, default 0.03). Returns the
    camera (6,) float32 and the (pan, tilt) applied in degrees (pan positive right, tilt positive up)."""
    p, c = _floats(pose, _POSE, "pose"), _floats(camera, _CAMERA, "camera")
    out, turn = np.zeros(PLACEMENT_FLOATS, np.float32), np.zeros(2, np.float32)
    _lib.cinecam_keep_in_frame(byref((intrinsics or Intrinsics())._native()), _guard_options(margin, knee), _ptr(p), p.size,
                               _ptr(c), c.size, _ptr(out), out.size, _ptr(turn))
    return out, (float(turn[0]), float(turn[1]))


def keep_in_frame_trajectory(motion: ArrayLike, cameras: ArrayLike, intrinsics: Optional[Intrinsics] = None,
                             margin: Optional[float] = None, knee: Optional[float] = None) -> Tuple[np.ndarray, KeepInFrameReport]:
    """:func:`keep_in_frame` on every frame: ``cameras`` (T, 6) from any source for the frames of ``motion``
    ((T, 21, 6) or (T, 126)). Returns the guarded cameras (a new (T, 6) array; the input is not changed)
    and what the guard did."""
    m = _floats(motion, _MOTION, "motion")
    out = np.array(_floats(cameras, ((m.shape[0], PLACEMENT_FLOATS),), "cameras"), dtype=np.float32, copy=True)
    report = _n.cinecam_keep_in_frame_report()
    _lib.cinecam_keep_in_frame_trajectory(byref((intrinsics or Intrinsics())._native()), _guard_options(margin, knee),
                                          _ptr(m), m.size, _ptr(out), out.size, byref(report))
    return out, KeepInFrameReport(int(report.frames), int(report.corrected_frames), float(report.largest_correction_deg))


__all__ += ["KeepInFrameReport", "keep_in_frame", "keep_in_frame_trajectory"]
# --- end keep-in-frame guard ---


# --- shot sizes ---------------------------------------------------------------------------------
class ShotSize(enum.IntEnum):
    """Shot sizes as camera operators name them, widest first (docs/CONVENTIONS.md, "Shot sizes"); the
    values are the C ``CINECAM_SHOT_*`` constants. ``KEEP`` (0) asks :func:`frame_shot` to keep the
    camera's own size. :attr:`label` is the name scenes and the CLI write (``"medium-close"``)."""

    KEEP = _n.CINECAM_SHOT_KEEP
    LONG = _n.CINECAM_SHOT_LONG  # the whole body with room around it
    FULL = _n.CINECAM_SHOT_FULL  # head to feet with a little room
    MEDIUM_LONG = _n.CINECAM_SHOT_MEDIUM_LONG  # cut above the knees
    MEDIUM = _n.CINECAM_SHOT_MEDIUM  # the waist in, cut just below the hip line
    MEDIUM_CLOSE = _n.CINECAM_SHOT_MEDIUM_CLOSE  # cut at mid-chest
    CLOSE_UP = _n.CINECAM_SHOT_CLOSE_UP  # head and shoulders

    @property
    def label(self) -> str:
        """The size's name as scenes write it: ``"long"``, ..., ``"close-up"``, or ``"keep"``."""
        return self.name.lower().replace("_", "-")

    @classmethod
    def parse(cls, size: Union[str, int]) -> "ShotSize":
        """A size from its name (``"medium-close"``, ``"keep"``) or its ``CINECAM_SHOT_*`` value; raises
        ``ValueError`` naming an unknown one."""
        if isinstance(size, str):
            for s in cls:
                if s.label == size:
                    return s
            raise ValueError(f"size: unknown shot {size!r}; expected long, full, medium-long, medium, medium-close, "
                             "close-up or keep")
        try:
            return cls(int(size))
        except ValueError:
            raise ValueError(f"size: unknown shot {size!r}; expected ShotSize.KEEP (0) or a size from "
                             "1 (long) to 6 (close-up)") from None


@dataclass(frozen=True)
class Framing:
    """What a camera shows of the actor (:func:`measure_framing`, :func:`frame_shot`). ``size`` is None where
    no size applies (the eyes are off frame, or a lying actor is cut); ``headroom`` (room above the crown, a
    share of the frame height, negative when the crown is cut) is None unless the actor is upright with the
    crown in front of the camera; ``lead_room`` (room ahead of the actor, body centre to frame edge, a share of
    the width) is None unless the actor faces more than 20° off the camera's axis; ``cut_at_joint`` is the pose
    index of the joint (ankle, knee, waist = Hips, elbow) whose line the bottom edge cuts at, or None."""

    size: Optional[ShotSize]
    headroom: Optional[float]
    lead_room: Optional[float]
    cut_at_joint: Optional[int]


def _framing(f: _n.cinecam_framing) -> Framing:
    return Framing(
        size=None if f.size == _n.CINECAM_SHOT_KEEP else ShotSize(f.size),
        headroom=float(f.headroom) if f.has_headroom else None,
        lead_room=float(f.lead_room) if f.has_lead_room else None,
        cut_at_joint=None if f.cut_at_joint < 0 else int(f.cut_at_joint),
    )


def _focal_range(focal_range_mm: Optional[Tuple[float, float]]) -> Optional[np.ndarray]:
    """A ``(min, max)`` focal range (mm) as the 2 floats the C ABI takes, or None (dolly only)."""
    if focal_range_mm is None:
        return None
    lo, hi = (float(v) for v in focal_range_mm)
    return np.array([lo, hi], np.float32)


def frame_shot(pose: ArrayLike, camera: ArrayLike, size: Union[str, int], intrinsics: Optional[Intrinsics] = None,
               focal_range_mm: Optional[Tuple[float, float]] = None) -> Tuple[np.ndarray, float, Framing]:
    """Frames ``camera`` (6,) to shot ``size`` (a :class:`ShotSize`, its value, or its name such as
    ``"medium-close"``) for ``pose`` ((21, 6) or (126,)): dollies it along its line to the framed part of the
    body and tilts it so the frame's edges fall where the size puts them, never on a joint line; its pan keeps
    the actor where ``camera`` had it horizontally (adjust it onto a third after). With ``focal_range_mm =
    (min, max)`` (1 <= min <= max <= 2000) it zooms within the range first and dollies for the rest; without,
    the focal length is kept. ``"keep"`` returns the camera as given. Returns the camera (6,) float32, its focal
    length in mm (give the camera that focal length) and the :class:`Framing` it gives. An unknown size raises
    ``ValueError`` naming it; a shot no camera can make from here raises ``CinecamError(INVALID_ARGUMENT)``
    saying what to change (start further away, or give or widen the focal range), as does a bad range.

    Example::

        camera, focal_mm, framing = cinecam.frame_shot(pose, c0, "medium-close", intrinsics, focal_range_mm=(18, 135))
    """
    code = int(ShotSize.parse(size))
    p, c = _floats(pose, _POSE, "pose"), _floats(camera, _CAMERA, "camera")
    rng = _focal_range(focal_range_mm)
    out, focal, framing = np.zeros(PLACEMENT_FLOATS, np.float32), c_float(), _n.cinecam_framing()
    _lib.cinecam_frame_shot(byref((intrinsics or Intrinsics())._native()), _ptr(p), p.size, _ptr(c), c.size, code,
                            None if rng is None else _ptr(rng), _ptr(out), out.size, byref(focal), byref(framing))
    return out, float(focal.value), _framing(framing)


def measure_framing(pose: ArrayLike, camera: ArrayLike, intrinsics: Optional[Intrinsics] = None) -> Framing:
    """What ``camera`` (6,) shows of ``pose`` ((21, 6) or (126,)): the shot size, headroom, lead room and any
    joint-line cut (:class:`Framing`), for any camera (a trajectory's, G's, your own)."""
    p, c = _floats(pose, _POSE, "pose"), _floats(camera, _CAMERA, "camera")
    framing = _n.cinecam_framing()
    _lib.cinecam_measure_framing(byref((intrinsics or Intrinsics())._native()), _ptr(p), p.size, _ptr(c), c.size,
                                 byref(framing))
    return _framing(framing)


__all__ += ["Framing", "ShotSize", "frame_shot", "measure_framing"]
# --- end shot sizes ---
