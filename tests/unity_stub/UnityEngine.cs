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
        public static void DestroyImmediate(Object obj) { throw StandIn.Fail(); }
    }

    public struct Color
    {
        public float r, g, b, a;
        public Color(float r, float g, float b, float a) { this.r = r; this.g = g; this.b = b; this.a = a; }
        public Color(float r, float g, float b) { this.r = r; this.g = g; this.b = b; a = 1f; }
    }

    public sealed class Gizmos  // gizmos: path and thirds
    {
        public static Color color { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public static void DrawLine(Vector3 from, Vector3 to) { throw StandIn.Fail(); }
        public static void DrawWireSphere(Vector3 center, float radius) { throw StandIn.Fail(); }
    }

    public class GUIContent
    {
        public GUIContent(string text) { throw StandIn.Fail(); }
        public GUIContent(string text, string tooltip) { throw StandIn.Fail(); }
    }

    public class Component : Object
    {
        public GameObject gameObject { get { throw StandIn.Fail(); } }
        public Transform transform { get { throw StandIn.Fail(); } }
        public T GetComponent<T>() { throw StandIn.Fail(); }
        public Component GetComponent(string type) { throw StandIn.Fail(); }
    }

    public class Behaviour : Component { public bool enabled { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } } }
    public class MonoBehaviour : Behaviour { }

    public sealed class GameObject : Object
    {
        public GameObject(string name) { throw StandIn.Fail(); }
        public Transform transform { get { throw StandIn.Fail(); } }
        public T GetComponent<T>() { throw StandIn.Fail(); }
        public T AddComponent<T>() where T : Component { throw StandIn.Fail(); }
        public static GameObject Find(string name) { throw StandIn.Fail(); }
        public static GameObject CreatePrimitive(PrimitiveType type) { throw StandIn.Fail(); }
    }

    public enum PrimitiveType { Sphere = 0, Capsule = 1, Cylinder = 2, Cube = 3, Plane = 4, Quad = 5 }

    public class Transform : Component
    {
        public Vector3 position { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public Quaternion rotation { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public Vector3 localScale { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public Vector3 forward { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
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
        public static Vector3 zero { get { throw StandIn.Fail(); } }
        public static Vector3 operator *(Vector3 a, float d) { throw StandIn.Fail(); }
        public static Vector3 operator -(Vector3 a, Vector3 b) { throw StandIn.Fail(); }
        public static float Dot(Vector3 lhs, Vector3 rhs) { throw StandIn.Fail(); }
        public static Vector3 Lerp(Vector3 a, Vector3 b, float t) { throw StandIn.Fail(); }
    }

    public struct Quaternion
    {
        public float x, y, z, w;
        public Vector3 eulerAngles { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public static Quaternion Euler(float x, float y, float z) { throw StandIn.Fail(); }
        public static Quaternion identity { get { throw StandIn.Fail(); } }
        public static Quaternion Slerp(Quaternion a, Quaternion b, float t) { throw StandIn.Fail(); }
    }

    public struct Mathf
    {
        public const float Deg2Rad = 0.0174532924F;
        public static float Tan(float f) { throw StandIn.Fail(); }
        public static int Clamp(int value, int min, int max) { throw StandIn.Fail(); }
        public static float Max(float a, float b) { throw StandIn.Fail(); }
        public static int Max(int a, int b) { throw StandIn.Fail(); }
        public static int RoundToInt(float f) { throw StandIn.Fail(); }
    }

    public class Time
    {
        public static float deltaTime { get { throw StandIn.Fail(); } }
        public static float unscaledDeltaTime { get { throw StandIn.Fail(); } }  // live loop
    }

    public class Application { public static string streamingAssetsPath { get { throw StandIn.Fail(); } } }  // networks: weight files

    public class Debug
    {
        public static void Log(object message) { throw StandIn.Fail(); }
        public static void LogWarning(object message, Object context) { throw StandIn.Fail(); }
        public static void LogWarning(object message) { throw StandIn.Fail(); }
        public static void LogError(object message, Object context) { throw StandIn.Fail(); }
    }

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
    public abstract class PropertyAttribute : Attribute { }
    [AttributeUsage(AttributeTargets.Field)] public sealed class RangeAttribute : PropertyAttribute { public RangeAttribute(float min, float max) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class MinAttribute : PropertyAttribute { public MinAttribute(float min) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class SerializeField : Attribute { }
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = true)] public sealed class ContextMenu : Attribute { public ContextMenu(string itemName) { } }
}

// Playables: what the Timeline track (Runtime/Timeline/) and the sample use. Compile-only, as above.
namespace UnityEngine
{
    public class ScriptableObject : Object
    {
        public static T CreateInstance<T>() where T : ScriptableObject { throw StandIn.Fail(); }
    }

    public interface IExposedPropertyTable { }

    public struct PropertyName
    {
        public static implicit operator PropertyName(string name) { throw StandIn.Fail(); }
    }

    public struct ExposedReference<T> where T : Object
    {
        public PropertyName exposedName;
        public T Resolve(IExposedPropertyTable resolver) { throw StandIn.Fail(); }
    }
}

namespace UnityEngine.Playables
{
    public interface IPlayable { }

    public interface IPlayableAsset { }

    public sealed class PlayableDirector : Behaviour, IExposedPropertyTable
    {
        public PlayableAsset playableAsset { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public bool playOnAwake { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public Object GetGenericBinding(Object key) { throw StandIn.Fail(); }
        public void SetGenericBinding(Object key, Object value) { throw StandIn.Fail(); }
        public void SetReferenceValue(PropertyName id, Object value) { throw StandIn.Fail(); }
        public void Play() { throw StandIn.Fail(); }
    }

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

    public abstract class PlayableAsset : ScriptableObject, IPlayableAsset
    {
        public abstract Playable CreatePlayable(PlayableGraph graph, GameObject owner);
        public virtual double duration { get { throw StandIn.Fail(); } }
    }

    public struct ScriptPlayable<T> : IPlayable where T : class, IPlayableBehaviour, new()
    {
        public static ScriptPlayable<T> Create(PlayableGraph graph, int inputCount = 0) { throw StandIn.Fail(); }
        public T GetBehaviour() { throw StandIn.Fail(); }
        public static implicit operator Playable(ScriptPlayable<T> playable) { throw StandIn.Fail(); }
        public static explicit operator ScriptPlayable<T>(Playable playable) { throw StandIn.Fail(); }
    }

    public static class PlayableExtensions
    {
        public static double GetTime<U>(this U playable) where U : struct, IPlayable { throw StandIn.Fail(); }
        public static int GetInputCount<U>(this U playable) where U : struct, IPlayable { throw StandIn.Fail(); }
        public static float GetInputWeight<U>(this U playable, int inputIndex) where U : struct, IPlayable { throw StandIn.Fail(); }
        public static Playable GetInput<U>(this U playable, int inputPort) where U : struct, IPlayable { throw StandIn.Fail(); }
    }
}
