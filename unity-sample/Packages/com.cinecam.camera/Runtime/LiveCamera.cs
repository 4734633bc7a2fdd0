// Live mode: the generator G drives the camera it is attached to (or its Cinemachine camera: see
// CameraOutput) while the game runs, at any frame rate, through a GeneratorLiveStream
// (Runtime/Core/Networks.cs): G steps at 30 fps and every frame gets the camera on the spline
// through G's cameras, one G step late. The start camera is this camera's placement, adjusted onto
// a third by ψ or, without ψ, by the exact adjuster. The emotion is clamped to G's range (one
// warning); changing it or the seed while playing restarts G from the current camera. Without a G
// (no embedded model, no weight file) the component disables itself.
using System;
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    [AddComponentMenu("Cinecam/Live Camera (G)")]
    [RequireComponent(typeof(Camera))]
    public sealed class LiveCamera : CinecamCameraBehaviour
    {
        [Tooltip("The actor's humanoid Animator.")]
        public Animator actor;
        [Tooltip("Emotion E: below 1 relaxed, above 1 tense (clamped to G's range). A change while playing restarts G from the current camera.")]
        [Range(EmotionRange.AcceptedMin, EmotionRange.AcceptedMax)]
        public float emotion = 1f;
        [Tooltip("Seed of G's sampling. A change while playing restarts G from the current camera.")]
        public int seed;
        [Tooltip("Dolly the start camera to this shot size first (long … close-up; Keep: as placed). Read when the camera is enabled.")]
        public ShotSize shotSize = ShotSize.Keep;
        [Tooltip("Move the start camera onto a rule-of-thirds line first (flag 2).")]
        public bool aestheticAdjustment = true;
        [Tooltip("G's weight file under StreamingAssets, used when the library embeds no trained G.")]
        public string generatorWeights = "cinecam/g.safetensors";
        [Tooltip("ψ's weight file under StreamingAssets; without one the exact adjuster is used.")]
        public string adjustorWeights = "cinecam/psi.safetensors";

        Generator generator;
        LiveGeneration live;
        EmotionRange range = EmotionRange.Accepted;
        EmotionGuard guard;
        ActorPose pose;

        /// <summary>Seconds the camera lags the game's time (one G step).</summary>
        public double Latency { get { return live != null ? live.Latency : 1.0 / 30.0; } }

        /// <summary>The emotion range of the loaded G (0.05 to 3 before one is loaded).</summary>
        public EmotionRange Range { get { return range; } }

        void OnEnable()
        {
            guard = new EmotionGuard(message => Debug.LogWarning(message, this));
            try
            {
                pose = new ActorPose(actor);
                generator = Networks.LoadGenerator(CinecamShot.WeightPath(generatorWeights));
                if (generator == null) { Debug.LogWarning("cinecam: " + name + ": no generator G (no trained model in this build, no weight file); Live Camera disabled", this); enabled = false; return; }
                range = EmotionRange.Of(generator);
                var intrinsics = UnityConvert.Intrinsics(GetComponent<Camera>());
                pose.Read();
                float[] start = FrameShot(shotSize, CurrentPlacement(), pose.Pose);
                if (aestheticAdjustment)
                {
                    AdjustReport report;
                    using (var psi = Networks.LoadAdjustor(CinecamShot.WeightPath(adjustorWeights)))
                    using (var exact = new ExactAdjustor())
                        start = psi != null ? psi.Adjust(intrinsics, start, pose.Pose, out report) : exact.Adjust(intrinsics, start, pose.Pose, out report);
                }
                live = new LiveGeneration(generator, start, guard.Apply(emotion, range, name), (ulong)(uint)seed);
                ClearTrail();
            }
            catch (Exception e) when (e is CinecamException || e is ArgumentException)
            {
                Debug.LogError("cinecam: " + name + ": Live Camera disabled: " + e.Message, this);
                enabled = false;
            }
        }

        void LateUpdate()
        {
            if (live == null) return;
            live.Emotion = guard.Apply(emotion, range, name);
            live.Seed = (ulong)(uint)seed;
            pose.Read();
            try
            {
                if (live.Advance(Time.deltaTime, new ArraySegment<float>(pose.Pose))) Drive(KeepInFrameIfOn(live.Camera, pose.Pose));
            }
            catch (CinecamException e)
            {
                Debug.LogError("cinecam: " + name + ": " + e.Message, this);
            }
        }

        /// <summary>A cut: the next frame starts a new shot from the start camera.</summary>
        public void Cut() { if (live != null) live.Reset(); }

        void OnDisable()
        {
            if (live != null) live.Dispose();
            if (generator != null) generator.Dispose();
            live = null;
            generator = null;
        }

        protected override float GuideDepth()
        {
            return actor != null ? CinecamGizmos.DepthOf(actor.transform.position, transform) : base.GuideDepth();
        }
    }

    /// <summary>An actor's 21 humanoid bones read into a cinecam pose each frame (optional bones stood in for).</summary>
    public sealed class ActorPose
    {
        readonly Transform[] bones = new Transform[Skeleton.JointCount];
        readonly bool[] present = new bool[Skeleton.JointCount];

        /// <summary>126 floats, refreshed by <see cref="Read"/>.</summary>
        public readonly float[] Pose = new float[Skeleton.PoseFloats];

        public ActorPose(Animator actor)
        {
            if (actor == null) throw new ArgumentException("set the actor (a humanoid Animator)");
            if (!actor.isHuman) throw new ArgumentException(actor.name + " has no humanoid avatar");
            for (int j = 0; j < bones.Length; j++)
            {
                bones[j] = actor.GetBoneTransform(AnimatorSampler.Bones[j]);
                present[j] = bones[j] != null;
            }
            Skeleton.FillMissing(Pose, 0, present);  // throws now, not every frame, if a required bone is missing
        }

        public void Read()
        {
            for (int j = 0; j < bones.Length; j++)
                if (present[j]) UnityConvert.ToPlacement(bones[j].position, bones[j].rotation, Pose, 6 * j);
            Skeleton.FillMissing(Pose, 0, present);
        }
    }
}
