// The reference director live (a native DirectorStream) with settings that can change while it
// runs. The C ABI fixes a stream's emotion, style, seed and shot length when it is made, so a
// change restarts the stream from the camera it returned last: the camera does not jump, the
// director's moves (push-in ease, orbit phase, handheld noise) start again from there.
// Engine-independent; LiveDirectorCamera is its Unity face.
using System;

namespace Cinecam.Shots
{
    public sealed class LiveDirection : IDisposable
    {
        readonly Intrinsics lens;
        readonly float[] start;
        readonly float[] camera = new float[6];
        DirectorStream stream;
        float emotion;
        DirectorStyle style;
        ulong seed;
        float shotDuration;
        bool dirty;

        /// <param name="startCamera">The first shot's camera (6 floats).</param>
        /// <param name="emotion">In <see cref="EmotionRange.Accepted"/> (the stream refuses anything else).</param>
        /// <param name="shotDuration">Expected shot length for the push-in, orbit and crane moves, seconds; 0 for 5 s.</param>
        public LiveDirection(Intrinsics lens, float[] startCamera, float emotion, DirectorStyle style, ulong seed, float shotDuration)
        {
            if (startCamera == null || startCamera.Length != 6) throw new ArgumentException("the start camera is 6 floats", "startCamera");
            this.lens = lens;
            start = (float[])startCamera.Clone();
            Array.Copy(startCamera, camera, 6);
            this.emotion = emotion;
            this.style = style;
            this.seed = seed;
            this.shotDuration = shotDuration;
            stream = new DirectorStream(lens, start, emotion, style, seed, shotDuration);
            applied = new Settings { Emotion = emotion, Style = style, Seed = seed, ShotDuration = shotDuration };
        }

        /// <summary>The camera for the latest frame [x, y, z, yaw, pitch, roll] (the start camera before the first).</summary>
        public float[] Camera { get { return camera; } }

        /// <summary>How many times a settings change restarted the stream.</summary>
        public int Restarts { get; private set; }

        /// <summary>Seconds the camera lags the game's time: one director step.</summary>
        public double Latency { get { return stream.Latency; } }

        /// <summary>Takes effect on the next <see cref="Push"/>, from the current camera.</summary>
        public float Emotion
        {
            get { return emotion; }
            set { if (value != emotion) { emotion = value; dirty = true; } }
        }

        public DirectorStyle Style
        {
            get { return style; }
            set { if (value != style) { style = value; dirty = true; } }
        }

        public ulong Seed
        {
            get { return seed; }
            set { if (value != seed) { seed = value; dirty = true; } }
        }

        public float ShotDuration
        {
            get { return shotDuration; }
            set { if (value != shotDuration) { shotDuration = value; dirty = true; } }
        }

        /// <summary>One game frame: the actor's pose (126 floats) and the seconds since the previous frame; updates
        /// <see cref="Camera"/>. A settings change since the last push first restarts the stream from <see cref="Camera"/>;
        /// if the new settings are refused (CinecamException), the old stream and settings stay.</summary>
        public float[] Push(ArraySegment<float> pose, float dtSeconds)
        {
            if (dirty) Restart(camera);
            stream.Push(new ReadOnlySpan<float>(pose.Array, pose.Offset, pose.Count), dtSeconds, camera);
            return camera;
        }

        /// <summary>A cut: the next push starts a new shot from <paramref name="cameraNow"/> (6 floats), or from the
        /// first shot's start camera when null.</summary>
        public void Cut(float[] cameraNow = null)
        {
            float[] from = cameraNow ?? start;
            if (dirty) Restart(from);
            else stream.Reset(from);
            Array.Copy(from, camera, 6);
        }

        void Restart(float[] from)
        {
            dirty = false;
            DirectorStream next;
            try
            {
                next = new DirectorStream(lens, from, emotion, style, seed, shotDuration);
            }
            catch (CinecamException)
            {
                emotion = applied.Emotion; style = applied.Style; seed = applied.Seed; shotDuration = applied.ShotDuration;
                throw;
            }
            stream.Dispose();
            stream = next;
            applied = new Settings { Emotion = emotion, Style = style, Seed = seed, ShotDuration = shotDuration };
            Restarts++;
        }

        struct Settings { public float Emotion; public DirectorStyle Style; public ulong Seed; public float ShotDuration; }
        Settings applied;

        public void Dispose() { stream.Dispose(); }
    }
}
