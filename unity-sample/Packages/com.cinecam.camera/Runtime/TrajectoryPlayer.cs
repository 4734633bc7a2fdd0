// Plays a cinecam trajectory on the camera it is attached to (or on its Cinemachine camera: see
// CameraOutput), by game time. The inspector of the Cinecam Shot that made it scrubs it in edit mode.
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    [AddComponentMenu("Cinecam/Trajectory Player")]
    [RequireComponent(typeof(Camera))]
    public sealed class TrajectoryPlayer : CinecamCameraBehaviour
    {
        [HideInInspector] public CameraTrajectory trajectory;
        public bool playOnStart = true;
        public bool loop;
        public float time;
        [Tooltip("The actor the thirds gizmo is drawn at (optional).")]
        public Transform actor;
        readonly float[] placement = new float[6];
        bool playing;

        void Start() { playing = playOnStart; }

        void Update()
        {
            if (!playing || !CameraTrajectory.HasFrames(trajectory)) return;
            time += Time.deltaTime;
            if (loop && trajectory.Duration > 0) time %= trajectory.Duration;
            Seek(time);
        }

        public void Play() { playing = true; }
        public void Stop() { playing = false; }
        public bool IsPlaying { get { return playing; } }

        /// <summary>Puts the camera where the trajectory is at <paramref name="seconds"/>.</summary>
        public void Seek(float seconds)
        {
            if (!CameraTrajectory.HasFrames(trajectory)) return;
            time = seconds;
            trajectory.Sample(seconds, placement);
            Drive(placement);
        }

        protected override CameraTrajectory PlannedPath() { return trajectory; }

        protected override float GuideDepth()
        {
            return actor != null ? CinecamGizmos.DepthOf(actor.position, transform) : base.GuideDepth();
        }
    }
}
