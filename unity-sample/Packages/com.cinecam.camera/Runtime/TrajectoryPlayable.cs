// A Timeline clip that plays a cinecam trajectory on a camera by clip time (put it on a Playable
// Track). Each evaluation samples the native Trajectory at the clip's local time, which gives the
// same camera for the same time whatever was played before: scrubbing, jumping and reverse playback
// are exact, with C1 positions and slerp-spline rotations between the 30 fps cameras.
using Cinecam.Shots;
using UnityEngine;
using UnityEngine.Playables;

namespace Cinecam.Unity
{
    public sealed class TrajectoryPlayableAsset : PlayableAsset
    {
        [Tooltip("The camera Transform the trajectory moves.")]
        public ExposedReference<Transform> target;
        [HideInInspector] public CameraTrajectory trajectory;

        public override Playable CreatePlayable(PlayableGraph graph, GameObject owner)
        {
            var playable = ScriptPlayable<TrajectoryPlayableBehaviour>.Create(graph);
            var behaviour = playable.GetBehaviour();
            behaviour.target = target.Resolve(graph.GetResolver());
            behaviour.trajectory = trajectory;
            return playable;
        }

        /// <summary>The clip's natural length: the trajectory's.</summary>
        public override double duration { get { return trajectory != null ? trajectory.Duration : 0.0; } }
    }

    public sealed class TrajectoryPlayableBehaviour : PlayableBehaviour
    {
        public Transform target;
        public CameraTrajectory trajectory;
        Trajectory native;
        readonly float[] placement = new float[CinecamLibrary.PlacementFloats];

        public override void ProcessFrame(Playable playable, FrameData info, object playerData)
        {
            if (target == null || trajectory == null) return;
            if (native == null) native = new Trajectory(trajectory.Cameras, trajectory.Fps);
            native.Sample(playable.GetTime(), placement);
            UnityConvert.Apply(placement, target);
        }

        public override void OnPlayableDestroy(Playable playable)
        {
            if (native != null) native.Dispose();
            native = null;
        }
    }
}
