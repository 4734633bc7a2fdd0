// Emotion ranges and the clamp-once guard, the gizmo geometry (thirds lines where cinecam's
// projection puts a third) and the live trail (Runtime/Core/Emotion.cs, FrameGuides.cs).
using System;
using System.Collections.Generic;
using System.Linq;
using Cinecam.Shots;
using NUnit.Framework;

namespace Cinecam.Tests
{
    [TestFixture]
    public class GuideTests
    {
        [Test]
        public void EmotionRangesComeFromMetadataOrTheLibrarysLimits()
        {
            var accepted = EmotionRange.Accepted;
            Assert.AreEqual(0.05f, accepted.Min, "min");
            Assert.AreEqual(3f, accepted.Max, "max");
            var narrow = EmotionRange.FromMetadata("{\"conventions\":1,\"emotion_range\":[0.5,2.0],\"model\":\"g\"}");
            Assert.AreEqual(0.5f, narrow.Min, "metadata min");
            Assert.AreEqual(2f, narrow.Max, "metadata max");
            Assert.AreEqual(0.05f, EmotionRange.FromMetadata("{\"model\":\"g\"}").Min, "no range: the accepted one");
            Assert.AreEqual(3f, EmotionRange.FromMetadata(null).Max, "no metadata: the accepted one");
            Assert.AreEqual(3f, EmotionRange.FromMetadata("{\"emotion_range\": [ 0.05 , 9e0 ]}").Max, "never wider than the library accepts");
            Assert.IsTrue(narrow.Contains(0.5f) && narrow.Contains(2f) && !narrow.Contains(2.01f), "inclusive bounds");
            Assert.AreEqual(2f, narrow.Clamp(5f), "clamped high");
            Assert.AreEqual(0.5f, narrow.Clamp(-1f), "clamped low");
            Assert.AreEqual(1f, narrow.Clamp(float.NaN), "NaN: neutral");
            StringAssert.Contains("0.05 <= E <= 3", accepted.ToString(), "printed as the library prints it");
        }

        [Test]
        public void TheGuardClampsAndWarnsOncePerExcursion()
        {
            var warnings = new List<string>();
            var guard = new EmotionGuard(warnings.Add);
            var range = EmotionRange.Accepted;
            Assert.AreEqual(1.5f, guard.Apply(1.5f, range, "cam"), "in range: unchanged");
            for (int frame = 0; frame < 100; frame++) Assert.AreEqual(3f, guard.Apply(4f, range, "cam"), "clamped every frame");
            Assert.AreEqual(1, warnings.Count, "but warned once");
            StringAssert.Contains("cam: emotion 4 is outside 0.05 <= E <= 3; using 3", warnings[0], "the message");
            Assert.IsTrue(guard.Clamped, "reports clamping");
            guard.Apply(0.01f, range, "cam");
            Assert.AreEqual(1, warnings.Count, "still the same excursion");
            guard.Apply(1f, range, "cam");
            Assert.IsFalse(guard.Clamped, "back in range");
            guard.Apply(-2f, range, "cam");
            Assert.AreEqual(2, warnings.Count, "a new excursion warns again");
        }

        [Test]
        public void ThirdsGizmoLinesProjectOntoTheThirds()
        {
            foreach (var gate in new[] { GateFit.Horizontal, GateFit.Vertical, GateFit.Fill, GateFit.Overscan })
            {
                var lens = Intrinsics.Default;
                lens.GateFit = gate;
                lens.WidthPx = 1280; lens.HeightPx = 1024;  // an aspect unlike the 3:2 sensor's, so the gate fit matters
                var camera = new float[] { 1f, 1.6f, -4f, 30f, -10f, 5f };
                float depth = 3f;
                float[] thirds = FrameGuides.Thirds(lens, camera, depth), outline = FrameGuides.Outline(lens, camera, depth);
                Assert.AreEqual(FrameGuides.SegmentFloats, thirds.Length, "four segments");
                // Project every segment end through the library (as joints of a pose) and read the pixels.
                float[] uv = Project(lens, camera, thirds);
                float w = lens.WidthPx, h = lens.HeightPx;
                // Image v grows downwards: the bottom end of a vertical line is at v = h.
                float[][] want = { new[] { w / 3, h }, new[] { w / 3, 0 }, new[] { 2 * w / 3, h }, new[] { 2 * w / 3, 0 },
                                   new[] { 0, 2 * h / 3 }, new[] { w, 2 * h / 3 }, new[] { 0, h / 3 }, new[] { w, h / 3 } };
                for (int p = 0; p < 8; p++)
                {
                    Assert.AreEqual(want[p][0], uv[2 * p], 0.05, gate + ": u of end " + p);
                    Assert.AreEqual(want[p][1], uv[2 * p + 1], 0.05, gate + ": v of end " + p);
                }
                float[] corners = Project(lens, camera, outline);
                Assert.AreEqual(0, corners[0], 0.05, gate + ": outline starts at the bottom-left corner");
                Assert.AreEqual(h, corners[1], 0.05, gate + ": outline starts at the bottom-left corner");
                Assert.AreEqual(w, corners[6], 0.05, gate + ": then bottom right to top right");
                Assert.AreEqual(0, corners[7], 0.05, gate + ": then bottom right to top right");
            }
            Assert.Throws<ArgumentOutOfRangeException>(() => FrameGuides.Thirds(Intrinsics.Default, new float[6], 0f), "depth 0");
        }

        // The 8 points of a segment list projected by cinecam_project_pose: 16 floats (u, v per point).
        static float[] Project(Intrinsics lens, float[] camera, float[] segments)
        {
            var pose = new float[Skeleton.PoseFloats];
            for (int p = 0; p < 8; p++) Array.Copy(segments, 3 * p, pose, 6 * p, 3);
            for (int j = 8; j < Skeleton.JointCount; j++) Array.Copy(segments, 0, pose, 6 * j, 3);
            var uv = new float[42];
            var visible = new byte[21];
            CinecamLibrary.ProjectPose(lens, camera, pose, uv, visible);
            return uv.Take(16).ToArray();
        }

        [Test]
        public void TheTrailKeepsTheLatestPositionsOldestFirst()
        {
            var trail = new PathTrail(3);
            var xyz = new float[3];
            for (int i = 1; i <= 5; i++) trail.Add(new float[] { i, 2 * i, 3 * i, 0, 0, 0 });
            Assert.AreEqual(3, trail.Count, "bounded");
            trail.Get(0, xyz);
            Assert.AreEqual(3f, xyz[0], "oldest kept");
            trail.Get(2, xyz);
            Assert.AreEqual(5f, xyz[0], "newest");
            Assert.AreEqual(15f, xyz[2], "its z");
            Assert.Throws<ArgumentOutOfRangeException>(() => trail.Get(3, xyz), "past the end");
            trail.Clear();
            Assert.AreEqual(0, trail.Count, "cleared");
        }
    }
}
