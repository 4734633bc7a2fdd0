// A Timeline clip holding a baked cinecam shot: the clip's inspector bakes it (ψ + G, or the
// director in a style, from the actor's Cinecam Shot) and stores the trajectory and lens in the
// clip asset; playing samples the native Trajectory at the clip's local time, so scrubbing,
// jumping and reverse playback give the same camera for the same time (C1 positions,
// slerp-spline rotations between the 30 fps cameras). The clip's length is the trajectory's.
using System;
using Cinecam.Shots;
using UnityEngine;
using UnityEngine.Playables;
using UnityEngine.Timeline;

namespace Cinecam.Unity
{
    [Serializable]
    public sealed class CinecamClip : PlayableAsset, ITimelineClipAsset
    {
        [Tooltip("The actor's Cinecam Shot: its motion (Animator clip range or imported take), lens, manual camera and weight files.")]
        public ExposedReference<CinecamShot> actor;
        [Tooltip("This clip's shot: emotion, seed, flags, G or the director.")]
        public ShotSettings settings = new ShotSettings { SynthesiseTrajectory = true };

        [HideInInspector] public CameraTrajectory trajectory;
        [HideInInspector] public Intrinsics lens;
        [HideInInspector] public bool hasLens;
        [HideInInspector] public string bakeReport = "";

        /// <summary>Whether the clip holds a trajectory to play.</summary>
        public bool IsBaked { get { return CameraTrajectory.HasFrames(trajectory); } }

        /// <summary>Bakes the shot from <paramref name="shot"/> with this clip's settings and stores the result here.</summary>
        public ShotResult Bake(CinecamShot shot)
        {
            if (shot == null) throw new InvalidOperationException("the clip's Actor is not set (a GameObject with a Cinecam Shot)");
            ShotResult result = shot.Run(settings);
            trajectory = result.Trajectory;
            lens = result.Lens;
            hasLens = true;
            bakeReport = CinecamShot.Describe(shot.name, result) + string.Format(", {0} frames, {1:F2} s", trajectory.FrameCount, trajectory.Duration);
            return result;
        }

        public ClipCaps clipCaps { get { return ClipCaps.Blending | ClipCaps.ClipIn | ClipCaps.SpeedMultiplier | ClipCaps.Extrapolation; } }

        /// <summary>Length of a clip not baked yet: Timeline's usual default, a placeholder until the bake.</summary>
        public const double UnbakedDuration = 5.0;

        /// <summary>The clip's natural length: the baked trajectory's (<see cref="UnbakedDuration"/> before it is baked).</summary>
        public override double duration { get { return IsBaked && trajectory.FrameCount > 1 ? trajectory.Duration : UnbakedDuration; } }

        public override Playable CreatePlayable(PlayableGraph graph, GameObject owner)
        {
            var playable = ScriptPlayable<CinecamBehaviour>.Create(graph);
            var behaviour = playable.GetBehaviour();
            behaviour.clip = this;
            return playable;
        }
    }

    /// <summary>One cinecam clip in a playing graph: samples its trajectory at the clip's local time.</summary>
    public sealed class CinecamBehaviour : PlayableBehaviour
    {
        public CinecamClip clip;
        Trajectory native;
        CameraTrajectory source;

        /// <summary>The clip's camera at <paramref name="time"/> seconds (clip-local) into 6 floats; false when not baked.</summary>
        public bool Sample(double time, float[] placement)
        {
            if (clip == null || !clip.IsBaked) return false;
            if (native == null || !ReferenceEquals(source, clip.trajectory))
            {
                // (Re)made when the clip is baked again while the graph lives, e.g. during edit-mode preview.
                if (native != null) native.Dispose();
                source = clip.trajectory;
                native = new Trajectory(source.Cameras, source.Fps);
            }
            native.Sample(time, placement);
            return true;
        }

        public override void OnPlayableDestroy(Playable playable)
        {
            if (native != null) native.Dispose();
            native = null;
            source = null;
        }
    }
}
