// The emotion E every camera model takes (below 1 relaxed, above 1 tense): the range the library
// accepts, the narrower range a G weight file may declare, and a guard that clamps an out-of-range
// value with one warning instead of letting every frame's call fail. Engine-independent.
using System;
using System.Globalization;
using System.Text.RegularExpressions;

namespace Cinecam.Shots
{
    /// <summary>An emotion range [Min, Max].</summary>
    public struct EmotionRange
    {
        /// <summary>The smallest emotion the director and the networks accept (include/cinecam.h, src/limits.rs).</summary>
        public const float AcceptedMin = 0.05f;
        /// <summary>The largest emotion the director and the networks accept.</summary>
        public const float AcceptedMax = 3f;

        public readonly float Min, Max;

        public EmotionRange(float min, float max)
        {
            if (!(min < max)) throw new ArgumentException("an emotion range needs min < max");
            Min = min;
            Max = max;
        }

        /// <summary>What the director (and any G without an emotion_range in its metadata) accepts: 0.05 to 3.</summary>
        public static EmotionRange Accepted { get { return new EmotionRange(AcceptedMin, AcceptedMax); } }

        static readonly Regex RangeJson = new Regex(
            "\"emotion_range\"\\s*:\\s*\\[\\s*([-+0-9.eE]+)\\s*,\\s*([-+0-9.eE]+)\\s*\\]", RegexOptions.CultureInvariant);

        /// <summary>The "emotion_range" [lo, hi] of a weight file's metadata JSON (Generator.MetadataJson), or
        /// <see cref="Accepted"/> when the metadata has none (the library treats a missing range the same way).</summary>
        public static EmotionRange FromMetadata(string metadataJson)
        {
            var m = metadataJson == null ? null : RangeJson.Match(metadataJson);
            float lo, hi;
            if (m == null || !m.Success
                || !float.TryParse(m.Groups[1].Value, NumberStyles.Float, CultureInfo.InvariantCulture, out lo)
                || !float.TryParse(m.Groups[2].Value, NumberStyles.Float, CultureInfo.InvariantCulture, out hi)
                || !(lo < hi))
                return Accepted;
            // The library refuses a file whose range is not inside the accepted one; stay inside it too.
            return new EmotionRange(Math.Max(lo, AcceptedMin), Math.Min(hi, AcceptedMax));
        }

        /// <summary>The range <paramref name="generator"/> accepts (its metadata's emotion_range).</summary>
        public static EmotionRange Of(Generator generator)
        {
            if (generator == null) throw new ArgumentNullException("generator");
            return FromMetadata(generator.MetadataJson);
        }

        public bool Contains(float emotion) { return emotion >= Min && emotion <= Max; }

        /// <summary>The nearest value in the range; NaN becomes the neutral 1 (clamped).</summary>
        public float Clamp(float emotion)
        {
            if (float.IsNaN(emotion)) emotion = 1f;
            return Math.Max(Min, Math.Min(Max, emotion));
        }

        public override string ToString()
        {
            return string.Format(CultureInfo.InvariantCulture, "{0} <= E <= {1}", Min, Max);
        }
    }

    /// <summary>Clamps an emotion into a range and reports the first out-of-range value once (again only after
    /// the value has been back in range), so a component fed a bad value warns once rather than failing every frame.</summary>
    public sealed class EmotionGuard
    {
        readonly Action<string> warn;
        bool warned;

        /// <param name="warn">Called with the message the first time a value is out of range (e.g. Debug.LogWarning).</param>
        public EmotionGuard(Action<string> warn)
        {
            if (warn == null) throw new ArgumentNullException("warn");
            this.warn = warn;
        }

        /// <summary>Whether the last value given to <see cref="Apply"/> was out of range.</summary>
        public bool Clamped { get; private set; }

        /// <summary><paramref name="emotion"/>, clamped into <paramref name="range"/>; <paramref name="who"/> names the value in the warning.</summary>
        public float Apply(float emotion, EmotionRange range, string who)
        {
            if (range.Contains(emotion))
            {
                Clamped = false;
                warned = false;
                return emotion;
            }
            float clamped = range.Clamp(emotion);
            Clamped = true;
            if (!warned)
            {
                warned = true;
                warn(string.Format(CultureInfo.InvariantCulture, "cinecam: {0}: emotion {1} is outside {2}; using {3}", who, emotion, range, clamped));
            }
            return clamped;
        }
    }
}
