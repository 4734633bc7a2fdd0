// The 21-joint skeleton in cinecam's order (docs/CONVENTIONS.md) and how a pose is packed.
// Engine-independent: unit-tested under plain Mono (Tests~/CoreTests.cs).
using System;

namespace Cinecam.Shots
{
    public static class Skeleton
    {
        public const int JointCount = 21;
        public const int PoseFloats = JointCount * 6;

        public static readonly string[] JointNames =
        {
            "Hips", "Spine", "Chest", "Neck", "Head",
            "LeftShoulder", "LeftUpperArm", "LeftLowerArm", "LeftHand",
            "RightShoulder", "RightUpperArm", "RightLowerArm", "RightHand",
            "LeftUpperLeg", "LeftLowerLeg", "LeftFoot", "LeftToes",
            "RightUpperLeg", "RightLowerLeg", "RightFoot", "RightToes",
        };

        // A humanoid avatar may lack Chest, Neck, the shoulders and the toes (Unity's optional bones).
        // A missing joint is placed at lerp(A, B, w) of two bones Unity always maps, with A's rotation;
        // the weights put it where cinecam's rest skeleton has it (src/skeleton.rs).
        struct Stand { public int Joint, A, B; public float W; }

        static readonly Stand[] StandIns =
        {
            new Stand { Joint = 2, A = 1, B = 4, W = 0.4f },    // Chest: Spine→Head
            new Stand { Joint = 3, A = 1, B = 4, W = 0.7f },    // Neck: Spine→Head
            new Stand { Joint = 5, A = 6, B = 10, W = 0.4f },   // LeftShoulder: LeftUpperArm→RightUpperArm
            new Stand { Joint = 9, A = 10, B = 6, W = 0.4f },   // RightShoulder
            new Stand { Joint = 16, A = 15, B = 15, W = 0f },   // LeftToes: the foot
            new Stand { Joint = 20, A = 19, B = 19, W = 0f },   // RightToes
        };

        /// <summary>Fills the joints whose <paramref name="present"/> flag is false; throws if a bone Unity
        /// requires is missing.</summary>
        public static void FillMissing(float[] pose, int offset, bool[] present)
        {
            for (int j = 0; j < JointCount; j++)
                if (!present[j] && Array.FindIndex(StandIns, s => s.Joint == j) < 0)
                    throw new ArgumentException("the humanoid has no " + JointNames[j] + " bone, which cinecam needs");
            foreach (var s in StandIns)
            {
                if (present[s.Joint]) continue;
                int d = offset + 6 * s.Joint, a = offset + 6 * s.A, b = offset + 6 * s.B;
                for (int k = 0; k < 3; k++) pose[d + k] = pose[a + k] + s.W * (pose[b + k] - pose[a + k]);
                for (int k = 3; k < 6; k++) pose[d + k] = pose[a + k];
            }
        }

        /// <summary>An angle in degrees mapped to (−180, 180], the range cinecam returns.</summary>
        public static float WrapDegrees(float degrees)
        {
            float a = degrees % 360f;
            if (a > 180f) a -= 360f;
            if (a <= -180f) a += 360f;
            return a;
        }
    }

    /// <summary>The frames sampled from a clip range at a frame rate.</summary>
    public static class FrameRange
    {
        /// <summary>Frames in [start, end] at <paramref name="fps"/>, both ends included.</summary>
        public static int Count(float start, float end, float fps)
        {
            if (!(fps > 0) || !(end >= start)) throw new ArgumentException("need fps > 0 and end >= start");
            return (int)Math.Floor((end - start) * fps + 1e-4) + 1;
        }

        public static float Time(float start, float fps, int frame) { return start + frame / fps; }
    }
}
