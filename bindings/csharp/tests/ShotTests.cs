// Whole shots and G live through the C# bindings: BVH import (bindings/testdata/walk.bvh and, where
// ../shared/mocap is present, a real file), the director on arrays (deterministic per seed), a scene's
// screenplay by G and by the director, GeneratorLiveStream at host rates other than G's own, the
// keep-in-frame guard, and shot sizes (Shot.Frame, Shot.Measure, ExactAdjustor.AdjustShot).
using System;
using System.IO;
using System.Linq;

namespace Cinecam.Tests
{
    public static class ShotTests
    {
        static string Walk { get { return Path.Combine(Paths.Repo, "bindings/testdata/walk.bvh"); } }

        static Generator G() { return Generator.FromFile(Paths.Weights("g.safetensors")); }

        static Adjustor Psi() { return Adjustor.FromFile(Paths.Weights("psi.safetensors")); }

        static float[] Pose(float[] frames, int t)
        {
            return new ArraySegment<float>(frames, t * CinecamLibrary.PoseFloats, CinecamLibrary.PoseFloats).ToArray();
        }

        static bool Finite(float[] a) { return a.All(v => !float.IsNaN(v) && !float.IsInfinity(v)); }

        [Test]
        static void BvhImportsFromTextBytesAndFiles()
        {
            long live = CinecamLibrary.LiveHandles;
            string text = File.ReadAllText(Walk);
            using (var fromText = Scene.FromBvh(text))
            using (var fromFile = Scene.LoadBvh(Walk))
            using (var at60 = Scene.FromBvh(File.ReadAllBytes(Walk), 60f))
            {
                Assert.Equal(40, fromText.FrameCount, "40 frames at the file's 30 fps");
                Assert.Equal(30f, fromText.Fps, "fps");
                Assert.True(fromText.GetFrames().SequenceEqual(fromFile.GetFrames()), "text and file give the same frames");
                Assert.True(at60.FrameCount >= 77 && at60.FrameCount <= 79, "resampled to 60 fps: " + at60.FrameCount);
                var frames = fromText.GetFrames();
                float minY = Enumerable.Range(0, 21).Min(j => frames[6 * j + 1]);
                Assert.True(Math.Abs(minY) < 0.05f, "the floor at y = 0, lowest joint at " + minY);
                Assert.True(Finite(fromText.Camera), "a rough camera");
            }
            var e = Assert.Throws<CinecamException>(() => Scene.FromBvh("HIERARCHY\nROOT"), "truncated BVH");
            Assert.Equal(Status.ParseError, e.Status, "status");
            Assert.True(e.NativeMessage.Contains("line"), "names the line: " + e.NativeMessage);
            Assert.Throws<ArgumentNullException>(() => Scene.FromBvh((byte[])null), "null bytes");
            Assert.Equal(live, CinecamLibrary.LiveHandles, "no handle leaks");
        }

        [Test]
        static void KeepInFrameTurnsALostCameraBackAndReportsATrajectory()
        {
            using (var scene = Scene.FromJson(File.ReadAllText(Paths.Example("standing_talk"))))
            {
                var frames = scene.GetFrames();
                var pose = Pose(frames, 0);
                var lost = (float[])scene.Camera.Clone();
                lost[3] += 40f;
                float pan, tilt;
                var turned = KeepInFrame.Camera(scene.Intrinsics, pose, lost, out pan, out tilt);
                Assert.True(pan < -5f && Math.Abs(tilt) < 0.5f, "turned back left: " + pan + ", " + tilt);
                Assert.True(turned.Take(3).SequenceEqual(lost.Take(3)), "the guard only turns");
                Assert.True(KeepInFrame.Camera(scene.Intrinsics, pose, scene.Camera, out pan, out tilt).SequenceEqual(scene.Camera), "a framed camera is left");
                var cameras = lost.Concat(scene.Camera).ToArray();
                var report = KeepInFrame.Trajectory(scene.Intrinsics, frames.Take(2 * CinecamLibrary.PoseFloats).ToArray(), cameras);
                Assert.Equal(2u, report.frames, "frames");
                Assert.Equal(1u, report.corrected_frames, "corrected frames");
                Assert.True(cameras.Take(6).SequenceEqual(turned), "in place, as one camera at a time");
                var wide = KeepInFrame.DefaultOptions;
                Assert.Equal(0.05f, wide.margin, "default margin");
                wide.margin = 0.6f;
                var e = Assert.Throws<CinecamException>(() => KeepInFrame.Camera(scene.Intrinsics, pose, lost, out pan, out tilt, wide), "margin 0.6");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("keep-in-frame options.margin"), e.NativeMessage);
            }
        }

        static readonly ShotSize[] Sizes = { ShotSize.Long, ShotSize.Full, ShotSize.MediumLong, ShotSize.Medium, ShotSize.MediumClose, ShotSize.CloseUp };

        static float DistanceToHead(float[] camera, float[] pose)
        {
            const int head = 4;  // pose index of the Head joint
            float dx = camera[0] - pose[6 * head], dy = camera[1] - pose[6 * head + 1], dz = camera[2] - pose[6 * head + 2];
            return (float)Math.Sqrt(dx * dx + dy * dy + dz * dz);
        }

        [Test]
        static void ShotFrameGivesEverySizeWhichMeasuresBackAndDolliesCloserSizesNearer()
        {
            foreach (var example in new[] { "standing_talk", "sitting", "walking_past" })
                using (var scene = Scene.FromJson(File.ReadAllText(Paths.Example(example))))
                {
                    var pose = Pose(scene.GetFrames(), 0);
                    float last = float.PositiveInfinity;
                    foreach (var size in Sizes)
                    {
                        float focal;
                        Framing framing;
                        var camera = Shot.Frame(scene.Intrinsics, pose, scene.Camera, size, out focal, out framing);
                        string what = example + " " + Shot.Name(size);
                        Assert.Equal(scene.Intrinsics.FocalLengthMm, focal, what + ": no range, the lens kept");
                        Assert.Equal((ShotSize?)size, framing.Size, what + ": measured size");
                        Assert.Equal(framing, Shot.Measure(scene.Intrinsics, pose, camera), what + ": the framing returned is the camera's");
                        Assert.True(framing.CutAtJoint == null, what + ": cuts at joint " + framing.CutAtJoint);
                        Assert.True(framing.Headroom.HasValue, what + ": an upright actor has headroom");
                        float d = DistanceToHead(camera, pose);
                        Assert.True(d < last, what + ": nearer than the wider size (" + d + " m, then " + last + " m)");
                        last = d;
                        Assert.Equal(size, Shot.ParseSize(Shot.Name(size)), "name round trip");
                    }
                }
        }

        [Test]
        static void ShotKeepLeavesTheCameraAndAFocalRangeZooms()
        {
            using (var scene = Scene.FromJson(File.ReadAllText(Paths.Example("standing_talk"))))
            {
                var pose = Pose(scene.GetFrames(), 0);
                var intr = scene.Intrinsics;
                float focal;
                Framing framing;
                Assert.True(Shot.Frame(intr, pose, scene.Camera, ShotSize.Keep, out focal, out framing).SequenceEqual(scene.Camera), "keep: the camera as given");
                Assert.Equal(intr.FocalLengthMm, focal, "keep: the lens kept");
                Assert.Equal(Shot.Measure(intr, pose, scene.Camera), framing, "keep: the camera's own framing");
                Assert.True(Shot.Frame(intr, pose, scene.Camera, ShotSize.Keep, 18f, 135f, out focal, out framing).SequenceEqual(scene.Camera), "keep with a range");
                Assert.Equal(intr.FocalLengthMm, focal, "keep with a range: the lens kept");

                var dollied = Shot.Frame(intr, pose, scene.Camera, ShotSize.CloseUp, out focal, out framing);
                var zoomed = Shot.Frame(intr, pose, scene.Camera, ShotSize.CloseUp, 18f, 135f, out focal, out framing);
                Assert.True(focal > intr.FocalLengthMm && focal <= 135f, "a close-up zooms in: " + focal + " mm");
                Assert.Equal((ShotSize?)ShotSize.CloseUp, framing.Size, "zoomed close-up");
                var lens = intr;
                lens.FocalLengthMm = focal;
                Assert.Equal(framing, Shot.Measure(lens, pose, zoomed), "measured with the new lens");
                Assert.True(DistanceToHead(zoomed, pose) > DistanceToHead(dollied, pose), "zooming first leaves less to dolly");
                Shot.Frame(intr, pose, scene.Camera, ShotSize.Long, 18f, 135f, out focal, out framing);
                Assert.True(focal >= 18f && focal < intr.FocalLengthMm && framing.Size == ShotSize.Long, "a long shot zooms out: " + focal + " mm");
            }
        }

        [Test]
        static void ShotRefusesUnknownSizesBadRangesAndImpossibleShotsWithTheReason()
        {
            using (var scene = Scene.FromJson(File.ReadAllText(Paths.Example("standing_talk"))))
            using (var lying = Scene.FromJson(File.ReadAllText(Paths.Example("lying"))))
            {
                var pose = Pose(scene.GetFrames(), 0);
                float focal;
                Framing framing;
                var e = Assert.Throws<CinecamException>(() => Shot.Frame(scene.Intrinsics, pose, scene.Camera, (ShotSize)9, out focal, out framing), "size 9");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("size is 9"), e.NativeMessage);
                var a = Assert.Throws<ArgumentException>(() => Shot.ParseSize("extreme-close-up"), "unknown name");
                Assert.True(a.Message.Contains("unknown shot 'extreme-close-up'"), a.Message);
                Assert.Equal(ShotSize.MediumClose, Shot.ParseSize("medium-close"), "medium-close");
                Assert.Equal("keep", Shot.Name(ShotSize.Keep), "keep's name");
                e = Assert.Throws<CinecamException>(() => Shot.Frame(scene.Intrinsics, pose, scene.Camera, ShotSize.CloseUp, 135f, 18f, out focal, out framing), "min > max");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("min is larger than max"), e.NativeMessage);
                var wide = scene.Intrinsics;
                wide.FocalLengthMm = 10f;  // a close-up would need the camera nearer than the near clip + 0.15 m
                e = Assert.Throws<CinecamException>(() => Shot.Frame(wide, pose, scene.Camera, ShotSize.CloseUp, out focal, out framing), "10 mm close-up");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("give a focal range"), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => Shot.Measure(scene.Intrinsics, pose.Take(125).ToArray(), scene.Camera), "short pose");
                Assert.Equal(Status.InvalidLength, e.Status, "status");

                var lyingPose = Pose(lying.GetFrames(), 0);
                Assert.True(Shot.Measure(lying.Intrinsics, lyingPose, lying.Camera).Headroom == null, "a lying actor has no headroom");
                Shot.Frame(lying.Intrinsics, lyingPose, lying.Camera, ShotSize.Medium, out focal, out framing);
                Assert.True(framing.Size == null, "a cut lying shot has no size");
            }
        }

        static Intrinsics Lens(Intrinsics intrinsics, float focalMm)
        {
            intrinsics.FocalLengthMm = focalMm;
            return intrinsics;
        }

        [Test]
        static void AdjustShotPutsEverySizeOnAThirdWithoutAJointLineCut()
        {
            using (var adjustor = new ExactAdjustor())
                foreach (var example in new[] { "standing_talk", "sitting", "walking_past" })
                    using (var scene = Scene.FromJson(File.ReadAllText(Paths.Example(example))))
                    {
                        var pose = Pose(scene.GetFrames(), 0);
                        var intr = scene.Intrinsics;
                        foreach (var size in Sizes)
                            foreach (var zoom in new[] { false, true })
                            {
                                string what = example + " " + Shot.Name(size) + (zoom ? " with 18-135 mm" : "");
                                float focal;
                                AdjustReport report;
                                var camera = zoom ? adjustor.AdjustShot(intr, scene.Camera, pose, size, 18f, 135f, out focal, out report)
                                                  : adjustor.AdjustShot(intr, scene.Camera, pose, size, out focal, out report);
                                if (zoom) Assert.True(focal >= 18f && focal <= 135f, what + ": within the range, " + focal + " mm");
                                else Assert.Equal(intr.FocalLengthMm, focal, what + ": no range, the lens kept");
                                var framing = Shot.Measure(Lens(intr, focal), pose, camera);
                                Assert.Equal((ShotSize?)size, framing.Size, what + ": measured size");
                                Assert.True(framing.CutAtJoint == null, what + ": cuts at joint " + framing.CutAtJoint);
                                Assert.True(report.Solved && report.RotsftAfterPx >= 0f && report.RotsftAfterPx <= 1f,
                                    what + ": on a third, RoTSft " + report.RotsftAfterPx + " px, solved " + report.Solved);
                                Assert.True(CinecamLibrary.EvaluateComposition(Lens(intr, focal), camera, pose).RotsftPx.Value <= 1f, what + ": measured on a third");
                            }
                    }
        }

        [Test]
        static void AdjustShotKeepIsAdjustAndAFarCloseUpZoomsInPlace()
        {
            using (var adjustor = new ExactAdjustor())
            using (var scene = Scene.FromJson(File.ReadAllText(Paths.Example("walking_past"))))
            {
                var pose = Pose(scene.GetFrames(), 0);
                var intr = scene.Intrinsics;
                float focal, zoomFocal;
                AdjustReport report, expected;
                var adjusted = adjustor.Adjust(intr, scene.Camera, pose, out expected);
                Assert.True(adjustor.AdjustShot(intr, scene.Camera, pose, ShotSize.Keep, out focal, out report).SequenceEqual(adjusted), "keep: Adjust's camera");
                Assert.Equal(expected, report, "keep: Adjust's report");
                Assert.Equal(intr.FocalLengthMm, focal, "keep: the lens kept");
                var zoomed = adjustor.AdjustZoom(intr, scene.Camera, pose, 18f, 135f, out zoomFocal, out expected);
                Assert.True(adjustor.AdjustShot(intr, scene.Camera, pose, ShotSize.Keep, 18f, 135f, out focal, out report).SequenceEqual(zoomed), "keep with a range: AdjustZoom's camera");
                Assert.Equal(expected, report, "keep with a range: AdjustZoom's report");
                Assert.Equal(zoomFocal, focal, "keep with a range: AdjustZoom's lens");

                // The rough camera is 5.7 m from the head: without a range a close-up dollies, with a long enough one it only zooms.
                float far = DistanceToHead(scene.Camera, pose);
                var dollied = adjustor.AdjustShot(intr, scene.Camera, pose, ShotSize.CloseUp, out focal, out report);
                Assert.True(focal == intr.FocalLengthMm && DistanceToHead(dollied, pose) < 0.3f * far, "no range: a dolly, " + DistanceToHead(dollied, pose) + " m");
                var inPlace = (float[])scene.Camera.Clone();
                report = adjustor.AdjustShot(intr, inPlace, pose, ShotSize.CloseUp, 18f, 300f, inPlace, out focal);
                Assert.True(focal > intr.FocalLengthMm && focal <= 300f, "a close-up from far away zooms in: " + focal + " mm");
                for (int k = 0; k < 3; k++) Assert.True(Math.Abs(inPlace[k] - scene.Camera[k]) < 1e-5f, "the zoom did it all: the camera stays put");
                Assert.True(report.Solved && report.AdjDisM < 1e-4f, "solved without moving");
                Assert.Equal((ShotSize?)ShotSize.CloseUp, Shot.Measure(Lens(intr, focal), pose, inPlace).Size, "a close-up with the new lens");
                Assert.True(Shot.Measure(intr, pose, inPlace).Size != ShotSize.CloseUp, "the zoom did the work");
                float arrayFocal;
                Assert.True(adjustor.AdjustShot(intr, scene.Camera, pose, ShotSize.CloseUp, 18f, 300f, out arrayFocal, out report).SequenceEqual(inPlace)
                    && arrayFocal == focal, "the array overload and out == in give the same camera");
            }
        }

        [Test]
        static void AdjustShotRefusesUnknownSizesBadRangesAndImpossibleShotsWithTheReason()
        {
            var adjustor = new ExactAdjustor();
            using (var scene = Scene.FromJson(File.ReadAllText(Paths.Example("walking_past"))))
            {
                var pose = Pose(scene.GetFrames(), 0);
                var intr = scene.Intrinsics;
                float focal;
                AdjustReport report;
                var untouched = new float[] { 9f, 9f, 9f, 9f, 9f, 9f };
                var e = Assert.Throws<CinecamException>(() => adjustor.AdjustShot(intr, scene.Camera, pose, (ShotSize)9, untouched, out focal), "size 9");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("size is 9") && e.NativeMessage.Contains("cinecam_exact_adjust_shot"), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => adjustor.AdjustShot(intr, scene.Camera, pose, ShotSize.CloseUp, 135f, 18f, untouched, out focal), "min > max");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("min is larger than max"), e.NativeMessage);
                // A 10 mm lens would have to come nearer than the near clip + 0.15 m.
                e = Assert.Throws<CinecamException>(() => adjustor.AdjustShot(Lens(intr, 10f), scene.Camera, pose, ShotSize.CloseUp, untouched, out focal), "10 mm close-up");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("give a focal range"), e.NativeMessage);
                Assert.True(untouched.All(v => v == 9f), "nothing is written when it throws");
                e = Assert.Throws<CinecamException>(() => adjustor.AdjustShot(intr, scene.Camera, pose.Take(125).ToArray(), ShotSize.Full, out focal, out report), "short pose");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
                adjustor.Dispose();
                Assert.Throws<ObjectDisposedException>(() => adjustor.AdjustShot(intr, scene.Camera, pose, ShotSize.Full, out focal, out report), "disposed");
            }
        }

        [Test]
        static void RealMocapImportsWherePresent()
        {
            string path = Path.Combine(Paths.Repo, "../shared/mocap/cmu/07/07_01.bvh");
            if (!File.Exists(path)) { Console.WriteLine("     (skipped: " + path + " not present)"); return; }
            using (var scene = Scene.LoadBvh(path))
            using (var g = G())
            {
                Assert.True(scene.FrameCount > 30, "a real take has frames: " + scene.FrameCount);
                var cams = scene.Direct(null, DirectorStyle.Handheld, 1);
                Assert.Equal(scene.FrameCount * 6, cams.Length, "one camera per frame");
                Assert.True(Finite(cams) && Finite(scene.Generate(g)), "finite cameras");
            }
        }

        [Test]
        static void DirectorIsDeterministicPerSeedAndChecksItsInputs()
        {
            using (var scene = Scene.LoadBvh(Walk))
            {
                var frames = scene.GetFrames();
                var a = Director.Direct(scene.Intrinsics, frames, 1.4f, scene.Camera, DirectorStyle.Handheld, 7);
                var b = Director.Direct(scene.Intrinsics, frames, 1.4f, scene.Camera, DirectorStyle.Handheld, 7);
                var c = Director.Direct(scene.Intrinsics, frames, 1.4f, scene.Camera, DirectorStyle.Handheld, 8);
                Assert.Equal(scene.FrameCount * 6, a.Length, "T x 6 floats");
                Assert.True(a.SequenceEqual(b), "the same seed gives the same cameras");
                Assert.True(!a.SequenceEqual(c), "another seed moves the handheld camera");
                var perFrame = Enumerable.Repeat(1.4f, scene.FrameCount).ToArray();
                Assert.True(Director.Direct(scene.Intrinsics, frames, perFrame, scene.Camera, DirectorStyle.Handheld, 7).SequenceEqual(a),
                    "a constant per-frame emotion is the constant emotion");
                var e = Assert.Throws<CinecamException>(() => Director.Direct(scene.Intrinsics, frames, 1f, scene.Camera, (DirectorStyle)9), "style 9");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("style is 9"), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => Director.Direct(scene.Intrinsics, frames, new float[] { 1f, 1f }, scene.Camera), "2 emotions");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
            }
        }

        [Test]
        static void ScenesAreShotWholeByGAndByTheDirector()
        {
            long live = CinecamLibrary.LiveHandles;
            using (var walking = Scene.FromJson(File.ReadAllText(Paths.Example("walking_past"))))
            using (var bvh = Scene.LoadBvh(Walk))
            using (var g = G())
            using (var psi = Psi())
            {
                foreach (var scene in new[] { walking, bvh })
                {
                    var byG = scene.Generate(g, psi, 3);
                    Assert.Equal(scene.FrameCount * 6, byG.Length, "G: frame_count x 6");
                    Assert.True(Finite(byG) && byG.SequenceEqual(scene.Generate(g, psi, 3)), "G: finite and deterministic");
                    Assert.Equal(scene.FrameCount * 6, scene.Generate(g).Length, "G with the exact adjuster");
                    var byDirector = scene.Direct(null, DirectorStyle.Steady, 3);
                    Assert.Equal(scene.FrameCount * 6, byDirector.Length, "director: frame_count x 6");
                    Assert.True(Finite(byDirector) && byDirector.SequenceEqual(scene.Direct(null, DirectorStyle.Steady, 3)), "director: deterministic");
                    Assert.Equal(scene.FrameCount * 6, scene.Direct(psi, DirectorStyle.Crane, 1).Length, "director with ψ cuts");
                }
                var e = Assert.Throws<CinecamException>(() => walking.Direct(null, (DirectorStyle)6), "style 6");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.Throws<ArgumentNullException>(() => walking.Generate(null), "null generator");
            }
            Assert.Equal(live, CinecamLibrary.LiveHandles, "no handle leaks");
        }

        [Test]
        static void GeneratorLiveStreamAgreesAcrossFrameRates()
        {
            long live = CinecamLibrary.LiveHandles;
            using (var scene = Scene.FromJson(File.ReadAllText(Paths.Example("walking_past"))))
            using (var g = G())
            using (var at30 = g.CreateLiveStream(scene.Camera, 1.2f, 4))
            using (var at60 = new GeneratorLiveStream(g, scene.Camera, 1.2f, 4))
            {
                Assert.Equal(1.0 / 30.0, at30.Latency, "latency");
                var frames = scene.GetFrames();
                for (int t = 0; t < 60; t++)
                {
                    var a = at30.Push(Pose(frames, t), 1f / 30f);
                    if (t > 0) at60.Push(Pose(frames, t - 1), 1f / 60f);  // the frame in between holds the pose
                    var b = at60.Push(Pose(frames, t), 1f / 60f);
                    for (int k = 0; k < 3; k++) Assert.True(Math.Abs(a[k] - b[k]) < 0.01f, "position within 1 cm at frame " + t);
                    for (int k = 3; k < 6; k++) Assert.True(Math.Abs(a[k] - b[k]) < 0.1f, "angles within 0.1° at frame " + t);
                }
                var e = Assert.Throws<CinecamException>(() => at60.Push(Pose(frames, 60), float.NaN), "NaN dt");
                Assert.Equal(Status.NonFinite, e.Status, "status");
                var first = Enumerable.Range(0, 10).Select(t => at30.Push(Pose(frames, t), 1f / 30f)).ToArray();
                at30.Reset();
                var again = Enumerable.Range(0, 40).Select(t => at30.Push(Pose(frames, t), 1f / 30f)).ToArray();
                at30.Reset();
                Assert.True(Enumerable.Range(0, 40).All(t => at30.Push(Pose(frames, t), 1f / 30f).SequenceEqual(again[t])), "Reset() replays the shot");
                at30.Reset(scene.Camera);
                Assert.True(first.Length == 10, "pushed");
                e = Assert.Throws<CinecamException>(() => new GeneratorLiveStream(g, scene.Camera, -1f), "negative emotion");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
            }
            Assert.Equal(live, CinecamLibrary.LiveHandles, "no handle leaks");
        }
    }
}
