// Runtime/Core with the networks: ψ replaces the exact adjuster when loaded, flag 1 runs G, the
// loaders fall back, and the live mode is G's live stream (on the spline, one step late). Weight
// files come from $CINECAM_TEST_WEIGHTS (scripts/test-bindings.sh writes untrained ones); in a
// Unity project the library's embedded networks stand in (TestFiles).
using System;
using System.Linq;
using Cinecam.Shots;
using NUnit.Framework;

namespace Cinecam.Tests
{
    [TestFixture]
    public class NetworkCoreTests
    {
        [Test]
        public void PipelineUsesPsiAndGWhenLoadedAndTheExactAdjusterOtherwise()
        {
            var take = TestFiles.Example("standing_talk");
            using (var exact = new ExactAdjustor())
            using (var psi = TestFiles.Psi())
            using (var g = TestFiles.G())
            {
                var settings = new ShotSettings { Emotion = 1.5f, Seed = 3 };
                var byPsi = ShotPipeline.Run(take, settings, exact, psi, null);
                Assert.IsTrue(byPsi.AdjustedByNetwork && byPsi.Report.Value.Method == AdjustMethod.Network && !byPsi.Generated, "ψ adjusts");
                var byExact = ShotPipeline.Run(take, settings, exact, null, null);
                Assert.IsTrue(!byExact.AdjustedByNetwork && byExact.Report.Value.Method != AdjustMethod.Network, "exact adjuster fallback");
                CollectionAssert.AreEqual(ShotPipeline.Run(take, settings, exact).Trajectory.Cameras, byExact.Trajectory.Cameras, "the 3-argument Run is the fallback");

                settings.SynthesiseTrajectory = true;
                var moving = ShotPipeline.Run(take, settings, exact, null, g);
                Assert.IsTrue(moving.Generated && moving.Model == CameraModel.Generator && moving.Trajectory.FrameCount == take.FrameCount, "flag 1: one camera per frame from G");
                var expected = g.Generate(take.Intrinsics, take.Frames, 1.5f, moving.AdjustedCamera, 3, adjust: false);
                CollectionAssert.AreEqual(expected, moving.Trajectory.Cameras, "G from the adjusted camera with the shot's emotion and seed");
                Assert.IsFalse(moving.Trajectory.Cameras.Take(6).SequenceEqual(moving.Trajectory.Cameras.Skip(6 * (take.FrameCount - 1))), "the camera moves");
                Assert.Throws<NotSupportedException>(() => ShotPipeline.Run(take, settings, exact, psi, null), "flag 1 without G");
                settings.Emotion = 0.01f;
                Assert.Throws<ArgumentOutOfRangeException>(() => ShotPipeline.Run(take, settings, exact, psi, g), "an emotion below G's range");
            }
        }

        [Test]
        public void LoadersFallBackWithoutWeights()
        {
            string psiFile = TestFiles.Weights("psi.safetensors");
            bool embedded;
            using (var g = Networks.LoadGenerator(null))
            using (var psi = Networks.LoadAdjustor(""))
            {
                // Null unless this library embeds trained weights.
                if (g != null) StringAssert.Contains("\"model\":\"g\"", g.MetadataJson, "embedded G");
                if (psi != null) StringAssert.Contains("\"model\":\"psi\"", psi.MetadataJson, "embedded ψ");
                embedded = g != null;
            }
            if (embedded)
            {
                // The embedded G wins: the weight file is not even read.
                using (var g = Networks.LoadGenerator(psiFile))
                    StringAssert.Contains("\"model\":\"g\"", g.MetadataJson, "the embedded G, not the file");
            }
            else
            {
                var e = Assert.Throws<CinecamException>(() => Networks.LoadGenerator(psiFile), "a ψ file as G");
                Assert.AreEqual(Status.ParseError, e.Status, "status");
            }
            // Either way a ψ file is never a G.
            var bad = Assert.Throws<CinecamException>(() => Generator.FromFile(psiFile), "a ψ file as G");
            Assert.AreEqual(Status.ParseError, bad.Status, "status");
        }

        [Test]
        public void GsEmotionRangeComesFromItsMetadata()
        {
            using (var g = TestFiles.G())
            {
                EmotionRange range = EmotionRange.Of(g);
                Assert.AreEqual(0.05f, range.Min, "the shipped and the test G: 0.05");
                Assert.AreEqual(3f, range.Max, "to 3");
            }
        }

        [Test]
        public void LiveGenerationIsGOnTheSplineOneStepLate()
        {
            var take = TestFiles.Example("standing_talk");
            using (var exact = new ExactAdjustor())
            using (var g = TestFiles.G())
            {
                AdjustReport r;
                var start = exact.Adjust(take.Intrinsics, take.Camera, take.Pose(0).ToArray(), out r);
                var expected = g.Generate(take.Intrinsics, take.Frames, 1.2f, start, 5, adjust: false);
                using (var live = new LiveGeneration(g, start, 1.2f, 5))
                {
                    CollectionAssert.AreEqual(start, live.Camera, "the start camera before the first frame");
                    Assert.AreEqual(1.0 / 30.0, live.Latency, 1e-12, "one G step late");
                    float worst = 0, worstBetween = 0;
                    var previous = new float[6];
                    for (int step = 0; step < 2 * take.FrameCount - 1; step++)  // a 60 fps game: G's frame n at step 2n
                    {
                        int frame = (step + 1) / 2;
                        Assert.IsTrue(live.Advance(step == 0 ? 0f : 1f / 60f, take.Pose(Math.Min(frame, take.FrameCount - 1))), "every frame moves the camera");
                        if (step % 2 == 0)
                        {
                            // At G's frame times the spline passes through G's camera one step back.
                            int key = Math.Max(step / 2 - 1, 0);
                            for (int k = 0; k < 6; k++) worst = Math.Max(worst, Math.Abs(live.Camera[k] - expected[6 * key + k]));
                        }
                        else
                        {
                            // Between them it moves on (no zero-order hold) and stays near its neighbours.
                            for (int k = 0; k < 3; k++) worstBetween = Math.Max(worstBetween, Math.Abs(live.Camera[k] - previous[k]));
                        }
                        Array.Copy(live.Camera, previous, 6);
                    }
                    Assert.AreEqual(take.FrameCount, live.Frames, "G stepped once per 1/30 s");
                    Assert.LessOrEqual(worst, 2e-3f, "live = Generate one step late within 2e-3");
                    Assert.Less(worstBetween, 0.05f, "small steps between G's frames");
                    Assert.IsFalse(live.Advance(0f, take.Pose(0)), "a paused frame (dt = 0) holds the camera");
                    live.Reset();
                    Assert.IsTrue(live.Advance(0f, take.Pose(0)) && live.Frames == 1, "Reset starts a new shot");
                    for (int k = 0; k < 6; k++) Assert.AreEqual(expected[k], live.Camera[k], 2e-3, "frame 0 again");
                    Assert.Throws<ArgumentOutOfRangeException>(() => live.Advance(-1f, take.Pose(0)), "negative dt");
                }
            }
        }

        [Test]
        public void ChangingGsEmotionLiveRestartsFromTheCurrentCamera()
        {
            var take = TestFiles.Example("standing_talk");
            using (var exact = new ExactAdjustor())
            using (var g = TestFiles.G())
            {
                AdjustReport r;
                var start = exact.Adjust(take.Intrinsics, take.Camera, take.Pose(0).ToArray(), out r);
                using (var live = new LiveGeneration(g, start, 1f, 5))
                using (var calm = new LiveGeneration(g, start, 1f, 5))
                {
                    const int half = 40;
                    for (int t = 0; t < half; t++)
                    {
                        live.Advance(t == 0 ? 0f : 1f / 30f, take.Pose(t));
                        calm.Advance(t == 0 ? 0f : 1f / 30f, take.Pose(t));
                    }
                    var before = (float[])live.Camera.Clone();
                    live.Emotion = 2.5f;
                    Assert.AreEqual(0, live.Restarts, "nothing happens until the next frame");
                    // The restart is G from the camera shown last, at the new emotion: a fresh stream from there.
                    using (var fresh = new LiveGeneration(g, before, 2.5f, 5))
                    {
                        bool differs = false;
                        for (int t = half; t < take.FrameCount; t++)
                        {
                            live.Advance(1f / 30f, take.Pose(t));
                            fresh.Advance(1f / 30f, take.Pose(t));
                            calm.Advance(1f / 30f, take.Pose(t));
                            for (int k = 0; k < 6; k++) Assert.AreEqual(fresh.Camera[k], live.Camera[k], 1e-5, "frame " + t);
                            differs |= Enumerable.Range(0, 6).Any(k => Math.Abs(live.Camera[k] - calm.Camera[k]) > 1e-4);
                        }
                        Assert.AreEqual(1, live.Restarts, "the change restarted G once");
                        Assert.AreEqual(take.FrameCount - half, live.Frames, "a new shot from the restart");
                        Assert.IsTrue(differs, "the new emotion changes the camera");
                    }
                    live.Emotion = 99f;
                    Assert.Throws<CinecamException>(() => live.Advance(1f / 30f, take.Pose(0)), "G refuses E = 99");
                    Assert.AreEqual(2.5f, live.Emotion, "the refused value is dropped");
                    Assert.IsTrue(live.Advance(1f / 30f, take.Pose(0)), "and the old stream goes on");
                }
            }
        }
    }
}
