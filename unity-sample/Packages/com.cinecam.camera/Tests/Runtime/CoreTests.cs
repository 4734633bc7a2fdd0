// NUnit tests of the engine-independent Runtime/Core logic against the real native library: in the
// Unity Test Runner (this assembly, UNITY_INCLUDE_TESTS) and, without Unity, under Mono's
// nunit-console (scripts/test-bindings.sh). Only NUnit API common to 2.6 and 3.x is used.
using System;
using System.IO;
using System.Linq;
using Cinecam.Shots;
using NUnit.Framework;

namespace Cinecam.Tests
{
    [TestFixture]
    public class CoreTests
    {
        static readonly string[] Examples = { "standing_talk", "sitting", "lying", "walking_past" };

        [Test]
        public void FrameRangeIncludesBothEnds()
        {
            Assert.AreEqual(151, FrameRange.Count(0f, 5f, 30f), "5 s at 30 fps");
            Assert.AreEqual(1, FrameRange.Count(2f, 2f, 30f), "an empty range is one frame");
            Assert.AreEqual(31, FrameRange.Count(0.5f, 1.5f, 30f), "offset range");
            Assert.AreEqual(1.5, FrameRange.Time(0.5f, 30f, 30), 1e-6, "last frame time");
            Assert.Throws<ArgumentException>(() => FrameRange.Count(1f, 0f, 30f), "end before start");
        }

        [Test]
        public void JointOrderFollowsTheConventions()
        {
            Assert.AreEqual(21, Skeleton.JointNames.Length, "joints");
            string conventions = File.ReadAllText(TestFiles.RepoFile("docs/CONVENTIONS.md"));
            for (int j = 0; j < 21; j++)
                Assert.IsTrue(conventions.Contains("| " + j + " | " + Skeleton.JointNames[j] + " |"), "joint " + j + " is " + Skeleton.JointNames[j]);
        }

        [Test]
        public void MissingOptionalBonesAreStoodInFor()
        {
            var take = TestFiles.Example("standing_talk");
            var pose = take.Pose(0).ToArray();
            var present = Enumerable.Repeat(true, 21).ToArray();
            var gappy = (float[])pose.Clone();
            foreach (int j in new[] { 2, 3, 5, 9, 16, 20 }) { present[j] = false; for (int k = 0; k < 6; k++) gappy[6 * j + k] = float.NaN; }
            Skeleton.FillMissing(gappy, 0, present);
            Assert.IsTrue(gappy.All(v => !float.IsNaN(v)), "every joint filled");
            for (int j = 0; j < 21; j++)
            {
                double d = Math.Sqrt(Enumerable.Range(0, 3).Sum(k => Math.Pow(gappy[6 * j + k] - pose[6 * j + k], 2)));
                Assert.Less(d, 0.15, Skeleton.JointNames[j] + " stand-in within 15 cm");
            }
            present[4] = false;  // Head is required
            Assert.Throws<ArgumentException>(() => Skeleton.FillMissing(gappy, 0, present), "a required bone");
        }

        [Test]
        public void QuaternionsMatchTheEulerConvention()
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
                    Assert.AreEqual(v[k], p[k] + 2 * q[3] * c1[k] + 2 * c2[k], 1e-5, "quaternion and matrix agree");
            }
            Placements.ToQuaternion(90, 0, 0, q);
            Assert.AreEqual(Math.Sqrt(0.5), q[1], 1e-6, "yaw 90 is (0, sin45, 0, cos45)");
            Assert.AreEqual(Math.Sqrt(0.5), q[3], 1e-6, "yaw 90 is (0, sin45, 0, cos45)");
        }

        static double[] Cross(double[] a, double[] b)
        {
            return new[] { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
        }

        [Test]
        public void TrajectorySamplingInterpolatesAndHolds()
        {
            var traj = new CameraTrajectory(10f, new float[] { 0, 1, 2, 170, 0, 0, 1, 1, 4, -170, 10, 0 });
            var p = new float[6];
            traj.Sample(0.05f, p);
            Assert.AreEqual(0.5, p[0], 1e-5, "positions lerp");
            Assert.AreEqual(3.0, p[2], 1e-5, "positions lerp");
            Assert.AreEqual(180.0, Math.Abs(Skeleton.WrapDegrees(p[3])), 1e-3, "yaw takes the short way through 180");
            Assert.AreEqual(5.0, p[4], 1e-4, "pitch lerps");
            traj.Sample(-1f, p);
            Assert.AreEqual(0f, p[0], "held before the start");
            traj.Sample(99f, p);
            Assert.AreEqual(1f, p[0], "held after the end");
            Assert.AreEqual(0.1, traj.Duration, 1e-6, "duration");
            Assert.IsTrue(CameraTrajectory.HasFrames(traj), "has frames");
        }

        [Test]
        public void AnUnsetTrajectoryAsUnityDeserialisesItHasNoFrames()
        {
            Assert.IsFalse(CameraTrajectory.HasFrames(null), "null");
            // What Unity makes of a serialised field that was never set: no constructor, empty array, fps 0.
            var empty = (CameraTrajectory)System.Runtime.Serialization.FormatterServices.GetUninitializedObject(typeof(CameraTrajectory));
            Assert.IsFalse(CameraTrajectory.HasFrames(empty), "no cameras");
            empty.Cameras = new float[0];
            Assert.IsFalse(CameraTrajectory.HasFrames(empty), "an empty array");
            empty.Cameras = new float[6];
            Assert.IsFalse(CameraTrajectory.HasFrames(empty), "fps 0");
        }

        [Test]
        public void BakedQuaternionKeysStayContinuous()
        {
            var cameras = new float[60 * 6];
            for (int t = 0; t < 60; t++) { cameras[6 * t + 3] = 150 + 2 * t; cameras[6 * t + 2] = t; }  // yaw wraps past 180
            var traj = new CameraTrajectory(30f, cameras);
            float[] times; float[][] values;
            traj.BakeKeys(out times, out values);
            Assert.AreEqual(7, values.Length, "seven curves");
            Assert.AreEqual(59 / 30.0, times[59], 1e-6, "key times");
            for (int t = 1; t < 60; t++)
            {
                double dot = Enumerable.Range(3, 4).Sum(k => values[k][t] * values[k][t - 1]);
                Assert.Greater(dot, 0.99, "neighbouring keys are close at frame " + t);
            }
        }

        [Test]
        public void TakesRoundTripThroughSceneJson()
        {
            var take = TestFiles.Example(TestFiles.HasExample("sitting") ? "sitting" : "standing_talk");
            take.Name = "a \"quoted\" take";
            var again = Take.FromJson(take.ToJson(), "again");
            CollectionAssert.AreEqual(take.Frames, again.Frames, "frames bit for bit");
            CollectionAssert.AreEqual(take.Camera, again.Camera, "camera");
            Assert.AreEqual(take.Fps, again.Fps, "fps");
            Assert.AreEqual(take.Emotion, again.Emotion, "emotion");
            Assert.AreEqual(take.Intrinsics.GateFit, again.Intrinsics.GateFit, "gate fit");
            Assert.AreEqual(take.Intrinsics.FocalLengthMm, again.Intrinsics.FocalLengthMm, "focal length");
        }

        [Test]
        public void TheAutoCameraSeesEveryJointOfEveryFrame()
        {
            int checkedTakes = 0;
            foreach (var name in Examples.Where(TestFiles.HasExample))
            {
                var take = TestFiles.Example(name);
                var camera = AutoCamera.Place(take);
                var uv = new float[42];
                var visible = new byte[21];
                for (int t = 0; t < take.FrameCount; t++)
                {
                    CinecamLibrary.ProjectPose(take.Intrinsics, camera, take.Pose(t).ToArray(), uv, visible);
                    Assert.IsTrue(visible.All(v => v == 1), name + ": every joint on frame at frame " + t);
                }
                checkedTakes++;
            }
            if (checkedTakes == 0) Assert.Ignore("no example take available here");
        }

        [Test]
        public void PipelineAdjustsAutoOrManualCameraAndRefusesFlag1WithoutG()
        {
            using (var adjustor = new ExactAdjustor())
            {
                var take = TestFiles.Example("standing_talk");
                var manual = new ShotSettings { InitialCamera = InitialCamera.Manual, ManualCamera = take.Camera };
                var result = ShotPipeline.Run(take, manual, adjustor);
                CollectionAssert.AreEqual(take.Camera, result.InitialCamera, "manual camera used");
                Assert.Less(result.Report.Value.RotsftAfterPx, 1f, "adjusted onto the line");
                Assert.AreEqual(take.FrameCount, result.Trajectory.FrameCount, "one camera per frame");
                Assert.AreEqual(take.Intrinsics.FocalLengthMm, result.Lens.FocalLengthMm, "the take's lens");

                var auto = ShotPipeline.Run(take, new ShotSettings(), adjustor);
                Assert.IsTrue(auto.Report.Value.Solved && auto.Report.Value.VisAccPct == 100f, "auto camera adjusted with every joint kept");

                var off = ShotPipeline.Run(take, new ShotSettings { AestheticAdjustment = false }, adjustor);
                Assert.IsTrue(off.AdjustedCamera.SequenceEqual(off.InitialCamera) && !off.Report.HasValue, "flag 2 off keeps the camera");

                Assert.Throws<NotSupportedException>(() => ShotPipeline.Run(take, new ShotSettings { SynthesiseTrajectory = true }, adjustor), "flag 1 with G, no G");
            }
        }

        [Test]
        public void PipelineRunsTheDirectorInAStyleWithoutG()
        {
            using (var adjustor = new ExactAdjustor())
            {
                var take = TestFiles.Example("standing_talk");
                var settings = new ShotSettings { SynthesiseTrajectory = true, Model = CameraModel.Director, Style = DirectorStyle.Handheld, Emotion = 2f, Seed = 4 };
                var result = ShotPipeline.Run(take, settings, adjustor);
                Assert.IsTrue(result.Generated && result.Model == CameraModel.Director, "flag 1 by the director");
                Assert.AreEqual(take.FrameCount, result.Trajectory.FrameCount, "one camera per frame");
                var expected = Director.Direct(take.Intrinsics, take.Frames, 2f, result.AdjustedCamera, DirectorStyle.Handheld, 4);
                CollectionAssert.AreEqual(expected, result.Trajectory.Cameras, "the director from the adjusted camera, with the shot's emotion, style and seed");
                var steady = ShotPipeline.Run(take, new ShotSettings { SynthesiseTrajectory = true, Model = CameraModel.Director, Emotion = 2f, Seed = 4 }, adjustor);
                Assert.IsFalse(steady.Trajectory.Cameras.SequenceEqual(result.Trajectory.Cameras), "the style matters");

                settings.Emotion = 3.5f;
                var e = Assert.Throws<ArgumentOutOfRangeException>(() => ShotPipeline.Run(take, settings, adjustor), "an emotion out of range");
                StringAssert.Contains("0.05 <= E <= 3", e.Message, "names the range");
            }
        }
    }
}
