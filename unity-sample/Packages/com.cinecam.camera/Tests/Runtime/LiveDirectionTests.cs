// The live director (Runtime/Core/LiveDirection.cs): a DirectorStream whose emotion, style, seed
// and shot length can change while it runs, restarting from the current camera.
using System;
using System.Linq;
using Cinecam.Shots;
using NUnit.Framework;

namespace Cinecam.Tests
{
    [TestFixture]
    public class LiveDirectionTests
    {
        static float[] Start(Take take)
        {
            using (var exact = new ExactAdjustor())
            {
                AdjustReport r;
                return exact.Adjust(take.Intrinsics, take.Camera, take.Pose(0).ToArray(), out r);
            }
        }

        [Test]
        public void WithoutChangesItIsTheDirectorStream()
        {
            var take = TestFiles.Example("standing_talk");
            var start = Start(take);
            using (var live = new LiveDirection(take.Intrinsics, start, 1.3f, DirectorStyle.Handheld, 9, 0f))
            using (var stream = new DirectorStream(take.Intrinsics, start, 1.3f, DirectorStyle.Handheld, 9, 0f))
            {
                CollectionAssert.AreEqual(start, live.Camera, "the start camera before the first frame");
                Assert.AreEqual(stream.Latency, live.Latency, "latency");
                var camera = new float[6];
                for (int t = 0; t < take.FrameCount; t++)
                {
                    float dt = t == 0 ? 0f : 1f / 45f;  // a 45 fps game
                    live.Push(take.Pose(t), dt);
                    stream.Push(take.Pose(t).ToArray(), dt, camera);
                    CollectionAssert.AreEqual(camera, live.Camera, "frame " + t);
                }
                Assert.AreEqual(0, live.Restarts, "no restarts");
            }
        }

        [Test]
        public void AStyleOrEmotionChangeRestartsFromTheCurrentCamera()
        {
            var take = TestFiles.Example("standing_talk");
            var start = Start(take);
            using (var live = new LiveDirection(take.Intrinsics, start, 1f, DirectorStyle.Steady, 3, 0f))
            {
                const int half = 60;
                for (int t = 0; t < half; t++) live.Push(take.Pose(t), t == 0 ? 0f : 1f / 30f);
                var before = (float[])live.Camera.Clone();
                live.Style = DirectorStyle.OrbitDrift;
                live.Emotion = 2.2f;
                live.Style = DirectorStyle.OrbitDrift;  // setting the same value again is no change
                live.Push(take.Pose(half), 1f / 30f);
                Assert.AreEqual(1, live.Restarts, "one restart for both changes");
                for (int k = 0; k < 3; k++) Assert.AreEqual(before[k], live.Camera[k], 0.05, "no jump");
                using (var fresh = new DirectorStream(take.Intrinsics, before, 2.2f, DirectorStyle.OrbitDrift, 3, 0f))
                {
                    var camera = new float[6];
                    fresh.Push(take.Pose(half).ToArray(), 1f / 30f, camera);
                    CollectionAssert.AreEqual(camera, live.Camera, "the new stream starts from the camera the old one returned last");
                    for (int t = half + 1; t < take.FrameCount; t++)
                    {
                        live.Push(take.Pose(t), 1f / 30f);
                        fresh.Push(take.Pose(t).ToArray(), 1f / 30f, camera);
                        CollectionAssert.AreEqual(camera, live.Camera, "frame " + t);
                    }
                }
                live.Emotion = 7f;
                Assert.Throws<CinecamException>(() => live.Push(take.Pose(0), 1f / 30f), "the director refuses E = 7");
                Assert.AreEqual(2.2f, live.Emotion, "the refused value is dropped");
                Assert.AreEqual(DirectorStyle.OrbitDrift, live.Style, "the style stays");
                live.Push(take.Pose(0), 1f / 30f);
                Assert.AreEqual(1, live.Restarts, "and the old stream goes on");
            }
        }

        [Test]
        public void ACutStartsANewShotFromTheGivenCamera()
        {
            var take = TestFiles.Example("standing_talk");
            var start = Start(take);
            using (var live = new LiveDirection(take.Intrinsics, start, 1f, DirectorStyle.PushIn, 1, 3f))
            {
                for (int t = 0; t < 30; t++) live.Push(take.Pose(t), t == 0 ? 0f : 1f / 30f);
                var elsewhere = (float[])start.Clone();
                elsewhere[0] += 0.5f;
                live.Cut(elsewhere);
                CollectionAssert.AreEqual(elsewhere, live.Camera, "the cut's camera");
                live.Push(take.Pose(30), 1f / 30f);
                for (int k = 0; k < 3; k++) Assert.AreEqual(elsewhere[k], live.Camera[k], 0.05, "the new shot starts there");
                live.Cut();
                CollectionAssert.AreEqual(start, live.Camera, "Cut() goes back to the first start camera");
            }
        }
    }
}
