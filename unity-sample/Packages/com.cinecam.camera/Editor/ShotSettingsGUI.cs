// The shot settings as the Cinecam Shot and Cinecam Clip inspectors show them: emotion slider
// limited to the range the models accept, seed, initial camera, flag 2, flag 1 with its model
// (G or the director) and the director's style.
using Cinecam.Shots;
using UnityEditor;
using UnityEngine;

namespace Cinecam.EditorTools
{
    public static class ShotSettingsGUI
    {
        /// <summary>Draws a ShotSettings property (call between serializedObject.Update and ApplyModifiedProperties).</summary>
        public static void Draw(SerializedProperty settings)
        {
            var emotion = settings.FindPropertyRelative("Emotion");
            EditorGUILayout.Slider(emotion, EmotionRange.AcceptedMin, EmotionRange.AcceptedMax,
                new GUIContent("Emotion", "E: below 1 relaxed, above 1 tense (0.05 to 3, the range of the director and the shipped G)."));
            EditorGUILayout.PropertyField(settings.FindPropertyRelative("Seed"), new GUIContent("Seed", "Same seed, same trajectory."));
            EditorGUILayout.PropertyField(settings.FindPropertyRelative("InitialCamera"),
                new GUIContent("Initial camera", "Auto: in front of the actor, every joint in view. Manual: the shot's Manual Camera."));
            EditorGUILayout.PropertyField(settings.FindPropertyRelative("AestheticAdjustment"),
                new GUIContent("Aesthetic adjustment (flag 2)", "Move the initial camera onto a rule-of-thirds line: ψ when loaded, else the exact adjuster."));
            var synthesise = settings.FindPropertyRelative("SynthesiseTrajectory");
            EditorGUILayout.PropertyField(synthesise,
                new GUIContent("Synthesise trajectory (flag 1)", "A moving camera from the (adjusted) initial camera. Off: that camera is held."));
            if (!synthesise.boolValue) return;
            EditorGUI.indentLevel++;
            var model = settings.FindPropertyRelative("Model");
            EditorGUILayout.PropertyField(model, new GUIContent("Model", "Generator: the network G(M, E, C0*). Director: the rule-based director."));
            if (model.enumValueIndex == (int)CameraModel.Director)
                EditorGUILayout.PropertyField(settings.FindPropertyRelative("Style"), new GUIContent("Style", "The director's style."));
            EditorGUI.indentLevel--;
        }
    }
}
