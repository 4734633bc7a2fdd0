// The paper's shot workflow (Supplementary, "Platform and Application"): choose the initial
// camera (auto or the user's), optionally apply the aesthetic adjustment (flag 2), optionally
// synthesise the moving camera (flag 1). Today the adjustment is the library's exact adjuster
// and flag 1 is refused; the SEAM comments mark where the neural calls go when the ABI has them.
using System;

namespace Cinecam.Shots
{
    public enum InitialCamera { Auto, Manual }

    [Serializable]
    public sealed class ShotSettings
    {
        /// <summary>E > 0: below 1 relaxed, above 1 tense (input of the generator G).</summary>
        public float Emotion = 1f;
        /// <summary>Seed of G's sampling, so a take can be regenerated exactly.</summary>
        public int Seed;
        /// <summary>Flag 1: synthesise the moving camera with G.</summary>
        public bool SynthesiseTrajectory;
        /// <summary>Flag 2: move the initial camera onto a rule-of-thirds line.</summary>
        public bool AestheticAdjustment = true;
        public InitialCamera InitialCamera = InitialCamera.Auto;
        /// <summary>The user's camera [x, y, z, yaw, pitch, roll], used when InitialCamera is Manual.</summary>
        public float[] ManualCamera = new float[6];
    }

    public sealed class ShotResult
    {
        public float[] InitialCamera;
        public float[] AdjustedCamera;
        /// <summary>Set when the aesthetic adjustment ran.</summary>
        public AdjustReport? Report;
        public CameraTrajectory Trajectory;
    }

    public static class ShotPipeline
    {
        public static ShotResult Run(Take take, ShotSettings settings, ExactAdjustor adjustor)
        {
            if (take.FrameCount == 0) throw new ArgumentException("the take has no frames");
            if (settings.SynthesiseTrajectory)
                // SEAM(G): call the generator here (motion T×21×6, C0*, emotion, seed → T×6 cameras)
                // once the C ABI exposes it; until then the flag is refused rather than imitated.
                throw new NotSupportedException("flag 1 (synthesise the moving camera) needs the generator G, which this cinecam build does not expose yet");

            var result = new ShotResult
            {
                InitialCamera = settings.InitialCamera == InitialCamera.Auto ? AutoCamera.Place(take) : (float[])settings.ManualCamera.Clone(),
            };
            result.AdjustedCamera = result.InitialCamera;
            if (settings.AestheticAdjustment)
            {
                // SEAM(ψ): the neural adjustor ψ takes the exact adjuster's place here when the ABI has it.
                AdjustReport report;
                result.AdjustedCamera = adjustor.Adjust(take.Intrinsics, result.InitialCamera, take.Pose(0).ToArray(), out report);
                result.Report = report;
            }
            result.Trajectory = CameraTrajectory.Static(result.AdjustedCamera, take.FrameCount, take.Fps);
            return result;
        }
    }
}
