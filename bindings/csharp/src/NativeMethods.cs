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
    public enum cinecam_status : int
    {
        CINECAM_STATUS_OK = 0,
        CINECAM_STATUS_NULL_POINTER = 1,
        CINECAM_STATUS_INVALID_LENGTH = 2,
        CINECAM_STATUS_INVALID_ARGUMENT = 3,
        CINECAM_STATUS_NON_FINITE = 4,
        CINECAM_STATUS_PARSE_ERROR = 5,
        CINECAM_STATUS_NO_JOINT_ON_FRAME = 6,
        CINECAM_STATUS_BUFFER_TOO_SMALL = 7,
        CINECAM_STATUS_ABI_MISMATCH = 8,
        CINECAM_STATUS_NOT_AVAILABLE = 9,
        CINECAM_STATUS_INTERNAL_ERROR = 10,
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_intrinsics
    {
        public float focal_length_mm;
        public float sensor_width_mm;
        public float sensor_height_mm;
        public uint width_px;
        public uint height_px;
        public uint gate_fit;
        public float near_clip_m;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_adjust_options
    {
        public float body_sigma_m;
        public float lie_threshold_m;
        public float max_translation_m;
        public float tolerance_px;
        public float clearance_m;
    }

    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct cinecam_composition
    {
        public fixed float body_centre_px[2];
        public fixed float candidates_px[4];
        public float rotsft_px;
        public float relative_angle_deg;
        public float head_pelvis_height_m;
        public uint visible_count;
        public fixed byte visible[21];
        public byte has_body_centre;
        public byte standing;
        public byte shot_side;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct cinecam_adjust_report
    {
        public float rotsft_before_px;
        public float rotsft_after_px;
        public float adjdis_m;
        public float visacc_pct;
        public float aesthetic_loss;
        public uint method;
        public byte solved;
    }

    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct cinecam_scene_info
    {
        public UIntPtr frame_count;
        public float fps;
        public float emotion;
        public fixed float camera[6];
        public cinecam_intrinsics intrinsics;
    }

    /// <summary>Owns a `cinecam_exact_adjustor *`; freed by Dispose or, failing that, the finalizer.</summary>
    public sealed class cinecam_exact_adjustor : SafeHandleZeroOrMinusOneIsInvalid
    {
        public cinecam_exact_adjustor() : base(true) { }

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
        public cinecam_scene() : base(true) { }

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
        protected AdoptableHandle() : base(true) { }

        /// <summary>Takes over <paramref name="other"/>'s pointer; <paramref name="other"/> is left closed without freeing it.</summary>
        protected internal void AdoptFrom(AdoptableHandle other)
        {
            SetHandle(other.handle);
            other.SetHandleAsInvalid();
            HandleCounter.Created();
        }

        protected abstract void Free(IntPtr pointer);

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

        protected override void Free(IntPtr pointer) { NativeMethods.cinecam_adjustor_free(pointer); }
    }

    /// <summary>Owns a `cinecam_generator *` (the network G). Streams made from it outlive it (they share the weights).</summary>
    public class cinecam_generator : AdoptableHandle
    {
        protected override void Free(IntPtr pointer) { NativeMethods.cinecam_generator_free(pointer); }
    }

    /// <summary>Owns a `cinecam_stream *` (G frame by frame); one thread at a time.</summary>
    public class cinecam_stream : AdoptableHandle
    {
        protected override void Free(IntPtr pointer) { NativeMethods.cinecam_stream_free(pointer); }
    }

    /// <summary>Owns a `cinecam_trajectory *`; freed by Dispose or, failing that, the finalizer.</summary>
    public sealed class cinecam_trajectory : SafeHandleZeroOrMinusOneIsInvalid
    {
        public cinecam_trajectory() : base(true) { }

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
        public cinecam_generator_live_stream() : base(true) { }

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
        public cinecam_director_stream() : base(true) { }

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

        public static long Live { get { return System.Threading.Interlocked.Read(ref live); } }

        internal static void Created() { System.Threading.Interlocked.Increment(ref live); }

        internal static void Released() { System.Threading.Interlocked.Decrement(ref live); }
    }

    public static unsafe class NativeMethods
    {
#if UNITY_IOS && !UNITY_EDITOR
        public const string Library = "__Internal";
#else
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

        public const uint CINECAM_VERSION_MAJOR = 0;
        public const uint CINECAM_VERSION_MINOR = 1;
        public const uint CINECAM_VERSION_PATCH = 0;
        public const uint CINECAM_ABI_VERSION = 1;
        public const uint CINECAM_JOINT_COUNT = 21;
        public const uint CINECAM_POSE_FLOATS = 126;
        public const uint CINECAM_PLACEMENT_FLOATS = 6;
        public const uint CINECAM_BAKED_KEY_FLOATS = 13;
        // --- networks (ψ, G, streams): constants ---
        public const uint CINECAM_PRECISION_F32 = 0;
        public const uint CINECAM_PRECISION_BF16 = 1;
        public const uint CINECAM_GENERATE_ADJUST = 1;
        public const uint CINECAM_ADJUST_METHOD_NETWORK = 5;

        // Version and errors
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern IntPtr cinecam_version();

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern uint cinecam_abi_version();

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_check_abi(uint expected);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern IntPtr cinecam_last_error_message();

        // Intrinsics and options
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_intrinsics_default(cinecam_intrinsics* @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_intrinsics_fov(cinecam_intrinsics* intrinsics, float* out_vertical_deg, float* out_horizontal_deg);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjust_options_default(cinecam_adjust_options* @out);

        // Projection and composition
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_project_pose(cinecam_intrinsics* intrinsics, float* camera, UIntPtr camera_len,
            float* pose, UIntPtr pose_len, float* out_uv, UIntPtr out_uv_len, byte* out_visible, UIntPtr out_visible_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_evaluate_composition(cinecam_intrinsics* intrinsics, float* camera, UIntPtr camera_len,
            float* pose, UIntPtr pose_len, cinecam_adjust_options* options, cinecam_composition* @out);

        // Exact adjustment
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_exact_adjustor_new(cinecam_adjust_options* options, out cinecam_exact_adjustor @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_exact_adjustor_free(IntPtr adjustor);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_exact_adjust(cinecam_exact_adjustor adjustor, cinecam_intrinsics* intrinsics,
            float* camera, UIntPtr camera_len, float* pose, UIntPtr pose_len, float* out_camera, UIntPtr out_camera_len,
            cinecam_adjust_report* out_report);

        // Scenes and trajectories as JSON
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_from_json(byte* json, UIntPtr json_len, out cinecam_scene @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_scene_free(IntPtr scene);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_get_info(cinecam_scene scene, cinecam_scene_info* @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_get_frames(cinecam_scene scene, float* @out, UIntPtr out_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_to_json(cinecam_scene scene, float* cameras, UIntPtr cameras_len,
            byte* buffer, UIntPtr buffer_len, UIntPtr* out_len);

        // --- networks (ψ, G, streams) ------------------------------------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjustor_new_default(out cinecam_adjustor @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjustor_new_from_bytes(byte* bytes, UIntPtr len, out cinecam_adjustor @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjustor_new_from_file(byte* path, out cinecam_adjustor @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_adjustor_free(IntPtr adjustor);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjustor_metadata_json(cinecam_adjustor adjustor, byte* buffer, UIntPtr buffer_len, UIntPtr* out_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjust(cinecam_adjustor adjustor, cinecam_intrinsics* intrinsics,
            float* camera, UIntPtr camera_len, float* pose, UIntPtr pose_len, float* out_camera, UIntPtr out_camera_len,
            cinecam_adjust_report* out_report);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_adjust_batch(cinecam_adjustor adjustor, cinecam_intrinsics* intrinsics, UIntPtr count,
            float* cameras, UIntPtr cameras_len, float* poses, UIntPtr poses_len, float* out_cameras, UIntPtr out_cameras_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_new_default(out cinecam_generator @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_new_from_bytes(byte* bytes, UIntPtr len, out cinecam_generator @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_new_from_file(byte* path, out cinecam_generator @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_generator_free(IntPtr generator);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_with_precision(cinecam_generator generator, uint precision, out cinecam_generator @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_metadata_json(cinecam_generator generator, byte* buffer, UIntPtr buffer_len, UIntPtr* out_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generate(cinecam_generator generator, cinecam_adjustor adjustor, cinecam_intrinsics* intrinsics,
            float* motion, UIntPtr motion_len, float* emotion, UIntPtr emotion_len, float* camera, UIntPtr camera_len,
            ulong seed, uint flags, float* out_cameras, UIntPtr out_cameras_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generate_batch(cinecam_generator generator, cinecam_adjustor adjustor, cinecam_intrinsics* intrinsics,
            UIntPtr batch, UIntPtr frames, float* motion, UIntPtr motion_len, float* emotions, UIntPtr emotions_len,
            float* cameras, UIntPtr cameras_len, ulong seed, uint flags, uint threads, float* out_cameras, UIntPtr out_cameras_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_stream_new(cinecam_generator generator, float* camera, UIntPtr camera_len,
            float emotion, ulong seed, out cinecam_stream @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_stream_push(cinecam_stream stream, float* pose, UIntPtr pose_len, float* out_camera, UIntPtr out_camera_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_stream_reset(cinecam_stream stream);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_stream_free(IntPtr stream);
        // --- end networks ---

        // Live loop: trajectories and director streams
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_new(float* cameras, UIntPtr cameras_len, float fps, out cinecam_trajectory @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_trajectory_free(IntPtr trajectory);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_duration(cinecam_trajectory trajectory, double* out_seconds);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_sample(cinecam_trajectory trajectory, double time_s, float* out_camera,
            UIntPtr out_camera_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_trajectory_bake(cinecam_trajectory trajectory, float rate_hz, float pos_tol_m,
            float angle_tol_deg, float* out_keys, UIntPtr out_keys_len, UIntPtr* out_key_count);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_director_stream_new(cinecam_intrinsics* intrinsics, float* camera, UIntPtr camera_len,
            float emotion, uint style, ulong seed, float duration_s, out cinecam_director_stream @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_director_stream_free(IntPtr stream);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_director_stream_push(cinecam_director_stream stream, float* pose, UIntPtr pose_len,
            float dt_s, float* out_camera, UIntPtr out_camera_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_director_stream_reset(cinecam_director_stream stream, float* camera, UIntPtr camera_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_director_stream_latency(cinecam_director_stream stream, double* out_seconds);

        // Whole shots: BVH import, the reference director on arrays, a scene's screenplay
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_from_bvh(byte* bytes, UIntPtr len, float fps, out cinecam_scene @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_direct(cinecam_intrinsics* intrinsics, float* motion, UIntPtr motion_len,
            float* emotion, UIntPtr emotion_len, float* camera, UIntPtr camera_len, uint style_code, ulong seed,
            float* out_cameras, UIntPtr out_cameras_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_generate(cinecam_generator generator, cinecam_adjustor adjustor, cinecam_scene scene,
            ulong seed, float* out_cameras, UIntPtr out_cameras_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_scene_direct(cinecam_adjustor adjustor, cinecam_scene scene, uint style_code, ulong seed,
            float* out_cameras, UIntPtr out_cameras_len);

        // Live loop: G streams
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_live_stream_new(cinecam_generator generator, float* camera, UIntPtr camera_len,
            float emotion, ulong seed, out cinecam_generator_live_stream @out);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern void cinecam_generator_live_stream_free(IntPtr stream);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_live_stream_push(cinecam_generator_live_stream stream, float* pose, UIntPtr pose_len,
            float dt_s, float* out_camera, UIntPtr out_camera_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_live_stream_reset(cinecam_generator_live_stream stream, float* camera, UIntPtr camera_len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
        public static extern cinecam_status cinecam_generator_live_stream_latency(cinecam_generator_live_stream stream, double* out_seconds);
    }
}
