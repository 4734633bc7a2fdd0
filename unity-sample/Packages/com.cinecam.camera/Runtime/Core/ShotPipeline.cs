// The paper's shot workflow (Supplementary, "Platform and Application"): choose the initial
// camera (auto or the user's), optionally apply the aesthetic adjustment (flag 2), optionally
// synthesise the moving camera (flag 1). The adjustment is the network ψ when its weights are
// loaded, else the library's exact adjuster; flag 1 runs the generator G (refused without one) or,
// when the settings choose it, the rule-based director in one of its styles.
using System;

namespace Cinecam.Shots
{
    public enum InitialCamera { Auto, Manual }

    /// <summary>What synthesises the moving camera for flag 1.</summary>
    public enum CameraModel
    {
        /// <summary>The paper's generator network G(M, E, C0*).</summary>
        Generator,
        /// <summary>The rule-based reference director in a <see cref="ShotSettings.Style"/>.</summary>
        Director,
    }

    [Serializable]
    public sealed class ShotSettings
    {
        /// <summary>0.05 <= E <= 3 (<see cref="EmotionRange"/>; G may declare a narrower range): below 1 relaxed, above 1 tense.</summary>
        public float Emotion = 1f;
        /// <summary>Seed of G's sampling (or the director's noise), so a take can be regenerated exactly.</summary>
        public int Seed;
        /// <summary>Flag 1: synthesise the moving camera (with <see cref="Model"/>); off, the adjusted camera is held.</summary>
        public bool SynthesiseTrajectory;
        /// <summary>Flag 1's model: G, or the director in <see cref="Style"/>.</summary>
        public CameraModel Model = CameraModel.Generator;
        /// <summary>The director's style when <see cref="Model"/> is Director.</summary>
        public DirectorStyle Style = DirectorStyle.Steady;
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
        /// <summary>Whether flag 1 synthesised the trajectory (by G or the director: see <see cref="Model"/>);
        /// otherwise it holds AdjustedCamera.</summary>
        public bool Generated;
        /// <summary>What made the trajectory when <see cref="Generated"/>.</summary>
        public CameraModel Model;
        public CameraTrajectory Trajectory;
        /// <summary>The take's lens, which the shot was made for (a player sets it on the camera).</summary>
        public Intrinsics Lens;
    }

    public static class ShotPipeline
    {
        /// <summary>The shot with the exact adjuster only (flag 1 is refused: no G).</summary>
        public static ShotResult Run(Take take, ShotSettings settings, ExactAdjustor adjustor)
        {
            return Run(take, settings, adjustor, null, null);
        }

        /// <summary>The shot: flag 2 adjusts with <paramref name="psi"/> when given, else with <paramref name="exact"/>
        /// (the fallback when no ψ weights are loaded); flag 1 makes the moving camera from the (adjusted) initial
        /// camera with <paramref name="generator"/> (refused without one) or with the director, as the settings say.
        /// An emotion outside the model's range is refused (ArgumentOutOfRangeException naming the range).</summary>
        public static ShotResult Run(Take take, ShotSettings settings, ExactAdjustor exact, Adjustor psi, Generator generator)
        {
            if (take.FrameCount == 0) throw new ArgumentException("the take has no frames");
            bool byG = settings.SynthesiseTrajectory && settings.Model == CameraModel.Generator;
            if (byG && generator == null)
                throw new NotSupportedException("flag 1 (synthesise the moving camera) needs the generator G: this cinecam build embeds no trained G and no weight file was loaded (docs/MODELS.md)");
            if (settings.SynthesiseTrajectory)
            {
                EmotionRange range = byG ? EmotionRange.Of(generator) : EmotionRange.Accepted;
                if (!range.Contains(settings.Emotion))
                    throw new ArgumentOutOfRangeException("settings", settings.Emotion, "the emotion must be in " + range + (byG ? " (G's range)" : ""));
            }
            if (settings.AestheticAdjustment && psi == null && exact == null) throw new ArgumentNullException("exact", "flag 2 needs ψ or the exact adjuster");

            var result = new ShotResult
            {
                InitialCamera = settings.InitialCamera == InitialCamera.Auto ? AutoCamera.Place(take) : (float[])settings.ManualCamera.Clone(),
                Lens = take.Intrinsics,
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
            if (byG)
            {
                // G(M, E, C0*): the start camera is already adjusted above (or kept, flag 2 off), so adjust: false.
                // G runs at the model's 30 fps: sample takes at 30 fps for the frames to line up with its time step.
                float[] cameras = generator.Generate(take.Intrinsics, take.Frames, settings.Emotion, result.AdjustedCamera,
                    (ulong)(uint)settings.Seed, adjust: false);
                result.Trajectory = new CameraTrajectory(take.Fps, cameras);
                result.Generated = true;
                result.Model = CameraModel.Generator;
            }
            else if (settings.SynthesiseTrajectory)
            {
                // The director from the (adjusted) initial camera, used as given.
                float[] cameras = Director.Direct(take.Intrinsics, take.Frames, settings.Emotion, result.AdjustedCamera,
                    settings.Style, (ulong)(uint)settings.Seed);
                result.Trajectory = new CameraTrajectory(take.Fps, cameras);
                result.Generated = true;
                result.Model = CameraModel.Director;
            }
            else
                result.Trajectory = CameraTrajectory.Static(result.AdjustedCamera, take.FrameCount, take.Fps);
            return result;
        }
    }
}
