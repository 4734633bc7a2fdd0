// Inspector for CinecamShot: emotion, seed, flags and the initial camera, plus the workflow
// buttons (Moving Camera Generation, bake, take import/export).
using Cinecam.Shots;
using Cinecam.Unity;
using UnityEditor;
using UnityEngine;

namespace Cinecam.EditorTools
{
    [CustomEditor(typeof(CinecamShot))]
    public sealed class CinecamShotEditor : Editor
    {
        public override void OnInspectorGUI()
        {
            var shot = (CinecamShot)target;
            DrawDefaultInspector();
            var s = shot.settings;
            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Shot", EditorStyles.boldLabel);
            EditorGUI.BeginChangeCheck();
            float emotion = EditorGUILayout.Slider("Emotion", s.Emotion, 0.1f, 3f);
            int seed = EditorGUILayout.IntField("Seed", s.Seed);
            var initial = (InitialCamera)EditorGUILayout.EnumPopup("Initial camera", s.InitialCamera);
            bool adjust = EditorGUILayout.Toggle("Aesthetic adjustment (flag 2)", s.AestheticAdjustment);
            using (new EditorGUI.DisabledScope(true))
                EditorGUILayout.Toggle("Synthesise trajectory (flag 1)", false);
            EditorGUILayout.HelpBox("Flag 1 needs the generator G, which this cinecam build does not expose yet; "
                + "the shot is the adjusted camera held for the whole take.", MessageType.Info);
            if (EditorGUI.EndChangeCheck())
            {
                Undo.RecordObject(shot, "Cinecam shot settings");
                s.Emotion = emotion;
                s.Seed = seed;
                s.InitialCamera = initial;
                s.AestheticAdjustment = adjust;
                EditorUtility.SetDirty(shot);
            }

            EditorGUILayout.Space();
            if (GUILayout.Button("Moving Camera Generation")) CinecamMenu.Generate(shot);
            using (new EditorGUI.DisabledScope(shot.trajectory == null))
                if (GUILayout.Button("Bake to AnimationClip…")) TakeFiles.Bake(shot);
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button("Import take…")) TakeFiles.Import(shot);
            if (GUILayout.Button("Export take…")) TakeFiles.Export(shot);
            EditorGUILayout.EndHorizontal();
        }
    }
}
