// Unity types <-> cinecam placements and intrinsics. cinecam uses Unity's conventions, so the
// conversion is a copy: Quaternion.Euler(pitch, yaw, roll) is cinecam's Ry·Rx·Rz.
using Cinecam.Shots;
using UnityEngine;

namespace Cinecam.Unity
{
    public static class UnityConvert
    {
        public static void ToPlacement(Vector3 position, Quaternion rotation, float[] placement, int offset = 0)
        {
            Vector3 e = rotation.eulerAngles;
            placement[offset] = position.x;
            placement[offset + 1] = position.y;
            placement[offset + 2] = position.z;
            placement[offset + 3] = Skeleton.WrapDegrees(e.y);
            placement[offset + 4] = Skeleton.WrapDegrees(e.x);
            placement[offset + 5] = Skeleton.WrapDegrees(e.z);
        }

        public static float[] ToPlacement(Transform t)
        {
            var p = new float[6];
            ToPlacement(t.position, t.rotation, p);
            return p;
        }

        public static Vector3 Position(float[] placement, int offset = 0)
        {
            return new Vector3(placement[offset], placement[offset + 1], placement[offset + 2]);
        }

        public static Quaternion Rotation(float[] placement, int offset = 0)
        {
            return Quaternion.Euler(placement[offset + 4], placement[offset + 3], placement[offset + 5]);
        }

        public static void Apply(float[] placement, Transform t)
        {
            t.SetPositionAndRotation(Position(placement), Rotation(placement));
        }

        /// <summary>The camera's lens: its physical properties if it uses them, else the vertical FOV
        /// on a 24 mm-high sensor with vertical gate fit (what Unity does for a non-physical camera).</summary>
        public static Intrinsics Intrinsics(Camera camera)
        {
            var i = Cinecam.Intrinsics.Default;
            i.WidthPx = (uint)camera.pixelWidth;
            i.HeightPx = (uint)camera.pixelHeight;
            i.NearClipM = camera.nearClipPlane;
            if (camera.usePhysicalProperties)
            {
                i.FocalLengthMm = camera.focalLength;
                i.SensorWidthMm = camera.sensorSize.x;
                i.SensorHeightMm = camera.sensorSize.y;
                i.GateFit = camera.gateFit == Camera.GateFitMode.Vertical ? GateFit.Vertical
                    : camera.gateFit == Camera.GateFitMode.Fill ? GateFit.Fill
                    : camera.gateFit == Camera.GateFitMode.Overscan ? GateFit.Overscan : GateFit.Horizontal;
            }
            else
            {
                i.SensorHeightMm = 24f;
                i.SensorWidthMm = 24f * camera.pixelWidth / camera.pixelHeight;
                i.FocalLengthMm = 12f / Mathf.Tan(camera.fieldOfView * Mathf.Deg2Rad / 2f);
                i.GateFit = GateFit.Vertical;
            }
            return i;
        }

        /// <summary>Sets a camera's lens from cinecam intrinsics (physical camera, same gate fit).</summary>
        public static void Apply(Intrinsics i, Camera camera)
        {
            camera.usePhysicalProperties = true;
            camera.focalLength = i.FocalLengthMm;
            camera.sensorSize = new Vector2(i.SensorWidthMm, i.SensorHeightMm);
            camera.gateFit = (Camera.GateFitMode)(i.GateFit == GateFit.Vertical ? 1 : i.GateFit == GateFit.Horizontal ? 2 : i.GateFit == GateFit.Fill ? 3 : 4);
            camera.nearClipPlane = i.NearClipM;
        }
    }
}
