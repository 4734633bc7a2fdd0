// Where a cinecam component puts its camera. A Camera that a CinemachineBrain drives is left
// alone (the brain would overwrite it every frame, and the two would fight): with Cinemachine 3
// installed (the CINECAM_CINEMACHINE define, set by the asmdef's versionDefines) the component
// drives a passive CinemachineCamera instead, which the brain then blends like any other; without
// one it warns once and does nothing. Otherwise the component moves its Camera's Transform.
#if CINECAM_CINEMACHINE
using CinemachineCamera = Unity.Cinemachine.CinemachineCamera;
#endif
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    public static class CameraOutput
    {
        /// <summary>Whether a CinemachineBrain (Cinemachine 2 or 3) sits on <paramref name="camera"/>'s GameObject.</summary>
        public static bool HasBrain(Component camera)
        {
            return camera != null && camera.GetComponent("CinemachineBrain") != null;
        }

        /// <summary>The Transform to write: <paramref name="cinemachineCamera"/>'s when set, null (after one warning,
        /// tracked by <paramref name="warned"/>) when a CinemachineBrain drives <paramref name="camera"/>, else camera's own.</summary>
        public static Transform Resolve(Component camera, Component cinemachineCamera, Object context, ref bool warned)
        {
            if (cinemachineCamera != null) return cinemachineCamera.transform;
            if (camera == null) return null;
            if (!HasBrain(camera)) return camera.transform;
            if (!warned)
            {
                warned = true;
                Debug.LogWarning("cinecam: " + camera.name + " is driven by a CinemachineBrain, so cinecam leaves its Transform alone. "
#if CINECAM_CINEMACHINE
                    + "Set the component's Cinemachine Camera to a passive CinemachineCamera (no Position or Rotation Control) for cinecam to drive.",
#else
                    + "Install Cinemachine 3 (com.unity.cinemachine) to drive a CinemachineCamera, or remove the brain.",
#endif
                    context);
            }
            return null;
        }

        /// <summary>Sets the lens: on <paramref name="camera"/> (a physical camera, same gate fit) unless a brain drives it,
        /// and on <paramref name="cinemachineCamera"/> (its vertical field of view and near clip) when given.</summary>
        public static void ApplyLens(Intrinsics lens, Camera camera, Component cinemachineCamera)
        {
            if (camera != null && !HasBrain(camera)) UnityConvert.Apply(lens, camera);
#if CINECAM_CINEMACHINE
            var cm = cinemachineCamera as CinemachineCamera;
            if (cm != null)
            {
                float vfov, hfov;
                lens.GetFieldOfView(out vfov, out hfov);
                var l = cm.Lens;
                l.FieldOfView = vfov;
                l.NearClipPlane = lens.NearClipM;
                cm.Lens = l;
            }
#endif
        }

        /// <summary>The Cinemachine camera a GameObject carries (a CinemachineCamera with Cinemachine 3), or null.</summary>
        public static Component CinemachineCameraOn(GameObject go)
        {
#if CINECAM_CINEMACHINE
            return go != null ? go.GetComponent<CinemachineCamera>() : null;
#else
            return null;
#endif
        }
    }

    /// <summary>What TrajectoryPlayer, LiveCamera and LiveDirectorCamera share: the output (this Camera, or a
    /// Cinemachine camera), a trail of the recent camera positions and the gizmos (path and thirds).</summary>
    [RequireComponent(typeof(Camera))]
    public abstract class CinecamCameraBehaviour : MonoBehaviour
    {
#if CINECAM_CINEMACHINE
        [Tooltip("Drive this passive CinemachineCamera (no Position or Rotation Control) instead of this Camera; " +
                 "needed when a CinemachineBrain drives this Camera.")]
        public CinemachineCamera cinemachineCamera;
#endif
        [Tooltip("Keep the actor's head and body centre inside the inner 90 % of the frame by the smallest pan/tilt " +
                 "(cinecam's keep-in-frame guard), whatever the director or G does.")]
        public bool keepInFrame = true;
        bool warnedBrain;
        PathTrail trail;
        readonly float[] xyz = new float[3];

        /// <summary>The Cinemachine camera this component drives, or null.</summary>
        public Component CinemachineTarget
        {
            get
            {
#if CINECAM_CINEMACHINE
                return cinemachineCamera;
#else
                return null;
#endif
            }
        }

        /// <summary>The Transform this component moves this frame, or null (a brain drives the Camera and no Cinemachine camera is set).</summary>
        protected Transform Output { get { return CameraOutput.Resolve(GetComponent<Camera>(), CinemachineTarget, this, ref warnedBrain); } }

        /// <summary>Where the camera is now (the output's placement, or this Camera's when there is none).</summary>
        protected float[] CurrentPlacement()
        {
            Transform t = CinemachineTarget != null ? CinemachineTarget.transform : transform;
            return UnityConvert.ToPlacement(t);
        }

        /// <summary>The start camera dollied to <paramref name="size"/> for the actor's pose (docs/CONVENTIONS.md,
        /// "Shot sizes"), the lens kept; the camera as it is for <see cref="ShotSize.Keep"/>. A shot no camera on
        /// its dolly line can make throws CinecamException saying what to change.</summary>
        protected float[] FrameShot(ShotSize size, float[] placement, float[] pose)
        {
            if (size == ShotSize.Keep) return placement;
            float focal;
            Framing framing;
            return Shot.Frame(UnityConvert.Intrinsics(GetComponent<Camera>()), pose, placement, size, out focal, out framing);
        }

        /// <summary>This frame's camera through the keep-in-frame guard when <see cref="keepInFrame"/> is on (a pure
        /// function of the frame, so it needs no state and never fights the mover's own smoothing).</summary>
        protected float[] KeepInFrameIfOn(float[] placement, float[] pose)
        {
            if (!keepInFrame) return placement;
            float pan, tilt;
            return KeepInFrame.Camera(UnityConvert.Intrinsics(GetComponent<Camera>()), pose, placement, out pan, out tilt);
        }

        /// <summary>Puts the camera at <paramref name="placement"/>; false when there is nothing to drive.</summary>
        protected bool Drive(float[] placement)
        {
            if (trail == null) trail = new PathTrail(300);
            trail.Add(placement);
            Transform t = Output;
            if (t == null) return false;
            UnityConvert.Apply(placement, t);
            return true;
        }

        protected void ClearTrail() { if (trail != null) trail.Clear(); }

        /// <summary>The depth of the thirds gizmo: the distance to what the camera films (3 m when unknown).</summary>
        protected virtual float GuideDepth() { return 3f; }

        /// <summary>The path the camera will take (a baked trajectory), or null; drawn in the gizmo.</summary>
        protected virtual CameraTrajectory PlannedPath() { return null; }

        protected virtual void OnDrawGizmosSelected()
        {
            var camera = GetComponent<Camera>();
            if (camera == null) return;
            Gizmos.color = new Color(1f, 0.75f, 0.2f, 1f);
            CinecamGizmos.DrawPath(PlannedPath());
            if (trail != null && trail.Count > 1)
            {
                Gizmos.color = new Color(0.3f, 0.8f, 1f, 1f);
                trail.Get(0, xyz);
                Vector3 previous = new Vector3(xyz[0], xyz[1], xyz[2]);
                for (int i = 1; i < trail.Count; i++)
                {
                    trail.Get(i, xyz);
                    var p = new Vector3(xyz[0], xyz[1], xyz[2]);
                    Gizmos.DrawLine(previous, p);
                    previous = p;
                }
            }
            Transform t = CinemachineTarget != null ? CinemachineTarget.transform : transform;
            CinecamGizmos.DrawThirds(UnityConvert.Intrinsics(camera), UnityConvert.ToPlacement(t), GuideDepth());
        }
    }

    /// <summary>Gizmo drawing from Runtime/Core's geometry (FrameGuides).</summary>
    public static class CinecamGizmos
    {
        /// <summary>A trajectory's path: a line through its camera positions and a tick every second.</summary>
        public static void DrawPath(CameraTrajectory trajectory)
        {
            if (!CameraTrajectory.HasFrames(trajectory) || trajectory.FrameCount < 2) return;
            float[] c = trajectory.Cameras;
            int perSecond = Mathf.Max(1, Mathf.RoundToInt(trajectory.Fps));
            for (int t = 1; t < trajectory.FrameCount; t++)
            {
                var a = new Vector3(c[6 * t - 6], c[6 * t - 5], c[6 * t - 4]);
                var b = new Vector3(c[6 * t], c[6 * t + 1], c[6 * t + 2]);
                Gizmos.DrawLine(a, b);
                if (t % perSecond == 0) Gizmos.DrawWireSphere(b, 0.03f);
            }
        }

        /// <summary>The frame's outline and its thirds at <paramref name="depth"/> in front of <paramref name="placement"/>.</summary>
        public static void DrawThirds(Intrinsics lens, float[] placement, float depth)
        {
            if (!(depth > 0)) return;
            float[] outline, thirds;
            try
            {
                outline = FrameGuides.Outline(lens, placement, depth);
                thirds = FrameGuides.Thirds(lens, placement, depth);
            }
            catch (System.Exception)
            {
                // A lens the library refuses (e.g. a 0-pixel view) or no native library: no gizmo, and no
                // exception on every repaint; the components report such problems where they run.
                return;
            }
            Color previous = Gizmos.color;
            Gizmos.color = new Color(1f, 1f, 1f, 0.5f);
            Segments(outline);
            Gizmos.color = new Color(1f, 0.3f, 0.3f, 0.9f);
            Segments(thirds);
            Gizmos.color = previous;
        }

        static void Segments(float[] s)
        {
            for (int k = 0; k + 6 <= s.Length; k += 6)
                Gizmos.DrawLine(new Vector3(s[k], s[k + 1], s[k + 2]), new Vector3(s[k + 3], s[k + 4], s[k + 5]));
        }

        /// <summary>The depth of a point along a placement's view direction (for the thirds gizmo), at least 0.5 m.</summary>
        public static float DepthOf(Vector3 point, Transform camera)
        {
            return Mathf.Max(0.5f, Vector3.Dot(point - camera.position, camera.forward));
        }
    }
}
