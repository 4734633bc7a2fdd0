// Runtime/Core with the networks: ψ replaces the exact adjuster when loaded, flag 1 runs G, the
// loaders fall back, and the live mode is G's live stream (on the spline, one step late). Weight files come
// from $CINECAM_TEST_WEIGHTS (scripts/test-bindings.sh writes untrained ones).
using System;
using System.IO;
using System.Linq;
using Cinecam.Shots;

namespace Cinecam.Tests
{
    public static class NetworkCoreTests
    {
        static Take Load(string name) { return Take.FromJson(File.ReadAllText(Paths.Example(name)), name); }

        [Test]
        static void PipelineUsesPsiAndGWhenLoadedAndTheExactAdjusterOtherwise()
        {
            var take = Load("standing_talk");
            using (var exact = new ExactAdjustor())
            using (var psi = Networks.LoadAdjustor(Paths.Weights("psi.safetensors")))
            using (var g = Networks.LoadGenerator(Paths.Weights("g.safetensors")))
            {
                Assert.True(psi != null && g != null, "weights load");
                var settings = new ShotSettings { Emotion = 1.5f, Seed = 3 };
                var byPsi = ShotPipeline.Run(take, settings, exact, psi, null);
                Assert.True(byPsi.AdjustedByNetwork && byPsi.Report.Value.Method == AdjustMethod.Network && !byPsi.Generated, "ψ adjusts");
                var byExact = ShotPipeline.Run(take, settings, exact, null, null);
                Assert.True(!byExact.AdjustedByNetwork && byExact.Report.Value.Method != AdjustMethod.Network, "exact adjuster fallback");
                Assert.True(byExact.Trajectory.Cameras.SequenceEqual(ShotPipeline.Run(take, settings, exact).Trajectory.Cameras), "the 3-argument Run is the fallback");

                settings.SynthesiseTrajectory = true;
                var moving = ShotPipeline.Run(take, settings, exact, null, g);
                Assert.True(moving.Generated && moving.Trajectory.FrameCount == take.FrameCount, "flag 1: one camera per frame from G");
                var expected = g.Generate(take.Intrinsics, take.Frames, 1.5f, moving.AdjustedCamera, 3, adjust: false);
                Assert.True(expected.SequenceEqual(moving.Trajectory.Cameras), "G from the adjusted camera with the shot's emotion and seed");
                Assert.True(!moving.Trajectory.Cameras.Take(6).SequenceEqual(moving.Trajectory.Cameras.Skip(6 * (take.FrameCount - 1))), "the camera moves");
                Assert.Throws<NotSupportedException>(() => ShotPipeline.Run(take, settings, exact, psi, null), "flag 1 without G");
            }
        }

        [Test]
        static void LoadersFallBackWithoutWeights()
        {
            bool embedded;
            using (var g = Networks.LoadGenerator(null))
            using (var psi = Networks.LoadAdjustor(""))
            {
                // Null unless this library embeds trained weights.
                if (g != null) Assert.True(g.MetadataJson.Contains("\"model\":\"g\""), "embedded G");
                if (psi != null) Assert.True(psi.MetadataJson.Contains("\"model\":\"psi\""), "embedded ψ");
                embedded = g != null;
            }
            if (embedded)
            {
                // The embedded G wins: the weight file is not even read.
                using (var g = Networks.LoadGenerator(Paths.Weights("psi.safetensors")))
                    Assert.True(g != null && g.MetadataJson.Contains("\"model\":\"g\""), "the embedded G, not the file");
            }
            else
            {
                var e = Assert.Throws<CinecamException>(() => Networks.LoadGenerator(Paths.Weights("psi.safetensors")), "a ψ file as G");
                Assert.Equal(Status.ParseError, e.Status, "status");
            }
            // Either way a ψ file is never a G.
            var bad = Assert.Throws<CinecamException>(() => Generator.FromFile(Paths.Weights("psi.safetensors")), "a ψ file as G");
            Assert.Equal(Status.ParseError, bad.Status, "status");
        }

        [Test]
        static void LiveGenerationIsGOnTheSplineOneStepLate()
        {
            var take = Load("walking_past");
            using (var exact = new ExactAdjustor())
            using (var g = Generator.FromFile(Paths.Weights("g.safetensors")))
            {
                AdjustReport r;
                var start = exact.Adjust(take.Intrinsics, take.Camera, take.Pose(0).ToArray(), out r);
                var expected = g.Generate(take.Intrinsics, take.Frames, 1.2f, start, 5, adjust: false);
                using (var live = new LiveGeneration(g, start, 1.2f, 5))
                {
                    Assert.True(live.Camera.SequenceEqual(start), "the start camera before the first frame");
                    Assert.Equal(1.0 / 30.0, live.Latency, "one G step late");
                    float worst = 0, worstBetween = 0;
                    var previous = new float[6];
                    for (int step = 0; step < 2 * take.FrameCount - 1; step++)  // a 60 fps game: G's frame n at step 2n
                    {
                        int frame = (step + 1) / 2;
                        Assert.True(live.Advance(step == 0 ? 0f : 1f / 60f, take.Pose(Math.Min(frame, take.FrameCount - 1))), "every frame moves the camera");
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
                    Assert.Equal(take.FrameCount, live.Frames, "G stepped once per 1/30 s");
                    Assert.True(worst <= 2e-3f, "live = Generate one step late within 2e-3, worst " + worst);
                    Assert.True(worstBetween < 0.05f, "small steps between G's frames, worst " + worstBetween);
                    Assert.True(!live.Advance(0f, take.Pose(0)), "a paused frame (dt = 0) holds the camera");
                    live.Reset();
                    Assert.True(live.Advance(0f, take.Pose(0)) && live.Frames == 1, "Reset starts a new shot");
                    for (int k = 0; k < 6; k++) Assert.True(Math.Abs(live.Camera[k] - expected[k]) <= 2e-3f, "frame 0 again");
                    Assert.Throws<ArgumentOutOfRangeException>(() => live.Advance(-1f, take.Pose(0)), "negative dt");
                }
            }
        }
    }
}
