// Unit tests of the engine-independent Runtime/Core logic under plain Mono, against the real
// cdylib (Tests~ is ignored by Unity; scripts/test-bindings.sh compiles and runs these).
using System;
using System.IO;
using System.Linq;
using Cinecam.Shots;

namespace Cinecam.Tests
{
    public static class CoreTests
    {
        static readonly string[] Examples = { "standing_talk", "sitting", "lying", "walking_past" };

        static Take Load(string name) { return Take.FromJson(File.ReadAllText(Paths.Example(name)), name); }

        [Test]
        static void FrameRangeIncludesBothEnds()
        {
            Assert.Equal(151, FrameRange.Count(0f, 5f, 30f), "5 s at 30 fps");
            Assert.Equal(1, FrameRange.Count(2f, 2f, 30f), "an empty range is one frame");
            Assert.Equal(31, FrameRange.Count(0.5f, 1.5f, 30f), "offset range");
            Assert.True(Math.Abs(FrameRange.Time(0.5f, 30f, 30) - 1.5f) < 1e-6f, "last frame time");
            Assert.Throws<ArgumentException>(() => FrameRange.Count(1f, 0f, 30f), "end before start");
        }

        [Test]
        static void JointOrderFollowsTheConventions()
        {
            Assert.Equal(21, Skeleton.JointNames.Length, "joints");
            string conventions = File.ReadAllText(Path.Combine(Paths.Repo, "docs/CONVENTIONS.md"));
            for (int j = 0; j < 21; j++)
                Assert.True(conventions.Contains("| " + j + " | " + Skeleton.JointNames[j] + " |"), "joint " + j + " is " + Skeleton.JointNames[j]);
        }

        [Test]
        static void MissingOptionalBonesAreStoodInFor()
        {
            var take = Load("standing_talk");
            var pose = take.Pose(0).ToArray();
            var present = Enumerable.Repeat(true, 21).ToArray();
            var gappy = (float[])pose.Clone();
            foreach (int j in new[] { 2, 3, 5, 9, 16, 20 }) { present[j] = false; for (int k = 0; k < 6; k++) gappy[6 * j + k] = float.NaN; }
            Skeleton.FillMissing(gappy, 0, present);
            Assert.True(gappy.All(v => !float.IsNaN(v)), "every joint filled");
            for (int j = 0; j < 21; j++)
            {
                double d = Math.Sqrt(Enumerable.Range(0, 3).Sum(k => Math.Pow(gappy[6 * j + k] - pose[6 * j + k], 2)));
                Assert.True(d < 0.15, Skeleton.JointNames[j] + " stand-in within 15 cm, got " + d);
            }
            present[4] = false;  // Head is required
            Assert.Throws<ArgumentException>(() => Skeleton.FillMissing(gappy, 0, present), "a required bone");
        }

        [Test]
        static void QuaternionsMatchTheEulerConvention()
        {
            var rng = new Random(7);
            var q = new float[4];
            for (int n = 0; n < 200; n++)
            {
                float yaw = (float)(rng.NextDouble() * 360 - 180), pitch = (float)(rng.NextDouble() * 180 - 90), roll = (float)(rng.NextDouble() * 360 - 180);
                Placements.ToQuaternion(yaw, pitch, roll, q);
                var v = new[] { 0.3, -0.5, 0.8 };
                Placements.Rotate(yaw, pitch, roll, v);
                // Rotate (0.3, -0.5, 0.8) by q: v' = v + 2w(u×v) + 2u×(u×v)
                double[] u = { q[0], q[1], q[2] }, p = { 0.3, -0.5, 0.8 };
                double[] c1 = Cross(u, p), c2 = Cross(u, c1);
                for (int k = 0; k < 3; k++)
                    Assert.True(Math.Abs(p[k] + 2 * q[3] * c1[k] + 2 * c2[k] - v[k]) < 1e-5, "quaternion and matrix agree");
            }
            Placements.ToQuaternion(90, 0, 0, q);
            Assert.True(Math.Abs(q[1] - Math.Sqrt(0.5)) < 1e-6 && Math.Abs(q[3] - Math.Sqrt(0.5)) < 1e-6, "yaw 90 is (0, sin45, 0, cos45)");
        }

        static double[] Cross(double[] a, double[] b)
        {
            return new[] { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
        }

        [Test]
        static void TrajectorySamplingInterpolatesAndHolds()
        {
            var traj = new CameraTrajectory(10f, new float[] { 0, 1, 2, 170, 0, 0, 1, 1, 4, -170, 10, 0 });
            var p = new float[6];
            traj.Sample(0.05f, p);
            Assert.True(Math.Abs(p[0] - 0.5f) < 1e-5f && Math.Abs(p[2] - 3f) < 1e-5f, "positions lerp");
            Assert.True(Math.Abs(Skeleton.WrapDegrees(p[3]) - 180f) < 1e-3f || Math.Abs(p[3] + 180f) < 1e-3f, "yaw takes the short way through 180, got " + p[3]);
            Assert.True(Math.Abs(p[4] - 5f) < 1e-4f, "pitch lerps");
            traj.Sample(-1f, p);
            Assert.Equal(0f, p[0], "held before the start");
            traj.Sample(99f, p);
            Assert.Equal(1f, p[0], "held after the end");
            Assert.True(Math.Abs(traj.Duration - 0.1f) < 1e-6f, "duration");
        }

        [Test]
        static void BakedQuaternionKeysStayContinuous()
        {
            var cameras = new float[60 * 6];
            for (int t = 0; t < 60; t++) { cameras[6 * t + 3] = 150 + 2 * t; cameras[6 * t + 2] = t; }  // yaw wraps past 180
            var traj = new CameraTrajectory(30f, cameras);
            float[] times; float[][] values;
            traj.BakeKeys(out times, out values);
            Assert.Equal(7, values.Length, "seven curves");
            Assert.True(Math.Abs(times[59] - 59 / 30f) < 1e-6f, "key times");
            for (int t = 1; t < 60; t++)
            {
                double dot = Enumerable.Range(3, 4).Sum(k => values[k][t] * values[k][t - 1]);
                Assert.True(dot > 0.99, "neighbouring keys are close at frame " + t);
            }
        }

        [Test]
        static void TakesRoundTripThroughSceneJson()
        {
            var take = Load("sitting");
            take.Name = "a \"quoted\" take";
            var again = Take.FromJson(take.ToJson(), "again");
            Assert.True(take.Frames.SequenceEqual(again.Frames), "frames bit for bit");
            Assert.True(take.Camera.SequenceEqual(again.Camera), "camera");
            Assert.Equal(take.Fps, again.Fps, "fps");
            Assert.Equal(take.Emotion, again.Emotion, "emotion");
            Assert.Equal(take.Intrinsics.GateFit, again.Intrinsics.GateFit, "gate fit");
            Assert.Equal(take.Intrinsics.FocalLengthMm, again.Intrinsics.FocalLengthMm, "focal length");
        }

        [Test]
        static void TheAutoCameraSeesEveryJointOfEveryFrame()
        {
            foreach (var name in Examples)
            {
                var take = Load(name);
                var camera = AutoCamera.Place(take);
                var uv = new float[42];
                var visible = new byte[21];
                for (int t = 0; t < take.FrameCount; t++)
                {
                    CinecamLibrary.ProjectPose(take.Intrinsics, camera, take.Pose(t).ToArray(), uv, visible);
                    Assert.True(visible.All(v => v == 1), name + ": every joint on frame at frame " + t);
                }
            }
        }

        [Test]
        static void PipelineAdjustsAutoOrManualCameraAndRefusesFlag1()
        {
            using (var adjustor = new ExactAdjustor())
            {
                var take = Load("standing_talk");
                var manual = new ShotSettings { InitialCamera = InitialCamera.Manual, ManualCamera = take.Camera };
                var result = ShotPipeline.Run(take, manual, adjustor);
                Assert.True(result.InitialCamera.SequenceEqual(take.Camera), "manual camera used");
                Assert.True(result.Report.Value.RotsftAfterPx < 1f, "adjusted onto the line");
                Assert.Equal(take.FrameCount, result.Trajectory.FrameCount, "one camera per frame");

                var auto = ShotPipeline.Run(take, new ShotSettings(), adjustor);
                Assert.True(auto.Report.Value.Solved && auto.Report.Value.VisAccPct == 100f, "auto camera adjusted with every joint kept");

                var off = ShotPipeline.Run(take, new ShotSettings { AestheticAdjustment = false }, adjustor);
                Assert.True(off.AdjustedCamera.SequenceEqual(off.InitialCamera) && !off.Report.HasValue, "flag 2 off keeps the camera");

                Assert.Throws<NotSupportedException>(() => ShotPipeline.Run(take, new ShotSettings { SynthesiseTrajectory = true }, adjustor), "flag 1 without G");
            }
        }

        static int Main(string[] args)
        {
            return TestRunner.Run(typeof(CoreTests).Assembly, args.Length > 0 ? args[0] : null);
        }
    }
}
