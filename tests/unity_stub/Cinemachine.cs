// COMPILE-ONLY STAND-IN for Cinemachine 3 (com.unity.cinemachine 3.x: assembly Unity.Cinemachine,
// namespace Unity.Cinemachine; see README.md): the types the package uses under CINECAM_CINEMACHINE.
// Every member throws. Never ship or run this.
using System;
using UnityEngine;

namespace Unity.Cinemachine
{
    [Serializable]
    public struct LensSettings
    {
        public float FieldOfView;
        public float OrthographicSize;
        public float NearClipPlane;
        public float FarClipPlane;
        public float Dutch;
    }

    public abstract class CinemachineVirtualCameraBase : MonoBehaviour { }

    public class CinemachineCamera : CinemachineVirtualCameraBase
    {
        public LensSettings Lens;
    }

    public class CinemachineBrain : MonoBehaviour { }
}
