// The paper's shot workflow (Supplementary, "Platform and Application"): choose the initial
// camera (auto or the user's), optionally apply the aesthetic adjustment (flag 2), optionally
// synthesise the moving camera (flag 1). The adjustment is the network ψ when its weights are
// loaded, else the library's exact adjuster; flag 1 runs the generator G and is refused without it.
using System;

namespace Cinecam.Shots
{
    public enum InitialCamera { Auto, Manual }

    [Serializable]
    public sealed class ShotSettings
    {
        /// <summary>0.05 <= E <= 3: below 1 relaxed, above 1 tense (input of the generator G).</summary>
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
        /// <summary>Whether ψ (true) or the exact adjuster (false) made AdjustedCamera.</summary>
        public bool AdjustedByNetwork;
        /// <summary>Whether G synthesised the trajectory (flag 1); otherwise it holds AdjustedCamera.</summary>
        public bool Generated;
        public CameraTrajectory Trajectory;
    }

    public static class ShotPipeline
    {
        /// <summary>The shot with the exact adjuster only (flag 1 is refused: no G).</summary>
        public static ShotResult Run(Take take, ShotSettings settings, ExactAdjustor adjustor)
        {
            return Run(take, settings, adjustor, null, null);
        }

        /// <summary>The shot: flag 2 adjusts with <paramref name="psi"/> when given, else with <paramref name="exact"/>
        /// (the fallback when no ψ weights are loaded); flag 1 generates the moving camera with
        /// <paramref name="generator"/> from the (adjusted) initial camera and refuses without one.</summary>
        public static ShotResult Run(Take take, ShotSettings settings, ExactAdjustor exact, Adjustor psi, Generator generator)
        {
            if (take.FrameCount == 0) throw new ArgumentException("the take has no frames");
            if (settings.SynthesiseTrajectory && generator == null)
                throw new NotSupportedException("flag 1 (synthesise the moving camera) needs the generator G: this cinecam build embeds no trained G and no weight file was loaded (docs/MODELS.md)");
            if (settings.AestheticAdjustment && psi == null && exact == null) throw new ArgumentNullException("exact", "flag 2 needs ψ or the exact adjuster");

            var result = new ShotResult
            {
                InitialCamera = settings.InitialCamera == InitialCamera.Auto ? AutoCamera.Place(take) : (float[])settings.ManualCamera.Clone(),
            };
            result.AdjustedCamera = result.InitialCamera;
            if (settings.AestheticAdjustment)
            {
                // ψ(M0, C0) when its weights are loaded; the exact adjuster otherwise.
                AdjustReport report;
                float[] pose0 = take.Pose(0).ToArray();
                result.AdjustedCamera = psi != null
                    ? psi.Adjust(take.Intrinsics, result.InitialCamera, pose0, out report)
                    : exact.Adjust(take.Intrinsics, result.InitialCamera, pose0, out report);
                result.Report = report;
                result.AdjustedByNetwork = psi != null;
            }
            if (settings.SynthesiseTrajectory)
            {
                // G(M, E, C0*): the start camera is already adjusted above (or kept, flag 2 off), so adjust: false.
                // G runs at the model's 30 fps: sample takes at 30 fps for the frames to line up with its time step.
                float[] cameras = generator.Generate(take.Intrinsics, take.Frames, settings.Emotion, result.AdjustedCamera,
                    (ulong)(uint)settings.Seed, adjust: false);
                result.Trajectory = new CameraTrajectory(take.Fps, cameras);
                result.Generated = true;
            }
            else
                result.Trajectory = CameraTrajectory.Static(result.AdjustedCamera, take.FrameCount, take.Fps);
            return result;
        }
    }
}
