// A camera trajectory (T × 6 placements at a frame rate): sampling for playback and the key
// arrays an AnimationClip is baked from.
using System;

namespace Cinecam.Shots
{
    [Serializable]
    public sealed class CameraTrajectory
    {
        public float Fps;
        /// <summary>FrameCount × 6 floats [x, y, z, yaw, pitch, roll].</summary>
        public float[] Cameras;

        public CameraTrajectory(float fps, float[] cameras)
        {
            if (!(fps > 0) || cameras == null || cameras.Length == 0 || cameras.Length % 6 != 0)
                throw new ArgumentException("a trajectory needs fps > 0 and T × 6 floats");
            Fps = fps;
            Cameras = cameras;
        }

        public int FrameCount { get { return Cameras.Length / 6; } }

        /// <summary>Whether <paramref name="trajectory"/> holds cameras to play. Unity deserialises a field of this
        /// type that was never set as an empty instance (Fps 0, no cameras), not as null: test with this.</summary>
        public static bool HasFrames(CameraTrajectory trajectory)
        {
            return trajectory != null && trajectory.Cameras != null && trajectory.Cameras.Length >= 6 && trajectory.Fps > 0;
        }
        public float Duration { get { return (FrameCount - 1) / Fps; } }

        /// <summary>One camera held for every frame (what adjustment alone produces).</summary>
        public static CameraTrajectory Static(float[] camera, int frames, float fps)
        {
            var cameras = new float[frames * 6];
            for (int t = 0; t < frames; t++) Array.Copy(camera, 0, cameras, t * 6, 6);
            return new CameraTrajectory(fps, cameras);
        }

        /// <summary>The placement at <paramref name="time"/> seconds: positions lerped, angles along the
        /// shorter arc; held at the first and last frames outside the trajectory.</summary>
        public void Sample(float time, float[] placement)
        {
            float f = Math.Max(0f, Math.Min(time * Fps, FrameCount - 1));
            int i = Math.Min((int)f, FrameCount - 1);
            int j = Math.Min(i + 1, FrameCount - 1);
            float u = f - i;
            for (int k = 0; k < 3; k++) placement[k] = Cameras[6 * i + k] + u * (Cameras[6 * j + k] - Cameras[6 * i + k]);
            for (int k = 3; k < 6; k++) placement[k] = Placements.LerpAngle(Cameras[6 * i + k], Cameras[6 * j + k], u);
        }

        /// <summary>Transform curve property names, in the order of <see cref="BakeKeys"/>' values.</summary>
        public static readonly string[] CurveProperties =
        {
            "localPosition.x", "localPosition.y", "localPosition.z",
            "localRotation.x", "localRotation.y", "localRotation.z", "localRotation.w",
        };

        /// <summary>One key per frame: times[t] and values[p][t] for each of CurveProperties. Quaternion
        /// signs are kept continuous so the clip does not spin through the long way round.</summary>
        public void BakeKeys(out float[] times, out float[][] values)
        {
            int n = FrameCount;
            times = new float[n];
            values = new float[CurveProperties.Length][];
            for (int p = 0; p < values.Length; p++) values[p] = new float[n];
            var q = new float[4];
            for (int t = 0; t < n; t++)
            {
                times[t] = t / Fps;
                for (int k = 0; k < 3; k++) values[k][t] = Cameras[6 * t + k];
                Placements.ToQuaternion(Cameras[6 * t + 3], Cameras[6 * t + 4], Cameras[6 * t + 5], q);
                float dot = 0;
                if (t > 0) for (int k = 0; k < 4; k++) dot += q[k] * values[3 + k][t - 1];
                float sign = dot < 0 ? -1f : 1f;
                for (int k = 0; k < 4; k++) values[3 + k][t] = sign * q[k];
            }
        }
    }
}
