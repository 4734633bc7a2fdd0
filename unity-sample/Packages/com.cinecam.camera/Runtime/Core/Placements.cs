// Placement math in cinecam's (and Unity's) convention: R = Ry(yaw)·Rx(pitch)·Rz(roll), degrees.
using System;

namespace Cinecam.Shots
{
    public static class Placements
    {
        const double Deg = Math.PI / 180.0;

        /// <summary>The rotation of [yaw, pitch, roll] as a quaternion (x, y, z, w), the same as
        /// Unity's Quaternion.Euler(pitch, yaw, roll).</summary>
        public static void ToQuaternion(float yaw, float pitch, float roll, float[] q)
        {
            double cy = Math.Cos(yaw * Deg / 2), sy = Math.Sin(yaw * Deg / 2);
            double cp = Math.Cos(pitch * Deg / 2), sp = Math.Sin(pitch * Deg / 2);
            double cr = Math.Cos(roll * Deg / 2), sr = Math.Sin(roll * Deg / 2);
            // qy ⊗ qx ⊗ qz
            q[0] = (float)(cy * sp * cr + sy * cp * sr);
            q[1] = (float)(sy * cp * cr - cy * sp * sr);
            q[2] = (float)(cy * cp * sr - sy * sp * cr);
            q[3] = (float)(cy * cp * cr + sy * sp * sr);
        }

        /// <summary>Interpolates angles along the shorter arc.</summary>
        public static float LerpAngle(float a, float b, float t)
        {
            return a + Skeleton.WrapDegrees(b - a) * t;
        }

        /// <summary>Rotates v by [yaw, pitch, roll] (for tests and the auto camera).</summary>
        public static void Rotate(float yaw, float pitch, float roll, double[] v)
        {
            double x = v[0], y = v[1], z = v[2];
            double c = Math.Cos(roll * Deg), s = Math.Sin(roll * Deg);
            double x1 = c * x - s * y, y1 = s * x + c * y, z1 = z;          // Rz
            c = Math.Cos(pitch * Deg); s = Math.Sin(pitch * Deg);
            double y2 = c * y1 - s * z1, z2 = s * y1 + c * z1, x2 = x1;    // Rx
            c = Math.Cos(yaw * Deg); s = Math.Sin(yaw * Deg);
            v[0] = c * x2 + s * z2; v[1] = y2; v[2] = -s * x2 + c * z2;     // Ry
        }
    }
}
