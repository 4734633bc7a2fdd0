// Builds the sample scene described in unity-sample/README.md from the example take that
// scripts/build-unity-plugin.sh copies to Assets/CinecamSample/Takes/.
using System.IO;
using Cinecam.Shots;
using Cinecam.Unity;
using UnityEditor;
using UnityEngine;

namespace Cinecam.Sample
{
    public static class SampleScene
    {
        const string TakePath = "Assets/CinecamSample/Takes/standing_talk.json";

        [MenuItem("Cinecam/Build Sample Scene")]
        static void Build()
        {
            if (!File.Exists(TakePath))
            {
                EditorUtility.DisplayDialog("Cinecam sample", TakePath + " is missing; run scripts/build-unity-plugin.sh", "OK");
                return;
            }
            var take = Take.FromJson(File.ReadAllText(TakePath), "standing_talk");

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
            Selection.activeGameObject = actor;
        }
    }
}
