// The cinecam sample: Cinecam ▸ Build Sample Scene makes the scene of the package's
// Documentation~ from the example take shipped beside this script (Takes/standing_talk.json);
// Cinecam ▸ Add Sample Timeline adds a Timeline that plays two baked cinecam clips on the shot
// camera (G at a calm emotion, then the director's push-in at a tense one, blended).
using System.IO;
using System.Linq;
using Cinecam.Shots;
using Cinecam.Unity;
using UnityEditor;
using UnityEngine;
using UnityEngine.Playables;
using UnityEngine.Timeline;

namespace Cinecam.Sample
{
    public static class SampleScene
    {
        /// <summary>The example take, wherever the sample was imported to (found by name and folder).</summary>
        static string TakePath()
        {
            return AssetDatabase.FindAssets("standing_talk")
                .Select(AssetDatabase.GUIDToAssetPath)
                .FirstOrDefault(p => p.EndsWith("/Takes/standing_talk.json"));
        }

        [MenuItem("Cinecam/Build Sample Scene")]
        static void Build()
        {
            string path = TakePath();
            if (path == null)
            {
                EditorUtility.DisplayDialog("Cinecam sample", "Takes/standing_talk.json is missing from the imported sample; import it again from the Package Manager.", "OK");
                return;
            }
            var take = Take.FromJson(File.ReadAllText(path), "standing_talk");

            var rough = new GameObject("Rough Camera").AddComponent<Camera>();
            UnityConvert.Apply(take.Camera, rough.transform);
            UnityConvert.Apply(take.Intrinsics, rough);
            rough.enabled = false;

            var shotCamera = new GameObject("Shot Camera").AddComponent<Camera>();
            UnityConvert.Apply(take.Intrinsics, shotCamera);

            var actor = new GameObject("Actor");
            var shot = actor.AddComponent<CinecamShot>();
            shot.importedTake = take;
            shot.useImportedTake = true;
            shot.fps = take.Fps;
            shot.settings.Emotion = take.Emotion;
            shot.settings.InitialCamera = InitialCamera.Manual;
            shot.manualCamera = rough;
            shot.targetCamera = shotCamera;
            actor.AddComponent<TakePuppet>();
            foreach (var o in new Object[] { rough.gameObject, shotCamera.gameObject, actor })
                Undo.RegisterCreatedObjectUndo(o, "Build cinecam sample scene");
            Selection.activeGameObject = actor;
        }

        [MenuItem("Cinecam/Add Sample Timeline")]
        static void AddTimeline()
        {
            var actor = GameObject.Find("Actor");
            var shotCamera = GameObject.Find("Shot Camera");
            CinecamShot shot = actor != null ? actor.GetComponent<CinecamShot>() : null;
            if (shot == null || shotCamera == null)
            {
                EditorUtility.DisplayDialog("Cinecam sample", "Build the sample scene first (Cinecam ▸ Build Sample Scene).", "OK");
                return;
            }
            string folder = Path.GetDirectoryName(Path.GetDirectoryName(TakePath() ?? "Assets/x/x")).Replace('\\', '/');
            var timeline = ScriptableObject.CreateInstance<TimelineAsset>();
            AssetDatabase.CreateAsset(timeline, AssetDatabase.GenerateUniqueAssetPath(folder + "/Cinecam Sample.playable"));

            var go = new GameObject("Cinecam Timeline");
            var director = go.AddComponent<PlayableDirector>();
            director.playableAsset = timeline;
            var track = timeline.CreateTrack<CinecamTrack>(null, "Cinecam");
            director.SetGenericBinding(track, shotCamera);

            // G, relaxed, for the first half; the director pushing in, tense, from 2 s, blended over 0.5 s.
            var calm = new ShotSettings { Emotion = 0.6f, Seed = 1, SynthesiseTrajectory = true, Model = CameraModel.Generator, InitialCamera = InitialCamera.Manual };
            var tense = new ShotSettings { Emotion = 2f, Seed = 2, SynthesiseTrajectory = true, Model = CameraModel.Director, Style = DirectorStyle.PushIn, InitialCamera = InitialCamera.Manual };
            TimelineClip first = AddClip(track, director, shot, calm, "G, E = 0.6");
            TimelineClip second = AddClip(track, director, shot, tense, "Director push-in, E = 2");
            first.duration = System.Math.Min(first.duration, 2.5);
            second.start = 2.0;
            second.clipIn = 2.0;  // the clip's local time is the take's time, as the puppet's
            second.duration = System.Math.Max(0.5, second.duration - 2.0);

            // The Timeline drives the shot camera now: its Trajectory Player (kept for the inspector's
            // preview) does not start on Play.
            var player = shotCamera.GetComponent<TrajectoryPlayer>();
            if (player == null) player = shotCamera.AddComponent<TrajectoryPlayer>();
            player.playOnStart = false;
            EditorUtility.SetDirty(timeline);
            AssetDatabase.SaveAssets();
            Undo.RegisterCreatedObjectUndo(go, "Add cinecam sample timeline");
            Selection.activeGameObject = go;
        }

        static TimelineClip AddClip(TrackAsset track, PlayableDirector director, CinecamShot shot, ShotSettings settings, string name)
        {
            TimelineClip clip = track.CreateClip<CinecamClip>();
            clip.displayName = name;
            var asset = (CinecamClip)clip.asset;
            asset.settings = settings;
            asset.actor.exposedName = GUID.Generate().ToString();
            director.SetReferenceValue(asset.actor.exposedName, shot);
            try
            {
                asset.Bake(shot);
            }
            catch (System.NotSupportedException e)
            {
                // No G in this build: the director, steady, instead.
                Debug.LogWarning("cinecam sample: " + e.Message + "; using the director instead");
                settings.Model = CameraModel.Director;
                asset.Bake(shot);
            }
            clip.duration = asset.duration;
            EditorUtility.SetDirty(asset);
            return clip;
        }
    }
}
