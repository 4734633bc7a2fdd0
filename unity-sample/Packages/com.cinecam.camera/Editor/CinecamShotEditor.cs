// Inspector for CinecamShot: the motion source and cameras, the shot settings (ShotSettingsGUI),
// the workflow buttons (Moving Camera Generation, bake, take import/export) and an edit-mode
// preview that scrubs the generated trajectory on the target camera.
using Cinecam.Shots;
using Cinecam.Unity;
using UnityEditor;
using UnityEngine;

namespace Cinecam.EditorTools
{
    [CustomEditor(typeof(CinecamShot))]
    public sealed class CinecamShotEditor : Editor
    {
        float previewTime;

        public override void OnInspectorGUI()
        {
            var shot = (CinecamShot)target;
            serializedObject.Update();
            DrawPropertiesExcluding(serializedObject, "settings");
            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Shot", EditorStyles.boldLabel);
            ShotSettingsGUI.Draw(serializedObject.FindProperty("settings"));
            serializedObject.ApplyModifiedProperties();

            EditorGUILayout.Space();
            if (GUILayout.Button("Moving Camera Generation")) CinecamMenu.Generate(shot);
            using (new EditorGUI.DisabledScope(!CameraTrajectory.HasFrames(shot.trajectory)))
                if (GUILayout.Button("Bake to AnimationClip…")) TakeFiles.Bake(shot);
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button("Import take…")) TakeFiles.Import(shot);
            if (GUILayout.Button("Export take…")) TakeFiles.Export(shot);
            EditorGUILayout.EndHorizontal();
            Preview(shot);
        }

        // Edit-mode preview: moves the target camera (undoably) along the trajectory.
        void Preview(CinecamShot shot)
        {
            if (!CameraTrajectory.HasFrames(shot.trajectory) || shot.trajectory.FrameCount < 2 || shot.targetCamera == null) return;
            var player = shot.targetCamera.GetComponent<TrajectoryPlayer>();
            if (player == null) return;
            EditorGUILayout.Space();
            EditorGUI.BeginChangeCheck();
            float t = EditorGUILayout.Slider("Preview (s)", previewTime, 0f, shot.trajectory.Duration);
            if (!EditorGUI.EndChangeCheck()) return;
            previewTime = t;
            Undo.RecordObject(shot.targetCamera.transform, "Cinecam preview");
            if (player.CinemachineTarget != null) Undo.RecordObject(player.CinemachineTarget.transform, "Cinecam preview");
            player.Seek(t);
            SceneView.RepaintAll();
        }
    }
}
