// Inspector for a Cinecam Clip on a Cinecam Track: the actor (a Cinecam Shot in the scene, resolved
// through the PlayableDirector the Timeline window shows), the shot settings and the Bake button,
// which runs the shot pipeline, stores the trajectory in the clip asset and fits the clip's length
// to it. While the clip is selected the Scene view shows the baked path.
using System;
using Cinecam.Unity;
using UnityEditor;
using UnityEditor.Timeline;
using UnityEngine;
using UnityEngine.Timeline;

namespace Cinecam.EditorTools
{
    [CustomEditor(typeof(CinecamClip))]
    public sealed class CinecamClipEditor : Editor
    {
        public override void OnInspectorGUI()
        {
            var clip = (CinecamClip)target;
            serializedObject.Update();
            EditorGUILayout.PropertyField(serializedObject.FindProperty("actor"), new GUIContent("Actor", "A GameObject with a Cinecam Shot: the motion, lens and manual camera."));
            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Shot", EditorStyles.boldLabel);
            ShotSettingsGUI.Draw(serializedObject.FindProperty("settings"));
            serializedObject.ApplyModifiedProperties();

            EditorGUILayout.Space();
            var director = TimelineEditor.inspectedDirector;
            CinecamShot shot = director != null ? clip.actor.Resolve(director) : null;
            if (shot == null)
                EditorGUILayout.HelpBox("Set Actor to a GameObject with a Cinecam Shot (select the clip in the Timeline window of a PlayableDirector).", MessageType.Warning);
            using (new EditorGUI.DisabledScope(shot == null))
                if (GUILayout.Button(clip.IsBaked ? "Bake shot again" : "Bake shot")) Bake(clip, shot);
            if (clip.IsBaked) EditorGUILayout.HelpBox(clip.bakeReport, MessageType.Info);
            else EditorGUILayout.HelpBox("Not baked yet: the clip moves no camera until it is.", MessageType.Info);
        }

        /// <summary>Bakes <paramref name="clip"/> from <paramref name="shot"/> (undoably) and fits its Timeline clip's length.</summary>
        public static void Bake(CinecamClip clip, CinecamShot shot)
        {
            try
            {
                Undo.RecordObject(clip, "Bake cinecam shot");
                clip.Bake(shot);
                EditorUtility.SetDirty(clip);
                FitLength(clip, TimelineEditor.inspectedAsset);
                TimelineEditor.Refresh(RefreshReason.ContentsModified);
            }
            catch (Exception e) when (e is CinecamException || e is InvalidOperationException || e is NotSupportedException || e is ArgumentException)
            {
                EditorUtility.DisplayDialog("Bake cinecam shot", e.Message, "OK");
            }
        }

        /// <summary>Sets the length of every clip of <paramref name="timeline"/> that plays <paramref name="asset"/> to the baked trajectory's.</summary>
        public static void FitLength(CinecamClip asset, TimelineAsset timeline)
        {
            if (timeline == null || !asset.IsBaked) return;
            foreach (TrackAsset track in timeline.GetOutputTracks())
                foreach (TimelineClip c in track.GetClips())
                    if (c.asset == asset)
                    {
                        Undo.RecordObject(track, "Bake cinecam shot");
                        c.duration = asset.duration;
                        EditorUtility.SetDirty(track);
                    }
        }

        void OnEnable() { SceneView.duringSceneGui += DrawPath; }
        void OnDisable() { SceneView.duringSceneGui -= DrawPath; }

        void DrawPath(SceneView view)
        {
            var clip = target as CinecamClip;
            if (clip == null || !clip.IsBaked || clip.trajectory.FrameCount < 2) return;  // IsBaked: HasFrames
            float[] c = clip.trajectory.Cameras;
            var points = new Vector3[clip.trajectory.FrameCount];
            for (int t = 0; t < points.Length; t++) points[t] = new Vector3(c[6 * t], c[6 * t + 1], c[6 * t + 2]);
            Handles.color = new Color(1f, 0.75f, 0.2f, 1f);
            Handles.DrawPolyLine(points);
        }
    }
}
