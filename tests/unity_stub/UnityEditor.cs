// COMPILE-ONLY STAND-IN for UnityEditor (see README.md): the used surface with Unity's
// signatures; every member throws. Never ship or run this.
using System;
using UnityEngine;

namespace UnityEditor
{
    static class StandIn
    {
        public static Exception Fail() { return new NotSupportedException("compile-only stand-in for UnityEditor"); }
    }

    public class Editor : ScriptableObject
    {
        public UnityEngine.Object target { get { throw StandIn.Fail(); } }
        public SerializedObject serializedObject { get { throw StandIn.Fail(); } }
        public virtual void OnInspectorGUI() { throw StandIn.Fail(); }
        public bool DrawDefaultInspector() { throw StandIn.Fail(); }
        protected static void DrawPropertiesExcluding(SerializedObject obj, params string[] propertyToExclude) { throw StandIn.Fail(); }
    }

    public class SerializedObject
    {
        public void Update() { throw StandIn.Fail(); }
        public bool ApplyModifiedProperties() { throw StandIn.Fail(); }
        public SerializedProperty FindProperty(string propertyPath) { throw StandIn.Fail(); }
    }

    public class SerializedProperty
    {
        public SerializedProperty FindPropertyRelative(string relativePropertyPath) { throw StandIn.Fail(); }
        public bool boolValue { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public float floatValue { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public int enumValueIndex { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
    }

    public struct GUID
    {
        public static GUID Generate() { throw StandIn.Fail(); }
    }

    public sealed class SceneView
    {
        public static Action<SceneView> duringSceneGui;
        public static void RepaintAll() { throw StandIn.Fail(); }
    }

    public sealed class Handles
    {
        public static Color color { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public static void DrawPolyLine(params Vector3[] points) { throw StandIn.Fail(); }
    }

    [AttributeUsage(AttributeTargets.Class)]
    public sealed class CustomEditor : Attribute { public CustomEditor(Type inspectedType) { } }

    [AttributeUsage(AttributeTargets.Method, AllowMultiple = true)]
    public sealed class MenuItem : Attribute
    {
        public MenuItem(string itemName) { }
        public MenuItem(string itemName, bool isValidateFunction) { }
        public MenuItem(string itemName, bool isValidateFunction, int priority) { }
    }

    public sealed class MenuCommand { public UnityEngine.Object context; }

    public enum MessageType { None = 0, Info = 1, Warning = 2, Error = 3 }

    public sealed class EditorStyles { public static GUIStyle boldLabel { get { throw StandIn.Fail(); } } }

    public sealed class EditorGUI
    {
        public static int indentLevel { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public static void BeginChangeCheck() { throw StandIn.Fail(); }
        public static bool EndChangeCheck() { throw StandIn.Fail(); }

        public struct DisabledScope : IDisposable
        {
            public DisabledScope(bool disabled) { throw StandIn.Fail(); }
            public void Dispose() { throw StandIn.Fail(); }
        }
    }

    public sealed class EditorGUILayout
    {
        public static void Space() { throw StandIn.Fail(); }
        public static void LabelField(string label, GUIStyle style, params GUILayoutOption[] options) { throw StandIn.Fail(); }
        public static float Slider(string label, float value, float leftValue, float rightValue, params GUILayoutOption[] options) { throw StandIn.Fail(); }
        public static void Slider(SerializedProperty property, float leftValue, float rightValue, GUIContent label, params GUILayoutOption[] options) { throw StandIn.Fail(); }
        public static bool PropertyField(SerializedProperty property, GUIContent label, params GUILayoutOption[] options) { throw StandIn.Fail(); }
        public static int IntField(string label, int value, params GUILayoutOption[] options) { throw StandIn.Fail(); }
        public static bool Toggle(string label, bool value, params GUILayoutOption[] options) { throw StandIn.Fail(); }
        public static Enum EnumPopup(string label, Enum selected, params GUILayoutOption[] options) { throw StandIn.Fail(); }
        public static void HelpBox(string message, MessageType type) { throw StandIn.Fail(); }
        public static void BeginHorizontal(params GUILayoutOption[] options) { throw StandIn.Fail(); }
        public static void EndHorizontal() { throw StandIn.Fail(); }
    }

    public sealed class Undo
    {
        public static void RecordObject(UnityEngine.Object objectToUndo, string name) { throw StandIn.Fail(); }
        public static T AddComponent<T>(GameObject gameObject) where T : Component { throw StandIn.Fail(); }
        public static void RegisterCreatedObjectUndo(UnityEngine.Object objectToUndo, string name) { throw StandIn.Fail(); }
    }

    public sealed class EditorUtility
    {
        public static void SetDirty(UnityEngine.Object target) { throw StandIn.Fail(); }
        public static bool DisplayDialog(string title, string message, string ok) { throw StandIn.Fail(); }
        public static string SaveFilePanel(string title, string directory, string defaultName, string extension) { throw StandIn.Fail(); }
        public static string OpenFilePanel(string title, string directory, string extension) { throw StandIn.Fail(); }
        public static string SaveFilePanelInProject(string title, string defaultName, string extension, string message) { throw StandIn.Fail(); }
    }

    public sealed class Selection { public static GameObject activeGameObject { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } } }

    public sealed class AssetDatabase
    {
        public static void CreateAsset(UnityEngine.Object asset, string path) { throw StandIn.Fail(); }
        public static void SaveAssets() { throw StandIn.Fail(); }
        public static string[] FindAssets(string filter) { throw StandIn.Fail(); }
        public static string GUIDToAssetPath(string guid) { throw StandIn.Fail(); }
        public static string GenerateUniqueAssetPath(string path) { throw StandIn.Fail(); }
    }
}
