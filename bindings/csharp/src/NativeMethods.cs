// Raw layer: a verbatim, hand-written mirror of include/cinecam.h. Names, field order and
// values are the header's so that tests/DriftTest.cs can check them mechanically; use the
// idiomatic layer (Cinecam.cs) unless you need the exact C call.
//
// Rules (keep them when adding a function):
// - Cdecl, ExactSpelling, blittable types only: float/uint/byte/UIntPtr, pointers, and
//   SafeHandle subclasses for opaque handles (the marshaller keeps a handle alive for the call).
// - `const struct H *` -> H handle; `struct H **` -> `out H`; `struct H *` (free) -> IntPtr;
//   `struct H *` in any other function (a mutable handle such as a stream) -> H handle.
// - Other pointers stay pointers (`float *` -> float*), fixed C arrays become fixed buffers.
// - No delegates or function pointers, so IL2CPP and old Mono compile it unchanged.
using System;
using System.Runtime.InteropServices;
using Microsoft.Win32.SafeHandles;

namespace Cinecam.Native
{
    /// <summary>The status every fallible C function returns (the C enum, value for value). After anything but
    /// <see cref="CINECAM_STATUS_OK"/>, <c>cinecam_last_error_message</c> says what was wrong, on the calling thread only.</summary>
    public enum cinecam_status : int
    {
        /// <summary>Success; the thread's error message is cleared.</summary>
        CINECAM_STATUS_OK = 0,
        /// <summary>A required pointer was NULL.</summary>
        CINECAM_STATUS_NULL_POINTER = 1,
        /// <summary>A buffer has the wrong number of elements (e.g. a camera that is not 6 floats, a pose that is not 126).</summary>
        CINECAM_STATUS_INVALID_LENGTH = 2,
        /// <summary>A value is outside its documented range (intrinsics, options, emotion, style, dt, precision).</summary>
        CINECAM_STATUS_INVALID_ARGUMENT = 3,
        /// <summary>NaN or infinity in an input (or a network whose weights overflow on this input).</summary>
        CINECAM_STATUS_NON_FINITE = 4,
        /// <summary>Malformed scene JSON, BVH or weight file; the message names the place.</summary>
        CINECAM_STATUS_PARSE_ERROR = 5,
        /// <summary>No joint of the actor is on frame from the given camera, so there is nothing to adjust.</summary>
        CINECAM_STATUS_NO_JOINT_ON_FRAME = 6,
        /// <summary>The output buffer is too small (or NULL, for a size query); the required size was written.</summary>
        CINECAM_STATUS_BUFFER_TOO_SMALL = 7,
        /// <summary>The caller was built against another ABI version than the loaded library.</summary>
        CINECAM_STATUS_ABI_MISMATCH = 8,
        /// <summary>Not available in this build (e.g. no trained ψ or G embedded).</summary>
        CINECAM_STATUS_NOT_AVAILABLE = 9,
        /// <summary>A bug in cinecam; the call had no effect and the library stays usable. Please report the message.</summary>
        CINECAM_STATUS_INTERNAL_ERROR = 10,
    }

    /// <summary>The C <c>cinecam_intrinsics</c>: a physical camera like Unity's. Get valid values from
    /// <c>cinecam_intrinsics_default</c>; an all-zero struct is refused with <see cref="cinecam_status.CINECAM_STATUS_INVALID_ARGUMENT"/>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_intrinsics
    {
        /// <summary>Focal length, millimetres (&gt; 0; default 35).</summary>
        public float focal_length_mm;
        /// <summary>Sensor width, millimetres (&gt; 0; default 36).</summary>
        public float sensor_width_mm;
        /// <summary>Sensor height, millimetres (&gt; 0; default 24).</summary>
        public float sensor_height_mm;
        /// <summary>Image width, pixels (1 to 16384; default 1920).</summary>
        public uint width_px;
        /// <summary>Image height, pixels (1 to 16384; default 1080).</summary>
        public uint height_px;
        /// <summary>0 vertical, 1 horizontal (Unity's default), 2 fill, 3 overscan (docs/CONVENTIONS.md).</summary>
        public uint gate_fit;
        /// <summary>Near clip, metres (&gt; 0; default 0.1): nearer joints count as off frame.</summary>
        public float near_clip_m;
    }

    /// <summary>The C <c>cinecam_adjust_options</c>: options of the composition analysis and the exact adjuster. Get
    /// the defaults from <c>cinecam_adjust_options_default</c> (or pass NULL); out-of-range values give
    /// <see cref="cinecam_status.CINECAM_STATUS_INVALID_ARGUMENT"/>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_adjust_options
    {
        /// <summary>σ of the body-centre weights around the torso, metres (&gt; 0; default 0.35).</summary>
        public float body_sigma_m;
        /// <summary>Head-minus-hips height at or above which the actor counts as standing, metres (default 0.35).</summary>
        public float lie_threshold_m;
        /// <summary>Largest camera translation the adjuster may use, metres (≥ 0; default 2).</summary>
        public float max_translation_m;
        /// <summary>Distance from a third's line still counted as on it, pixels (&gt; 0; default 0.05).</summary>
        public float tolerance_px;
        /// <summary>Minimum distance from the camera to any joint and to the ground, metres (≥ 0; default 0.25; 0 turns the check off).</summary>
        public float clearance_m;
    }

    /// <summary>The C <c>cinecam_composition</c>: the composition of one pose seen from one camera.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct cinecam_composition
    {
        /// <summary>Weighted mean of the on-frame joints (u right, v down), pixels; valid only if <see cref="has_body_centre"/> is 1.</summary>
        public fixed float body_centre_px[2];
        /// <summary>Algorithm 1's two alignment candidates (u1, v1, u2, v2), pixels; equal when one line applies.</summary>
        public fixed float candidates_px[4];
        /// <summary>RoTSft: distance of the body centre to the nearer candidate, pixels (−1 without a centre).</summary>
        public float rotsft_px;
        /// <summary>Angle about +Y from the actor's facing to the camera, degrees in [0, 360).</summary>
        public float relative_angle_deg;
        /// <summary>Head height minus hips height, metres.</summary>
        public float head_pelvis_height_m;
        /// <summary>How many of the 21 joints are on frame.</summary>
        public uint visible_count;
        /// <summary>1 if joint j (HumanBodyBones order, docs/CONVENTIONS.md) is on frame, else 0.</summary>
        public fixed byte visible[21];
        /// <summary>1 when there is a body centre (some weighted joint is on frame), so it and RoTSft are valid.</summary>
        public byte has_body_centre;
        /// <summary>1 standing (head-minus-hips ≥ <c>lie_threshold_m</c>), 0 lying.</summary>
        public byte standing;
        /// <summary>0 front, 1 right, 2 back, 3 left.</summary>
        public byte shot_side;
    }

    /// <summary>The C <c>cinecam_adjust_report</c>: what one adjustment achieved (the paper's Table I metrics).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_adjust_report
    {
        /// <summary>RoTSft of the input camera, pixels (−1 without a body centre).</summary>
        public float rotsft_before_px;
        /// <summary>RoTSft of the adjusted camera, pixels (−1 without a body centre).</summary>
        public float rotsft_after_px;
        /// <summary>How far the camera moved, metres.</summary>
        public float adjdis_m;
        /// <summary>Share of the 21 joints whose visibility is unchanged, percent.</summary>
        public float visacc_pct;
        /// <summary>λ-weighted aesthetic loss L_aes of the result (docs/CONVENTIONS.md).</summary>
        public float aesthetic_loss;
        /// <summary>0 unchanged, 1 pan/tilt, 2 pan/tilt + roll, 3 dolly/truck/crane + pan/tilt, 4 partial, 5 the network ψ.</summary>
        public uint method;
        /// <summary>1 when the centre is on its line and every joint kept its visibility.</summary>
        public byte solved;
    }

    /// <summary>The C <c>cinecam_scene_info</c>: what <c>cinecam_scene_get_info</c> reports about a parsed scene.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct cinecam_scene_info
    {
        /// <summary>Frames of the actor (T ≥ 1).</summary>
        public UIntPtr frame_count;
        /// <summary>Frames per second of the scene.</summary>
        public float fps;
        /// <summary>The scene's emotion E (0.05 to 3; below 1 relaxed, above 1 tense).</summary>
        public float emotion;
        /// <summary>The rough initial camera [x, y, z, yaw, pitch, roll] (metres, degrees).</summary>
        public fixed float camera[6];
        /// <summary>The scene's camera intrinsics.</summary>
        public cinecam_intrinsics intrinsics;
    }

    /// <summary>Owns a `cinecam_exact_adjustor *`; freed by Dispose or, failing that, the finalizer.</summary>
    public sealed class cinecam_exact_adjustor : SafeHandleZeroOrMinusOneIsInvalid
    {
        /// <summary>Public for the marshaller, which makes one for <c>cinecam_exact_adjustor_new</c>'s <c>out</c>; one made by hand holds no pointer.</summary>
        public cinecam_exact_adjustor() : base(true) { }

        /// <summary>Frees the native object; SafeHandle calls it once, on Dispose or from the finalizer.</summary>
        /// <returns>Always true: the free functions cannot fail.</returns>
        protected override bool ReleaseHandle()
        {
            NativeMethods.cinecam_exact_adjustor_free(handle);
            HandleCounter.Released();
            return true;
        }
    }

    /// <summary>Owns a `cinecam_scene *`; freed by Dispose or, failing that, the finalizer.</summary>
    public sealed class cinecam_scene : SafeHandleZeroOrMinusOneIsInvalid
    {
        /// <summary>Public for the marshaller, which makes one for a scene constructor's <c>out</c>; one made by hand holds no pointer.</summary>
        public cinecam_scene() : base(true) { }

        /// <summary>Frees the native object; SafeHandle calls it once, on Dispose or from the finalizer.</summary>
        /// <returns>Always true: the free functions cannot fail.</returns>
        protected override bool ReleaseHandle()
        {
            NativeMethods.cinecam_scene_free(handle);
            HandleCounter.Released();
            return true;
        }
    }

    // --- networks (ψ, G, streams): handles ---------------------------------------------------
    // Not sealed: the idiomatic Cinecam.Adjustor, Cinecam.Generator and Cinecam.GeneratorStream derive
    // from them and adopt the handle a `new` function returned (AdoptFrom), so they are SafeHandles too.

    /// <summary>What the adoptable handles share: taking over a freshly returned pointer, and counting
    /// creations and releases for the leak tests. Each subclass names only its free function.</summary>
    public abstract class AdoptableHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        /// <summary>An empty (invalid) handle that owns what it is given: the marshaller fills it from an <c>out</c>
        /// parameter, or <see cref="AdoptFrom"/> moves a pointer into it.</summary>
        protected AdoptableHandle() : base(true) { }

        /// <summary>Takes over <paramref name="other"/>'s pointer; <paramref name="other"/> is left closed without freeing it.</summary>
        protected internal void AdoptFrom(AdoptableHandle other)
        {
            SetHandle(other.handle);
            other.SetHandleAsInvalid();
            HandleCounter.Created();
        }

        /// <summary>Calls the C free function for this handle's type; runs once, from <see cref="ReleaseHandle"/>.</summary>
        /// <param name="pointer">The owned pointer, never NULL.</param>
        protected abstract void Free(IntPtr pointer);

        /// <summary>Frees the native object; SafeHandle calls it once, on Dispose or from the finalizer.</summary>
        /// <returns>Always true: the free functions cannot fail.</returns>
        protected override bool ReleaseHandle()
        {
            Free(handle);
            HandleCounter.Released();
            return true;
        }
    }

    /// <summary>Owns a `cinecam_adjustor *` (the network ψ); freed by Dispose or, failing that, the finalizer.</summary>
    public class cinecam_adjustor : AdoptableHandle
    {
        /// <summary>A NULL handle, for the optional `adjustor` of cinecam_generate (a null SafeHandle cannot be marshalled).</summary>
        public static readonly cinecam_adjustor Null = new cinecam_adjustor();

        /// <summary>Frees ψ with <c>cinecam_adjustor_free</c>.</summary>
        /// <param name="pointer">The owned pointer.</param>
        protected override void Free(IntPtr pointer) { NativeMethods.cinecam_adjustor_free(pointer); }
    }

    /// <summary>Owns a `cinecam_generator *` (the network G). Streams made from it outlive it (they share the weights).</summary>
    public class cinecam_generator : AdoptableHandle
    {
        /// <summary>Frees G with <c>cinecam_generator_free</c>; streams made from it keep working.</summary>
        /// <param name="pointer">The owned pointer.</param>
        protected override void Free(IntPtr pointer) { NativeMethods.cinecam_generator_free(pointer); }
    }

    /// <summary>Owns a `cinecam_stream *` (G frame by frame); one thread at a time.</summary>
    public class cinecam_stream : AdoptableHandle
    {
        /// <summary>Frees the stream with <c>cinecam_stream_free</c>.</summary>
        /// <param name="pointer">The owned pointer.</param>
        protected override void Free(IntPtr pointer) { NativeMethods.cinecam_stream_free(pointer); }
    }

    /// <summary>Owns a `cinecam_trajectory *`; freed by Dispose or, failing that, the finalizer.</summary>
    public sealed class cinecam_trajectory : SafeHandleZeroOrMinusOneIsInvalid
    {
        /// <summary>Public for the marshaller, which makes one for <c>cinecam_trajectory_new</c>'s <c>out</c>; one made by hand holds no pointer.</summary>
        public cinecam_trajectory() : base(true) { }

        /// <summary>Frees the native object; SafeHandle calls it once, on Dispose or from the finalizer.</summary>
        /// <returns>Always true: the free functions cannot fail.</returns>
        protected override bool ReleaseHandle()
        {
            NativeMethods.cinecam_trajectory_free(handle);
            HandleCounter.Released();
            return true;
        }
    }

    /// <summary>Owns a `cinecam_generator_live_stream *` (G live at any host frame rate); freed by Dispose or, failing that, the finalizer.</summary>
    public sealed class cinecam_generator_live_stream : SafeHandleZeroOrMinusOneIsInvalid
    {
        /// <summary>Public for the marshaller, which makes one for <c>cinecam_generator_live_stream_new</c>'s <c>out</c>; one made by hand holds no pointer.</summary>
        public cinecam_generator_live_stream() : base(true) { }

        /// <summary>Frees the native object; SafeHandle calls it once, on Dispose or from the finalizer.</summary>
        /// <returns>Always true: the free functions cannot fail.</returns>
        protected override bool ReleaseHandle()
        {
            NativeMethods.cinecam_generator_live_stream_free(handle);
            HandleCounter.Released();
            return true;
        }
    }

    /// <summary>Owns a `cinecam_director_stream *`; freed by Dispose or, failing that, the finalizer.</summary>
    public sealed class cinecam_director_stream : SafeHandleZeroOrMinusOneIsInvalid
    {
        /// <summary>Public for the marshaller, which makes one for <c>cinecam_director_stream_new</c>'s <c>out</c>; one made by hand holds no pointer.</summary>
        public cinecam_director_stream() : base(true) { }

        /// <summary>Frees the native object; SafeHandle calls it once, on Dispose or from the finalizer.</summary>
        /// <returns>Always true: the free functions cannot fail.</returns>
        protected override bool ReleaseHandle()
        {
            NativeMethods.cinecam_director_stream_free(handle);
            HandleCounter.Released();
            return true;
        }
    }

    /// <summary>Counts native handles that are alive, so hosts and tests can spot leaks.</summary>
    public static class HandleCounter
    {
        static long live;

        /// <summary>Handles made by the Cinecam classes and not yet released. Raw handles returned straight from
        /// <see cref="NativeMethods"/> are counted only when released, so the count is exact only if you stay with the Cinecam classes.</summary>
        public static long Live { get { return System.Threading.Interlocked.Read(ref live); } }

        internal static void Created() { System.Threading.Interlocked.Increment(ref live); }

        internal static void Released() { System.Threading.Interlocked.Decrement(ref live); }
    }

    /// <summary>The C functions of include/cinecam.h, one <c>DllImport</c> each, names and parameters as in the header.
    /// Sizes are element counts (<c>UIntPtr</c> for <c>size_t</c>); pointers must be valid for the length passed with them.
    /// Every function that returns <see cref="cinecam_status"/> reports failure only through it: read
    /// <c>cinecam_last_error_message</c> on the same thread right after. The first call loads the library and, if it
    /// is missing, throws a <see cref="DllNotFoundException"/> (inside a TypeInitializationException) that says where it was looked for.</summary>
    public static unsafe class NativeMethods
    {
#if UNITY_IOS && !UNITY_EDITOR
        /// <summary>The library name given to DllImport: statically linked on iOS.</summary>
        public const string Library = "__Internal";
#else
        /// <summary>The library name given to DllImport: the runtime maps it to libcinecam.so, cinecam.dll or libcinecam.dylib.</summary>
        public const string Library = "cinecam";
#endif

        /// <summary>Loads the library before the first call, so a missing one fails with where it
        /// is looked for and how to fix it, rather than a bare DllNotFoundException("cinecam").</summary>
        static NativeMethods()
        {
            try
            {
                cinecam_abi_version();
            }
            catch (DllNotFoundException e)
            {
                throw new DllNotFoundException(
                    "cinecam: the native library '" + Library + "' was not found (libcinecam.so on Linux, cinecam.dll on Windows, " +
                    "libcinecam.dylib on macOS). It is looked for next to the program (in Unity: the package's Plugins folder " +
                    "for this platform), then on the system's library path (LD_LIBRARY_PATH, PATH or DYLD_LIBRARY_PATH). " +
                    "Build it with `cargo build --release -p cinecam` and copy it there, or add its folder to that variable. (" +
                    e.Message + ")", e);
            }
        }

        /// <summary>Major version of the header these bindings mirror.</summary>
        public const uint CINECAM_VERSION_MAJOR = 0;
        /// <summary>Minor version of the header these bindings mirror.</summary>
        public const uint CINECAM_VERSION_MINOR = 1;
        /// <summary>Patch version of the header these bindings mirror.</summary>
        public const uint CINECAM_VERSION_PATCH = 0;
        /// <summary>The ABI these bindings were written for; pass it to <c>cinecam_check_abi</c>. Bumped on every
        /// incompatible change of a signature, struct layout or enum value.</summary>
        public const uint CINECAM_ABI_VERSION = 1;
        /// <summary>Joints in a pose (Unity's HumanBodyBones subset, docs/CONVENTIONS.md).</summary>
        public const uint CINECAM_JOINT_COUNT = 21;
        /// <summary>Floats in one pose: 21 joints × [x, y, z, yaw, pitch, roll].</summary>
        public const uint CINECAM_POSE_FLOATS = 126;
        /// <summary>Floats in one placement (a camera): [x, y, z, yaw, pitch, roll], metres and degrees.</summary>
        public const uint CINECAM_PLACEMENT_FLOATS = 6;
        /// <summary><c>method</c> of a report from <c>cinecam_exact_adjust_zoom</c> when it changed the focal length.</summary>
        public const uint CINECAM_ADJUST_METHOD_ZOOM = 6;
        /// <summary>Floats per baked key: time, x, y, z, yaw, pitch, roll, then the six slopes per second.</summary>
        public const uint CINECAM_BAKED_KEY_FLOATS = 13;
        // --- networks (ψ, G, streams): constants ---
        /// <summary><c>precision</c> of <c>cinecam_generator_with_precision</c>: the recurrent weights as trained (f32).</summary>
        public const uint CINECAM_PRECISION_F32 = 0;
        /// <summary><c>precision</c> of <c>cinecam_generator_with_precision</c>: the GRU's recurrent weights rounded to bfloat16
        /// (arithmetic stays f32).</summary>
        public const uint CINECAM_PRECISION_BF16 = 1;
        /// <summary><c>flags</c> bit of <c>cinecam_generate</c>: adjust the start camera onto a third first, with the given ψ or,
        /// when it is NULL, the exact adjuster.</summary>
        public const uint CINECAM_GENERATE_ADJUST = 1;
        /// <summary><c>method</c> of a report from <c>cinecam_adjust</c>: the network ψ.</summary>
        public const uint CINECAM_ADJUST_METHOD_NETWORK = 5;
        // --- shot sizes: constants ---
        /// <summary><c>size</c> of <c>cinecam_frame_shot</c>: keep the camera's own size (the camera is returned as given).
        /// In <see cref="cinecam_framing.size"/>: no size applies (the eyes are off frame, or a lying actor is cut).</summary>
        public const uint CINECAM_SHOT_KEEP = 0;
        /// <summary>Shot size: the whole body with room around it.</summary>
        public const uint CINECAM_SHOT_LONG = 1;
        /// <summary>Shot size: head to feet with a little room.</summary>
        public const uint CINECAM_SHOT_FULL = 2;
        /// <summary>Shot size: cut above the knees.</summary>
        public const uint CINECAM_SHOT_MEDIUM_LONG = 3;
        /// <summary>Shot size: the waist in, cut just below the hip line.</summary>
        public const uint CINECAM_SHOT_MEDIUM = 4;
        /// <summary>Shot size: cut at mid-chest.</summary>
        public const uint CINECAM_SHOT_MEDIUM_CLOSE = 5;
        /// <summary>Shot size: head and shoulders.</summary>
        public const uint CINECAM_SHOT_CLOSE_UP = 6;

        // Version and errors
        /// <summary>The library version, e.g. "0.1.0": a static NUL-terminated string the library owns (never free it).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern IntPtr cinecam_version();

        /// <summary>The ABI version the loaded library was built with; compare with <see cref="CINECAM_ABI_VERSION"/>.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern uint cinecam_abi_version();

        /// <summary><see cref="cinecam_status.CINECAM_STATUS_ABI_MISMATCH"/> unless <paramref name="expected"/> (pass
        /// <see cref="CINECAM_ABI_VERSION"/>) is the loaded library's ABI.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_check_abi(uint expected);

        /// <summary>The message of the last failed call on this thread ("" after a success): UTF-8 owned by the library,
        /// valid only until the next cinecam call on the same thread, so copy it at once; never free it.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern IntPtr cinecam_last_error_message();

        // Intrinsics and options
        /// <summary>Writes the default intrinsics: 35 mm, 36×24 mm sensor, 1920×1080, horizontal fit, near clip 0.1 m.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_intrinsics_default(cinecam_intrinsics* @out);

        /// <summary>Vertical and horizontal field of view, degrees (Unity's Camera.fieldOfView is the vertical one);
        /// <see cref="cinecam_status.CINECAM_STATUS_INVALID_ARGUMENT"/> for degenerate intrinsics.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_intrinsics_fov(cinecam_intrinsics* intrinsics, float* out_vertical_deg, float* out_horizontal_deg);

        /// <summary>Writes the default adjustment options.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjust_options_default(cinecam_adjust_options* @out);

        // Projection and composition
        /// <summary>Projects the 21 joints of a pose (126 floats) through a camera (6 floats): 42 floats (u, v per joint,
        /// pixels, top-left origin) to <paramref name="out_uv"/> and 21 bytes (1 on frame) to <paramref name="out_visible"/>.
        /// Joints behind the camera get (0, 0).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_project_pose(cinecam_intrinsics* intrinsics, float* camera, UIntPtr camera_len,
            float* pose, UIntPtr pose_len, float* out_uv, UIntPtr out_uv_len, byte* out_visible, UIntPtr out_visible_len);

        /// <summary>Body centre, visibility, shot side and Algorithm 1's candidates for a pose and a camera;
        /// <paramref name="options"/> may be NULL for the defaults.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_evaluate_composition(cinecam_intrinsics* intrinsics, float* camera, UIntPtr camera_len,
            float* pose, UIntPtr pose_len, cinecam_adjust_options* options, cinecam_composition* @out);

        // Exact adjustment
        /// <summary>Creates an exact adjuster (<paramref name="options"/> NULL for the defaults). The caller owns the
        /// handle: Dispose frees it. Out-of-range options give INVALID_ARGUMENT and an invalid handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_exact_adjustor_new(cinecam_adjust_options* options, out cinecam_exact_adjustor @out);

        /// <summary>Frees an exact adjuster; NULL is ignored. Only <see cref="cinecam_exact_adjustor"/> calls it: freeing a
        /// handle's pointer yourself frees it twice.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_exact_adjustor_free(IntPtr adjustor);

        /// <summary>Moves a camera (6 floats) as little as possible so the body centre of a pose (126 floats) lies on its
        /// rule-of-thirds line with every joint's visibility kept. <paramref name="out_camera"/> (6 floats) may be the
        /// camera's memory; <paramref name="out_report"/> may be NULL. NO_JOINT_ON_FRAME when the camera sees no joint,
        /// INVALID_ARGUMENT when it is closer than <c>clearance_m</c> to a joint.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_exact_adjust(cinecam_exact_adjustor adjustor, cinecam_intrinsics* intrinsics,
            float* camera, UIntPtr camera_len, float* pose, UIntPtr pose_len, float* out_camera, UIntPtr out_camera_len,
            cinecam_adjust_report* out_report);

        /// <summary>As <see cref="cinecam_exact_adjust"/>, and when pan/tilt and roll cannot keep every joint's visibility the
        /// adjuster may zoom: the focal length in [<paramref name="focal_min_mm"/>, <paramref name="focal_max_mm"/>]
        /// (1 &lt;= min &lt;= max &lt;= 2000, else INVALID_ARGUMENT) nearest the intrinsics' one, tried before any
        /// dolly/truck/crane. Writes the camera to <paramref name="out_camera"/> (6 floats) and its focal length (mm) to
        /// <paramref name="out_focal_length_mm"/> (the intrinsics' own unless it zoomed; then the report's <c>method</c> is
        /// <see cref="CINECAM_ADJUST_METHOD_ZOOM"/>); <paramref name="out_report"/> may be NULL.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_exact_adjust_zoom(cinecam_exact_adjustor adjustor, cinecam_intrinsics* intrinsics,
            float* camera, UIntPtr camera_len, float* pose, UIntPtr pose_len, float focal_min_mm, float focal_max_mm,
            float* out_camera, UIntPtr out_camera_len, float* out_focal_length_mm, cinecam_adjust_report* out_report);

        // Scenes and trajectories as JSON
        /// <summary>Parses a scene (docs/SCENE_FORMAT.md) from <paramref name="json_len"/> bytes of UTF-8, no terminator
        /// needed; PARSE_ERROR names the place. The caller owns the handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_from_json(byte* json, UIntPtr json_len, out cinecam_scene @out);

        /// <summary>Frees a scene; NULL is ignored. Only <see cref="cinecam_scene"/> calls it.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_scene_free(IntPtr scene);

        /// <summary>Frame count, fps, emotion, initial camera and intrinsics of a scene.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_get_info(cinecam_scene scene, cinecam_scene_info* @out);

        /// <summary>Copies the actor's frames into <paramref name="out"/>, which must hold exactly frame_count × 126 floats.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_get_frames(cinecam_scene scene, float* @out, UIntPtr out_len);

        /// <summary>Writes a trajectory JSON (cameras, frame_count × 6 floats, plus per-frame composition metrics) and a NUL.
        /// <paramref name="out_len"/> receives the JSON's length in bytes without the NUL; with <paramref name="buffer"/> NULL or
        /// shorter than that plus 1, returns BUFFER_TOO_SMALL and leaves the buffer untouched: call once to size, again to fill.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_to_json(cinecam_scene scene, float* cameras, UIntPtr cameras_len,
            byte* buffer, UIntPtr buffer_len, UIntPtr* out_len);

        // --- networks (ψ, G, streams) ------------------------------------------------------------
        /// <summary>The trained ψ compiled into the library; NOT_AVAILABLE if this build has none. The caller owns the handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjustor_new_default(out cinecam_adjustor @out);

        /// <summary>ψ from a safetensors weight file in memory (docs/MODELS.md); the bytes are only read during the call.
        /// PARSE_ERROR or NON_FINITE for a bad file (docs/ERRORS.md row 18).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjustor_new_from_bytes(byte* bytes, UIntPtr len, out cinecam_adjustor @out);

        /// <summary>ψ from a weight file on disk; <paramref name="path"/> is NUL-terminated UTF-8.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjustor_new_from_file(byte* path, out cinecam_adjustor @out);

        /// <summary>Frees ψ; NULL is ignored. Only <see cref="cinecam_adjustor"/> calls it.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_adjustor_free(IntPtr adjustor);

        /// <summary>ψ's metadata (architecture, provenance) as JSON, with the size-query convention of
        /// <c>cinecam_trajectory_to_json</c>.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjustor_metadata_json(cinecam_adjustor adjustor, byte* buffer, UIntPtr buffer_len, UIntPtr* out_len);

        /// <summary>ψ's rule-of-thirds adjustment of a camera (6 floats) for a pose (126 floats);
        /// <paramref name="out_report"/> may be NULL, its <c>method</c> is <see cref="CINECAM_ADJUST_METHOD_NETWORK"/>.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjust(cinecam_adjustor adjustor, cinecam_intrinsics* intrinsics,
            float* camera, UIntPtr camera_len, float* pose, UIntPtr pose_len, float* out_camera, UIntPtr out_camera_len,
            cinecam_adjust_report* out_report);

        /// <summary>ψ over <paramref name="count"/> (pose, camera) pairs: cameras count × 6, poses count × 126, out_cameras count × 6 floats.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjust_batch(cinecam_adjustor adjustor, cinecam_intrinsics* intrinsics, UIntPtr count,
            float* cameras, UIntPtr cameras_len, float* poses, UIntPtr poses_len, float* out_cameras, UIntPtr out_cameras_len);

        /// <summary>The trained G compiled into the library; NOT_AVAILABLE if this build has none. The caller owns the handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_new_default(out cinecam_generator @out);

        /// <summary>G from a safetensors weight file in memory; the bytes are only read during the call.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_new_from_bytes(byte* bytes, UIntPtr len, out cinecam_generator @out);

        /// <summary>G from a weight file on disk; <paramref name="path"/> is NUL-terminated UTF-8.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_new_from_file(byte* path, out cinecam_generator @out);

        /// <summary>Frees G; NULL is ignored; streams made from it stay valid. Only <see cref="cinecam_generator"/> calls it.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_generator_free(IntPtr generator);

        /// <summary>A new G with these weights and its recurrent weights stored at <paramref name="precision"/>
        /// (<see cref="CINECAM_PRECISION_F32"/> or <see cref="CINECAM_PRECISION_BF16"/>); the original is unchanged.
        /// INVALID_ARGUMENT for bf16 back to f32 (the rounded weights cannot be restored).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_with_precision(cinecam_generator generator, uint precision, out cinecam_generator @out);

        /// <summary>G's metadata as JSON, with the size-query convention of <c>cinecam_trajectory_to_json</c>.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_metadata_json(cinecam_generator generator, byte* buffer, UIntPtr buffer_len, UIntPtr* out_len);

        /// <summary>A camera per frame of <paramref name="motion"/> (T × 126 floats) into <paramref name="out_cameras"/> (T × 6);
        /// <paramref name="emotion"/> holds 1 or T values. With <see cref="CINECAM_GENERATE_ADJUST"/> in <paramref name="flags"/>
        /// the start camera is first adjusted by <paramref name="adjustor"/> (ψ) or, for <see cref="cinecam_adjustor.Null"/>, the
        /// exact adjuster. The same inputs and seed give bit-identical output.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generate(cinecam_generator generator, cinecam_adjustor adjustor, cinecam_intrinsics* intrinsics,
            float* motion, UIntPtr motion_len, float* emotion, UIntPtr emotion_len, float* camera, UIntPtr camera_len,
            ulong seed, uint flags, float* out_cameras, UIntPtr out_cameras_len);

        /// <summary><paramref name="batch"/> shots of <paramref name="frames"/> frames: motion batch × frames × 126, emotions one per
        /// shot, cameras batch × 6, out_cameras batch × frames × 6; shot k uses seed + k. <paramref name="threads"/> 0 or 1 runs on
        /// the calling thread only.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generate_batch(cinecam_generator generator, cinecam_adjustor adjustor, cinecam_intrinsics* intrinsics,
            UIntPtr batch, UIntPtr frames, float* motion, UIntPtr motion_len, float* emotions, UIntPtr emotions_len,
            float* cameras, UIntPtr cameras_len, ulong seed, uint flags, uint threads, float* out_cameras, UIntPtr out_cameras_len);

        /// <summary>G frame by frame from an already adjusted start camera (6 floats): push one pose per 30 fps model
        /// frame and get the camera <c>cinecam_generate</c> gives for the same frames and seed. The caller owns the handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_stream_new(cinecam_generator generator, float* camera, UIntPtr camera_len,
            float emotion, ulong seed, out cinecam_stream @out);

        /// <summary>The camera (6 floats) for the next pose (126 floats). One thread at a time.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_stream_push(cinecam_stream stream, float* pose, UIntPtr pose_len, float* out_camera, UIntPtr out_camera_len);

        /// <summary>Starts the stream over: the next pose is frame 0 of a new shot.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_stream_reset(cinecam_stream stream);

        /// <summary>Frees a stream; NULL is ignored. Only <see cref="cinecam_stream"/> calls it.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_stream_free(IntPtr stream);
        // --- end networks ---

        // Live loop: trajectories and director streams
        /// <summary>A trajectory through <paramref name="cameras"/> (T × 6 floats, T ≥ 1) spaced 1/<paramref name="fps"/> s
        /// apart: positions on a C1 Catmull-Rom spline, rotations on a quaternion spline. The caller owns the handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_new(float* cameras, UIntPtr cameras_len, float fps, out cinecam_trajectory @out);

        /// <summary>Frees a trajectory; NULL is ignored. Only <see cref="cinecam_trajectory"/> calls it.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_trajectory_free(IntPtr trajectory);

        /// <summary>Seconds from the first camera to the last: (T − 1) / fps.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_duration(cinecam_trajectory trajectory, double* out_seconds);

        /// <summary>The camera (6 floats) at <paramref name="time_s"/> seconds, the same bits whatever was sampled before;
        /// held at the first and last cameras outside [0, duration].</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_sample(cinecam_trajectory trajectory, double time_s, float* out_camera,
            UIntPtr out_camera_len);

        /// <summary>Keyframes sampled at <paramref name="rate_hz"/>, keeping only those that cubic Hermite curves through the others
        /// (Unity's AnimationCurve) cannot reproduce within <paramref name="pos_tol_m"/> metres and <paramref name="angle_tol_deg"/>
        /// degrees; <see cref="CINECAM_BAKED_KEY_FLOATS"/> floats a key. Size query as <c>cinecam_trajectory_to_json</c>, in keys.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_bake(cinecam_trajectory trajectory, float rate_hz, float pos_tol_m,
            float angle_tol_deg, float* out_keys, UIntPtr out_keys_len, UIntPtr* out_key_count);

        /// <summary>The reference director live: starts from <paramref name="camera"/> (6 floats) at the constant
        /// <paramref name="emotion"/> (0.05 to 3) in <paramref name="style"/> 0..5 (steady, handheld, push-in, lateral-track,
        /// orbit-drift, crane); <paramref name="duration_s"/> is the expected shot length for the eased moves (0: 5 s).
        /// The caller owns the handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_director_stream_new(cinecam_intrinsics* intrinsics, float* camera, UIntPtr camera_len,
            float emotion, uint style, ulong seed, float duration_s, out cinecam_director_stream @out);

        /// <summary>Frees a director stream; NULL is ignored. Only <see cref="cinecam_director_stream"/> calls it.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_director_stream_free(IntPtr stream);

        /// <summary>One host frame: the pose (126 floats) and <paramref name="dt_s"/>, seconds since the previous push
        /// (ignored on the first); writes the camera (6 floats) from one model step ago. dt NaN: NON_FINITE, negative:
        /// INVALID_ARGUMENT (nothing changes); 0: the last camera again; over 0.5 s: a restart from the last camera.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_director_stream_push(cinecam_director_stream stream, float* pose, UIntPtr pose_len,
            float dt_s, float* out_camera, UIntPtr out_camera_len);

        /// <summary>A cut: the next push starts again from <paramref name="camera"/> (6 floats) or, when it is NULL, from the
        /// camera the stream was made with.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_director_stream_reset(cinecam_director_stream stream, float* camera, UIntPtr camera_len);

        /// <summary>How far the returned camera lags the host's time, seconds: one director step (1/30 s).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_director_stream_latency(cinecam_director_stream stream, double* out_seconds);

        // Whole shots: BVH import, the reference director on arrays, a scene's screenplay
        /// <summary>A scene from BVH bytes (Unity, Mixamo, CMU, Daz, Bandai, LAFAN1 rigs) retargeted to the 21 joints,
        /// resampled to <paramref name="fps"/> (0 for 30), the floor at y = 0, with a rough full-shot camera; PARSE_ERROR
        /// names the line. The caller owns the handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_from_bvh(byte* bytes, UIntPtr len, float fps, out cinecam_scene @out);

        /// <summary>The reference director on arrays: a camera per frame of <paramref name="motion"/> (T × 126) into
        /// <paramref name="out_cameras"/> (T × 6) from <paramref name="camera"/> as given; emotion 1 or T values,
        /// <paramref name="style_code"/> 0..5. Deterministic for a seed.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_direct(cinecam_intrinsics* intrinsics, float* motion, UIntPtr motion_len,
            float* emotion, UIntPtr emotion_len, float* camera, UIntPtr camera_len, uint style_code, ulong seed,
            float* out_cameras, UIntPtr out_cameras_len);

        /// <summary>Shoots a scene's whole screenplay with G (continuing or cutting per segment; cuts adjusted by ψ or,
        /// for <see cref="cinecam_adjustor.Null"/>, the exact adjuster); writes frame_count × 6 floats.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_generate(cinecam_generator generator, cinecam_adjustor adjustor, cinecam_scene scene,
            ulong seed, float* out_cameras, UIntPtr out_cameras_len);

        /// <summary>As <c>cinecam_scene_generate</c> with the reference director (<paramref name="style_code"/> 0..5) instead of G.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_direct(cinecam_adjustor adjustor, cinecam_scene scene, uint style_code, ulong seed,
            float* out_cameras, UIntPtr out_cameras_len);

        // Live loop: G streams
        /// <summary>G live: starts from <paramref name="camera"/> (6 floats) at the constant <paramref name="emotion"/>
        /// with noise from <paramref name="seed"/>; shares G's weights, so the generator may be freed afterwards.
        /// The caller owns the handle.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_live_stream_new(cinecam_generator generator, float* camera, UIntPtr camera_len,
            float emotion, ulong seed, out cinecam_generator_live_stream @out);

        /// <summary>Frees a G live stream; NULL is ignored. Only <see cref="cinecam_generator_live_stream"/> calls it.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_generator_live_stream_free(IntPtr stream);

        /// <summary>As <c>cinecam_director_stream_push</c> for G: one host frame in, G's camera one step ago out, same dt rules.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_live_stream_push(cinecam_generator_live_stream stream, float* pose, UIntPtr pose_len,
            float dt_s, float* out_camera, UIntPtr out_camera_len);

        /// <summary>As <c>cinecam_director_stream_reset</c> for G: a cut, from <paramref name="camera"/> or, when NULL, the first camera.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_live_stream_reset(cinecam_generator_live_stream stream, float* camera, UIntPtr camera_len);

        /// <summary>How far the returned camera lags the host's time, seconds: one G step (1/30 s).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_live_stream_latency(cinecam_generator_live_stream stream, double* out_seconds);

        // Keep-in-frame guard
        /// <summary>Writes the guard's defaults (the inner 90 % of the frame, a knee 3 % wide) to <paramref name="out"/>.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_keep_in_frame_options_default(cinecam_keep_in_frame_options* @out);

        /// <summary>The keep-in-frame guard on one camera: the smallest pan/tilt keeping the head and body centre of
        /// <paramref name="pose"/> in the safe area; <paramref name="options"/> may be NULL (defaults),
        /// <paramref name="out_pan_tilt_deg"/> NULL or 2 floats (pan positive right, tilt positive up).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_keep_in_frame(cinecam_intrinsics* intrinsics, cinecam_keep_in_frame_options* options,
            float* pose, UIntPtr pose_len, float* camera, UIntPtr camera_len, float* out_camera, UIntPtr out_camera_len, float* out_pan_tilt_deg);

        /// <summary>The guard on a whole trajectory in place (<paramref name="cameras"/> T × 6 for the T × 126 floats of
        /// <paramref name="motion"/>); refused input leaves the cameras as they were. <paramref name="out_report"/> may be NULL.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_keep_in_frame_trajectory(cinecam_intrinsics* intrinsics, cinecam_keep_in_frame_options* options,
            float* motion, UIntPtr motion_len, float* cameras, UIntPtr cameras_len, cinecam_keep_in_frame_report* out_report);

        // Shot sizes
        /// <summary>Frames <paramref name="camera"/> (6 floats) to shot <paramref name="size"/> (a <c>CINECAM_SHOT_*</c>) for
        /// <paramref name="pose"/> (126 floats): dollies it along its line and tilts it so the frame's edges fall where the size
        /// puts them, never on a joint line, its pan keeping the actor where the camera had it horizontally.
        /// <paramref name="focal_range_mm"/> is NULL (dolly only, the focal length kept) or 2 floats [min, max] (1–2000 mm)
        /// to zoom within first. <paramref name="out_camera"/> (6 floats) may equal camera; <paramref name="out_focal_length_mm"/>
        /// and <paramref name="out_framing"/> may be NULL. <c>CINECAM_SHOT_KEEP</c> returns the camera as given; a shot no camera
        /// can make gives INVALID_ARGUMENT saying what to change, and nothing is written.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_frame_shot(cinecam_intrinsics* intrinsics, float* pose, UIntPtr pose_len,
            float* camera, UIntPtr camera_len, uint size, float* focal_range_mm, float* out_camera, UIntPtr out_camera_len,
            float* out_focal_length_mm, cinecam_framing* out_framing);

        /// <summary>What <paramref name="camera"/> (6 floats) shows of <paramref name="pose"/> (126 floats): the shot size,
        /// headroom, lead room and any joint-line cut, written to <paramref name="out_framing"/>.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_measure_framing(cinecam_intrinsics* intrinsics, float* pose, UIntPtr pose_len,
            float* camera, UIntPtr camera_len, cinecam_framing* out_framing);

        /// <summary>What <c>cinecam shoot</c> and <c>cinecam adjust --shot</c> do to a rough camera, with the exact adjuster:
        /// <see cref="cinecam_frame_shot"/> to <paramref name="size"/> (a <c>CINECAM_SHOT_*</c>), then the thirds adjustment of
        /// <see cref="cinecam_exact_adjust"/>, a few passes (each pass sizes again from the adjusted camera). With
        /// <paramref name="focal_range_mm"/> (NULL or 2 floats [min, max], 1–2000 mm) both the sizing and the adjustment may zoom
        /// within it, as <see cref="cinecam_exact_adjust_zoom"/>. <c>CINECAM_SHOT_KEEP</c> is <c>cinecam_exact_adjust</c> (or
        /// <c>_zoom</c> with a range). <paramref name="out_camera"/> (6 floats) may equal camera; <paramref name="out_focal_length_mm"/>
        /// and <paramref name="out_report"/> (the last adjustment's) may be NULL. Refused shots as <c>cinecam_frame_shot</c>
        /// (INVALID_ARGUMENT saying what to change); nothing is written.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_exact_adjust_shot(cinecam_exact_adjustor adjustor, cinecam_intrinsics* intrinsics,
            float* camera, UIntPtr camera_len, float* pose, UIntPtr pose_len, uint size, float* focal_range_mm,
            float* out_camera, UIntPtr out_camera_len, float* out_focal_length_mm, cinecam_adjust_report* out_report);
    }

    /// <summary>The C <c>cinecam_keep_in_frame_options</c>: the guard's safe area and knee as fractions of the frame.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_keep_in_frame_options
    {
        /// <summary>Distance of the safe area from each frame edge (default 0.05: the inner 90 %); in [0, 0.4).</summary>
        public float margin;
        /// <summary>Width of the soft knee on each side of the safe edge (default 0.03); margin + knee &lt; 0.45.</summary>
        public float knee;
    }

    /// <summary>The C <c>cinecam_keep_in_frame_report</c>: what the guard did to a trajectory.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_keep_in_frame_report
    {
        /// <summary>Frames guarded.</summary>
        public uint frames;
        /// <summary>Frames it turned (by more than 0.001°).</summary>
        public uint corrected_frames;
        /// <summary>The largest turn, degrees.</summary>
        public float largest_correction_deg;
    }

    /// <summary>The C <c>cinecam_framing</c>: how a camera frames the actor (<c>cinecam_measure_framing</c>,
    /// <c>cinecam_frame_shot</c>). Byte for byte the C layout: 24 bytes, each flag padded to the next float.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_framing
    {
        /// <summary><c>CINECAM_SHOT_*</c>, or <c>CINECAM_SHOT_KEEP</c> (0) when no size applies.</summary>
        public uint size;
        /// <summary>1 when <see cref="headroom"/> applies (an upright actor whose crown is in front of the camera).</summary>
        public byte has_headroom;
        /// <summary>Room above the crown as a share of the frame height; negative when the crown is cut.</summary>
        public float headroom;
        /// <summary>1 when <see cref="lead_room"/> applies (the actor faces more than 20° off the camera's axis).</summary>
        public byte has_lead_room;
        /// <summary>Room ahead of the actor (the way it faces), body centre to frame edge, share of the width.</summary>
        public float lead_room;
        /// <summary>The joint (pose index) whose line (ankle, knee, waist = Hips, elbow) the bottom edge cuts at within 5 %
        /// of the frame height, or −1.</summary>
        public int cut_at_joint;
    }
}
