// The reference director filming an actor live, at whatever frame rate the game runs: each frame
// reads the actor's humanoid bones, pushes them with the frame's delta time through a native
// DirectorStream (which steps the director at 30 Hz and interpolates for this frame's time), and
// puts the camera there. See docs/LIVE.md for the latency (one director step), pauses and gaps.
using System;
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    [AddComponentMenu("Cinecam/Live Director Camera")]
    [RequireComponent(typeof(Camera))]
    public sealed class LiveDirectorCamera : MonoBehaviour
    {
        [Tooltip("The actor's humanoid Animator.")]
        public Animator actor;
        [Tooltip("Emotion E: below 1 relaxed, above 1 tense (0.05 <= E <= 3).")]
        public float emotion = 1f;
        public DirectorStyle style = DirectorStyle.Steady;
        public int seed;
        [Tooltip("Expected shot length for the push-in, orbit and crane moves, seconds; 0 for 5 s.")]
        public float shotDuration;
        [Tooltip("Film in unscaled time (keeps moving while Time.timeScale is 0 or slowed). Off: game time, so a paused game holds the camera.")]
        public bool useUnscaledTime;

        DirectorStream stream;
        Transform[] bones;
        bool[] present;
        readonly float[] pose = new float[Skeleton.PoseFloats];
        readonly float[] placement = new float[CinecamLibrary.PlacementFloats];

        /// <summary>The director's camera lags the game's time by this much (one 30 Hz step).</summary>
        public double Latency { get { return stream != null ? stream.Latency : 1.0 / 30.0; } }

        void OnDisable()
        {
            if (stream != null) stream.Dispose();
            stream = null;
        }

        // After the Animator has posed the actor for this frame.
        void LateUpdate()
        {
            if (actor == null) return;
            if (stream == null) Begin();
            ReadPose();
            float dt = useUnscaledTime ? Time.unscaledDeltaTime : Time.deltaTime;
            stream.Push(pose, dt, placement);
            UnityConvert.Apply(placement, transform);
        }

        /// <summary>A cut: the next frame starts a new shot from where the camera is now.</summary>
        public void Cut()
        {
            if (stream != null) stream.Reset(UnityConvert.ToPlacement(transform));
        }

        /// <summary>Starts the director from the camera's current placement and lens.</summary>
        void Begin()
        {
            if (!actor.isHuman) throw new ArgumentException(actor.name + " has no humanoid avatar");
            bones = new Transform[Skeleton.JointCount];
            present = new bool[Skeleton.JointCount];
            for (int j = 0; j < bones.Length; j++)
            {
                bones[j] = actor.GetBoneTransform(AnimatorSampler.Bones[j]);
                present[j] = bones[j] != null;
            }
            var lens = UnityConvert.Intrinsics(GetComponent<Camera>());
            stream = new DirectorStream(lens, UnityConvert.ToPlacement(transform), emotion, style, (ulong)(uint)seed, shotDuration);
        }

        void ReadPose()
        {
            for (int j = 0; j < bones.Length; j++)
                if (present[j]) UnityConvert.ToPlacement(bones[j].position, bones[j].rotation, pose, 6 * j);
            Skeleton.FillMissing(pose, 0, present);
        }
    }
}
