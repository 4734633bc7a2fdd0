// Samples an Animator's humanoid bones over a clip range into a cinecam take.
using System;
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    public static class AnimatorSampler
    {
        /// <summary>HumanBodyBones for each cinecam joint, in Skeleton order.</summary>
        public static readonly HumanBodyBones[] Bones =
        {
            HumanBodyBones.Hips, HumanBodyBones.Spine, HumanBodyBones.Chest, HumanBodyBones.Neck, HumanBodyBones.Head,
            HumanBodyBones.LeftShoulder, HumanBodyBones.LeftUpperArm, HumanBodyBones.LeftLowerArm, HumanBodyBones.LeftHand,
            HumanBodyBones.RightShoulder, HumanBodyBones.RightUpperArm, HumanBodyBones.RightLowerArm, HumanBodyBones.RightHand,
            HumanBodyBones.LeftUpperLeg, HumanBodyBones.LeftLowerLeg, HumanBodyBones.LeftFoot, HumanBodyBones.LeftToes,
            HumanBodyBones.RightUpperLeg, HumanBodyBones.RightLowerLeg, HumanBodyBones.RightFoot, HumanBodyBones.RightToes,
        };

        /// <summary>Poses of <paramref name="animator"/> playing <paramref name="clip"/> from start to end seconds
        /// at fps (clip.SampleAnimation poses the rig; run it in edit mode or on a paused animator).</summary>
        public static float[] Sample(Animator animator, AnimationClip clip, float start, float end, float fps)
        {
            if (!animator.isHuman) throw new ArgumentException(animator.name + " has no humanoid avatar");
            var bones = new Transform[Skeleton.JointCount];
            var present = new bool[Skeleton.JointCount];
            for (int j = 0; j < bones.Length; j++)
            {
                bones[j] = animator.GetBoneTransform(Bones[j]);
                present[j] = bones[j] != null;
            }
            int count = FrameRange.Count(start, end, fps);
            var frames = new float[count * Skeleton.PoseFloats];
            for (int t = 0; t < count; t++)
            {
                clip.SampleAnimation(animator.gameObject, FrameRange.Time(start, fps, t));
                for (int j = 0; j < bones.Length; j++)
                    if (present[j]) UnityConvert.ToPlacement(bones[j].position, bones[j].rotation, frames, t * Skeleton.PoseFloats + 6 * j);
                Skeleton.FillMissing(frames, t * Skeleton.PoseFloats, present);
            }
            return frames;
        }
    }
}
