// COMPILE-ONLY STAND-IN for UnityEngine (see README.md): the used surface with Unity's
// signatures; every member throws. Never ship or run this.
using System;

namespace UnityEngine
{
    static class StandIn
    {
        public static Exception Fail() { return new NotSupportedException("compile-only stand-in for UnityEngine"); }
    }

    public class Object
    {
        public string name { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
    }

    public class Component : Object
    {
        public GameObject gameObject { get { throw StandIn.Fail(); } }
        public Transform transform { get { throw StandIn.Fail(); } }
        public T GetComponent<T>() { throw StandIn.Fail(); }
    }

    public class Behaviour : Component { public bool enabled { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } } }
    public class MonoBehaviour : Behaviour { }

    public sealed class GameObject : Object
    {
        public GameObject(string name) { throw StandIn.Fail(); }
        public Transform transform { get { throw StandIn.Fail(); } }
        public T GetComponent<T>() { throw StandIn.Fail(); }
        public T AddComponent<T>() where T : Component { throw StandIn.Fail(); }
        public static GameObject CreatePrimitive(PrimitiveType type) { throw StandIn.Fail(); }
    }

    public enum PrimitiveType { Sphere = 0, Capsule = 1, Cylinder = 2, Cube = 3, Plane = 4, Quad = 5 }

    public class Transform : Component
    {
        public Vector3 position { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public Quaternion rotation { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public Vector3 localScale { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public void SetPositionAndRotation(Vector3 position, Quaternion rotation) { throw StandIn.Fail(); }
        public void SetParent(Transform parent, bool worldPositionStays) { throw StandIn.Fail(); }
    }

    public struct Vector2
    {
        public float x, y;
        public Vector2(float x, float y) { this.x = x; this.y = y; }
    }

    public struct Vector3
    {
        public float x, y, z;
        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public static Vector3 one { get { throw StandIn.Fail(); } }
        public static Vector3 operator *(Vector3 a, float d) { throw StandIn.Fail(); }
    }

    public struct Quaternion
    {
        public float x, y, z, w;
        public Vector3 eulerAngles { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public static Quaternion Euler(float x, float y, float z) { throw StandIn.Fail(); }
    }

    public struct Mathf
    {
        public const float Deg2Rad = 0.0174532924F;
        public static float Tan(float f) { throw StandIn.Fail(); }
        public static int Clamp(int value, int min, int max) { throw StandIn.Fail(); }
    }

    public class Time
    {
        public static float deltaTime { get { throw StandIn.Fail(); } }
        public static float unscaledDeltaTime { get { throw StandIn.Fail(); } }  // live loop
    }

    public class Application { public static string streamingAssetsPath { get { throw StandIn.Fail(); } } }  // networks: weight files

    public class Debug { public static void Log(object message) { throw StandIn.Fail(); } }

    public class Camera : Behaviour
    {
        public enum GateFitMode { None = 0, Vertical = 1, Horizontal = 2, Fill = 3, Overscan = 4 }
        public static Camera main { get { throw StandIn.Fail(); } }
        public int pixelWidth { get { throw StandIn.Fail(); } }
        public int pixelHeight { get { throw StandIn.Fail(); } }
        public float nearClipPlane { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public float fieldOfView { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public bool usePhysicalProperties { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public float focalLength { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public Vector2 sensorSize { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public GateFitMode gateFit { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
    }

    public enum HumanBodyBones
    {
        Hips = 0, LeftUpperLeg = 1, RightUpperLeg = 2, LeftLowerLeg = 3, RightLowerLeg = 4, LeftFoot = 5, RightFoot = 6,
        Spine = 7, Chest = 8, Neck = 9, Head = 10, LeftShoulder = 11, RightShoulder = 12, LeftUpperArm = 13,
        RightUpperArm = 14, LeftLowerArm = 15, RightLowerArm = 16, LeftHand = 17, RightHand = 18, LeftToes = 19,
        RightToes = 20, LeftEye = 21, RightEye = 22, Jaw = 23, UpperChest = 54, LastBone = 55,
    }

    public class RuntimeAnimatorController : Object { public AnimationClip[] animationClips { get { throw StandIn.Fail(); } } }

    public class Animator : Behaviour
    {
        public bool isHuman { get { throw StandIn.Fail(); } }
        public RuntimeAnimatorController runtimeAnimatorController { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public Transform GetBoneTransform(HumanBodyBones humanBoneId) { throw StandIn.Fail(); }
    }

    public sealed class AnimationClip : Object
    {
        public float length { get { throw StandIn.Fail(); } }
        public float frameRate { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public bool legacy { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public void SampleAnimation(GameObject go, float time) { throw StandIn.Fail(); }
        public void SetCurve(string relativePath, Type type, string propertyName, AnimationCurve curve) { throw StandIn.Fail(); }
        public void EnsureQuaternionContinuity() { throw StandIn.Fail(); }
    }

    public struct Keyframe { public Keyframe(float time, float value) { throw StandIn.Fail(); } }

    public class AnimationCurve { public AnimationCurve(params Keyframe[] keys) { throw StandIn.Fail(); } }

    public sealed class GUIStyle { }

    public class GUILayout { public static bool Button(string text, params GUILayoutOption[] options) { throw StandIn.Fail(); } }

    public sealed class GUILayoutOption { }

    [AttributeUsage(AttributeTargets.Class)] public sealed class AddComponentMenu : Attribute { public AddComponentMenu(string menuName) { } }
    [AttributeUsage(AttributeTargets.Class)] public sealed class DisallowMultipleComponent : Attribute { }
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)] public sealed class RequireComponent : Attribute { public RequireComponent(Type requiredComponent) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class TooltipAttribute : Attribute { public TooltipAttribute(string tooltip) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class HideInInspector : Attribute { }
    [AttributeUsage(AttributeTargets.Field)] public sealed class SerializeField : Attribute { }
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = true)] public sealed class ContextMenu : Attribute { public ContextMenu(string itemName) { } }
}

// Live loop: what the Timeline playable (Runtime/TrajectoryPlayable.cs) uses. Compile-only, as above.
namespace UnityEngine
{
    public class ScriptableObject : Object { }

    public interface IExposedPropertyTable { }

    public struct ExposedReference<T> where T : Object
    {
        public T Resolve(IExposedPropertyTable resolver) { throw StandIn.Fail(); }
    }
}

namespace UnityEngine.Playables
{
    public interface IPlayable { }

    public interface IPlayableBehaviour { }

    public struct Playable : IPlayable { }

    public struct FrameData { }

    public struct PlayableGraph
    {
        public IExposedPropertyTable GetResolver() { throw StandIn.Fail(); }
    }

    public abstract class PlayableBehaviour : IPlayableBehaviour
    {
        public virtual void ProcessFrame(Playable playable, FrameData info, object playerData) { throw StandIn.Fail(); }
        public virtual void OnPlayableDestroy(Playable playable) { throw StandIn.Fail(); }
    }

    public abstract class PlayableAsset : ScriptableObject
    {
        public abstract Playable CreatePlayable(PlayableGraph graph, GameObject owner);
        public virtual double duration { get { throw StandIn.Fail(); } }
    }

    public struct ScriptPlayable<T> : IPlayable where T : class, IPlayableBehaviour, new()
    {
        public static ScriptPlayable<T> Create(PlayableGraph graph, int inputCount = 0) { throw StandIn.Fail(); }
        public T GetBehaviour() { throw StandIn.Fail(); }
        public static implicit operator Playable(ScriptPlayable<T> playable) { throw StandIn.Fail(); }
    }

    public static class PlayableExtensions
    {
        public static double GetTime<U>(this U playable) where U : struct, IPlayable { throw StandIn.Fail(); }
    }
}
