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

    /// <summary>How G stores its GRU's recurrent weights (Generator.WithPrecision).</summary>
    public enum Precision { F32 = (int)NativeMethods.CINECAM_PRECISION_F32, Bf16 = (int)NativeMethods.CINECAM_PRECISION_BF16 }

    public enum AdjustMethod { Unchanged = 0, PanTilt = 1, PanTiltRoll = 2, MoveAndPanTilt = 3, Partial = 4, Network = (int)NativeMethods.CINECAM_ADJUST_METHOD_NETWORK }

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
            return Wrap(h);
        }

        /// <summary>A scene from BVH text (Unity, Mixamo, CMU, Daz, Bandai or LAFAN1 rigs), retargeted to the 21
        /// joints, resampled to <paramref name="fps"/>, the floor at y = 0, with a rough full-shot camera.
        /// A malformed file throws CinecamException(ParseError) naming the line.</summary>
        public static Scene FromBvh(byte[] bvh, float fps = 30f)
        {
            if (bvh == null) throw new ArgumentNullException("bvh");
            cinecam_scene h;
            fixed (byte* p = bvh)
                CinecamException.Check(NativeMethods.cinecam_scene_from_bvh(p, CinecamLibrary.Len(bvh.Length), fps, out h));
            return Wrap(h);
        }

        /// <summary>FromBvh on BVH text.</summary>
        public static Scene FromBvh(string bvh, float fps = 30f)
        {
            if (bvh == null) throw new ArgumentNullException("bvh");
            return FromBvh(Encoding.UTF8.GetBytes(bvh), fps);
        }

        /// <summary>FromBvh on a .bvh file.</summary>
        public static Scene LoadBvh(string path, float fps = 30f)
        {
            if (path == null) throw new ArgumentNullException("path");
            return FromBvh(System.IO.File.ReadAllBytes(path), fps);
        }

        /// <summary>Shoots the scene's whole screenplay with G: each segment continues from the last camera or cuts to a
        /// freshly adjusted placement (by <paramref name="adjustor"/>, ψ, or the exact adjuster when null); one shot when it
        /// has none. Returns FrameCount × 6 floats.</summary>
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

        /// <summary>The trained ψ compiled into the library; throws CinecamException(NotAvailable) when this build has none.</summary>
        public static Adjustor Default() { return Loader.Default(); }

        /// <summary>ψ from a weight file (safetensors); ParseError names what is wrong with it.</summary>
        public static Adjustor FromFile(string path) { return Loader.FromFile(path); }

        /// <summary>ψ from the bytes of a weight file.</summary>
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

        /// <summary>Returns the adjusted camera as a new array.</summary>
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

        /// <summary>The trained G compiled into the library; throws CinecamException(NotAvailable) when this build has none.</summary>
        public static Generator Default() { return Loader.Default(); }

        /// <summary>G from a weight file (safetensors); ParseError names what is wrong with it (e.g. a ψ file).</summary>
        public static Generator FromFile(string path) { return Loader.FromFile(path); }

        /// <summary>G from the bytes of a weight file.</summary>
        public static Generator FromBytes(byte[] weights) { return Loader.FromBytes(weights); }

        /// <summary>The weight file's metadata (architecture, provenance, "trained") as JSON.</summary>
        public string MetadataJson
        {
            get { return CinecamLibrary.Utf8((b, n, needed) => NativeMethods.cinecam_generator_metadata_json(this, b, n, needed)); }
        }

        /// <summary>A new Generator with these weights and the recurrent ones stored at <paramref name="precision"/>
        /// (Bf16: half the recurrent weights' bytes, within 5e-3 of f32; speed in docs/KERNELS.md); this one is unchanged.</summary>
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
        /// (ψ) or, when it is null, by the exact adjuster.</summary>
        public float[] Generate(Intrinsics intrinsics, ReadOnlySpan<float> motion, float emotion, ReadOnlySpan<float> camera,
            ulong seed = 0, bool adjust = true, Adjustor adjustor = null)
        {
            float e = emotion;
            return Generate(intrinsics, motion, new ReadOnlySpan<float>(&e, 1), camera, seed, adjust, adjustor);
        }

        /// <summary>As above with one emotion per frame (<paramref name="emotion"/> T values, or 1).</summary>
        public float[] Generate(Intrinsics intrinsics, ReadOnlySpan<float> motion, ReadOnlySpan<float> emotion, ReadOnlySpan<float> camera,
            ulong seed = 0, bool adjust = true, Adjustor adjustor = null)
        {
            var result = new float[motion.Length / CinecamLibrary.PoseFloats * CinecamLibrary.PlacementFloats];
            GenerateInto(intrinsics, motion, emotion, camera, result, seed, adjust, adjustor);
            return result;
        }

        /// <summary>Generate into a caller buffer (<paramref name="outCameras"/> T × 6 floats), for hosts that reuse memory.</summary>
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

        public bool IsDisposed { get { return IsClosed; } }
    }

    /// <summary>G one frame at a time for a live game: Push one pose per model frame (30 fps) and get that
    /// frame's camera, equal (within 1e-4) to Generator.Generate on the same frames, emotion and seed with
    /// adjust off. Keeps working after its Generator is disposed (the weights are shared). One thread at a time.</summary>
    public sealed unsafe class GeneratorStream : cinecam_stream
    {
        /// <param name="startCamera">6 floats, already adjusted (Generate's adjust flag does not apply here).</param>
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

        /// <summary>The camera (6 floats into <paramref name="outCamera"/>) for the next pose (126 floats).</summary>
        public void Push(ReadOnlySpan<float> pose, Span<float> outCamera)
        {
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativeMethods.cinecam_stream_push(this, p, CinecamLibrary.Len(pose.Length), o, CinecamLibrary.Len(outCamera.Length)));
        }

        /// <summary>The camera for the next pose, as a new array.</summary>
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

        public bool IsDisposed { get { return IsClosed; } }
    }
    // --- end networks ---

    // --- live loop (docs/LIVE.md) ---

    /// <summary>The director's artist styles, in the order cinecam_director_stream_new takes them.</summary>
    public enum DirectorStyle : uint { Steady = 0, Handheld = 1, PushIn = 2, LateralTrack = 3, OrbitDrift = 4, Crane = 5 }

    /// <summary>A camera trajectory evaluated at any time: the same bits for the same time in any order,
    /// so Timeline scrubbing and reverse playback are exact. Immutable: share one across threads.</summary>
    public sealed unsafe class Trajectory : IDisposable
    {
        /// <summary>Floats per baked key: time, x, y, z, yaw, pitch, roll, then the six slopes per second.</summary>
        public const int BakedKeyFloats = (int)NativeMethods.CINECAM_BAKED_KEY_FLOATS;

        readonly cinecam_trajectory handle;

        /// <param name="cameras">T × 6 floats [x, y, z, yaw, pitch, roll], one every 1/<paramref name="fps"/> s.</param>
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

        /// <summary>Writes the camera at <paramref name="time"/> seconds (held outside [0, Duration]) to 6 floats.</summary>
        public void Sample(double time, Span<float> outCamera)
        {
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativeMethods.cinecam_trajectory_sample(handle, time, o, CinecamLibrary.Len(outCamera.Length)));
        }

        public float[] Sample(double time)
        {
            var camera = new float[CinecamLibrary.PlacementFloats];
            Sample(time, camera);
            return camera;
        }

        /// <summary>Keys (KeyCount × BakedKeyFloats floats) sampled at <paramref name="rateHz"/>, keeping only those that
        /// per-channel Hermite curves (AnimationCurve) through the others cannot reproduce within the tolerances.</summary>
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

        public bool IsDisposed { get { return handle.IsClosed; } }

        public void Dispose() { handle.Dispose(); }
    }

    /// <summary>What the director's and G's live streams share: push a host frame (pose and dt) and get the camera
    /// for it, cut with Reset, and read the latency. Each stream names only its native calls. Feed it from one thread.</summary>
    public abstract unsafe class LiveStream<THandle> : IDisposable where THandle : SafeHandle
    {
        /// <summary>Set by the subclass's constructor from its native `_new` function.</summary>
        protected THandle handle;

        internal LiveStream() { }

        protected abstract cinecam_status NativePush(float* pose, UIntPtr poseLen, float dt, float* outCamera, UIntPtr outCameraLen);
        protected abstract cinecam_status NativeReset(float* camera, UIntPtr cameraLen);
        protected abstract cinecam_status NativeLatency(double* seconds);

        /// <summary>Pushes one frame: the pose (126 floats) and the seconds since the previous push; writes the camera
        /// (6 floats). dt = 0 returns the last camera; a gap over 0.5 s restarts the stream's camera from it.</summary>
        public void Push(ReadOnlySpan<float> pose, float dt, Span<float> outCamera)
        {
            fixed (float* p = &MemoryMarshal.GetReference(pose))
            fixed (float* o = &MemoryMarshal.GetReference(outCamera))
                CinecamException.Check(NativePush(p, CinecamLibrary.Len(pose.Length), dt, o, CinecamLibrary.Len(outCamera.Length)));
        }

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

        public bool IsDisposed { get { return handle.IsClosed; } }

        public void Dispose() { handle.Dispose(); }
    }

    /// <summary>The reference director in a game loop at any frame rate: push each frame's pose and
    /// Time.deltaTime, get the camera for that frame (Latency seconds behind). Feed it from one thread.</summary>
    public sealed unsafe class DirectorStream : LiveStream<cinecam_director_stream>
    {
        /// <param name="camera">The start camera (6 floats; adjust it onto a third first for the best framing).</param>
        /// <param name="durationS">The shot's expected length for the push-in/orbit/crane ease; 0 for 5 s.</param>
        public DirectorStream(Intrinsics intrinsics, ReadOnlySpan<float> camera, float emotion, DirectorStyle style = DirectorStyle.Steady,
            ulong seed = 0, float durationS = 0f)
        {
            cinecam_intrinsics n = intrinsics.ToNative();
            fixed (float* c = &MemoryMarshal.GetReference(camera))
                CinecamException.Check(NativeMethods.cinecam_director_stream_new(&n, c, CinecamLibrary.Len(camera.Length), emotion,
                    (uint)style, seed, durationS, out handle));
            HandleCounter.Created();
        }

        protected override cinecam_status NativePush(float* pose, UIntPtr poseLen, float dt, float* outCamera, UIntPtr outCameraLen)
        {
            return NativeMethods.cinecam_director_stream_push(handle, pose, poseLen, dt, outCamera, outCameraLen);
        }

        protected override cinecam_status NativeReset(float* camera, UIntPtr cameraLen)
        {
            return NativeMethods.cinecam_director_stream_reset(handle, camera, cameraLen);
        }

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
        /// <param name="camera">The start camera (6 floats; adjust it onto a third first for the best framing).</param>
        public GeneratorLiveStream(Generator generator, ReadOnlySpan<float> camera, float emotion, ulong seed = 0)
        {
            if (generator == null) throw new ArgumentNullException("generator");
            fixed (float* c = &MemoryMarshal.GetReference(camera))
                CinecamException.Check(NativeMethods.cinecam_generator_live_stream_new(generator, c, CinecamLibrary.Len(camera.Length),
                    emotion, seed, out handle));
            HandleCounter.Created();
        }

        protected override cinecam_status NativePush(float* pose, UIntPtr poseLen, float dt, float* outCamera, UIntPtr outCameraLen)
        {
            return NativeMethods.cinecam_generator_live_stream_push(handle, pose, poseLen, dt, outCamera, outCameraLen);
        }

        protected override cinecam_status NativeReset(float* camera, UIntPtr cameraLen)
        {
            return NativeMethods.cinecam_generator_live_stream_reset(handle, camera, cameraLen);
        }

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
}
