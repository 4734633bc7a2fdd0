// Live mode: the generator G drives the camera it is attached to while the game runs, at any frame
// rate, through a GeneratorLiveStream (Runtime/Core/Networks.cs): G steps at 30 fps and every frame
// gets the camera on the spline through G's cameras, one G step late. The start
// camera is this camera's placement, adjusted onto a third by ψ or, without ψ weights, by the
// exact adjuster. Without a G (no embedded model, no weight file) the component disables itself.
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    [AddComponentMenu("Cinecam/Live Camera (G)")]
    [RequireComponent(typeof(Camera))]
    public sealed class LiveCamera : MonoBehaviour
    {
        [Tooltip("The actor's humanoid Animator.")]
        public Animator actor;
        [Tooltip("Emotion E (0.05 <= E <= 3): below 1 relaxed, above 1 tense.")]
        public float emotion = 1f;
        public int seed;
        [Tooltip("Move the start camera onto a rule-of-thirds line first (flag 2).")]
        public bool aestheticAdjustment = true;
        [Tooltip("G's weight file under StreamingAssets, used when the library embeds no trained G.")]
        public string generatorWeights = "cinecam/g.safetensors";
        [Tooltip("ψ's weight file under StreamingAssets; without one the exact adjuster is used.")]
        public string adjustorWeights = "cinecam/psi.safetensors";

        LiveGeneration live;
        Transform[] bones;
        bool[] present;
        readonly float[] pose = new float[Skeleton.PoseFloats];

        void OnEnable()
        {
            if (actor == null || !actor.isHuman) { Debug.Log("cinecam: " + name + ": LiveCamera needs a humanoid actor"); enabled = false; return; }
            bones = new Transform[Skeleton.JointCount];
            present = new bool[Skeleton.JointCount];
            for (int j = 0; j < bones.Length; j++)
            {
                bones[j] = actor.GetBoneTransform(AnimatorSampler.Bones[j]);
                present[j] = bones[j] != null;
            }
            SamplePose();
            var camera = GetComponent<Camera>();
            var intrinsics = UnityConvert.Intrinsics(camera);
            float[] start = UnityConvert.ToPlacement(transform);
            using (var generator = Networks.LoadGenerator(CinecamShot.WeightPath(generatorWeights)))
            {
                if (generator == null) { Debug.Log("cinecam: " + name + ": no generator G (no trained model in this build, no weight file)"); enabled = false; return; }
                if (aestheticAdjustment)
                {
                    AdjustReport report;
                    using (var psi = Networks.LoadAdjustor(CinecamShot.WeightPath(adjustorWeights)))
                    using (var exact = new ExactAdjustor())
                        start = psi != null ? psi.Adjust(intrinsics, start, pose, out report) : exact.Adjust(intrinsics, start, pose, out report);
                }
                live = new LiveGeneration(generator, start, emotion, (ulong)(uint)seed);  // the stream keeps the weights
            }
        }

        void SamplePose()
        {
            for (int j = 0; j < bones.Length; j++)
                if (present[j]) UnityConvert.ToPlacement(bones[j].position, bones[j].rotation, pose, 6 * j);
            Skeleton.FillMissing(pose, 0, present);
        }

        void LateUpdate()
        {
            if (live == null) return;
            SamplePose();
            if (live.Advance(Time.deltaTime, new System.ArraySegment<float>(pose))) UnityConvert.Apply(live.Camera, transform);
        }

        void OnDisable()
        {
            if (live != null) live.Dispose();
            live = null;
        }
    }
}
