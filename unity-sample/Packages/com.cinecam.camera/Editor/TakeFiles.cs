// Takes in and out as cinecam scene JSON, and the trajectory baked to an .anim asset.
using System.IO;
using Cinecam.Shots;
using Cinecam.Unity;
using UnityEditor;
using UnityEngine;

namespace Cinecam.EditorTools
{
    public static class TakeFiles
    {
        public static void Export(CinecamShot shot)
        {
            string path = EditorUtility.SaveFilePanel("Export take as cinecam scene JSON", "", shot.name + ".json", "json");
            if (string.IsNullOrEmpty(path)) return;
            try
            {
                Take take = shot.CurrentTake();
                take.Emotion = shot.settings.Emotion;
                File.WriteAllText(path, take.ToJson());
            }
            catch (System.Exception e)
            {
                EditorUtility.DisplayDialog("Export take", e.Message, "OK");
            }
        }

        public static void Import(CinecamShot shot)
        {
            string path = EditorUtility.OpenFilePanel("Import a cinecam scene JSON take", "", "json");
            if (string.IsNullOrEmpty(path)) return;
            try
            {
                Take take = Take.FromJson(File.ReadAllText(path), Path.GetFileNameWithoutExtension(path));
                Undo.RecordObject(shot, "Import take");
                shot.importedTake = take;
                shot.useImportedTake = true;
                shot.fps = take.Fps;
                shot.settings.Emotion = take.Emotion;
                shot.settings.ManualCamera = (float[])take.Camera.Clone();
                if (shot.manualCamera != null)
                {
                    Undo.RecordObject(shot.manualCamera.transform, "Import take");
                    UnityConvert.Apply(take.Camera, shot.manualCamera.transform);
                    UnityConvert.Apply(take.Intrinsics, shot.manualCamera);
                }
                EditorUtility.SetDirty(shot);
            }
            catch (CinecamException e)
            {
                EditorUtility.DisplayDialog("Import take", e.NativeMessage, "OK");
            }
        }

        public static void Bake(CinecamShot shot)
        {
            string path = EditorUtility.SaveFilePanelInProject("Bake camera trajectory", shot.name + "_camera", "anim", "Where to save the clip");
            if (string.IsNullOrEmpty(path)) return;
            AssetDatabase.CreateAsset(TrajectoryClipBaker.Bake(shot.trajectory, Path.GetFileNameWithoutExtension(path)), path);
            AssetDatabase.SaveAssets();
        }
    }
}
