// Plays a cinecam trajectory on the camera it is attached to.
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    [AddComponentMenu("Cinecam/Trajectory Player")]
    [RequireComponent(typeof(Camera))]
    public sealed class TrajectoryPlayer : MonoBehaviour
    {
        [HideInInspector] public CameraTrajectory trajectory;
        public bool playOnStart = true;
        public bool loop;
        public float time;
        readonly float[] placement = new float[6];
        bool playing;

        void Start() { playing = playOnStart; }

        void Update()
        {
            if (!playing || trajectory == null) return;
            time += Time.deltaTime;
            if (loop && trajectory.Duration > 0) time %= trajectory.Duration;
            Seek(time);
        }

        public void Play() { playing = true; }
        public void Stop() { playing = false; }

        /// <summary>Puts the camera where the trajectory is at <paramref name="seconds"/>.</summary>
        public void Seek(float seconds)
        {
            if (trajectory == null) return;
            time = seconds;
            trajectory.Sample(seconds, placement);
            UnityConvert.Apply(placement, transform);
        }
    }
}
