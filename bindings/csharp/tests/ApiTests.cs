// The idiomatic layer against the real cdylib: adjust, scenes, trajectory JSON, errors,
// threads and handle lifetimes.
using System;
using System.IO;
using System.Linq;
using System.Runtime.CompilerServices;
using System.Threading;
using Cinecam.Native;

namespace Cinecam.Tests
{
    public static class ApiTests
    {
        static readonly string[] Examples = { "standing_talk", "sitting", "lying", "walking_past" };

        static Scene Load(string name) { return Scene.FromJson(File.ReadAllText(Paths.Example(name))); }

        static float[] Pose(float[] frames, int t)
        {
            return new ArraySegment<float>(frames, t * CinecamLibrary.PoseFloats, CinecamLibrary.PoseFloats).ToArray();
        }

        [Test]
        static void VersionAndAbi()
        {
            Assert.True(CinecamLibrary.Version.StartsWith("0."), "version 0.x, got " + CinecamLibrary.Version);
            CinecamLibrary.CheckAbi();
            Assert.Equal(NativeMethods.CINECAM_ABI_VERSION, CinecamLibrary.AbiVersion, "ABI version");
            Assert.Equal(cinecam_status.CINECAM_STATUS_ABI_MISMATCH, NativeMethods.cinecam_check_abi(NativeMethods.CINECAM_ABI_VERSION + 1), "other ABI");
            Assert.True(CinecamLibrary.LastErrorMessage.Contains("ABI"), "message names the ABI");
        }

        [Test]
        static void IntrinsicsDefaultsAndFieldOfView()
        {
            var i = Intrinsics.Default;
            Assert.Equal(1920u, i.WidthPx, "width");
            Assert.Equal(GateFit.Horizontal, i.GateFit, "gate fit");
            float v, h;
            i.GetFieldOfView(out v, out h);
            Assert.True(Math.Abs(v - 32.27f) < 0.01f && h > v, "vertical fov 32.27, got " + v);
        }

        [Test]
        static void InvalidIntrinsicsThrowWithStatusAndMessage()
        {
            var i = Intrinsics.Default;
            i.FocalLengthMm = 0;
            float v, h;
            var e = Assert.Throws<CinecamException>(() => i.GetFieldOfView(out v, out h), "zero focal length");
            Assert.Equal(Status.InvalidArgument, e.Status, "status");
            Assert.True(e.NativeMessage.Contains("focal_length_mm"), "message names the field: " + e.NativeMessage);
            Assert.True(e.Message.Contains(e.NativeMessage), "Message carries the native message");
        }

        [Test]
        static void SceneLoadsWithInfoAndFrames()
        {
            using (var scene = Load("standing_talk"))
            {
                Assert.Equal(150, scene.FrameCount, "frames");
                Assert.Equal(30f, scene.Fps, "fps");
                Assert.Equal(1.0f, scene.Emotion, "emotion");
                Assert.Equal(6, scene.Camera.Length, "camera floats");
                Assert.Equal(150 * 126, scene.GetFrames().Length, "frame floats");
                Assert.Equal(1080u, scene.Intrinsics.HeightPx, "intrinsics");
            }
        }

        [Test]
        static void MalformedSceneThrowsParseErrorWithItsPlace()
        {
            long live = CinecamLibrary.LiveHandles;
            var e = Assert.Throws<CinecamException>(() => Scene.FromJson("{\"format\": "), "truncated JSON");
            Assert.Equal(Status.ParseError, e.Status, "status");
            Assert.True(e.NativeMessage.Contains("line 1"), "message has the line: " + e.NativeMessage);
            const string shortJoint = "{\"format\":\"cinecam-scene\",\"version\":1,\"camera\":[0,1,3,180,0,0],\"actor\":{\"frames\":[[[0,1,0,0,0]]]}}";
            e = Assert.Throws<CinecamException>(() => Scene.FromJson(shortJoint), "short joint");
            Assert.True(e.NativeMessage.Contains("actor.frames[0]"), "message has the place: " + e.NativeMessage);
            Assert.Equal(live, CinecamLibrary.LiveHandles, "no handle leaks from failed parses");
        }

        [Test]
        static void AdjustPutsTheActorOnAThirdsLine()
        {
            using (var adjustor = new ExactAdjustor())
                foreach (var name in Examples)
                    using (var scene = Load(name))
                    {
                        var pose = Pose(scene.GetFrames(), 0);
                        AdjustReport report;
                        var camera = adjustor.Adjust(scene.Intrinsics, scene.Camera, pose, out report);
                        Assert.True(report.RotsftAfterPx < report.RotsftBeforePx, name + ": RoTSft decreases");
                        Assert.Equal(100f, report.VisAccPct, name + ": visibility kept");
                        var after = CinecamLibrary.EvaluateComposition(scene.Intrinsics, camera, pose);
                        Assert.True(Math.Abs(after.RotsftPx.Value - report.RotsftAfterPx) < 1e-3f, name + ": report agrees with evaluation");
                        if (report.Solved) Assert.True(after.RotsftPx.Value <= 1f, name + ": solved means on the line");
                    }
        }

        [Test]
        static void AdjustZoomLengthensTheLensOnlyWhenItMust()
        {
            using (var adjustor = new ExactAdjustor())
            using (var closeUp = Scene.FromJson(File.ReadAllText(Path.Combine(Paths.Repo, "bindings/testdata/close_up.json"))))
            using (var scene = Load("standing_talk"))
            {
                // A trailing-cut close-up at 85 mm: no turn or move keeps the shot, a longer lens does.
                var pose = Pose(closeUp.GetFrames(), 0);
                AdjustReport r;
                float focal;
                var camera = adjustor.AdjustZoom(closeUp.Intrinsics, closeUp.Camera, pose, 18, 135, out focal, out r);
                Assert.Equal(AdjustMethod.Zoom, r.Method, "zoomed");
                Assert.True(r.Solved && r.AdjDisM == 0f, "solved without moving");
                Assert.True(focal > 85f && focal <= 135f, "a longer lens within the range: " + focal);
                var lens = closeUp.Intrinsics;
                lens.FocalLengthMm = focal;
                var before = CinecamLibrary.EvaluateComposition(closeUp.Intrinsics, closeUp.Camera, pose);
                var after = CinecamLibrary.EvaluateComposition(lens, camera, pose);
                Assert.True(before.Visible.SequenceEqual(after.Visible), "every joint's visibility kept");
                Assert.True(after.RotsftPx.Value <= 0.5f, "on the third");
                adjustor.Adjust(closeUp.Intrinsics, closeUp.Camera, pose, out r);
                Assert.True(!r.Solved && r.Method == AdjustMethod.Partial, "without zoom: partial");
                // A scene pan/tilt solves keeps its lens and gets the same camera as Adjust.
                var sPose = Pose(scene.GetFrames(), 0);
                var expected = adjustor.Adjust(scene.Intrinsics, scene.Camera, sPose, out r);
                var same = adjustor.AdjustZoom(scene.Intrinsics, scene.Camera, sPose, 18, 135, out focal, out r);
                Assert.True(expected.SequenceEqual(same) && focal == scene.Intrinsics.FocalLengthMm, "lens kept");
                var e = Assert.Throws<CinecamException>(() => adjustor.AdjustZoom(scene.Intrinsics, scene.Camera, sPose, 135, 18, out focal, out r), "min > max");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("min is larger than max"), e.NativeMessage);
            }
        }

        [Test]
        static void AdjustAcceptsSpansAndInPlaceOutput()
        {
            using (var adjustor = new ExactAdjustor(AdjustOptions.Default))
            using (var scene = Load("sitting"))
            {
                var frames = scene.GetFrames();
                AdjustReport r;
                var expected = adjustor.Adjust(scene.Intrinsics, scene.Camera, Pose(frames, 10), out r);
                var inPlace = (float[])scene.Camera.Clone();
                adjustor.Adjust(scene.Intrinsics, inPlace, new ReadOnlySpan<float>(frames, 10 * 126, 126), inPlace);
                Assert.True(expected.SequenceEqual(inPlace), "a span of the frame buffer and out == in give the same camera");
            }
        }

        [Test]
        static void AdjustErrorsCarryStatusAndMessage()
        {
            using (var adjustor = new ExactAdjustor())
            using (var scene = Load("standing_talk"))
            {
                var pose = Pose(scene.GetFrames(), 0);
                var e = Assert.Throws<CinecamException>(() => adjustor.Adjust(scene.Intrinsics, new float[5], pose, new float[6]), "5-float camera");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("camera: expected 6"), e.NativeMessage);
                AdjustReport r;
                e = Assert.Throws<CinecamException>(() => adjustor.Adjust(scene.Intrinsics, new float[] { 0, 1, 50, 0, 0, 0 }, pose, out r), "actor behind");
                Assert.Equal(Status.NoJointOnFrame, e.Status, "status");
                var bad = AdjustOptions.Default;
                bad.BodySigmaM = -1;
                e = Assert.Throws<CinecamException>(() => new ExactAdjustor(bad), "negative sigma");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                pose[3 * 6 + 1] = float.NaN;
                e = Assert.Throws<CinecamException>(() => CinecamLibrary.EvaluateComposition(scene.Intrinsics, scene.Camera, pose), "NaN");
                Assert.Equal(Status.NonFinite, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("pose[3] (Neck)[1] (y)"), e.NativeMessage);
            }
        }

        [Test]
        static void ProjectionAgreesWithComposition()
        {
            using (var scene = Load("walking_past"))
            {
                var pose = Pose(scene.GetFrames(), 0);
                var uv = new float[42];
                var visible = new byte[21];
                CinecamLibrary.ProjectPose(scene.Intrinsics, scene.Camera, pose, uv, visible);
                var c = CinecamLibrary.EvaluateComposition(scene.Intrinsics, scene.Camera, pose);
                Assert.Equal(visible.Count(v => v != 0), c.VisibleCount, "visible count");
                Assert.True(c.Visible.Select(v => v ? (byte)1 : (byte)0).SequenceEqual(visible), "visibility flags");
                var e = Assert.Throws<CinecamException>(() => CinecamLibrary.ProjectPose(scene.Intrinsics, scene.Camera, pose, new float[40], visible), "short uv");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
            }
        }

        [Test]
        static void TrajectoryJsonForAStaticAdjustedCamera()
        {
            using (var adjustor = new ExactAdjustor())
            using (var scene = Load("standing_talk"))
            {
                AdjustReport r;
                var camera = adjustor.Adjust(scene.Intrinsics, scene.Camera, Pose(scene.GetFrames(), 0), out r);
                var cameras = Enumerable.Range(0, scene.FrameCount).SelectMany(_ => camera).ToArray();
                string json = scene.TrajectoryToJson(cameras);
                Assert.True(json.StartsWith("{") && json.EndsWith("}"), "one JSON object without the NUL");
                Assert.True(json.Contains("\"cinecam-trajectory\"") && json.Contains("\"summary\""), "a trajectory");
                var e = Assert.Throws<CinecamException>(() => scene.TrajectoryToJson(camera), "one camera for 150 frames");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
            }
        }

        [Test]
        static void ThreadsShareOneAdjustorBitForBit()
        {
            using (var adjustor = new ExactAdjustor())
            using (var scene = Load("standing_talk"))
            {
                var frames = scene.GetFrames();
                var intrinsics = scene.Intrinsics;
                var expected = new float[scene.FrameCount * 6];
                for (int t = 0; t < scene.FrameCount; t++)
                    adjustor.Adjust(intrinsics, scene.Camera, new ReadOnlySpan<float>(frames, t * 126, 126), new Span<float>(expected, t * 6, 6));
                int mismatches = 0, wrongMessages = 0;
                var threads = Enumerable.Range(0, 8).Select(k => new Thread(() =>
                {
                    var output = new float[6];
                    for (int round = 0; round < 4; round++)
                        for (int t = k % 3; t < scene.FrameCount; t += 3)
                        {
                            adjustor.Adjust(intrinsics, scene.Camera, new ReadOnlySpan<float>(frames, t * 126, 126), output);
                            for (int i = 0; i < 6; i++)
                                if (BitConverter.ToInt32(BitConverter.GetBytes(output[i]), 0) != BitConverter.ToInt32(BitConverter.GetBytes(expected[t * 6 + i]), 0))
                                    Interlocked.Increment(ref mismatches);
                            // Error messages are per thread: a failure here must not leak into another thread's exception.
                            try { adjustor.Adjust(intrinsics, new float[k + 1 == 6 ? 5 : k + 1], frames.Take(126).ToArray(), output); }
                            catch (CinecamException e) { if (!e.NativeMessage.Contains("got " + (k + 1 == 6 ? 5 : k + 1))) Interlocked.Increment(ref wrongMessages); }
                        }
                })).ToList();
                threads.ForEach(t => t.Start());
                threads.ForEach(t => t.Join());
                Assert.Equal(0, mismatches, "floats differing from the single-threaded run");
                Assert.Equal(0, wrongMessages, "messages from another thread");
            }
        }

        [Test]
        static void DisposedHandlesRefuseUse()
        {
            var adjustor = new ExactAdjustor();
            adjustor.Dispose();
            adjustor.Dispose();
            Assert.True(adjustor.IsDisposed, "disposed");
            AdjustReport r;
            Assert.Throws<ObjectDisposedException>(() => adjustor.Adjust(Intrinsics.Default, new float[6], new float[126], out r), "use after Dispose");
        }

        [MethodImpl(MethodImplOptions.NoInlining)]
        static void MakeGarbage(string json)
        {
            for (int i = 0; i < 20; i++)
            {
                new ExactAdjustor();
                Scene.FromJson(json);
            }
        }

        [Test]
        static void TheFinalizerReleasesForgottenHandles()
        {
            string json = File.ReadAllText(Paths.Example("lying"));
            long before = CinecamLibrary.LiveHandles;
            MakeGarbage(json);
            Assert.True(CinecamLibrary.LiveHandles >= before + 40, "40 handles alive");
            for (int i = 0; i < 10 && CinecamLibrary.LiveHandles > before; i++)
            {
                GC.Collect();
                GC.WaitForPendingFinalizers();
            }
            Assert.Equal(before, CinecamLibrary.LiveHandles, "live handles after collection");
        }

        static int Main(string[] args)
        {
            return TestRunner.Run(typeof(ApiTests).Assembly, args.Length > 0 ? args[0] : null);
        }
    }
}
