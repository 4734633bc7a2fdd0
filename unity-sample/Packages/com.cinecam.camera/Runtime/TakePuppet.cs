// Shows a take's motion as 21 spheres, so a shot can be set up and checked without a rigged
// character (the sample scene uses it for the imported example take).
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    [AddComponentMenu("Cinecam/Take Puppet")]
    [RequireComponent(typeof(CinecamShot))]
    public sealed class TakePuppet : MonoBehaviour
    {
        public float jointSize = 0.08f;
        public float time;
        public bool play = true;
        Transform[] joints;

        void Update()
        {
            var take = GetComponent<CinecamShot>().importedTake;
            if (take == null || take.FrameCount == 0) return;
            if (joints == null)
            {
                joints = new Transform[Skeleton.JointCount];
                for (int j = 0; j < joints.Length; j++)
                {
                    var sphere = GameObject.CreatePrimitive(PrimitiveType.Sphere);
                    sphere.name = Skeleton.JointNames[j];
                    sphere.transform.SetParent(transform, false);
                    sphere.transform.localScale = Vector3.one * jointSize;
                    joints[j] = sphere.transform;
                }
            }
            if (play) time += Time.deltaTime;
            int frame = Mathf.Clamp((int)(time * take.Fps), 0, take.FrameCount - 1);
            if (frame == take.FrameCount - 1) time = 0;
            for (int j = 0; j < joints.Length; j++)
                UnityConvert.Apply(Slice(take.Frames, frame * Skeleton.PoseFloats + 6 * j), joints[j]);
        }

        readonly float[] scratch = new float[6];

        float[] Slice(float[] frames, int offset)
        {
            System.Array.Copy(frames, offset, scratch, 0, 6);
            return scratch;
        }
    }
}
