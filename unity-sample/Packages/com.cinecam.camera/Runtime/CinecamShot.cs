// The shot on an actor: settings (emotion, seed, flags, G or the director, initial camera), the
// source motion (the Animator's clip range or an imported take) and the generated trajectory.
using System;
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    [AddComponentMenu("Cinecam/Cinecam Shot")]
    [DisallowMultipleComponent]
    public sealed class CinecamShot : MonoBehaviour
    {
        [Tooltip("The actor's humanoid Animator (defaults to the one on this object).")]
        public Animator animator;
        [Tooltip("The clip to sample; its length is the default range.")]
        public AnimationClip clip;
        public float startTime;
        [Tooltip("End of the range in seconds; 0 means the clip's end.")]
        public float endTime;
        public float fps = 30f;

        public ShotSettings settings = new ShotSettings();
        [Tooltip("The user's camera, used when the initial camera is Manual; its lens is used in both modes.")]
        public Camera manualCamera;
        [Tooltip("The camera that plays the result (gets a TrajectoryPlayer).")]
        public Camera targetCamera;

        [Tooltip("G's weight file under StreamingAssets (docs/MODELS.md); used when the library embeds no trained G. Empty: flag 1 is unavailable.")]
        public string generatorWeights = "cinecam/g.safetensors";
        [Tooltip("ψ's weight file under StreamingAssets; used when the library embeds no trained ψ. Empty or missing: the exact adjuster.")]
        public string adjustorWeights = "cinecam/psi.safetensors";

        [Tooltip("Use the imported take instead of sampling the Animator.")]
        public bool useImportedTake;
        [HideInInspector] public Take importedTake;
        [HideInInspector] public CameraTrajectory trajectory;

        /// <summary>The motion to shoot: the imported take, or the Animator sampled over the clip range.</summary>
        public Take CurrentTake()
        {
            if (useImportedTake)
            {
                if (importedTake == null || importedTake.FrameCount == 0) throw new InvalidOperationException("no take has been imported");
                return importedTake;
            }
            var a = animator != null ? animator : GetComponent<Animator>();
            if (a == null || clip == null) throw new InvalidOperationException(name + ": set an Animator and a clip, or import a take");
            Camera lens = manualCamera != null ? manualCamera : targetCamera;
            return new Take
            {
                Name = name,
                Fps = fps,
                Emotion = settings.Emotion,
                Frames = AnimatorSampler.Sample(a, clip, startTime, endTime > 0 ? endTime : clip.length, fps),
                Camera = manualCamera != null ? UnityConvert.ToPlacement(manualCamera.transform) : new float[6],
                Intrinsics = lens != null ? UnityConvert.Intrinsics(lens) : Intrinsics.Default,
            };
        }

        /// <summary>A weight file under StreamingAssets, or null when it is not set or not there (the exact-adjuster fallback).</summary>
        public static string WeightPath(string relative)
        {
            if (string.IsNullOrEmpty(relative)) return null;
            string path = System.IO.Path.Combine(Application.streamingAssetsPath, relative);
            return System.IO.File.Exists(path) ? path : null;
        }

        /// <summary>Runs the shot pipeline on <see cref="CurrentTake"/> with <paramref name="shotSettings"/> (this shot's
        /// settings, or a Timeline clip's) and the networks this shot names; changes nothing in the scene.</summary>
        public ShotResult Run(ShotSettings shotSettings)
        {
            Take take = CurrentTake();
            if (shotSettings.InitialCamera == InitialCamera.Manual)
            {
                if (manualCamera == null) throw new InvalidOperationException("the initial camera is Manual but no manual camera is set");
                shotSettings.ManualCamera = UnityConvert.ToPlacement(manualCamera.transform);
            }
            take.Emotion = shotSettings.Emotion;
            bool needG = shotSettings.SynthesiseTrajectory && shotSettings.Model == CameraModel.Generator;
            ShotResult result;
            using (var adjustor = new ExactAdjustor())
            using (var psi = shotSettings.AestheticAdjustment ? Networks.LoadAdjustor(WeightPath(adjustorWeights)) : null)
            using (var generator = needG ? Networks.LoadGenerator(WeightPath(generatorWeights)) : null)
                result = ShotPipeline.Run(take, shotSettings, adjustor, psi, generator);
            return result;
        }

        /// <summary>"Moving Camera Generation": runs the shot pipeline and hands the result to the target camera.</summary>
        [ContextMenu("Moving Camera Generation")]
        public ShotResult Generate()
        {
            ShotResult result = Run(settings);
            trajectory = result.Trajectory;
            if (targetCamera != null)
            {
                // Not `??`: a destroyed Unity object compares equal to null only through its == operator.
                var player = targetCamera.GetComponent<TrajectoryPlayer>();
                if (player == null) player = targetCamera.gameObject.AddComponent<TrajectoryPlayer>();
                player.trajectory = trajectory;
                player.actor = transform;
                CameraOutput.ApplyLens(result.Lens, targetCamera, player.CinemachineTarget);
                player.Seek(0f);
            }
            Debug.Log(Describe(name, result));
            return result;
        }

        /// <summary>One line on what the pipeline did (RoTSft before and after, distance moved, which models).</summary>
        public static string Describe(string who, ShotResult result)
        {
            string motion = !result.Generated ? "" : result.Model == CameraModel.Generator ? ", trajectory by G" : ", trajectory by the director";
            return result.Report.HasValue
                ? string.Format("cinecam: {0}: RoTSft {1:F1} px -> {2:F2} px, moved {3:F2} m ({4}{5})", who, result.Report.Value.RotsftBeforePx, result.Report.Value.RotsftAfterPx, result.Report.Value.AdjDisM,
                    result.AdjustedByNetwork ? "ψ" : "exact adjuster", motion)
                : "cinecam: " + who + ": initial camera kept (aesthetic adjustment off" + motion + ")";
        }

        // The generated path and the thirds of the target camera's frame at the actor.
        void OnDrawGizmosSelected()
        {
            Gizmos.color = new Color(1f, 0.75f, 0.2f, 1f);
            CinecamGizmos.DrawPath(trajectory);
            if (targetCamera != null)
                CinecamGizmos.DrawThirds(UnityConvert.Intrinsics(targetCamera), UnityConvert.ToPlacement(targetCamera.transform),
                    CinecamGizmos.DepthOf(transform.position, targetCamera.transform));
        }
    }
}
