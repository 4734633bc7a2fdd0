// Idiomatic layer over NativeMethods: value types with C# names, exceptions instead of
// status codes, SafeHandle-owned objects, and array/Span overloads. No UnityEngine
// dependency, so it runs on plain .NET/Mono; Vector3/Quaternion helpers live in the Unity package.
using System;
using System.Runtime.InteropServices;
using System.Text;
using Cinecam.Native;

namespace Cinecam
{
    /// <summary>Mirrors cinecam_status; DriftTest checks every value against the header.</summary>
    public enum Status
    {
        Ok = 0,
        NullPointer = 1,
        InvalidLength = 2,
        InvalidArgument = 3,
        NonFinite = 4,
        ParseError = 5,
        NoJointOnFrame = 6,
        BufferTooSmall = 7,
        AbiMismatch = 8,
        NotAvailable = 9,
        InternalError = 10,
    }

    /// <summary>A failed cinecam call: the native status and the library's message for it.</summary>
    public class CinecamException : Exception
    {
        public Status Status { get; private set; }
        public string NativeMessage { get; private set; }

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

    public enum GateFit : uint { Vertical = 0, Horizontal = 1, Fill = 2, Overscan = 3 }

    /// <summary>Like Unity's physical camera (docs/CONVENTIONS.md).</summary>
    [Serializable]
    public struct Intrinsics
    {
        public float FocalLengthMm;
        public float SensorWidthMm;
        public float SensorHeightMm;
        public uint WidthPx;
        public uint HeightPx;
        public GateFit GateFit;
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
        public unsafe void GetFieldOfView(out float verticalDeg, out float horizontalDeg)
        {
            cinecam_intrinsics n = ToNative();
            float v, h;
            CinecamException.Check(NativeMethods.cinecam_intrinsics_fov(&n, &v, &h));
            verticalDeg = v;
            horizontalDeg = h;
        }

        public cinecam_intrinsics ToNative()
        {
            return new cinecam_intrinsics
            {
                focal_length_mm = FocalLengthMm, sensor_width_mm = SensorWidthMm, sensor_height_mm = SensorHeightMm,
                width_px = WidthPx, height_px = HeightPx, gate_fit = (uint)GateFit, near_clip_m = NearClipM,
            };
        }

        public static Intrinsics FromNative(cinecam_intrinsics n)
        {
            return new Intrinsics
            {
                FocalLengthMm = n.focal_length_mm, SensorWidthMm = n.sensor_width_mm, SensorHeightMm = n.sensor_height_mm,
                WidthPx = n.width_px, HeightPx = n.height_px, GateFit = (GateFit)n.gate_fit, NearClipM = n.near_clip_m,
            };
        }
    }

    /// <summary>Options of the composition analysis and the exact adjuster.</summary>
    [Serializable]
    public struct AdjustOptions
    {
        public float BodySigmaM;
        public float LieThresholdM;
        public float MaxTranslationM;
        public float TolerancePx;
        public float ClearanceM;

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

        public cinecam_adjust_options ToNative()
        {
            return new cinecam_adjust_options
            {
                body_sigma_m = BodySigmaM, lie_threshold_m = LieThresholdM, max_translation_m = MaxTranslationM,
                tolerance_px = TolerancePx, clearance_m = ClearanceM,
            };
        }
    }

    public enum ShotSide { Front = 0, Right = 1, Back = 2, Left = 3 }

    /// <summary>The composition of one pose seen from one camera.</summary>
    public sealed class Composition
    {
        /// <summary>Body centre in pixels (u right, v down); null when no joint is on frame.</summary>
        public float[] BodyCentrePx;
        /// <summary>Algorithm 1's candidates (u1, v1, u2, v2).</summary>
        public float[] CandidatesPx;
        /// <summary>Distance to the nearer candidate, pixels; null without a body centre.</summary>
        public float? RotsftPx;
        public float RelativeAngleDeg;
        public float HeadPelvisHeightM;
        public bool[] Visible;
        public int VisibleCount;
        public bool Standing;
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

    public enum AdjustMethod { Unchanged = 0, PanTilt = 1, PanTiltRoll = 2, MoveAndPanTilt = 3, Partial = 4 }

    /// <summary>What one adjustment achieved (the paper's Table I metrics).</summary>
    public struct AdjustReport
    {
        /// <summary>RoTSft before and after, pixels; −1 when no joint is on frame.</summary>
        public float RotsftBeforePx, RotsftAfterPx;
        public float AdjDisM, VisAccPct, AestheticLoss;
        public AdjustMethod Method;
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
        public const int JointCount = (int)NativeMethods.CINECAM_JOINT_COUNT;
        public const int PoseFloats = (int)NativeMethods.CINECAM_POSE_FLOATS;
        public const int PlacementFloats = (int)NativeMethods.CINECAM_PLACEMENT_FLOATS;

        public static string Version { get { return Utf8(NativeMethods.cinecam_version()); } }

        /// <summary>The ABI version of the loaded library; these bindings were written for NativeMethods.CINECAM_ABI_VERSION.</summary>
        public static uint AbiVersion { get { return NativeMethods.cinecam_abi_version(); } }

        /// <summary>The native message of the last failed call on this thread ("" after a success).</summary>
        public static string LastErrorMessage { get { return Utf8(NativeMethods.cinecam_last_error_message()); } }

        /// <summary>Native handles (adjusters, scenes) currently alive; for leak checks.</summary>
        public static long LiveHandles { get { return HandleCounter.Live; } }

        /// <summary>Throws CinecamException(AbiMismatch) unless the loaded library has the ABI these bindings were written for.</summary>
        public static void CheckAbi()
        {
            CinecamException.Check(NativeMethods.cinecam_check_abi(NativeMethods.CINECAM_ABI_VERSION));
        }

        /// <summary>Projects 21 joints: writes 42 floats (u, v per joint) and 21 on-frame flags.</summary>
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

        /// <summary>Body centre, visibility, shot side and Algorithm 1's candidates; options null for the defaults.</summary>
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

        /// <param name="options">null for the library's defaults.</param>
        public ExactAdjustor(AdjustOptions? options = null)
        {
            cinecam_adjust_options o = options.HasValue ? options.Value.ToNative() : default(cinecam_adjust_options);
            CinecamException.Check(NativeMethods.cinecam_exact_adjustor_new(options.HasValue ? &o : null, out handle));
            HandleCounter.Created();
        }

        /// <summary>Adjusts <paramref name="camera"/> (6 floats) for <paramref name="pose"/> (126 floats) into
        /// <paramref name="outCamera"/> (6 floats; may be the same memory as camera).</summary>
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

        /// <summary>Returns the adjusted camera as a new array.</summary>
        public float[] Adjust(Intrinsics intrinsics, float[] camera, float[] pose, out AdjustReport report)
        {
            var result = new float[CinecamLibrary.PlacementFloats];
            report = Adjust(intrinsics, camera, pose, result);
            return result;
        }

        public bool IsDisposed { get { return handle.IsClosed; } }

        public void Dispose() { handle.Dispose(); }
    }

    /// <summary>A parsed scene (docs/SCENE_FORMAT.md): frames, initial camera, intrinsics and emotion.</summary>
    public sealed unsafe class Scene : IDisposable
    {
        readonly cinecam_scene handle;

        public int FrameCount { get; private set; }
        public float Fps { get; private set; }
        public float Emotion { get; private set; }
        /// <summary>The rough initial camera C0 [x, y, z, yaw, pitch, roll].</summary>
        public float[] Camera { get; private set; }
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

        /// <summary>Parses scene JSON; throws CinecamException(ParseError) with the place and reason.</summary>
        public static Scene FromJson(string json)
        {
            return FromJson(Encoding.UTF8.GetBytes(json));
        }

        public static Scene FromJson(byte[] utf8)
        {
            cinecam_scene h;
            fixed (byte* p = utf8)
                CinecamException.Check(NativeMethods.cinecam_scene_from_json(p, CinecamLibrary.Len(utf8.Length), out h));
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

        /// <summary>The actor's frames, FrameCount × 126 floats.</summary>
        public float[] GetFrames()
        {
            var frames = new float[FrameCount * CinecamLibrary.PoseFloats];
            fixed (float* p = frames)
                CinecamException.Check(NativeMethods.cinecam_scene_get_frames(handle, p, CinecamLibrary.Len(frames.Length)));
            return frames;
        }

        /// <summary>Trajectory JSON for cameras (FrameCount × 6 floats), with per-frame composition metrics.</summary>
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

        public bool IsDisposed { get { return handle.IsClosed; } }

        public void Dispose() { handle.Dispose(); }
    }
}
