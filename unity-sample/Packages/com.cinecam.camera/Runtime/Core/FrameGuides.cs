// Geometry for the gizmos: the frame's outline and its rule-of-thirds lines at a depth inside a
// camera's frustum, in world space, from cinecam's own field of view (so the lines are where the
// adjuster puts the actor, whatever the gate fit), and a bounded trail of recent camera positions.
// Engine-independent: the gizmos only draw the segments.
using System;

namespace Cinecam.Shots
{
    public static class FrameGuides
    {
        /// <summary>Floats per segment list: 4 segments × 2 ends × xyz.</summary>
        public const int SegmentFloats = 24;

        /// <summary>The two vertical and two horizontal thirds lines of the image at <paramref name="depth"/> metres in front
        /// of <paramref name="placement"/> (6 floats): 4 segments, each two world points, into 24 floats.</summary>
        public static float[] Thirds(Intrinsics lens, float[] placement, float depth)
        {
            double w, h;
            HalfExtents(lens, depth, out w, out h);
            var s = new float[SegmentFloats];
            int k = 0;
            foreach (double x in new[] { -w / 3, w / 3 }) { Point(placement, x, -h, depth, s, ref k); Point(placement, x, h, depth, s, ref k); }
            foreach (double y in new[] { -h / 3, h / 3 }) { Point(placement, -w, y, depth, s, ref k); Point(placement, w, y, depth, s, ref k); }
            return s;
        }

        /// <summary>The image's border at <paramref name="depth"/>: 4 segments as in <see cref="Thirds"/>.</summary>
        public static float[] Outline(Intrinsics lens, float[] placement, float depth)
        {
            double w, h;
            HalfExtents(lens, depth, out w, out h);
            double[][] c = { new[] { -w, -h }, new[] { w, -h }, new[] { w, h }, new[] { -w, h } };
            var s = new float[SegmentFloats];
            int k = 0;
            for (int i = 0; i < 4; i++)
            {
                Point(placement, c[i][0], c[i][1], depth, s, ref k);
                Point(placement, c[(i + 1) % 4][0], c[(i + 1) % 4][1], depth, s, ref k);
            }
            return s;
        }

        static void HalfExtents(Intrinsics lens, float depth, out double w, out double h)
        {
            if (!(depth > 0)) throw new ArgumentOutOfRangeException("depth", "must be > 0");
            float vfov, hfov;
            lens.GetFieldOfView(out vfov, out hfov);
            w = depth * Math.Tan(hfov * Math.PI / 360.0);
            h = depth * Math.Tan(vfov * Math.PI / 360.0);
        }

        // Camera space as Unity's: +x right, +y up, +z forward.
        static void Point(float[] placement, double x, double y, double z, float[] into, ref int k)
        {
            var v = new[] { x, y, z };
            Placements.Rotate(placement[3], placement[4], placement[5], v);
            for (int i = 0; i < 3; i++) into[k++] = (float)(placement[i] + v[i]);
        }
    }

    /// <summary>The last <see cref="Capacity"/> camera positions, oldest first (a live camera's gizmo trail).</summary>
    public sealed class PathTrail
    {
        readonly float[] points;
        int next, count;

        public PathTrail(int capacity)
        {
            if (capacity < 2) throw new ArgumentOutOfRangeException("capacity", "must be >= 2");
            points = new float[3 * capacity];
        }

        public int Capacity { get { return points.Length / 3; } }
        public int Count { get { return count; } }

        /// <summary>Adds the position of <paramref name="placement"/> (its first 3 floats), dropping the oldest when full.</summary>
        public void Add(float[] placement)
        {
            Array.Copy(placement, 0, points, 3 * next, 3);
            next = (next + 1) % Capacity;
            if (count < Capacity) count++;
        }

        public void Clear() { next = count = 0; }

        /// <summary>Position <paramref name="i"/> (0 = oldest) into xyz.</summary>
        public void Get(int i, float[] xyz)
        {
            if (i < 0 || i >= count) throw new ArgumentOutOfRangeException("i");
            int slot = (next - count + i + Capacity) % Capacity;
            Array.Copy(points, 3 * slot, xyz, 0, 3);
        }
    }
}
