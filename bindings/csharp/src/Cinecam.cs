// Idiomatic layer over NativeMethods: value types with C# names, exceptions instead of
// status codes, SafeHandle-owned objects, and array/Span overloads. No UnityEngine
// dependency, so it runs on plain .NET/Mono; Vector3/Quaternion helpers live in the Unity package.
using System;
using System.Runtime.InteropServices;
using System.Text;
using Cinecam.Native;

namespace Cinecam
{
    /// <summary>Why a call failed (<see cref="CinecamException.Status"/>): the C <c>cinecam_status</c>, value for value
    /// (the drift test checks every value against the header).</summary>
    public enum Status
    {
        /// <summary>Success (never carried by a <see cref="CinecamException"/>).</summary>
        Ok = 0,
        /// <summary>A required pointer was NULL.</summary>
        NullPointer = 1,
        /// <summary>A buffer has the wrong number of floats: a camera is 6, a pose 126, a motion T × 126.</summary>
        InvalidLength = 2,
        /// <summary>A value is outside its documented range (intrinsics, options, emotion 0.05 to 3, dt, precision),
        /// or the camera is inside the actor.</summary>
        InvalidArgument = 3,
        /// <summary>NaN or infinity in a camera, pose or dt, or a network whose weights overflow on this input.</summary>
        NonFinite = 4,
        /// <summary>Malformed scene JSON, BVH or weight file; the message names the place.</summary>
        ParseError = 5,
        /// <summary>The camera sees no joint of the actor, so there is nothing to adjust: aim it at the actor first.</summary>
        NoJointOnFrame = 6,
        /// <summary>An output buffer is too small; the bindings size their buffers, so callers should not see it.</summary>
        BufferTooSmall = 7,
        /// <summary>The loaded library has another ABI than these bindings (<see cref="CinecamLibrary.CheckAbi"/>).</summary>
        AbiMismatch = 8,
        /// <summary>Not in this build, e.g. no trained ψ or G embedded: load a weight file instead.</summary>
        NotAvailable = 9,
        /// <summary>A bug in cinecam; the call had no effect and the library stays usable. Please report the message.</summary>
        InternalError = 10,
    }

    /// <summary>A failed cinecam call: the native status and the library's message for it. Every method of these
    /// bindings that calls the library throws it instead of returning a status; the message is read on the failing
    /// thread right after the call, so it is always this call's.</summary>
    public class CinecamException : Exception
    {
        /// <summary>Why the call failed, for <c>catch (CinecamException e) when (e.Status == Status.NotAvailable)</c>.</summary>
        public Status Status { get; private set; }
        /// <summary>The library's message, "function: what and where" (e.g. which float of which joint is NaN).</summary>
        public string NativeMessage { get; private set; }

        /// <summary>Wraps a failed call; the bindings throw it, and hosts may too (e.g. in tests).</summary>
        /// <param name="status">The native status.</param>
        /// <param name="nativeMessage">The library's message for it.</param>
        public CinecamException(Status status, string nativeMessage)
            : base(string.Format("cinecam: {0}: {1}", status, nativeMessage))
        {
            Status = status;
            NativeMessage = nativeMessage;
        }

        /// <summary>Throws unless <paramref name="status"/> is OK. Must run on the calling thread,
        /// right after the call, because the native message is thread-local.</summary>
        internal static void Check(cinecam_status status)
        {
            if (status != cinecam_status.CINECAM_STATUS_OK)
                throw new CinecamException((Status)status, CinecamLibrary.LastErrorMessage);
        }
    }

    /// <summary>Which part of the sensor the image covers when the sensor and resolution aspects differ, as Unity's
    /// Camera.gateFit (docs/CONVENTIONS.md). Unity's None (stretched pixels) is not supported.</summary>
    public enum GateFit : uint
    {
        /// <summary>The sensor's full height; width = height × resolution aspect.</summary>
        Vertical = 0,
        /// <summary>The sensor's full width; height = width ÷ resolution aspect. Unity's and cinecam's default.</summary>
        Horizontal = 1,
        /// <summary>The largest region of the resolution's aspect inside the sensor.</summary>
        Fill = 2,
        /// <summary>The smallest region of the resolution's aspect that contains the sensor.</summary>
        Overscan = 3,
    }

    /// <summary>Like Unity's physical camera (docs/CONVENTIONS.md). Start from <see cref="Default"/>: <c>new Intrinsics()</c>
    /// is all zeros, which every call taking intrinsics refuses with InvalidArgument (as it does a resolution over 16384).</summary>
    [Serializable]
    public struct Intrinsics
    {
        /// <summary>Focal length, millimetres (&gt; 0; default 35).</summary>
        public float FocalLengthMm;
        /// <summary>Sensor width, millimetres (&gt; 0; default 36).</summary>
        public float SensorWidthMm;
        /// <summary>Sensor height, millimetres (&gt; 0; default 24).</summary>
        public float SensorHeightMm;
        /// <summary>Image width, pixels (1 to 16384; default 1920).</summary>
        public uint WidthPx;
        /// <summary>Image height, pixels (1 to 16384; default 1080).</summary>
        public uint HeightPx;
        /// <summary>Which part of the sensor the image covers (default Horizontal, as Unity).</summary>
        public GateFit GateFit;
        /// <summary>Near clip, metres (&gt; 0; default 0.1): nearer joints count as off frame.</summary>
        public float NearClipM;

        /// <summary>35 mm, 36×24 mm sensor, 1920×1080, horizontal fit, near 0.1 m (from the library).</summary>
        public static unsafe Intrinsics Default
        {
            get
            {
                cinecam_intrinsics n;
                CinecamException.Check(NativeMethods.cinecam_intrinsics_default(&n));
                return FromNative(n);
            }
        }

        /// <summary>Vertical and horizontal field of view, degrees; Unity's Camera.fieldOfView is the vertical one.</summary>
        /// <exception cref="CinecamException">InvalidArgument for degenerate intrinsics (no field of view strictly between 0° and 180°).</exception>
        public unsafe void GetFieldOfView(out float verticalDeg, out float horizontalDeg)
        {
            cinecam_intrinsics n = ToNative();
            float v, h;
            CinecamException.Check(NativeMethods.cinecam_intrinsics_fov(&n, &v, &h));
            verticalDeg = v;
            horizontalDeg = h;
        }

        /// <summary>The same values as the C struct, for calls to <see cref="NativeMethods"/>.</summary>
        public cinecam_intrinsics ToNative()
        {
            return new cinecam_intrinsics
            {
                focal_length_mm = FocalLengthMm, sensor_width_mm = SensorWidthMm, sensor_height_mm = SensorHeightMm,
                width_px = WidthPx, height_px = HeightPx, gate_fit = (uint)GateFit, near_clip_m = NearClipM,
            };
        }

        /// <summary>The same values from the C struct.</summary>
        /// <param name="n">Intrinsics from a native call.</param>
        public static Intrinsics FromNative(cinecam_intrinsics n)
        {
            return new Intrinsics
            {
                FocalLengthMm = n.focal_length_mm, SensorWidthMm = n.sensor_width_mm, SensorHeightMm = n.sensor_height_mm,
                WidthPx = n.width_px, HeightPx = n.height_px, GateFit = (GateFit)n.gate_fit, NearClipM = n.near_clip_m,
            };
        }
    }

    /// <summary>Options of the composition analysis and the exact adjuster; out-of-range values throw InvalidArgument
    /// where they are used.</summary>
    [Serializable]
    public struct AdjustOptions
    {
        /// <summary>σ of the body-centre weights around the torso, metres (&gt; 0; default 0.35).</summary>
        public float BodySigmaM;
        /// <summary>Head-minus-hips height at or above which the actor counts as standing, metres (default 0.35).</summary>
        public float LieThresholdM;
        /// <summary>Largest camera move the exact adjuster may use, metres (≥ 0; default 2).</summary>
        public float MaxTranslationM;
        /// <summary>Distance from the line still counted as on it, pixels (&gt; 0; default 0.05).</summary>
        public float TolerancePx;
        /// <summary>Minimum distance from the camera to any joint and to the ground, metres (≥ 0; default 0.25). A start
        /// camera closer than this to a joint is refused (InvalidArgument); 0 turns the check off.</summary>
        public float ClearanceM;

        /// <summary>The library's defaults. Start from these: <c>new AdjustOptions()</c> is all zeros, which the library refuses.</summary>
        public static unsafe AdjustOptions Default
        {
            get
            {
                cinecam_adjust_options n;
                CinecamException.Check(NativeMethods.cinecam_adjust_options_default(&n));
                return new AdjustOptions
                {
                    BodySigmaM = n.body_sigma_m, LieThresholdM = n.lie_threshold_m, MaxTranslationM = n.max_translation_m,
                    TolerancePx = n.tolerance_px, ClearanceM = n.clearance_m,
                };
            }
        }

        /// <summary>The same values as the C struct, for calls to <see cref="NativeMethods"/>.</summary>
        public cinecam_adjust_options ToNative()
        {
            return new cinecam_adjust_options
            {
                body_sigma_m = BodySigmaM, lie_threshold_m = LieThresholdM, max_translation_m = MaxTranslationM,
                tolerance_px = TolerancePx, clearance_m = ClearanceM,
            };
        }
    }

    /// <summary>Where the camera stands relative to the actor's facing (Algorithm 1's sectors of
    /// <see cref="Composition.RelativeAngleDeg"/>).</summary>
    public enum ShotSide
    {
        /// <summary>In front of the actor: the relative angle is under 45° or over 315°.</summary>
        Front = 0,
        /// <summary>On the actor's right: 45° to 135°.</summary>
        Right = 1,
        /// <summary>Behind the actor: 135° to 225°.</summary>
        Back = 2,
        /// <summary>On the actor's left: 225° to 315°.</summary>
        Left = 3,
    }

    /// <summary>The composition of one pose seen from one camera.</summary>
    public sealed class Composition
    {
        /// <summary>Body centre in pixels (u right, v down); null when no joint is on frame.</summary>
        public float[] BodyCentrePx;
        /// <summary>Algorithm 1's candidates (u1, v1, u2, v2).</summary>
        public float[] CandidatesPx;
        /// <summary>Distance to the nearer candidate, pixels; null without a body centre.</summary>
        public float? RotsftPx;
        /// <summary>Angle about +Y from the actor's facing (taken from the hips) to the camera, degrees in [0, 360):
        /// 0 front, 90 on the actor's right.</summary>
        public float RelativeAngleDeg;
        /// <summary>Head height minus hips height, metres; standing when at least LieThresholdM.</summary>
        public float HeadPelvisHeightM;
        /// <summary>21 flags, one per joint in HumanBodyBones order (docs/CONVENTIONS.md): on frame and in front of the near clip.</summary>
        public bool[] Visible;
        /// <summary>How many of the 21 joints are on frame.</summary>
        public int VisibleCount;
        /// <summary>Standing (sitting and crouching count) rather than lying; picks Algorithm 1's branch.</summary>
        public bool Standing;
        /// <summary>The sector of RelativeAngleDeg the camera is in.</summary>
        public ShotSide ShotSide;

        internal static unsafe Composition FromNative(cinecam_composition* n)
        {
            var c = new Composition
            {
                CandidatesPx = new[] { n->candidates_px[0], n->candidates_px[1], n->candidates_px[2], n->candidates_px[3] },
                RelativeAngleDeg = n->relative_angle_deg,
                HeadPelvisHeightM = n->head_pelvis_height_m,
                Visible = new bool[NativeMethods.CINECAM_JOINT_COUNT],
                VisibleCount = (int)n->visible_count,
                Standing = n->standing != 0,
                ShotSide = (ShotSide)n->shot_side,
            };
            if (n->has_body_centre != 0)
            {
                c.BodyCentrePx = new[] { n->body_centre_px[0], n->body_centre_px[1] };
                c.RotsftPx = n->rotsft_px;
            }
            for (int j = 0; j < c.Visible.Length; j++) c.Visible[j] = n->visible[j] != 0;
            return c;
        }
    }

    /// <summary>How G stores its GRU's recurrent weights (Generator.WithPrecision).</summary>
    public enum Precision
    {
        /// <summary>The recurrent weights as trained.</summary>
        F32 = (int)NativeMethods.CINECAM_PRECISION_F32,
        /// <summary>The GRU's recurrent weights rounded to bfloat16 (arithmetic stays f32; cameras within 5e-3 of F32).
        /// One-way: a Bf16 generator cannot go back to F32.</summary>
        Bf16 = (int)NativeMethods.CINECAM_PRECISION_BF16,
    }

    /// <summary>How an adjustment moved the camera (<see cref="AdjustReport.Method"/>).</summary>
    public enum AdjustMethod
    {
        /// <summary>The camera was already on its third; nothing moved.</summary>
        Unchanged = 0,
        /// <summary>Turned in place (pan and tilt).</summary>
        PanTilt = 1,
        /// <summary>Turned in place with roll as well.</summary>
        PanTiltRoll = 2,
        /// <summary>Moved (dolly, truck or crane, within MaxTranslationM) and turned.</summary>
        MoveAndPanTilt = 3,
        /// <summary>No exact solution: the best partial turn that keeps every joint's visibility, or the start camera
        /// itself when no turn keeps it (Solved is false).</summary>
        Partial = 4,
        /// <summary>Adjusted by the network ψ (<see cref="Adjustor"/>).</summary>
        Network = (int)NativeMethods.CINECAM_ADJUST_METHOD_NETWORK,
        /// <summary>Zoomed to a focal length from the range (<see cref="ExactAdjustor.AdjustZoom(Intrinsics, ReadOnlySpan{float}, ReadOnlySpan{float}, float, float, Span{float}, out float)"/>)
        /// and turned in place.</summary>
        Zoom = (int)NativeMethods.CINECAM_ADJUST_METHOD_ZOOM,
    }

    /// <summary>What one adjustment achieved (the paper's Table I metrics).</summary>
    public struct AdjustReport
    {
        /// <summary>RoTSft (body centre to the nearer third's candidate) of the input camera, pixels; −1 without a body centre.</summary>
        public float RotsftBeforePx;
        /// <summary>RoTSft of the adjusted camera, pixels; −1 without a body centre.</summary>
        public float RotsftAfterPx;
        /// <summary>How far the camera's position moved, metres.</summary>
        public float AdjDisM;
        /// <summary>Share of the 21 joints whose on-frame visibility is unchanged, percent.</summary>
        public float VisAccPct;
        /// <summary>The paper's L_aes = L_cmp + 0.25·L_adj + 0.01·L_vis of the result (docs/CONVENTIONS.md); lower is better.</summary>
        public float AestheticLoss;
        /// <summary>How the camera was moved.</summary>
        public AdjustMethod Method;
        /// <summary>True when the body centre is on its line and every joint kept its visibility.</summary>
        public bool Solved;

        internal static AdjustReport FromNative(cinecam_adjust_report n)
        {
            return new AdjustReport
            {
                RotsftBeforePx = n.rotsft_before_px, RotsftAfterPx = n.rotsft_after_px, AdjDisM = n.adjdis_m,
                VisAccPct = n.visacc_pct, AestheticLoss = n.aesthetic_loss, Method = (AdjustMethod)n.method, Solved = n.solved != 0,
            };
        }
    }

    /// <summary>Library-wide calls: version, ABI check, projection and composition.</summary>
    public static unsafe class CinecamLibrary
    {
        /// <summary>Joints in a pose: 21, in Unity's HumanBodyBones order.</summary>
        public const int JointCount = (int)NativeMethods.CINECAM_JOINT_COUNT;
        /// <summary>Floats in one pose: 21 joints × [x, y, z, yaw, pitch, roll] = 126.</summary>
        public const int PoseFloats = (int)NativeMethods.CINECAM_POSE_FLOATS;
        /// <summary>Floats in one camera: [x, y, z, yaw, pitch, roll] = 6 (metres, degrees).</summary>
        public const int PlacementFloats = (int)NativeMethods.CINECAM_PLACEMENT_FLOATS;

        /// <summary>The loaded library's version, e.g. "0.1.0".</summary>
        public static string Version { get { return Utf8(NativeMethods.cinecam_version()); } }

        /// <summary>The ABI version of the loaded library; these bindings were written for NativeMethods.CINECAM_ABI_VERSION.</summary>
        public static uint AbiVersion { get { return NativeMethods.cinecam_abi_version(); } }

        /// <summary>The native message of the last failed call on this thread ("" after a success).</summary>
        public static string LastErrorMessage { get { return Utf8(NativeMethods.cinecam_last_error_message()); } }

        /// <summary>Native objects made by these classes and not yet freed (every handle type); for leak checks.</summary>
        public static long LiveHandles { get { return HandleCounter.Live; } }

        /// <summary>Throws unless the loaded library has the ABI these bindings were written for; call it once at start-up.</summary>
        /// <exception cref="CinecamException">AbiMismatch, naming both versions.</exception>
        public static void CheckAbi()
        {
            CinecamException.Check(NativeMethods.cinecam_check_abi(NativeMethods.CINECAM_ABI_VERSION));
        }

        /// <summary>Projects the 21 joints of <paramref name="pose"/> (126 floats) through <paramref name="camera"/> (6 floats):
        /// writes exactly 42 floats (u, v per joint, pixels, top-left origin) to <paramref name="outUv"/> and 21 bytes (1 on frame)
        /// to <paramref name="outVisible"/>. Joints behind the camera get (0, 0).</summary>
        /// <exception cref="CinecamException">InvalidLength for any other buffer length, NonFinite for NaN,
        /// InvalidArgument for bad intrinsics.</exception>
        public static void ProjectPose(Intrinsics intrinsics, ReadOnlySpan<float> camera, ReadOnlySpan<float> pose,
            Span<float> outUv, Span<byte> outVisible)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* uv = &MemoryMarshal.GetReference(outUv))
            fixed (byte* vis = &MemoryMarshal.GetReference(outVisible))
                CinecamException.Check(NativeMethods.cinecam_project_pose(&n, c, Len(camera.Length), p, Len(pose.Length),
                    uv, Len(outUv.Length), vis, Len(outVisible.Length)));
        }

        /// <summary>Body centre, visibility, shot side and Algorithm 1's candidates of <paramref name="pose"/> (126 floats) seen
        /// from <paramref name="camera"/> (6 floats); <paramref name="options"/> null for the defaults. A camera that sees no joint
        /// is not an error: the result has no body centre.</summary>
        /// <exception cref="CinecamException">InvalidLength, NonFinite, or InvalidArgument for bad intrinsics or options.</exception>
        public static Composition EvaluateComposition(Intrinsics intrinsics, ReadOnlySpan<float> camera, ReadOnlySpan<float> pose,
            AdjustOptions? options = null)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            cinecam_adjust_options o = options.HasValue ? options.Value.ToNative() : default(cinecam_adjust_options);
            cinecam_composition result;
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* p = &MemoryMarshal.GetReference(pose))
                CinecamException.Check(NativeMethods.cinecam_evaluate_composition(&n, c, Len(camera.Length), p, Len(pose.Length),
                    options.HasValue ? &o : null, &result));
            return Composition.FromNative(&result);
        }

        internal static UIntPtr Len(int length) { return (UIntPtr)(uint)length; }

        internal delegate cinecam_status SizedCall(byte* buffer, UIntPtr length, UIntPtr* needed);

        /// <summary>A UTF-8 string from a function with the ABI's size-query convention: called once to
        /// size the buffer, then again to fill it.</summary>
        internal static string Utf8(SizedCall call)
        {
            UIntPtr needed;
            var status = call(null, UIntPtr.Zero, &needed);
            if (status != cinecam_status.CINECAM_STATUS_BUFFER_TOO_SMALL) CinecamException.Check(status);
            var buffer = new byte[(int)(ulong)needed + 1];
            fixed (byte* b = buffer)
                CinecamException.Check(call(b, Len(buffer.Length), &needed));
            return Encoding.UTF8.GetString(buffer, 0, (int)(ulong)needed);
        }

        /// <summary>NUL-terminated UTF-8 (for paths).</summary>
        internal static byte[] CString(string s) { return Encoding.UTF8.GetBytes(s + "\0"); }

        internal static string Utf8(IntPtr s)
        {
            if (s == IntPtr.Zero) return "";
            int n = 0;
            while (Marshal.ReadByte(s, n) != 0) n++;
            var bytes = new byte[n];
            Marshal.Copy(s, bytes, 0, n);
            return Encoding.UTF8.GetString(bytes);
        }
    }

    /// <summary>The exact rule-of-thirds adjuster. Immutable once made: share one across threads.</summary>
    public sealed unsafe class ExactAdjustor : IDisposable
    {
        readonly cinecam_exact_adjustor handle;

        /// <summary>Makes an exact adjuster; dispose it to free the native object.</summary>
        /// <param name="options">null for the library's defaults (<see cref="AdjustOptions.Default"/>).</param>
        /// <exception cref="CinecamException">InvalidArgument for out-of-range options.</exception>
        public ExactAdjustor(AdjustOptions? options = null)
        {
            cinecam_adjust_options o = options.HasValue ? options.Value.ToNative() : default(cinecam_adjust_options);
            CinecamException.Check(NativeMethods.cinecam_exact_adjustor_new(options.HasValue ? &o : null, out handle));
            HandleCounter.Created();
        }

        /// <summary>Moves <paramref name="camera"/> (6 floats) as little as possible so the body centre of <paramref name="pose"/>
        /// (126 floats) lies on its rule-of-thirds line with every joint's visibility kept; writes the result to
        /// <paramref name="outCamera"/> (6 floats; may be the same memory as camera). When the report's Solved is false the
        /// result is the best partial turn.</summary>
        /// <exception cref="CinecamException">NoJointOnFrame when the camera sees no joint; InvalidArgument when it is closer
        /// than ClearanceM to a joint or the intrinsics are bad; InvalidLength or NonFinite for bad buffers.</exception>
        public AdjustReport Adjust(Intrinsics intrinsics, ReadOnlySpan<float> camera, ReadOnlySpan<float> pose, Span<float> outCamera)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            cinecam_adjust_report report;
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativeMethods.cinecam_exact_adjust(handle, &n, c, CinecamLibrary.Len(camera.Length),
                    p, CinecamLibrary.Len(pose.Length), o, CinecamLibrary.Len(outCamera.Length), &report));
            return AdjustReport.FromNative(report);
        }

        /// <summary>As the Span overload, returning the adjusted camera as a new 6-float array.</summary>
        public float[] Adjust(Intrinsics intrinsics, float[] camera, float[] pose, out AdjustReport report)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            report = Adjust(intrinsics, camera, pose, result);
            return result;
        }

        /// <summary>As <see cref="Adjust(Intrinsics, ReadOnlySpan{float}, ReadOnlySpan{float}, Span{float})"/>, and when
        /// pan/tilt and roll cannot keep every joint's visibility the adjuster may zoom: the focal length in
        /// [<paramref name="focalMinMm"/>, <paramref name="focalMaxMm"/>] (1 ≤ min ≤ max ≤ 2000) nearest
        /// intrinsics.FocalLengthMm, tried before any dolly, truck or crane. Give the camera
        /// <paramref name="focalLengthMm"/>: the intrinsics' own unless it zoomed (the report's Method is then
        /// <see cref="AdjustMethod.Zoom"/>). Example: <c>adjustor.AdjustZoom(intr, c0, pose, 18, 135, c1, out focal)</c>.</summary>
        /// <exception cref="CinecamException">InvalidArgument for a range outside 1–2000 mm, min &gt; max or NaN; otherwise as Adjust.</exception>
        public AdjustReport AdjustZoom(Intrinsics intrinsics, ReadOnlySpan<float> camera, ReadOnlySpan<float> pose, float focalMinMm, float focalMaxMm,
            Span<float> outCamera, out float focalLengthMm)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            cinecam_adjust_report report;
            float focal;
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativeMethods.cinecam_exact_adjust_zoom(handle, &n, c, CinecamLibrary.Len(camera.Length),
                    p, CinecamLibrary.Len(pose.Length), focalMinMm, focalMaxMm, o, CinecamLibrary.Len(outCamera.Length), &focal, &report));
            focalLengthMm = focal;
            return AdjustReport.FromNative(report);
        }

        /// <summary>As the Span overload of AdjustZoom, returning the adjusted camera as a new 6-float array.</summary>
        public float[] AdjustZoom(Intrinsics intrinsics, float[] camera, float[] pose, float focalMinMm, float focalMaxMm,
            out float focalLengthMm, out AdjustReport report)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            report = AdjustZoom(intrinsics, camera, pose, focalMinMm, focalMaxMm, result, out focalLengthMm);
            return result;
        }

        /// <summary>What <c>cinecam shoot</c> and <c>cinecam adjust --shot</c> do to a rough camera: frames
        /// <paramref name="camera"/> (6 floats) to shot <paramref name="size"/> for <paramref name="pose"/> (126 floats) by a dolly
        /// (as <see cref="Shot.Frame(Intrinsics, ReadOnlySpan{float}, ReadOnlySpan{float}, ShotSize, out float, out Framing)"/>),
        /// then moves it onto its rule-of-thirds line (as <see cref="Adjust(Intrinsics, ReadOnlySpan{float}, ReadOnlySpan{float}, Span{float})"/>),
        /// a few passes: the adjustment's pan moves the rows of a tilted camera, so each pass sizes again from the adjusted camera.
        /// The focal length is kept. <see cref="ShotSize.Keep"/> is Adjust. Returns the last adjustment's report.</summary>
        /// <param name="intrinsics">The camera's lens and frame.</param>
        /// <param name="camera">The rough camera, 6 floats.</param>
        /// <param name="pose">The actor's pose, 126 floats.</param>
        /// <param name="size">The shot size to frame.</param>
        /// <param name="outCamera">Receives the camera, 6 floats; may be the same memory as camera.</param>
        /// <param name="focalLengthMm">The camera's focal length: intrinsics.FocalLengthMm.</param>
        /// <exception cref="CinecamException">InvalidArgument for a size that is not a <see cref="ShotSize"/> or a shot no camera can
        /// make from here (the message says what to change: start further away, or give a focal range); otherwise as Adjust.
        /// Nothing is written when it throws.</exception>
        public AdjustReport AdjustShot(Intrinsics intrinsics, ReadOnlySpan<float> camera, ReadOnlySpan<float> pose, ShotSize size,
            Span<float> outCamera, out float focalLengthMm)
        {
            return AdjustShot(intrinsics, camera, pose, size, null, outCamera, out focalLengthMm);
        }

        /// <summary>As <see cref="AdjustShot(Intrinsics, ReadOnlySpan{float}, ReadOnlySpan{float}, ShotSize, Span{float}, out float)"/>,
        /// and both the sizing and the adjustment may zoom within [<paramref name="focalMinMm"/>, <paramref name="focalMaxMm"/>]
        /// (1 ≤ min ≤ max ≤ 2000): the sizing zooms first and dollies for what the range cannot reach, the adjustment as
        /// <see cref="AdjustZoom(Intrinsics, ReadOnlySpan{float}, ReadOnlySpan{float}, float, float, Span{float}, out float)"/>.
        /// <see cref="ShotSize.Keep"/> is AdjustZoom. Give the camera <paramref name="focalLengthMm"/>. Example:
        /// <c>adjustor.AdjustShot(intr, c0, pose, ShotSize.MediumClose, 18, 135, c1, out focal)</c>.</summary>
        /// <param name="intrinsics">The camera's lens and frame; its focal length is where the zoom starts.</param>
        /// <param name="camera">The rough camera, 6 floats.</param>
        /// <param name="pose">The actor's pose, 126 floats.</param>
        /// <param name="size">The shot size to frame.</param>
        /// <param name="focalMinMm">The shortest focal length the zoom may use, mm.</param>
        /// <param name="focalMaxMm">The longest focal length the zoom may use, mm.</param>
        /// <param name="outCamera">Receives the camera, 6 floats; may be the same memory as camera.</param>
        /// <param name="focalLengthMm">The focal length the shot needs, within the range.</param>
        /// <exception cref="CinecamException">InvalidArgument for a range outside 1–2000 mm, min &gt; max or NaN; otherwise as the
        /// overload without a range.</exception>
        public AdjustReport AdjustShot(Intrinsics intrinsics, ReadOnlySpan<float> camera, ReadOnlySpan<float> pose, ShotSize size,
            float focalMinMm, float focalMaxMm, Span<float> outCamera, out float focalLengthMm)
        {
            float* range = stackalloc float[2];
            range[0] = focalMinMm;
            range[1] = focalMaxMm;
            return AdjustShot(intrinsics, camera, pose, size, range, outCamera, out focalLengthMm);
        }

        /// <summary>As the Span overload of AdjustShot without a focal range, returning the camera as a new 6-float array.</summary>
        /// <param name="intrinsics">The camera's lens and frame.</param>
        /// <param name="camera">The rough camera, 6 floats.</param>
        /// <param name="pose">The actor's pose, 126 floats.</param>
        /// <param name="size">The shot size to frame.</param>
        /// <param name="focalLengthMm">The camera's focal length: intrinsics.FocalLengthMm.</param>
        /// <param name="report">The last adjustment's report.</param>
        public float[] AdjustShot(Intrinsics intrinsics, float[] camera, float[] pose, ShotSize size, out float focalLengthMm, out AdjustReport report)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            report = AdjustShot(intrinsics, camera, pose, size, result, out focalLengthMm);
            return result;
        }

        /// <summary>As the Span overload of AdjustShot with a focal range, returning the camera as a new 6-float array.</summary>
        /// <param name="intrinsics">The camera's lens and frame; its focal length is where the zoom starts.</param>
        /// <param name="camera">The rough camera, 6 floats.</param>
        /// <param name="pose">The actor's pose, 126 floats.</param>
        /// <param name="size">The shot size to frame.</param>
        /// <param name="focalMinMm">The shortest focal length the zoom may use, mm.</param>
        /// <param name="focalMaxMm">The longest focal length the zoom may use, mm.</param>
        /// <param name="focalLengthMm">The focal length the shot needs, within the range.</param>
        /// <param name="report">The last adjustment's report.</param>
        public float[] AdjustShot(Intrinsics intrinsics, float[] camera, float[] pose, ShotSize size, float focalMinMm, float focalMaxMm,
            out float focalLengthMm, out AdjustReport report)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            report = AdjustShot(intrinsics, camera, pose, size, focalMinMm, focalMaxMm, result, out focalLengthMm);
            return result;
        }

        AdjustReport AdjustShot(Intrinsics intrinsics, ReadOnlySpan<float> camera, ReadOnlySpan<float> pose, ShotSize size, float* range,
            Span<float> outCamera, out float focalLengthMm)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            cinecam_adjust_report report;
            float focal;
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativeMethods.cinecam_exact_adjust_shot(handle, &n, c, CinecamLibrary.Len(camera.Length),
                    p, CinecamLibrary.Len(pose.Length), (uint)size, range, o, CinecamLibrary.Len(outCamera.Length), &focal, &report));
            focalLengthMm = focal;
            return AdjustReport.FromNative(report);
        }

        /// <summary>True after Dispose; a call that needs the native object then throws ObjectDisposedException.</summary>
        public bool IsDisposed { get { return handle.IsClosed; } }

        /// <summary>Frees the native object now rather than at finalization. Calling it again does nothing.</summary>
        public void Dispose() { handle.Dispose(); }
    }

    /// <summary>A parsed scene (docs/SCENE_FORMAT.md): frames, initial camera, intrinsics and emotion.</summary>
    public sealed unsafe class Scene : IDisposable
    {
        readonly cinecam_scene handle;

        /// <summary>Frames of the actor (T ≥ 1).</summary>
        public int FrameCount { get; private set; }
        /// <summary>Frames per second of the scene's motion.</summary>
        public float Fps { get; private set; }
        /// <summary>The scene's emotion E, 0.05 to 3 (below 1 relaxed, above 1 tense; 1 for an imported BVH).</summary>
        public float Emotion { get; private set; }
        /// <summary>The rough initial camera C0 [x, y, z, yaw, pitch, roll].</summary>
        public float[] Camera { get; private set; }
        /// <summary>The scene's camera intrinsics.</summary>
        public Intrinsics Intrinsics { get; private set; }

        Scene(cinecam_scene handle)
        {
            this.handle = handle;
            cinecam_scene_info info;
            CinecamException.Check(NativeMethods.cinecam_scene_get_info(handle, &info));
            FrameCount = checked((int)(ulong)info.frame_count);
            Fps = info.fps;
            Emotion = info.emotion;
            Camera = new float[CinecamLibrary.PlacementFloats];
            for (int i = 0; i < Camera.Length; i++) Camera[i] = info.camera[i];
            Intrinsics = Intrinsics.FromNative(info.intrinsics);
        }

        /// <summary>Parses scene JSON (docs/SCENE_FORMAT.md). Dispose the scene to free the native copy.</summary>
        /// <exception cref="CinecamException">ParseError with the place and reason (also for an emotion outside 0.05 to 3).</exception>
        public static Scene FromJson(string json)
        {
            return FromJson(Encoding.UTF8.GetBytes(json));
        }

        /// <summary>Parses scene JSON from UTF-8 bytes (no terminator needed).</summary>
        /// <exception cref="CinecamException">ParseError with the place and reason.</exception>
        public static Scene FromJson(byte[] utf8)
        {
            cinecam_scene h;
            fixed (byte* p = utf8)
                CinecamException.Check(NativeMethods.cinecam_scene_from_json(p, CinecamLibrary.Len(utf8.Length), out h));
            return Wrap(h);
        }

        /// <summary>A scene from a BVH file's bytes (Unity, Mixamo, CMU, Daz, Bandai or LAFAN1 rigs), retargeted to the 21
        /// joints, resampled to <paramref name="fps"/> (1 to 1000; 0 also means 30), the floor at y = 0, with a rough full-shot camera and E = 1.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="bvh"/> is null.</exception>
        /// <exception cref="CinecamException">ParseError naming the line of a malformed file; InvalidArgument for a bad fps.</exception>
        public static Scene FromBvh(byte[] bvh, float fps = 30f)
        {
            if (bvh == null) throw new ArgumentNullException("bvh");
            cinecam_scene h;
            fixed (byte* p = bvh)
                CinecamException.Check(NativeMethods.cinecam_scene_from_bvh(p, CinecamLibrary.Len(bvh.Length), fps, out h));
            return Wrap(h);
        }

        /// <summary>FromBvh on BVH text (encoded as UTF-8).</summary>
        public static Scene FromBvh(string bvh, float fps = 30f)
        {
            if (bvh == null) throw new ArgumentNullException("bvh");
            return FromBvh(Encoding.UTF8.GetBytes(bvh), fps);
        }

        /// <summary>FromBvh on a .bvh file; File.ReadAllBytes's IO exceptions pass through.</summary>
        public static Scene LoadBvh(string path, float fps = 30f)
        {
            if (path == null) throw new ArgumentNullException("path");
            return FromBvh(System.IO.File.ReadAllBytes(path), fps);
        }

        /// <summary>Shoots the scene's whole screenplay with G: each segment continues from the last camera or cuts to a
        /// freshly adjusted placement (by <paramref name="adjustor"/>, ψ, or the exact adjuster when null); one shot when it
        /// has none. Returns FrameCount × 6 floats; the same seed gives the same cameras.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="generator"/> is null.</exception>
        public float[] Generate(Generator generator, Adjustor adjustor = null, ulong seed = 0)
        {
            if (generator == null) throw new ArgumentNullException("generator");
            var cameras = new float[checked(FrameCount * CinecamLibrary.PlacementFloats)];
            fixed (float* o = cameras)
                CinecamException.Check(NativeMethods.cinecam_scene_generate(generator, adjustor ?? cinecam_adjustor.Null, handle, seed,
                    o, CinecamLibrary.Len(cameras.Length)));
            return cameras;
        }

        /// <summary>As Generate, shot by the reference director in <paramref name="style"/> instead of G.</summary>
        public float[] Direct(Adjustor adjustor = null, DirectorStyle style = DirectorStyle.Steady, ulong seed = 0)
        {
            var cameras = new float[checked(FrameCount * CinecamLibrary.PlacementFloats)];
            fixed (float* o = cameras)
                CinecamException.Check(NativeMethods.cinecam_scene_direct(adjustor ?? cinecam_adjustor.Null, handle, (uint)style, seed,
                    o, CinecamLibrary.Len(cameras.Length)));
            return cameras;
        }

        static Scene Wrap(cinecam_scene h)
        {
            HandleCounter.Created();
            try
            {
                return new Scene(h);
            }
            catch
            {
                h.Dispose();
                throw;
            }
        }

        /// <summary>A copy of the actor's frames, FrameCount × 126 floats (one pose per frame).</summary>
        public float[] GetFrames()
        {
            var frames = new float[FrameCount * CinecamLibrary.PoseFloats];
            fixed (float* p = frames)
                CinecamException.Check(NativeMethods.cinecam_scene_get_frames(handle, p, CinecamLibrary.Len(frames.Length)));
            return frames;
        }

        /// <summary>The trajectory file (JSON) for <paramref name="cameras"/> (exactly FrameCount × 6 floats), with per-frame
        /// composition metrics (format "cinecam-trajectory", docs/SCENE_FORMAT.md).</summary>
        /// <exception cref="CinecamException">InvalidLength for another length, NonFinite for NaN.</exception>
        public string TrajectoryToJson(ReadOnlySpan<float> cameras)
        {
            fixed (float* c = &MemoryMarshal.GetReference(cameras))
            {
                UIntPtr needed;
                var status = NativeMethods.cinecam_trajectory_to_json(handle, c, CinecamLibrary.Len(cameras.Length), null, UIntPtr.Zero, &needed);
                if (status != cinecam_status.CINECAM_STATUS_BUFFER_TOO_SMALL) CinecamException.Check(status);
                var buffer = new byte[(int)(ulong)needed + 1];
                UIntPtr written;
                fixed (byte* b = buffer)
                    CinecamException.Check(NativeMethods.cinecam_trajectory_to_json(handle, c, CinecamLibrary.Len(cameras.Length),
                        b, CinecamLibrary.Len(buffer.Length), &written));
                return Encoding.UTF8.GetString(buffer, 0, (int)(ulong)written);
            }
        }

        /// <summary>True after Dispose; a call that needs the native object then throws ObjectDisposedException.</summary>
        public bool IsDisposed { get { return handle.IsClosed; } }

        /// <summary>Frees the native object now rather than at finalization. Calling it again does nothing.</summary>
        public void Dispose() { handle.Dispose(); }
    }

    // --- networks (ψ, G, streams) ----------------------------------------------------------------
    // Adjustor, Generator and GeneratorStream are SafeHandles (they derive from the raw handle
    // types), so Dispose frees them, a call in flight keeps them alive, and a forgotten one is
    // freed by the finalizer. The trained defaults may be missing from a build: Default() then
    // throws CinecamException(NotAvailable); load a weight file (docs/MODELS.md) instead.

    /// <summary>How ψ and G come from the library's defaults, a weight file or its bytes: they differ only in
    /// which native constructor they call, so both load through this one path.</summary>
    unsafe sealed class NetworkLoader<TRaw, TNetwork> where TRaw : AdoptableHandle where TNetwork : TRaw
    {
        internal delegate cinecam_status NewDefault(out TRaw raw);
        internal delegate cinecam_status NewFromFile(byte* path, out TRaw raw);
        internal delegate cinecam_status NewFromBytes(byte* bytes, UIntPtr len, out TRaw raw);

        readonly Func<TNetwork> make;
        readonly NewDefault newDefault;
        readonly NewFromFile newFromFile;
        readonly NewFromBytes newFromBytes;

        internal NetworkLoader(Func<TNetwork> make, NewDefault newDefault, NewFromFile newFromFile, NewFromBytes newFromBytes)
        {
            this.make = make;
            this.newDefault = newDefault;
            this.newFromFile = newFromFile;
            this.newFromBytes = newFromBytes;
        }

        internal TNetwork Adopt(cinecam_status status, TRaw raw)
        {
            using (raw)
            {
                CinecamException.Check(status);
                var network = make();
                network.AdoptFrom(raw);
                return network;
            }
        }

        internal TNetwork Default()
        {
            TRaw raw;
            var status = newDefault(out raw);
            return Adopt(status, raw);
        }

        internal TNetwork FromFile(string path)
        {
            if (path == null) throw new ArgumentNullException("path");
            TRaw raw;
            cinecam_status status;
            fixed (byte* p = CinecamLibrary.CString(path))
                status = newFromFile(p, out raw);
            return Adopt(status, raw);
        }

        internal TNetwork FromBytes(byte[] weights)
        {
            if (weights == null) throw new ArgumentNullException("weights");
            TRaw raw;
            cinecam_status status;
            fixed (byte* b = weights)
                status = newFromBytes(b, CinecamLibrary.Len(weights.Length), out raw);
            return Adopt(status, raw);
        }
    }

    /// <summary>The aesthetic adjustor network ψ: C0* = ψ(M0, C0). Immutable once loaded: share one across threads.</summary>
    public sealed unsafe class Adjustor : cinecam_adjustor
    {
        Adjustor() { }

        static readonly NetworkLoader<cinecam_adjustor, Adjustor> Loader = new NetworkLoader<cinecam_adjustor, Adjustor>(
            () => new Adjustor(), NativeMethods.cinecam_adjustor_new_default, NativeMethods.cinecam_adjustor_new_from_file,
            NativeMethods.cinecam_adjustor_new_from_bytes);

        /// <summary>The trained ψ compiled into the library. Dispose it to free the native object.</summary>
        /// <exception cref="CinecamException">NotAvailable when this build embeds none: load a weight file instead.</exception>
        public static Adjustor Default() { return Loader.Default(); }

        /// <summary>ψ from a safetensors weight file (docs/MODELS.md); a relative <paramref name="path"/> is resolved by the
        /// library against the process's working directory.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="path"/> is null.</exception>
        /// <exception cref="CinecamException">InvalidArgument when the file cannot be read; ParseError naming what is wrong
        /// (truncated, not cinecam's, a G file, a wrong shape); NonFinite for a NaN weight.</exception>
        public static Adjustor FromFile(string path) { return Loader.FromFile(path); }

        /// <summary>ψ from the bytes of a weight file; the bytes are only read during the call.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="weights"/> is null.</exception>
        /// <exception cref="CinecamException">ParseError or NonFinite, as FromFile.</exception>
        public static Adjustor FromBytes(byte[] weights) { return Loader.FromBytes(weights); }

        /// <summary>The weight file's metadata (architecture, provenance, "trained") as JSON.</summary>
        public string MetadataJson
        {
            get { return CinecamLibrary.Utf8((b, n, needed) => NativeMethods.cinecam_adjustor_metadata_json(this, b, n, needed)); }
        }

        /// <summary>ψ's adjustment of <paramref name="camera"/> (6 floats) for <paramref name="pose"/> (126 floats) into
        /// <paramref name="outCamera"/> (6 floats); the report's Method is AdjustMethod.Network.</summary>
        public AdjustReport Adjust(Intrinsics intrinsics, ReadOnlySpan<float> camera, ReadOnlySpan<float> pose, Span<float> outCamera)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            cinecam_adjust_report report;
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativeMethods.cinecam_adjust(this, &n, c, CinecamLibrary.Len(camera.Length),
                    p, CinecamLibrary.Len(pose.Length), o, CinecamLibrary.Len(outCamera.Length), &report));
            return AdjustReport.FromNative(report);
        }

        /// <summary>As the Span overload, returning the adjusted camera as a new 6-float array.</summary>
        public float[] Adjust(Intrinsics intrinsics, float[] camera, float[] pose, out AdjustReport report)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            report = Adjust(intrinsics, camera, pose, result);
            return result;
        }

        /// <summary>ψ over N (camera, pose) pairs: <paramref name="cameras"/> N × 6, <paramref name="poses"/> N × 126; returns N × 6.</summary>
        public float[] AdjustBatch(Intrinsics intrinsics, ReadOnlySpan<float> cameras, ReadOnlySpan<float> poses)
        {
            int count = cameras.Length / CinecamLibrary.PlacementFloats;
            var result = new float[count * CinecamLibrary.PlacementFloats];
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* c = &MemoryMarshal.GetReference(cameras))
            fixed (float* p = &MemoryMarshal.GetReference(poses))
            fixed (float* o = result)
                CinecamException.Check(NativeMethods.cinecam_adjust_batch(this, &n, CinecamLibrary.Len(count), c, CinecamLibrary.Len(cameras.Length),
                    p, CinecamLibrary.Len(poses.Length), o, CinecamLibrary.Len(result.Length)));
            return result;
        }

        /// <summary>True after Dispose; a call that needs the native object then throws ObjectDisposedException.</summary>
        public bool IsDisposed { get { return IsClosed; } }
    }

    /// <summary>The trajectory generator network G: C' = G(M, E, C0*). Immutable once loaded: share one
    /// across threads; the same inputs and seed give bit-identical cameras.</summary>
    public sealed unsafe class Generator : cinecam_generator
    {
        Generator() { }

        static readonly NetworkLoader<cinecam_generator, Generator> Loader = new NetworkLoader<cinecam_generator, Generator>(
            () => new Generator(), NativeMethods.cinecam_generator_new_default, NativeMethods.cinecam_generator_new_from_file,
            NativeMethods.cinecam_generator_new_from_bytes);

        /// <summary>The trained G compiled into the library. Dispose it to free the native object.</summary>
        /// <exception cref="CinecamException">NotAvailable when this build embeds none: load a weight file instead.</exception>
        public static Generator Default() { return Loader.Default(); }

        /// <summary>G from a safetensors weight file (docs/MODELS.md); a relative <paramref name="path"/> is resolved by the
        /// library against the process's working directory.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="path"/> is null.</exception>
        /// <exception cref="CinecamException">InvalidArgument when the file cannot be read; ParseError naming what is wrong
        /// (truncated, not cinecam's, a ψ file, a wrong shape); NonFinite for a NaN weight.</exception>
        public static Generator FromFile(string path) { return Loader.FromFile(path); }

        /// <summary>G from the bytes of a weight file; the bytes are only read during the call.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="weights"/> is null.</exception>
        /// <exception cref="CinecamException">ParseError or NonFinite, as FromFile.</exception>
        public static Generator FromBytes(byte[] weights) { return Loader.FromBytes(weights); }

        /// <summary>The weight file's metadata (architecture, provenance, "trained") as JSON.</summary>
        public string MetadataJson
        {
            get { return CinecamLibrary.Utf8((b, n, needed) => NativeMethods.cinecam_generator_metadata_json(this, b, n, needed)); }
        }

        /// <summary>A new Generator with these weights and the recurrent ones stored at <paramref name="precision"/>
        /// (Bf16: half the recurrent weights' bytes, within 5e-3 of f32; speed in docs/KERNELS.md); this one is unchanged.
        /// Dispose the new one as well.</summary>
        /// <exception cref="CinecamException">InvalidArgument for F32 from a Bf16 generator (the rounding cannot be undone).</exception>
        public Generator WithPrecision(Precision precision)
        {
            cinecam_generator raw;
            var status = NativeMethods.cinecam_generator_with_precision(this, (uint)precision, out raw);
            return Loader.Adopt(status, raw);
        }

        static uint Flags(bool adjust) { return adjust ? NativeMethods.CINECAM_GENERATE_ADJUST : 0u; }

        /// <summary>A camera per frame for <paramref name="motion"/> (T × 126 floats) under one emotion for the
        /// whole shot, from <paramref name="camera"/> (6 floats); returns T × 6 floats. With
        /// <paramref name="adjust"/> the start camera is first moved onto a third, by <paramref name="adjustor"/>
        /// (ψ) or, when it is null, by the exact adjuster. The same inputs and seed give bit-identical cameras.</summary>
        /// <exception cref="CinecamException">InvalidLength (motion not T × 126, camera not 6 floats); InvalidArgument for an
        /// emotion outside 0.05 to 3 or bad intrinsics; NonFinite for NaN; with adjust, the adjuster's errors too.</exception>
        public float[] Generate(Intrinsics intrinsics, ReadOnlySpan<float> motion, float emotion, ReadOnlySpan<float> camera,
            ulong seed = 0, bool adjust = true, Adjustor adjustor = null)
        {
            float e = emotion;
            return Generate(intrinsics, motion, new ReadOnlySpan<float>(&e, 1), camera, seed, adjust, adjustor);
        }

        /// <summary>As the other Generate with one emotion per frame (<paramref name="emotion"/> T values, or 1).</summary>
        public float[] Generate(Intrinsics intrinsics, ReadOnlySpan<float> motion, ReadOnlySpan<float> emotion, ReadOnlySpan<float> camera,
            ulong seed = 0, bool adjust = true, Adjustor adjustor = null)
        {
            var result = new float[motion.Length / CinecamLibrary.PoseFloats * CinecamLibrary.PlacementFloats];
            GenerateInto(intrinsics, motion, emotion, camera, result, seed, adjust, adjustor);
            return result;
        }

        /// <summary>Generate into a caller buffer (<paramref name="outCameras"/> exactly T × 6 floats), for hosts that reuse memory.</summary>
        public void GenerateInto(Intrinsics intrinsics, ReadOnlySpan<float> motion, ReadOnlySpan<float> emotion, ReadOnlySpan<float> camera,
            Span<float> outCameras, ulong seed = 0, bool adjust = true, Adjustor adjustor = null)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* m = &MemoryMarshal.GetReference(motion))
            fixed (float* e = &MemoryMarshal.GetReference(emotion))
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* o = &MemoryMarshal.GetReference(outCameras))
                CinecamException.Check(NativeMethods.cinecam_generate(this, adjustor ?? cinecam_adjustor.Null, &n,
                    m, CinecamLibrary.Len(motion.Length), e, CinecamLibrary.Len(emotion.Length), c, CinecamLibrary.Len(camera.Length),
                    seed, Flags(adjust), o, CinecamLibrary.Len(outCameras.Length)));
        }

        /// <summary>emotions.Length shots of <paramref name="frames"/> frames: <paramref name="motion"/> batch × frames × 126,
        /// <paramref name="emotions"/> one per shot, <paramref name="cameras"/> batch × 6; returns batch × frames × 6.
        /// Shot k equals Generate with seed + k. <paramref name="threads"/> (0 or 1: this thread) splits the batch.</summary>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="frames"/> or <paramref name="threads"/> is negative.</exception>
        /// <exception cref="CinecamException">As Generate, for any shot.</exception>
        public float[] GenerateBatch(Intrinsics intrinsics, int frames, ReadOnlySpan<float> motion, ReadOnlySpan<float> emotions,
            ReadOnlySpan<float> cameras, ulong seed = 0, bool adjust = true, Adjustor adjustor = null, int threads = 1)
        {
            if (frames < 0) throw new ArgumentOutOfRangeException("frames");
            if (threads < 0) throw new ArgumentOutOfRangeException("threads");
            int batch = emotions.Length;
            var result = new float[checked(batch * frames * CinecamLibrary.PlacementFloats)];
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* m = &MemoryMarshal.GetReference(motion))
            fixed (float* e = &MemoryMarshal.GetReference(emotions))
            fixed (float* c = &MemoryMarshal.GetReference(cameras))
            fixed (float* o = result)
                CinecamException.Check(NativeMethods.cinecam_generate_batch(this, adjustor ?? cinecam_adjustor.Null, &n,
                    CinecamLibrary.Len(batch), CinecamLibrary.Len(frames), m, CinecamLibrary.Len(motion.Length),
                    e, CinecamLibrary.Len(emotions.Length), c, CinecamLibrary.Len(cameras.Length),
                    seed, Flags(adjust), (uint)threads, o, CinecamLibrary.Len(result.Length)));
            return result;
        }

        /// <summary>G live at any host frame rate from <paramref name="camera"/> (already adjusted); see GeneratorLiveStream.</summary>
        public GeneratorLiveStream CreateLiveStream(ReadOnlySpan<float> camera, float emotion, ulong seed = 0)
        {
            return new GeneratorLiveStream(this, camera, emotion, seed);
        }

        /// <summary>A frame-by-frame stream from <paramref name="startCamera"/> (already adjusted); see GeneratorStream.</summary>
        public GeneratorStream CreateStream(ReadOnlySpan<float> startCamera, float emotion, ulong seed = 0)
        {
            return new GeneratorStream(this, startCamera, emotion, seed);
        }

        /// <summary>True after Dispose; a call that needs the native object then throws ObjectDisposedException.</summary>
        public bool IsDisposed { get { return IsClosed; } }
    }

    /// <summary>G one frame at a time for a live game: Push one pose per model frame (30 fps) and get that
    /// frame's camera, equal (within 1e-4) to Generator.Generate on the same frames, emotion and seed with
    /// adjust off. Keeps working after its Generator is disposed (the weights are shared). One thread at a time.</summary>
    public sealed unsafe class GeneratorStream : cinecam_stream
    {
        /// <summary>Starts a stream of <paramref name="generator"/>; dispose it to free the native object.</summary>
        /// <param name="generator">The G to run; it may be disposed while the stream lives.</param>
        /// <param name="startCamera">6 floats, already adjusted (Generate's adjust flag does not apply here).</param>
        /// <param name="emotion">E for the whole shot, 0.05 to 3 (below 1 relaxed, above 1 tense).</param>
        /// <param name="seed">Seeds G's noise; the same seed gives the same cameras.</param>
        /// <exception cref="ArgumentNullException"><paramref name="generator"/> is null.</exception>
        /// <exception cref="CinecamException">InvalidLength, NonFinite or InvalidArgument for a bad camera or emotion.</exception>
        public GeneratorStream(Generator generator, ReadOnlySpan<float> startCamera, float emotion, ulong seed = 0)
        {
            if (generator == null) throw new ArgumentNullException("generator");
            cinecam_stream raw;
            cinecam_status status;
            fixed (float* c = &MemoryMarshal.GetReference(startCamera))
                status = NativeMethods.cinecam_stream_new(generator, c, CinecamLibrary.Len(startCamera.Length), emotion, seed, out raw);
            using (raw)
            {
                CinecamException.Check(status);
                AdoptFrom(raw);
            }
        }

        /// <summary>The camera (6 floats into <paramref name="outCamera"/>) for the next pose (126 floats), one model frame
        /// (1/30 s) after the previous one.</summary>
        /// <exception cref="CinecamException">InvalidLength or NonFinite for a bad pose or buffer.</exception>
        public void Push(ReadOnlySpan<float> pose, Span<float> outCamera)
        {
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativeMethods.cinecam_stream_push(this, p, CinecamLibrary.Len(pose.Length), o, CinecamLibrary.Len(outCamera.Length)));
        }

        /// <summary>The camera for the next pose, as a new 6-float array.</summary>
        public float[] Push(ReadOnlySpan<float> pose)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            Push(pose, result);
            return result;
        }

        /// <summary>Starts over: the next pose is frame 0 of a new shot (same start camera, emotion and seed).</summary>
        public void Reset()
        {
            CinecamException.Check(NativeMethods.cinecam_stream_reset(this));
        }

        /// <summary>True after Dispose; a call that needs the native object then throws ObjectDisposedException.</summary>
        public bool IsDisposed { get { return IsClosed; } }
    }
    // --- end networks ---

    // --- live loop (docs/LIVE.md) ---

    /// <summary>The director's artist styles, in the order cinecam_director_stream_new takes them.</summary>
    public enum DirectorStyle : uint
    {
        /// <summary>Follows the actor with smooth springs; little drift.</summary>
        Steady = 0,
        /// <summary>Follows with looser springs and a constant operator sway, even when calm.</summary>
        Handheld = 1,
        /// <summary>Follows while dollying in, eased over the shot's duration.</summary>
        PushIn = 2,
        /// <summary>Trucks along with the actor's travel, keeping height.</summary>
        LateralTrack = 3,
        /// <summary>Follows while slowly orbiting the actor, eased over the shot's duration.</summary>
        OrbitDrift = 4,
        /// <summary>Follows while craning up or down, eased over the shot's duration.</summary>
        Crane = 5,
    }

    /// <summary>A camera trajectory evaluated at any time: the same bits for the same time in any order,
    /// so Timeline scrubbing and reverse playback are exact. Immutable: share one across threads.</summary>
    public sealed unsafe class Trajectory : IDisposable
    {
        /// <summary>Floats per baked key: time, x, y, z, yaw, pitch, roll, then the six slopes per second.</summary>
        public const int BakedKeyFloats = (int)NativeMethods.CINECAM_BAKED_KEY_FLOATS;

        readonly cinecam_trajectory handle;

        /// <summary>A trajectory through <paramref name="cameras"/>: positions on a C1 Catmull-Rom spline, rotations on a
        /// spline of unit quaternions. The cameras are copied; dispose it to free the native object.</summary>
        /// <param name="cameras">T × 6 floats [x, y, z, yaw, pitch, roll], one every 1/<paramref name="fps"/> s; T ≥ 1.</param>
        /// <param name="fps">Camera rate, frames per second.</param>
        /// <exception cref="CinecamException">InvalidLength for no cameras or a length not a multiple of 6, NonFinite
        /// for NaN, InvalidArgument for a bad fps.</exception>
        public Trajectory(ReadOnlySpan<float> cameras, float fps)
        {
            fixed (float* c = &MemoryMarshal.GetReference(cameras))
                CinecamException.Check(NativeMethods.cinecam_trajectory_new(c, CinecamLibrary.Len(cameras.Length), fps, out handle));
            HandleCounter.Created();
        }

        /// <summary>Seconds from the first camera to the last.</summary>
        public double Duration
        {
            get
            {
                double d;
                CinecamException.Check(NativeMethods.cinecam_trajectory_duration(handle, &d));
                return d;
            }
        }

        /// <summary>Writes the camera at <paramref name="time"/> seconds (held at the ends outside [0, Duration]) to
        /// <paramref name="outCamera"/> (exactly 6 floats).</summary>
        public void Sample(double time, Span<float> outCamera)
        {
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativeMethods.cinecam_trajectory_sample(handle, time, o, CinecamLibrary.Len(outCamera.Length)));
        }

        /// <summary>The camera at <paramref name="time"/> seconds as a new 6-float array.</summary>
        public float[] Sample(double time)
        {
            var camera = new float[CinecamLibrary.PlacementFloats];
            Sample(time, camera);
            return camera;
        }

        /// <summary>Keys (KeyCount × BakedKeyFloats floats) sampled at <paramref name="rateHz"/>, keeping only those that
        /// per-channel Hermite curves (AnimationCurve) through the others cannot reproduce within
        /// <paramref name="positionToleranceM"/> metres and <paramref name="angleToleranceDeg"/> degrees.</summary>
        /// <exception cref="CinecamException">InvalidArgument for a rate outside (0, 1000] Hz, a negative tolerance, or more
        /// samples than the bake allows (lower the rate or split the shot).</exception>
        public float[] Bake(float rateHz, float positionToleranceM = 0.001f, float angleToleranceDeg = 0.05f)
        {
            UIntPtr count;
            var status = NativeMethods.cinecam_trajectory_bake(handle, rateHz, positionToleranceM, angleToleranceDeg, null, UIntPtr.Zero, &count);
            if (status != cinecam_status.CINECAM_STATUS_BUFFER_TOO_SMALL) CinecamException.Check(status);
            var keys = new float[checked((int)(ulong)count * BakedKeyFloats)];
            fixed (float* k = keys)
                CinecamException.Check(NativeMethods.cinecam_trajectory_bake(handle, rateHz, positionToleranceM, angleToleranceDeg,
                    k, CinecamLibrary.Len(keys.Length), &count));
            return keys;
        }

        /// <summary>True after Dispose; a call that needs the native object then throws ObjectDisposedException.</summary>
        public bool IsDisposed { get { return handle.IsClosed; } }

        /// <summary>Frees the native object now rather than at finalization. Calling it again does nothing.</summary>
        public void Dispose() { handle.Dispose(); }
    }

    /// <summary>What the director's and G's live streams share: push a host frame (pose and dt) and get the camera
    /// for it, cut with Reset, and read the latency. Each stream names only its native calls. Feed it from one thread.</summary>
    public abstract unsafe class LiveStream<THandle> : IDisposable where THandle : SafeHandle
    {
        /// <summary>Set by the subclass's constructor from its native `_new` function.</summary>
        protected THandle handle;

        internal LiveStream() { }

        /// <summary>The stream's native push: Push's arguments as pointers and lengths.</summary>
        /// <param name="pose">126 floats.</param>
        /// <param name="poseLen">Floats at <paramref name="pose"/>.</param>
        /// <param name="dt">Seconds since the previous push.</param>
        /// <param name="outCamera">Receives 6 floats.</param>
        /// <param name="outCameraLen">Floats at <paramref name="outCamera"/>.</param>
        /// <returns>The native status; the caller checks it.</returns>
        protected abstract cinecam_status NativePush(float* pose, UIntPtr poseLen, float dt, float* outCamera, UIntPtr outCameraLen);
        /// <summary>The stream's native reset.</summary>
        /// <param name="camera">6 floats, or null for the stream's first camera.</param>
        /// <param name="cameraLen">Floats at <paramref name="camera"/>.</param>
        /// <returns>The native status; the caller checks it.</returns>
        protected abstract cinecam_status NativeReset(float* camera, UIntPtr cameraLen);
        /// <summary>The stream's native latency query.</summary>
        /// <param name="seconds">Receives the latency.</param>
        /// <returns>The native status; the caller checks it.</returns>
        protected abstract cinecam_status NativeLatency(double* seconds);

        /// <summary>Pushes one frame: the pose (126 floats) and the seconds since the previous push; writes the camera
        /// (6 floats). dt = 0 returns the last camera; a gap over 0.5 s restarts the stream's camera from it.</summary>
        /// <exception cref="CinecamException">NonFinite for a NaN or infinite dt, InvalidArgument for a negative one (time cannot
        /// run backwards: Reset for a cut); the stream is then unchanged. InvalidLength or NonFinite for a bad pose.</exception>
        public void Push(ReadOnlySpan<float> pose, float dt, Span<float> outCamera)
        {
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativePush(p, CinecamLibrary.Len(pose.Length), dt, o, CinecamLibrary.Len(outCamera.Length)));
        }

        /// <summary>As the Span overload of Push, returning the camera as a new 6-float array.</summary>
        public float[] Push(float[] pose, float dt)
        {
            var camera = new float[CinecamLibrary.PlacementFloats];
            Push(pose, dt, camera);
            return camera;
        }

        /// <summary>A cut: the next push starts a new shot from <paramref name="camera"/> (6 floats).</summary>
        public void Reset(ReadOnlySpan<float> camera)
        {
            fixed (float* c = &MemoryMarshal.GetReference(camera))
                CinecamException.Check(NativeReset(c, CinecamLibrary.Len(camera.Length)));
        }

        /// <summary>The next push starts the shot again from the camera the stream was made with.</summary>
        public void Reset()
        {
            CinecamException.Check(NativeReset(null, UIntPtr.Zero));
        }

        /// <summary>Seconds between a push and the model time of the camera it returns (one step, 1/30 s).</summary>
        public double Latency
        {
            get
            {
                double l;
                CinecamException.Check(NativeLatency(&l));
                return l;
            }
        }

        /// <summary>True after Dispose; a call that needs the native object then throws ObjectDisposedException.</summary>
        public bool IsDisposed { get { return handle.IsClosed; } }

        /// <summary>Frees the native object now rather than at finalization. Calling it again does nothing.</summary>
        public void Dispose() { handle.Dispose(); }
    }

    /// <summary>The reference director in a game loop at any frame rate: push each frame's pose and
    /// Time.deltaTime, get the camera for that frame (Latency seconds behind). Feed it from one thread.</summary>
    public sealed unsafe class DirectorStream : LiveStream<cinecam_director_stream>
    {
        /// <summary>Starts the director; dispose it to free the native object.</summary>
        /// <param name="intrinsics">The camera the director frames for.</param>
        /// <param name="camera">The start camera (6 floats; adjust it onto a third first for the best framing).</param>
        /// <param name="emotion">E for the whole shot, 0.05 to 3 (below 1 relaxed, above 1 tense).</param>
        /// <param name="style">The artist style.</param>
        /// <param name="seed">Seeds the director's noise; the same seed and frames give the same cameras.</param>
        /// <param name="durationS">The shot's expected length for the push-in/orbit/crane ease; 0 for 5 s. After it the move holds.</param>
        /// <exception cref="CinecamException">InvalidArgument for bad intrinsics, emotion or duration; InvalidLength or
        /// NonFinite for a bad camera.</exception>
        public DirectorStream(Intrinsics intrinsics, ReadOnlySpan<float> camera, float emotion, DirectorStyle style = DirectorStyle.Steady,
            ulong seed = 0, float durationS = 0f)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* c = &MemoryMarshal.GetReference(camera))
                CinecamException.Check(NativeMethods.cinecam_director_stream_new(&n, c, CinecamLibrary.Len(camera.Length), emotion,
                    (uint)style, seed, durationS, out handle));
            HandleCounter.Created();
        }

        /// <summary>Calls the native push of this stream type.</summary>
        /// <param name="pose">126 floats.</param>
        /// <param name="poseLen">Floats at <paramref name="pose"/>.</param>
        /// <param name="dt">Seconds since the previous push.</param>
        /// <param name="outCamera">Receives 6 floats.</param>
        /// <param name="outCameraLen">Floats at <paramref name="outCamera"/>.</param>
        /// <returns>The native status.</returns>
        protected override cinecam_status NativePush(float* pose, UIntPtr poseLen, float dt, float* outCamera, UIntPtr outCameraLen)
        {
            return NativeMethods.cinecam_director_stream_push(handle, pose, poseLen, dt, outCamera, outCameraLen);
        }

        /// <summary>Calls the native reset of this stream type.</summary>
        /// <param name="camera">6 floats, or null for the stream's first camera.</param>
        /// <param name="cameraLen">Floats at <paramref name="camera"/>.</param>
        /// <returns>The native status.</returns>
        protected override cinecam_status NativeReset(float* camera, UIntPtr cameraLen)
        {
            return NativeMethods.cinecam_director_stream_reset(handle, camera, cameraLen);
        }

        /// <summary>Calls the native latency query of this stream type.</summary>
        /// <param name="seconds">Receives the latency.</param>
        /// <returns>The native status.</returns>
        protected override cinecam_status NativeLatency(double* seconds)
        {
            return NativeMethods.cinecam_director_stream_latency(handle, seconds);
        }
    }

    /// <summary>G in a game loop at any frame rate, as DirectorStream is the director: push each frame's pose and
    /// Time.deltaTime, get the camera for that frame (Latency seconds behind). Keeps working after its Generator is
    /// disposed (the weights are shared). Feed it from one thread.</summary>
    public sealed unsafe class GeneratorLiveStream : LiveStream<cinecam_generator_live_stream>
    {
        /// <summary>Starts G live; dispose it to free the native object.</summary>
        /// <param name="generator">The G to run; it may be disposed while the stream lives.</param>
        /// <param name="camera">The start camera (6 floats; adjust it onto a third first for the best framing).</param>
        /// <param name="emotion">E for the whole shot, 0.05 to 3 (below 1 relaxed, above 1 tense).</param>
        /// <param name="seed">Seeds G's noise.</param>
        /// <exception cref="ArgumentNullException"><paramref name="generator"/> is null.</exception>
        /// <exception cref="CinecamException">InvalidArgument for a bad emotion; InvalidLength or NonFinite for a bad camera.</exception>
        public GeneratorLiveStream(Generator generator, ReadOnlySpan<float> camera, float emotion, ulong seed = 0)
        {
            if (generator == null) throw new ArgumentNullException("generator");
            fixed (float* c = &MemoryMarshal.GetReference(camera))
                CinecamException.Check(NativeMethods.cinecam_generator_live_stream_new(generator, c, CinecamLibrary.Len(camera.Length),
                    emotion, seed, out handle));
            HandleCounter.Created();
        }

        /// <summary>Calls the native push of this stream type.</summary>
        /// <param name="pose">126 floats.</param>
        /// <param name="poseLen">Floats at <paramref name="pose"/>.</param>
        /// <param name="dt">Seconds since the previous push.</param>
        /// <param name="outCamera">Receives 6 floats.</param>
        /// <param name="outCameraLen">Floats at <paramref name="outCamera"/>.</param>
        /// <returns>The native status.</returns>
        protected override cinecam_status NativePush(float* pose, UIntPtr poseLen, float dt, float* outCamera, UIntPtr outCameraLen)
        {
            return NativeMethods.cinecam_generator_live_stream_push(handle, pose, poseLen, dt, outCamera, outCameraLen);
        }

        /// <summary>Calls the native reset of this stream type.</summary>
        /// <param name="camera">6 floats, or null for the stream's first camera.</param>
        /// <param name="cameraLen">Floats at <paramref name="camera"/>.</param>
        /// <returns>The native status.</returns>
        protected override cinecam_status NativeReset(float* camera, UIntPtr cameraLen)
        {
            return NativeMethods.cinecam_generator_live_stream_reset(handle, camera, cameraLen);
        }

        /// <summary>Calls the native latency query of this stream type.</summary>
        /// <param name="seconds">Receives the latency.</param>
        /// <returns>The native status.</returns>
        protected override cinecam_status NativeLatency(double* seconds)
        {
            return NativeMethods.cinecam_generator_live_stream_latency(handle, seconds);
        }
    }

    /// <summary>The reference director on raw arrays (no scene, no handle).</summary>
    public static unsafe class Director
    {
        /// <summary>A camera per frame of <paramref name="motion"/> (T × 126 floats) from <paramref name="camera"/> (6 floats,
        /// used as given) at one emotion; returns T × 6 floats. Deterministic for a seed.</summary>
        public static float[] Direct(Intrinsics intrinsics, ReadOnlySpan<float> motion, float emotion, ReadOnlySpan<float> camera,
            DirectorStyle style = DirectorStyle.Steady, ulong seed = 0)
        {
            float e = emotion;
            return Direct(intrinsics, motion, new ReadOnlySpan<float>(&e, 1), camera, style, seed);
        }

        /// <summary>As above with one emotion per frame (<paramref name="emotion"/> T values, or 1).</summary>
        public static float[] Direct(Intrinsics intrinsics, ReadOnlySpan<float> motion, ReadOnlySpan<float> emotion, ReadOnlySpan<float> camera,
            DirectorStyle style = DirectorStyle.Steady, ulong seed = 0)
        {
            var cameras = new float[motion.Length / CinecamLibrary.PoseFloats * CinecamLibrary.PlacementFloats];
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* m = &MemoryMarshal.GetReference(motion))
            fixed (float* e = &MemoryMarshal.GetReference(emotion))
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* o = cameras)
                CinecamException.Check(NativeMethods.cinecam_direct(&n, m, CinecamLibrary.Len(motion.Length), e, CinecamLibrary.Len(emotion.Length),
                    c, CinecamLibrary.Len(camera.Length), (uint)style, seed, o, CinecamLibrary.Len(cameras.Length)));
            return cameras;
        }
    }
    // --- end live loop ---

    /// <summary>The keep-in-frame guard: turns a camera from any source (G, the director, a live stream, your own)
    /// by the smallest pan/tilt that keeps the actor's head and body centre inside the safe area. A pure function of
    /// the frame, so guarding each camera a live stream returns equals guarding the baked trajectory.</summary>
    public static unsafe class KeepInFrame
    {
        /// <summary>The library's defaults: the inner 90 % of the frame (margin 0.05), a soft knee 3 % wide.</summary>
        public static cinecam_keep_in_frame_options DefaultOptions
        {
            get
            {
                cinecam_keep_in_frame_options o;
                CinecamException.Check(NativeMethods.cinecam_keep_in_frame_options_default(&o));
                return o;
            }
        }

        /// <summary>Guards one camera (6 floats) for one <paramref name="pose"/> (126 floats); returns the turned camera.</summary>
        /// <param name="intrinsics">The camera's lens and frame.</param>
        /// <param name="pose">The actor's pose this frame, 126 floats.</param>
        /// <param name="camera">The camera to guard, 6 floats.</param>
        /// <param name="panDeg">The pan applied, degrees (positive: right).</param>
        /// <param name="tiltDeg">The tilt applied, degrees (positive: up).</param>
        /// <param name="options">Safe area and knee; null for <see cref="DefaultOptions"/>.</param>
        /// <exception cref="CinecamException">Invalid lengths, non-finite input or options out of range.</exception>
        public static float[] Camera(Intrinsics intrinsics, ReadOnlySpan<float> pose, ReadOnlySpan<float> camera, out float panDeg, out float tiltDeg,
            cinecam_keep_in_frame_options? options = null)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            float* turn = stackalloc float[2];
            cinecam_intrinsics n = intrinsics.ToNative();
            cinecam_keep_in_frame_options o = options ?? default(cinecam_keep_in_frame_options);
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* r = result)
                CinecamException.Check(NativeMethods.cinecam_keep_in_frame(&n, options.HasValue ? &o : null, p, CinecamLibrary.Len(pose.Length),
                    c, CinecamLibrary.Len(camera.Length), r, CinecamLibrary.Len(result.Length), turn));
            panDeg = turn[0];
            tiltDeg = turn[1];
            return result;
        }

        /// <summary>Guards a trajectory in place: <paramref name="cameras"/> (T × 6 floats) for the frames of
        /// <paramref name="motion"/> (T × 126 floats); on refused input the cameras are left as they were.</summary>
        /// <param name="intrinsics">The camera's lens and frame.</param>
        /// <param name="motion">The actor's poses, T × 126 floats.</param>
        /// <param name="cameras">The cameras, T × 6 floats, turned in place.</param>
        /// <param name="options">Safe area and knee; null for <see cref="DefaultOptions"/>.</param>
        /// <returns>How many frames it turned and the largest turn.</returns>
        /// <exception cref="CinecamException">Invalid lengths, non-finite input or options out of range.</exception>
        public static cinecam_keep_in_frame_report Trajectory(Intrinsics intrinsics, ReadOnlySpan<float> motion, Span<float> cameras,
            cinecam_keep_in_frame_options? options = null)
        {
            cinecam_keep_in_frame_report report;
            cinecam_intrinsics n = intrinsics.ToNative();
            cinecam_keep_in_frame_options o = options ?? default(cinecam_keep_in_frame_options);
            fixed (float* m = &MemoryMarshal.GetReference(motion))
            fixed (float* c = &MemoryMarshal.GetReference(cameras))
                CinecamException.Check(NativeMethods.cinecam_keep_in_frame_trajectory(&n, options.HasValue ? &o : null, m, CinecamLibrary.Len(motion.Length),
                    c, CinecamLibrary.Len(cameras.Length), &report));
            return report;
        }
    }

    /// <summary>Shot sizes as camera operators name them, widest first (docs/CONVENTIONS.md, "Shot sizes"): the C
    /// <c>CINECAM_SHOT_*</c> constants, value for value. <see cref="Keep"/> asks <see cref="Shot.Frame(Intrinsics, ReadOnlySpan{float}, ReadOnlySpan{float}, ShotSize, out float, out Framing)"/>
    /// to keep the camera's own size. <see cref="Shot.Name"/> and <see cref="Shot.ParseSize"/> convert to and from the names
    /// scenes and the CLI write ("medium-close").</summary>
    public enum ShotSize : uint
    {
        /// <summary>Keep the camera's own size: Shot.Frame returns the camera as given.</summary>
        Keep = NativeMethods.CINECAM_SHOT_KEEP,
        /// <summary>The whole body with room around it.</summary>
        Long = NativeMethods.CINECAM_SHOT_LONG,
        /// <summary>Head to feet with a little room.</summary>
        Full = NativeMethods.CINECAM_SHOT_FULL,
        /// <summary>Cut above the knees (mid-thigh): the "American" or three-quarter shot.</summary>
        MediumLong = NativeMethods.CINECAM_SHOT_MEDIUM_LONG,
        /// <summary>The waist in, cut just below the hip line.</summary>
        Medium = NativeMethods.CINECAM_SHOT_MEDIUM,
        /// <summary>Cut at mid-chest.</summary>
        MediumClose = NativeMethods.CINECAM_SHOT_MEDIUM_CLOSE,
        /// <summary>Head and shoulders.</summary>
        CloseUp = NativeMethods.CINECAM_SHOT_CLOSE_UP,
    }

    /// <summary>What a camera shows of the actor (<see cref="Shot.Measure"/>); each value is null where it does not apply.</summary>
    public struct Framing
    {
        /// <summary>The shot size; null where no size applies (the eyes are off frame, or a lying actor is cut).</summary>
        public ShotSize? Size;
        /// <summary>Room above the crown as a share of the frame height, negative when the crown is cut; null unless the actor
        /// is upright with the crown in front of the camera.</summary>
        public float? Headroom;
        /// <summary>Room ahead of the actor (the way it faces), body centre to frame edge, as a share of the width; null unless
        /// the actor faces more than 20° off the camera's axis.</summary>
        public float? LeadRoom;
        /// <summary>The pose index of the joint (ankle, knee, waist = Hips, elbow) whose line the bottom edge cuts at, within 5 %
        /// of the frame height; null when it cuts at none.</summary>
        public int? CutAtJoint;

        /// <summary>The same values from the C struct.</summary>
        /// <param name="n">A framing from a native call.</param>
        public static Framing FromNative(cinecam_framing n)
        {
            return new Framing
            {
                Size = n.size == NativeMethods.CINECAM_SHOT_KEEP ? (ShotSize?)null : (ShotSize)n.size,
                Headroom = n.has_headroom != 0 ? n.headroom : (float?)null,
                LeadRoom = n.has_lead_room != 0 ? n.lead_room : (float?)null,
                CutAtJoint = n.cut_at_joint >= 0 ? n.cut_at_joint : (int?)null,
            };
        }
    }

    /// <summary>Shot sizes: frame a camera from any source to a size (a dolly, or a zoom within a focal range first), and read
    /// the size, headroom, lead room and any joint-line cut off any camera. Run an adjuster after Frame to put the body on a third.</summary>
    public static unsafe class Shot
    {
        static readonly string[] Names = { "keep", "long", "full", "medium-long", "medium", "medium-close", "close-up" };

        /// <summary>The size's name as scenes and the CLI write it: "long", "full", "medium-long", "medium", "medium-close",
        /// "close-up", or "keep".</summary>
        /// <param name="size">A shot size.</param>
        /// <exception cref="ArgumentOutOfRangeException">A value that is not a <see cref="ShotSize"/>.</exception>
        public static string Name(ShotSize size)
        {
            if ((uint)size >= Names.Length) throw new ArgumentOutOfRangeException("size", size, "not a ShotSize (0 keep to 6 close-up)");
            return Names[(int)size];
        }

        /// <summary>The size named <paramref name="name"/> as scenes write it ("medium-close", "keep").</summary>
        /// <param name="name">One of long, full, medium-long, medium, medium-close, close-up or keep.</param>
        /// <exception cref="ArgumentException">An unknown name; the message names it.</exception>
        public static ShotSize ParseSize(string name)
        {
            if (name == null) throw new ArgumentNullException("name");
            int i = Array.IndexOf(Names, name);
            if (i < 0) throw new ArgumentException("unknown shot '" + name + "'; expected long, full, medium-long, medium, medium-close, close-up or keep", "name");
            return (ShotSize)i;
        }

        /// <summary>Frames <paramref name="camera"/> (6 floats) to shot <paramref name="size"/> for <paramref name="pose"/> (126
        /// floats) by a dolly: moves it along its line to the framed part of the body and tilts it, so the frame's edges fall where
        /// the size puts them, never on a joint line; its pan keeps the actor where the camera had it horizontally. The focal length
        /// is kept. <see cref="ShotSize.Keep"/> returns the camera as given. Returns the new camera.</summary>
        /// <param name="intrinsics">The camera's lens and frame.</param>
        /// <param name="pose">The actor's pose, 126 floats.</param>
        /// <param name="camera">The rough camera, 6 floats.</param>
        /// <param name="size">The shot size to frame.</param>
        /// <param name="focalLengthMm">The camera's focal length: intrinsics.FocalLengthMm.</param>
        /// <param name="framing">What the returned camera shows (as <see cref="Measure"/> on it).</param>
        /// <exception cref="CinecamException">InvalidArgument for a size that is not a <see cref="ShotSize"/> or a shot no camera can
        /// make from here (the message says what to change: start further away, or give a focal range); InvalidLength or NonFinite
        /// for bad buffers.</exception>
        public static float[] Frame(Intrinsics intrinsics, ReadOnlySpan<float> pose, ReadOnlySpan<float> camera, ShotSize size,
            out float focalLengthMm, out Framing framing)
        {
            return Frame(intrinsics, pose, camera, size, null, out focalLengthMm, out framing);
        }

        /// <summary>As <see cref="Frame(Intrinsics, ReadOnlySpan{float}, ReadOnlySpan{float}, ShotSize, out float, out Framing)"/>,
        /// zooming first within [<paramref name="focalMinMm"/>, <paramref name="focalMaxMm"/>] (1 ≤ min ≤ max ≤ 2000) and dollying
        /// for what the range cannot reach. Give the camera <paramref name="focalLengthMm"/>. Example:
        /// <c>Shot.Frame(intr, pose, c0, ShotSize.MediumClose, 18, 135, out focal, out framing)</c>.</summary>
        /// <param name="intrinsics">The camera's lens and frame; its focal length is where the zoom starts.</param>
        /// <param name="pose">The actor's pose, 126 floats.</param>
        /// <param name="camera">The rough camera, 6 floats.</param>
        /// <param name="size">The shot size to frame.</param>
        /// <param name="focalMinMm">The shortest focal length the zoom may use, mm.</param>
        /// <param name="focalMaxMm">The longest focal length the zoom may use, mm.</param>
        /// <param name="focalLengthMm">The focal length the shot needs, within the range (intrinsics.FocalLengthMm for Keep).</param>
        /// <param name="framing">What the returned camera shows with that focal length.</param>
        /// <exception cref="CinecamException">InvalidArgument for a range outside 1–2000 mm, min &gt; max or NaN; otherwise as the
        /// overload without a range.</exception>
        public static float[] Frame(Intrinsics intrinsics, ReadOnlySpan<float> pose, ReadOnlySpan<float> camera, ShotSize size,
            float focalMinMm, float focalMaxMm, out float focalLengthMm, out Framing framing)
        {
            float* range = stackalloc float[2];
            range[0] = focalMinMm;
            range[1] = focalMaxMm;
            return Frame(intrinsics, pose, camera, size, range, out focalLengthMm, out framing);
        }

        static float[] Frame(Intrinsics intrinsics, ReadOnlySpan<float> pose, ReadOnlySpan<float> camera, ShotSize size, float* range,
            out float focalLengthMm, out Framing framing)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            float focal;
            cinecam_framing f;
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* c = &MemoryMarshal.GetReference(camera))
            fixed (float* r = result)
                CinecamException.Check(NativeMethods.cinecam_frame_shot(&n, p, CinecamLibrary.Len(pose.Length), c, CinecamLibrary.Len(camera.Length),
                    (uint)size, range, r, CinecamLibrary.Len(result.Length), &focal, &f));
            focalLengthMm = focal;
            framing = Framing.FromNative(f);
            return result;
        }

        /// <summary>What <paramref name="camera"/> (6 floats) shows of <paramref name="pose"/> (126 floats): the shot size, headroom,
        /// lead room and any joint-line cut. Any camera: a trajectory's, G's, the director's, your own.</summary>
        /// <param name="intrinsics">The camera's lens and frame.</param>
        /// <param name="pose">The actor's pose, 126 floats.</param>
        /// <param name="camera">The camera, 6 floats.</param>
        /// <exception cref="CinecamException">InvalidLength, NonFinite, or InvalidArgument for bad intrinsics.</exception>
        public static Framing Measure(Intrinsics intrinsics, ReadOnlySpan<float> pose, ReadOnlySpan<float> camera)
        {
            cinecam_framing f;
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* c = &MemoryMarshal.GetReference(camera))
                CinecamException.Check(NativeMethods.cinecam_measure_framing(&n, p, CinecamLibrary.Len(pose.Length), c, CinecamLibrary.Len(camera.Length), &f));
            return Framing.FromNative(f);
        }
    }
}
