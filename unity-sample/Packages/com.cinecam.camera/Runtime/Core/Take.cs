// A take: the actor's motion plus the camera and lens it was shot with, read and written as
// cinecam scene JSON (docs/SCENE_FORMAT.md) so the CLI, Python and C++ tools read the same files.
using System;
using System.Globalization;
using System.Text;

namespace Cinecam.Shots
{
    [Serializable]
    public sealed class Take
    {
        public string Name = "take";
        public float Fps = 30f;
        public float Emotion = 1f;
        /// <summary>FrameCount × 126 floats, joints in Skeleton order.</summary>
        public float[] Frames = new float[0];
        /// <summary>The initial camera [x, y, z, yaw, pitch, roll].</summary>
        public float[] Camera = new float[6];
        public Intrinsics Intrinsics;

        public int FrameCount { get { return Frames.Length / Skeleton.PoseFloats; } }

        public ArraySegment<float> Pose(int frame)
        {
            return new ArraySegment<float>(Frames, frame * Skeleton.PoseFloats, Skeleton.PoseFloats);
        }

        /// <summary>Reads scene JSON through the library's parser (errors name their place).</summary>
        public static Take FromJson(string json, string name)
        {
            using (var scene = Scene.FromJson(json))
                return new Take
                {
                    Name = name, Fps = scene.Fps, Emotion = scene.Emotion, Frames = scene.GetFrames(),
                    Camera = scene.Camera, Intrinsics = scene.Intrinsics,
                };
        }

        static readonly string[] GateFits = { "vertical", "horizontal", "fill", "overscan" };

        /// <summary>Scene JSON; floats are written round-trip exact.</summary>
        public string ToJson()
        {
            if (Frames.Length == 0 || Frames.Length % Skeleton.PoseFloats != 0)
                throw new InvalidOperationException("a take needs T × 126 floats, has " + Frames.Length);
            var s = new StringBuilder(Frames.Length * 10);
            s.Append("{\"format\":\"cinecam-scene\",\"version\":1,\"name\":").Append(Quote(Name));
            s.Append(",\"fps\":").Append(F(Fps)).Append(",\"emotion\":").Append(F(Emotion));
            var i = Intrinsics;
            s.Append(",\"intrinsics\":{\"focal_length_mm\":").Append(F(i.FocalLengthMm))
                .Append(",\"sensor_size_mm\":[").Append(F(i.SensorWidthMm)).Append(',').Append(F(i.SensorHeightMm))
                .Append("],\"resolution_px\":[").Append(i.WidthPx).Append(',').Append(i.HeightPx)
                .Append("],\"gate_fit\":\"").Append(GateFits[(int)i.GateFit])
                .Append("\",\"near_clip_m\":").Append(F(i.NearClipM)).Append('}');
            s.Append(",\"camera\":");
            Floats(s, Camera, 0, 6);
            s.Append(",\"actor\":{\"frames\":[");
            for (int t = 0; t < FrameCount; t++)
            {
                s.Append(t == 0 ? "[" : ",[");
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    if (j > 0) s.Append(',');
                    Floats(s, Frames, t * Skeleton.PoseFloats + 6 * j, 6);
                }
                s.Append(']');
            }
            return s.Append("]}}").ToString();
        }

        static void Floats(StringBuilder s, float[] a, int offset, int count)
        {
            s.Append('[');
            for (int k = 0; k < count; k++) s.Append(k == 0 ? "" : ",").Append(F(a[offset + k]));
            s.Append(']');
        }

        static string F(float f)
        {
            if (float.IsNaN(f) || float.IsInfinity(f)) throw new InvalidOperationException("a take holds a non-finite number");
            return f.ToString("R", CultureInfo.InvariantCulture);
        }

        static string Quote(string text)
        {
            var s = new StringBuilder("\"");
            foreach (char c in text)
            {
                if (c == '"' || c == '\\') s.Append('\\').Append(c);
                else if (c < ' ') s.AppendFormat("\\u{0:x4}", (int)c);
                else s.Append(c);
            }
            return s.Append('"').ToString();
        }
    }
}
