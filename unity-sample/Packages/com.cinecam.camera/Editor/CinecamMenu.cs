// "Moving Camera Generation" on the selected actor: GameObject menu, hierarchy context menu
// and the Animator component's context menu.
using System;
using Cinecam.Unity;
using UnityEditor;
using UnityEngine;

namespace Cinecam.EditorTools
{
    public static class CinecamMenu
    {
        const string Item = "GameObject/Cinecam/Moving Camera Generation";

        [MenuItem(Item, false, 20)]
        static void GenerateForSelection()
        {
            var actor = Selection.activeGameObject;
            var shot = actor.GetComponent<CinecamShot>();
            if (shot == null)
            {
                shot = Undo.AddComponent<CinecamShot>(actor);
                shot.animator = actor.GetComponent<Animator>();
                shot.targetCamera = Camera.main;
                if (shot.animator != null && shot.clip == null && shot.animator.runtimeAnimatorController != null
                    && shot.animator.runtimeAnimatorController.animationClips.Length > 0)
                    shot.clip = shot.animator.runtimeAnimatorController.animationClips[0];
            }
            Generate(shot);
        }

        [MenuItem(Item, true)]
        static bool CanGenerate()
        {
            var actor = Selection.activeGameObject;
            return actor != null && (actor.GetComponent<Animator>() != null || actor.GetComponent<CinecamShot>() != null);
        }

        [MenuItem("CONTEXT/Animator/Moving Camera Generation")]
        static void GenerateFromAnimator(MenuCommand command)
        {
            Selection.activeGameObject = ((Animator)command.context).gameObject;
            GenerateForSelection();
        }

        /// <summary>Runs the shot and reports failures (native status and message) in a dialog.</summary>
        public static void Generate(CinecamShot shot)
        {
            try
            {
                if (shot.targetCamera != null) Undo.RecordObject(shot.targetCamera.transform, "Moving Camera Generation");
                Undo.RecordObject(shot, "Moving Camera Generation");
                shot.Generate();
                EditorUtility.SetDirty(shot);
            }
            catch (Exception e) when (e is CinecamException || e is InvalidOperationException || e is NotSupportedException || e is ArgumentException)
            {
                EditorUtility.DisplayDialog("Moving Camera Generation", e.Message, "OK");
            }
        }
    }
}
