// The cinecam Timeline track: holds Cinecam Clips and drives its binding, a GameObject with a
// Camera (its Transform and lens) or a passive CinemachineCamera (its Transform and, with
// Cinemachine 3, its lens). A Camera that a CinemachineBrain drives is left alone with one warning
// (see CameraOutput). Overlapping clips blend (positions lerp, rotations slerp by clip weight).
using Cinecam.Shots;
using UnityEngine;
using UnityEngine.Playables;
using UnityEngine.Timeline;

namespace Cinecam.Unity
{
    [TrackColor(0.95f, 0.6f, 0.15f)]
    [TrackClipType(typeof(CinecamClip))]
    [TrackBindingType(typeof(GameObject))]
    public sealed class CinecamTrack : TrackAsset
    {
        [Tooltip("Also set the bound camera's lens to the lens each clip was baked for.")]
        public bool applyLens = true;

        public override Playable CreateTrackMixer(PlayableGraph graph, GameObject go, int inputCount)
        {
            var mixer = ScriptPlayable<CinecamMixer>.Create(graph, inputCount);
            mixer.GetBehaviour().applyLens = applyLens;
            return mixer;
        }

        // Edit-mode preview: Timeline restores what is gathered here when the preview stops.
        public override void GatherProperties(PlayableDirector director, IPropertyCollector driver)
        {
            var go = director != null ? director.GetGenericBinding(this) as GameObject : null;
            if (go != null)
            {
                foreach (string p in new[] { "m_LocalPosition.x", "m_LocalPosition.y", "m_LocalPosition.z",
                                             "m_LocalRotation.x", "m_LocalRotation.y", "m_LocalRotation.z", "m_LocalRotation.w" })
                    driver.AddFromName<Transform>(go, p);
                if (applyLens && go.GetComponent<Camera>() != null)
                    foreach (string p in new[] { "field of view", "near clip plane", "m_FocalLength", "m_SensorSize.x", "m_SensorSize.y", "m_GateFitMode", "m_projectionMatrixMode" })
                        driver.AddFromName<Camera>(go, p);
            }
            base.GatherProperties(director, driver);
        }
    }

    /// <summary>The track's mixer: blends the active clips' cameras by weight and drives the binding.</summary>
    public sealed class CinecamMixer : PlayableBehaviour
    {
        public bool applyLens = true;
        readonly float[] placement = new float[6];
        bool warnedBrain;
        bool haveRest;
        Vector3 restPosition;
        Quaternion restRotation;

        public override void ProcessFrame(Playable playable, FrameData info, object playerData)
        {
            var go = playerData as GameObject;
            if (go == null) return;
            Component cinemachine = CameraOutput.CinemachineCameraOn(go);
            var camera = go.GetComponent<Camera>();
            Transform target = cinemachine != null ? go.transform
                : camera != null ? CameraOutput.Resolve(camera, null, go, ref warnedBrain) : go.transform;
            if (target == null) return;
            if (!haveRest)
            {
                restPosition = target.position;
                restRotation = target.rotation;
                haveRest = true;
            }

            float total = 0f, strongest = 0f;
            CinecamClip lensClip = null;
            Vector3 position = Vector3.zero;
            Quaternion rotation = Quaternion.identity;
            int inputs = playable.GetInputCount();
            for (int i = 0; i < inputs; i++)
            {
                float w = playable.GetInputWeight(i);
                if (w <= 0f) continue;
                var input = (ScriptPlayable<CinecamBehaviour>)playable.GetInput(i);
                CinecamBehaviour clip = input.GetBehaviour();
                if (clip == null || !clip.Sample(input.GetTime(), placement)) continue;
                Vector3 p = UnityConvert.Position(placement);
                Quaternion q = UnityConvert.Rotation(placement);
                total += w;
                position = total == w ? p : Vector3.Lerp(position, p, w / total);
                rotation = total == w ? q : Quaternion.Slerp(rotation, q, w / total);
                if (w > strongest) { strongest = w; lensClip = clip.clip; }
            }
            if (total <= 0f) return;
            if (total < 1f)
            {
                // Easing in from (or out to) no clip: blend with where the camera was when the graph started.
                position = Vector3.Lerp(restPosition, position, total);
                rotation = Quaternion.Slerp(restRotation, rotation, total);
            }
            target.SetPositionAndRotation(position, rotation);
            if (applyLens && lensClip != null && lensClip.hasLens) CameraOutput.ApplyLens(lensClip.lens, camera, cinemachine);
        }

        public override void OnPlayableDestroy(Playable playable) { haveRest = false; }
    }
}
