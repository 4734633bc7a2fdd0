// Bakes a trajectory into an AnimationClip on the Transform of the object it is played on
// (one key per frame). AnimationClip.SetCurve works for any clip in the Editor and only for
// legacy clips in a player build, hence the flag.
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    public static class TrajectoryClipBaker
    {
        /// <summary>Keys are world placements: play the clip on an unparented camera (or a parent at the origin).</summary>
        public static AnimationClip Bake(CameraTrajectory trajectory, string clipName, bool legacy = false)
        {
            var clip = new AnimationClip { name = clipName, frameRate = trajectory.Fps, legacy = legacy };
            float[] times;
            float[][] values;
            trajectory.BakeKeys(out times, out values);
            for (int p = 0; p < values.Length; p++)
            {
                var keys = new Keyframe[times.Length];
                for (int t = 0; t < times.Length; t++) keys[t] = new Keyframe(times[t], values[p][t]);
                clip.SetCurve("", typeof(Transform), CameraTrajectory.CurveProperties[p], new AnimationCurve(keys));
            }
            clip.EnsureQuaternionContinuity();
            return clip;
        }
    }
}
