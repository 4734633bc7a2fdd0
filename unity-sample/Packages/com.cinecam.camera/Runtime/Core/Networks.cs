// The networks in the Unity package: loading ψ and G (the trained weights compiled into the
// library when it has them, else a weight file, else none: the shot then falls back to the exact
// adjuster and refuses flag 1), and the live mode, G at any game frame rate through a GeneratorLiveStream.
using System;

namespace Cinecam.Shots
{
    public static class Networks
    {
        /// <summary>The embedded trained G, else G from <paramref name="weightsPath"/> (null or "" for none), else null.
        /// A weight file that fails to load throws (CinecamException names the problem).</summary>
        public static Generator LoadGenerator(string weightsPath)
        {
            try { return Generator.Default(); }
            catch (CinecamException e) when (e.Status == Status.NotAvailable) { }
            return string.IsNullOrEmpty(weightsPath) ? null : Generator.FromFile(weightsPath);
        }

        /// <summary>The embedded trained ψ, else ψ from <paramref name="weightsPath"/>, else null (use the exact adjuster).</summary>
        public static Adjustor LoadAdjustor(string weightsPath)
        {
            try { return Adjustor.Default(); }
            catch (CinecamException e) when (e.Status == Status.NotAvailable) { }
            return string.IsNullOrEmpty(weightsPath) ? null : Adjustor.FromFile(weightsPath);
        }
    }

    /// <summary>Live mode: feed the actor's current pose every game frame with the elapsed time. G runs at 30 fps
    /// inside a GeneratorLiveStream, which resamples the poses to G's frames and returns, every game frame, the
    /// camera on a C1 spline through G's cameras for that frame's time, one model step (1/30 s) late, so a 60 or
    /// 144 fps game gets a smooth camera rather than one held between G's frames (docs/LIVE.md). The emotion and seed
    /// may change while it runs: the C ABI fixes them per stream, so the next frame restarts G from the camera shown
    /// last (no jump; G's motion starts again from there). One thread at a time.</summary>
    public sealed class LiveGeneration : IDisposable
    {
        public const float ModelFps = 30f;
        readonly Generator generator;
        readonly float[] start;
        readonly float[] camera = new float[6];
        GeneratorLiveStream stream;
        float emotion, appliedEmotion;
        ulong seed, appliedSeed;
        bool dirty;
        double elapsed;
        int stepped;

        /// <param name="generator">Kept for restarts when the emotion or seed changes: dispose it after this.</param>
        /// <param name="startCamera">Already adjusted (ψ or the exact adjuster), 6 floats.</param>
        /// <param name="emotion">In <see cref="EmotionRange.Of"/>(generator).</param>
        public LiveGeneration(Generator generator, float[] startCamera, float emotion, ulong seed)
        {
            if (generator == null) throw new ArgumentNullException("generator");
            if (startCamera == null || startCamera.Length != 6) throw new ArgumentException("the start camera is 6 floats", "startCamera");
            this.generator = generator;
            start = (float[])startCamera.Clone();
            stream = generator.CreateLiveStream(start, emotion, seed);
            Array.Copy(startCamera, camera, 6);
            this.emotion = appliedEmotion = emotion;
            this.seed = appliedSeed = seed;
        }

        /// <summary>The camera for the latest game frame [x, y, z, yaw, pitch, roll] (the start camera before the first).</summary>
        public float[] Camera { get { return camera; } }

        /// <summary>G's frames stepped so far in this shot (one per 1/30 s of game time, the first at time 0); a restart
        /// for a new emotion or seed starts a new shot.</summary>
        public int Frames { get { return stepped; } }

        /// <summary>How many times an emotion or seed change restarted G.</summary>
        public int Restarts { get; private set; }

        /// <summary>Seconds the camera lags the game's time: one G step.</summary>
        public double Latency { get { return stream.Latency; } }

        /// <summary>Takes effect on the next <see cref="Advance"/>, which restarts G from <see cref="Camera"/>.</summary>
        public float Emotion
        {
            get { return emotion; }
            set { if (value != emotion) { emotion = value; dirty = true; } }
        }

        /// <summary>Takes effect on the next <see cref="Advance"/>, as <see cref="Emotion"/>.</summary>
        public ulong Seed
        {
            get { return seed; }
            set { if (value != seed) { seed = value; dirty = true; } }
        }

        /// <summary>Advances by <paramref name="dtSeconds"/> (ignored on the first frame) with <paramref name="pose"/>
        /// (126 floats) and updates Camera; returns whether the camera changed (false only for a paused frame,
        /// dt = 0). A gap over 0.5 s restarts G from the camera last shown. After an emotion or seed change the frame
        /// restarts G from Camera first; if G refuses the new value (CinecamException), the old stream and values stay.</summary>
        public bool Advance(float dtSeconds, ArraySegment<float> pose)
        {
            if (!(dtSeconds >= 0) || float.IsInfinity(dtSeconds)) throw new ArgumentOutOfRangeException("dtSeconds", "must be finite and >= 0");
            if (dirty) Restart();
            bool first = stepped == 0;
            if (!first && dtSeconds == 0f) return false;
            stream.Push(new ReadOnlySpan<float>(pose.Array, pose.Offset, pose.Count), dtSeconds, camera);
            if (first || dtSeconds > 0.5f)
            {
                elapsed = 0;
                stepped = 1;
            }
            else
            {
                elapsed += dtSeconds;
                stepped = (int)Math.Floor(elapsed * ModelFps + 1e-6) + 1;
            }
            return true;
        }

        void Restart()
        {
            dirty = false;
            GeneratorLiveStream next;
            try
            {
                next = generator.CreateLiveStream(camera, emotion, seed);
            }
            catch (CinecamException)
            {
                emotion = appliedEmotion;
                seed = appliedSeed;
                throw;
            }
            stream.Dispose();
            stream = next;
            appliedEmotion = emotion;
            appliedSeed = seed;
            elapsed = 0;
            stepped = 0;
            Restarts++;
        }

        /// <summary>A cut: the next frame starts a new shot from the first start camera (current emotion and seed).</summary>
        public void Reset()
        {
            if (dirty)
            {
                Array.Copy(start, camera, 6);
                Restart();
            }
            else
            {
                stream.Reset(start);
                Array.Copy(start, camera, 6);
            }
            elapsed = 0;
            stepped = 0;
        }

        public void Dispose() { stream.Dispose(); }
    }
}
