// COMPILE-ONLY STAND-IN for the Timeline package's runtime assembly (Unity.Timeline, namespace
// UnityEngine.Timeline; see README.md): the used surface with Timeline's signatures; every member
// throws. Never ship or run this.
using System;
using System.Collections.Generic;
using UnityEngine.Playables;

namespace UnityEngine.Timeline
{
    static class StandIn
    {
        public static Exception Fail() { return new NotSupportedException("compile-only stand-in for Unity.Timeline"); }
    }

    [Flags]
    public enum ClipCaps { None = 0, Looping = 1, Extrapolation = 2, ClipIn = 4, SpeedMultiplier = 8, Blending = 16, AutoScale = 32, All = -1 }

    public interface ITimelineClipAsset { ClipCaps clipCaps { get; } }

    // In the engine (UnityEngine.CoreModule) in Unity; here with Timeline's types for brevity.
    public interface IPropertyCollector
    {
        void AddFromName<T>(GameObject obj, string name) where T : Component;
    }

    public sealed class TimelineClip
    {
        public Object asset { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public double start { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public double duration { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public double clipIn { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
        public string displayName { get { throw StandIn.Fail(); } set { throw StandIn.Fail(); } }
    }

    public abstract class TrackAsset : PlayableAsset
    {
        public override Playable CreatePlayable(PlayableGraph graph, GameObject go) { throw StandIn.Fail(); }
        public virtual Playable CreateTrackMixer(PlayableGraph graph, GameObject go, int inputCount) { throw StandIn.Fail(); }
        public virtual void GatherProperties(PlayableDirector director, IPropertyCollector driver) { throw StandIn.Fail(); }
        public IEnumerable<TimelineClip> GetClips() { throw StandIn.Fail(); }
        public TimelineClip CreateClip<T>() where T : ScriptableObject, IPlayableAsset { throw StandIn.Fail(); }
    }

    public class TimelineAsset : PlayableAsset
    {
        public override Playable CreatePlayable(PlayableGraph graph, GameObject go) { throw StandIn.Fail(); }
        public IEnumerable<TrackAsset> GetOutputTracks() { throw StandIn.Fail(); }
        public T CreateTrack<T>(TrackAsset parent, string name) where T : TrackAsset, new() { throw StandIn.Fail(); }
    }

    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
    public class TrackClipTypeAttribute : Attribute { public TrackClipTypeAttribute(Type clipClass) { } }

    [AttributeUsage(AttributeTargets.Class)]
    public class TrackBindingTypeAttribute : Attribute { public TrackBindingTypeAttribute(Type type) { } }

    [AttributeUsage(AttributeTargets.Class)]
    public class TrackColorAttribute : Attribute { public TrackColorAttribute(float r, float g, float b) { } }
}
