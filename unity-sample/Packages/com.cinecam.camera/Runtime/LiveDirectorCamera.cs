// The reference director filming an actor live, at whatever frame rate the game runs: each frame
// reads the actor's humanoid bones, pushes them with the frame's delta time through a native
// DirectorStream (which steps the director at 30 Hz and interpolates for this frame's time), and
// puts the camera there (or on its Cinemachine camera: see CameraOutput). See docs/LIVE.md for the
// latency (one director step), pauses and gaps. The emotion is clamped to 0.05..3 (one warning);
// changing the emotion, style, seed or shot length while playing restarts the director from the
// current camera (Runtime/Core/LiveDirection.cs).
using System;
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    [AddComponentMenu("Cinecam/Live Director Camera")]
    [RequireComponent(typeof(Camera))]
    public sealed class LiveDirectorCamera : CinecamCameraBehaviour
    {
        [Tooltip("The actor's humanoid Animator.")]
        public Animator actor;
        [Tooltip("Emotion E: below 1 relaxed, above 1 tense. A change while playing restarts the director from the current camera.")]
        [Range(EmotionRange.AcceptedMin, EmotionRange.AcceptedMax)]
        public float emotion = 1f;
        [Tooltip("The director's style. A change while playing restarts the director from the current camera.")]
        public DirectorStyle style = DirectorStyle.Steady;
        public int seed;
        [Tooltip("Expected shot length for the push-in, orbit and crane moves, seconds; 0 for 5 s.")]
        [Min(0f)]
        public float shotDuration;
        [Tooltip("Frame the start camera, and the camera after a Cut, to this shot size (long … close-up), then onto a " +
                 "rule-of-thirds line (the exact adjuster); Keep: start from the camera as placed. The director then holds the size.")]
        public ShotSize shotSize = ShotSize.Keep;
        [Tooltip("Film in unscaled time (keeps moving while Time.timeScale is 0 or slowed). Off: game time, so a paused game holds the camera.")]
        public bool useUnscaledTime;

        LiveDirection direction;
        ActorPose pose;
        EmotionGuard guard;
        bool failed;

        /// <summary>The director's camera lags the game's time by this much (one 30 Hz step).</summary>
        public double Latency { get { return direction != null ? direction.Latency : 1.0 / 30.0; } }

        void OnEnable()
        {
            failed = false;
            guard = new EmotionGuard(message => Debug.LogWarning(message, this));
        }

        void OnDisable()
        {
            if (direction != null) direction.Dispose();
            direction = null;
        }

        // After the Animator has posed the actor for this frame.
        void LateUpdate()
        {
            if (actor == null || failed) return;
            try
            {
                float e = guard.Apply(emotion, EmotionRange.Accepted, name);
                if (direction == null) Begin(e);
                direction.Emotion = e;
                direction.Style = style;
                direction.Seed = (ulong)(uint)seed;
                direction.ShotDuration = Mathf.Max(0f, shotDuration);
                pose.Read();
                direction.Push(new ArraySegment<float>(pose.Pose), useUnscaledTime ? Time.unscaledDeltaTime : Time.deltaTime);
                Drive(KeepInFrameIfOn(direction.Camera, pose.Pose));
            }
            catch (Exception e) when (e is CinecamException || e is ArgumentException)
            {
                // Once, not every frame: a bad setup stays bad until someone changes it.
                Debug.LogError("cinecam: " + name + ": Live Director Camera stopped: " + e.Message, this);
                failed = true;
                enabled = false;
            }
        }

        /// <summary>A cut: the next frame starts a new shot from where the camera is now (framed to
        /// <see cref="shotSize"/> for the actor's current pose).</summary>
        public void Cut()
        {
            if (direction == null) return;
            pose.Read();
            direction.Cut(StartCamera());
        }

        /// <summary>Starts the director from the camera's current placement and lens.</summary>
        void Begin(float e)
        {
            pose = new ActorPose(actor);
            pose.Read();
            var lens = UnityConvert.Intrinsics(GetComponent<Camera>());
            direction = new LiveDirection(lens, StartCamera(), e, style, (ulong)(uint)seed, Mathf.Max(0f, shotDuration));
            ClearTrail();
        }

        /// <summary>The camera now, framed to <see cref="shotSize"/> and put on a third (the exact adjuster's
        /// <c>AdjustShot</c>, what <c>cinecam shoot</c> does at a cut), or as it is for Keep.</summary>
        float[] StartCamera()
        {
            float[] now = CurrentPlacement();
            if (shotSize == ShotSize.Keep) return now;
            float focal;
            AdjustReport report;
            using (var exact = new ExactAdjustor())
                return exact.AdjustShot(UnityConvert.Intrinsics(GetComponent<Camera>()), now, pose.Pose, shotSize, out focal, out report);
        }

        protected override float GuideDepth()
        {
            return actor != null ? CinecamGizmos.DepthOf(actor.transform.position, transform) : base.GuideDepth();
        }
    }
}
