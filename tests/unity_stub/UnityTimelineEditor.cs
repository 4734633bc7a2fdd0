// COMPILE-ONLY STAND-IN for the Timeline package's Editor assembly (Unity.Timeline.Editor,
// namespace UnityEditor.Timeline; see README.md). Every member throws. Never ship or run this.
using System;
using UnityEngine.Playables;
using UnityEngine.Timeline;

namespace UnityEditor.Timeline
{
    public enum RefreshReason { ContentsModified = 1, SceneNeedsUpdate = 2, WindowNeedsRedraw = 4, ContentsAddedOrRemoved = 8 }

    public static class TimelineEditor
    {
        public static PlayableDirector inspectedDirector { get { throw new NotSupportedException("compile-only stand-in"); } }
        public static TimelineAsset inspectedAsset { get { throw new NotSupportedException("compile-only stand-in"); } }
        public static void Refresh(RefreshReason reason) { throw new NotSupportedException("compile-only stand-in"); }
    }
}
