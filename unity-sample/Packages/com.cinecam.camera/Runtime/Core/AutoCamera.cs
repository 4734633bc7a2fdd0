// AUTOCAM's "auto" initial camera: a level camera in front of the actor (facing taken from the
// hips as in docs/CONVENTIONS.md) far enough back that every joint of every frame is in view.
// The aesthetic adjustment then moves it onto a thirds line.
using System;

namespace Cinecam.Shots
{
    public static class AutoCamera
    {
        /// <summary>The auto camera for <paramref name="take"/>; <paramref name="margin"/> ≥ 1 leaves room around the actor.</summary>
        public static float[] Place(Take take, float margin = 1.2f)
        {
            var f = take.Frames;
            // Facing from frame 0's hip line: (RightUpperLeg − LeftUpperLeg) × up.
            int l = 6 * 13, r = 6 * 17;
            double hx = f[r] - f[l], hz = f[r + 2] - f[l + 2];
            double fx = -hz, fz = hx, len = Math.Sqrt(fx * fx + fz * fz);
            if (len < 1e-6) { fx = 0; fz = 1; } else { fx /= len; fz /= len; }

            // Bounding sphere of every joint in every frame (centre of the box, farthest joint).
            double[] lo = { double.MaxValue, double.MaxValue, double.MaxValue }, hi = { double.MinValue, double.MinValue, double.MinValue };
            for (int i = 0; i < f.Length; i += 6)
                for (int k = 0; k < 3; k++) { lo[k] = Math.Min(lo[k], f[i + k]); hi[k] = Math.Max(hi[k], f[i + k]); }
            double cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2, cz = (lo[2] + hi[2]) / 2, radius = 0;
            for (int i = 0; i < f.Length; i += 6)
            {
                double dx = f[i] - cx, dy = f[i + 1] - cy, dz = f[i + 2] - cz;
                radius = Math.Max(radius, Math.Sqrt(dx * dx + dy * dy + dz * dz));
            }

            float vfov, hfov;
            take.Intrinsics.GetFieldOfView(out vfov, out hfov);
            double halfFov = Math.Min(vfov, hfov) * Math.PI / 360.0;
            double distance = Math.Max(radius * margin / Math.Sin(halfFov), radius + take.Intrinsics.NearClipM + 0.25);
            double px = cx + fx * distance, pz = cz + fz * distance;
            float yaw = (float)(Math.Atan2(-fx, -fz) * 180.0 / Math.PI);
            return new[] { (float)px, (float)cy, (float)pz, yaw, 0f, 0f };
        }
    }
}
