// The live loop through the C# bindings: scrub-exact trajectories, baking, and the director
// stream at host frame rates other than its own.
using System;
using System.IO;
using System.Linq;

namespace Cinecam.Tests
{
    public static class LiveTests
    {
        static Scene Walking() { return Scene.FromJson(File.ReadAllText(Paths.Example("walking_past"))); }

        static float[] Pose(float[] frames, int t)
        {
            return new ArraySegment<float>(frames, t * CinecamLibrary.PoseFloats, CinecamLibrary.PoseFloats).ToArray();
        }

        /// <summary>A turn through ±180° at 30 fps.</summary>
        static float[] Turn()
        {
            var cameras = new float[30 * 6];
            for (int t = 0; t < 30; t++)
            {
                cameras[6 * t] = 0.1f * t;
                cameras[6 * t + 1] = 1.6f;
                cameras[6 * t + 3] = 150f + 2f * t;
                cameras[6 * t + 4] = 5f;
            }
            return cameras;
        }

        [Test]
        static void TrajectorySamplesAreTheSameInAnyOrder()
        {
            using (var trajectory = new Trajectory(Turn(), 30f))
            {
                Assert.True(Math.Abs(trajectory.Duration - 29.0 / 30.0) < 1e-12, "duration");
                var times = Enumerable.Range(0, 200).Select(k => -0.1 + k * 0.006).ToArray();
                var forwards = times.Select(t => trajectory.Sample(t)).ToArray();
                var random = new Random(3);
                for (int n = 0; n < 500; n++)
                {
                    int k = random.Next(times.Length);
                    Assert.True(trajectory.Sample(times[k]).SequenceEqual(forwards[k]), "same bits at t = " + times[k]);
                }
                Assert.True(Math.Abs(trajectory.Sample(0.5)[3] - 180f) < 0.01f, "yaw 180 halfway, continuous: " + trajectory.Sample(0.5)[3]);
                int keys = trajectory.Bake(60f).Length / Trajectory.BakedKeyFloats;
                Assert.True(keys >= 2 && keys < 59, "a steady turn bakes to few keys, got " + keys);
            }
        }

        [Test]
        static void DirectorStreamAgreesAcrossFrameRates()
        {
            long live = CinecamLibrary.LiveHandles;
            using (var scene = Walking())
            using (var at30 = new DirectorStream(scene.Intrinsics, scene.Camera, 1.2f, DirectorStyle.Handheld, 4))
            using (var at60 = new DirectorStream(scene.Intrinsics, scene.Camera, 1.2f, DirectorStyle.Handheld, 4))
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
                at60.Reset();
            }
            Assert.Equal(live, CinecamLibrary.LiveHandles, "no handle leaks");
        }
    }
}
