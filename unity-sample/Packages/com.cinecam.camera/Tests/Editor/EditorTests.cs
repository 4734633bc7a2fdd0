// Edit-mode tests of the Unity-facing code: conversions, where the camera goes (CameraOutput), the
// Timeline clip's length and bake, and the shot on a GameObject. They need UnityEngine itself, so
// they run only in the Unity Test Runner (Window ▸ General ▸ Test Runner ▸ EditMode); without
// Unity, scripts/test-bindings.sh compiles them against tests/unity_stub.
using System.Linq;
using Cinecam.Shots;
using Cinecam.Unity;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.Timeline;

namespace Cinecam.Tests
{
    [TestFixture]
    public class EditorTests
    {
        GameObject go;

        [TearDown]
        public void DestroyObjects()
        {
            if (go != null) Object.DestroyImmediate(go);
            go = null;
        }

        [Test]
        public void PlacementsRoundTripThroughATransform()
        {
            go = new GameObject("cinecam test");
            var placement = new float[] { 1f, 2f, -3f, 40f, -20f, 10f };
            UnityConvert.Apply(placement, go.transform);
            float[] back = UnityConvert.ToPlacement(go.transform);
            for (int k = 0; k < 6; k++) Assert.AreEqual(placement[k], back[k], 1e-3, "component " + k);
        }

        [Test]
        public void ALensRoundTripsThroughAPhysicalCamera()
        {
            go = new GameObject("cinecam test");
            var camera = go.AddComponent<Camera>();
            var lens = Intrinsics.Default;
            lens.FocalLengthMm = 50f;
            lens.GateFit = GateFit.Fill;
            UnityConvert.Apply(lens, camera);
            Intrinsics back = UnityConvert.Intrinsics(camera);
            Assert.AreEqual(50f, back.FocalLengthMm, 1e-4, "focal length");
            Assert.AreEqual(GateFit.Fill, back.GateFit, "gate fit");
        }

        [Test]
        public void WithoutABrainTheCameraMovesItsOwnTransform()
        {
            go = new GameObject("cinecam test");
            var camera = go.AddComponent<Camera>();
            bool warned = false;
            Assert.AreSame(go.transform, CameraOutput.Resolve(camera, null, camera, ref warned), "its own Transform");
            Assert.IsFalse(warned, "no warning");
            Assert.IsFalse(CameraOutput.HasBrain(camera), "no brain");
        }

        [Test]
        public void AClipIsAsLongAsItsBakedTrajectory()
        {
            var clip = ScriptableObject.CreateInstance<CinecamClip>();
            try
            {
                Assert.IsFalse(clip.IsBaked, "not baked");
                Assert.AreEqual(CinecamClip.UnbakedDuration, clip.duration, "an unbaked clip has a placeholder length");
                clip.trajectory = CameraTrajectory.Static(new float[6], 91, 30f);
                Assert.AreEqual(3.0, clip.duration, 1e-6, "91 frames at 30 fps: 3 s");
                Assert.IsTrue((clip.clipCaps & ClipCaps.Blending) != 0, "clips blend");
                var behaviour = new CinecamBehaviour { clip = clip };
                var placement = new float[6];
                Assert.IsTrue(behaviour.Sample(1.5, placement), "a baked clip samples");
                behaviour.OnPlayableDestroy(default(UnityEngine.Playables.Playable));
            }
            finally
            {
                Object.DestroyImmediate(clip);
            }
        }

        [Test]
        public void AShotOnAGameObjectBakesIntoAClip()
        {
            go = new GameObject("cinecam actor");
            var shot = go.AddComponent<CinecamShot>();
            shot.importedTake = TestFiles.Example("standing_talk");
            shot.useImportedTake = true;
            var clip = ScriptableObject.CreateInstance<CinecamClip>();
            try
            {
                clip.settings = new ShotSettings { SynthesiseTrajectory = true, Model = CameraModel.Director, Style = DirectorStyle.PushIn, Emotion = 2f };
                ShotResult result = clip.Bake(shot);
                Assert.IsTrue(clip.IsBaked && result.Generated, "baked by the director");
                Assert.AreEqual(shot.importedTake.FrameCount, clip.trajectory.FrameCount, "one camera per frame");
                Assert.AreEqual((shot.importedTake.FrameCount - 1) / 30.0, clip.duration, 1e-4, "the clip's length");
                Assert.IsTrue(clip.hasLens && clip.lens.FocalLengthMm == shot.importedTake.Intrinsics.FocalLengthMm, "the take's lens");
                StringAssert.Contains("director", clip.bakeReport, "the report says what made it");
                Assert.IsFalse(clip.trajectory.Cameras.Take(6).SequenceEqual(clip.trajectory.Cameras.Skip(clip.trajectory.Cameras.Length - 6)), "the push-in moves");
            }
            finally
            {
                Object.DestroyImmediate(clip);
            }
        }
    }
}
