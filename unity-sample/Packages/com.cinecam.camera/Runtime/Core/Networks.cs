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
    /// 144 fps game gets a smooth camera rather than one held between G's frames (docs/LIVE.md). One thread at a time.</summary>
    public sealed class LiveGeneration : IDisposable
    {
        public const float ModelFps = 30f;
        readonly GeneratorLiveStream stream;
        readonly float[] camera = new float[6];
        double elapsed;
        int stepped;

        /// <param name="startCamera">Already adjusted (ψ or the exact adjuster), 6 floats.</param>
        public LiveGeneration(Generator generator, float[] startCamera, float emotion, ulong seed)
        {
            stream = generator.CreateLiveStream(startCamera, emotion, seed);
            Array.Copy(startCamera, camera, 6);
        }

        /// <summary>The camera for the latest game frame [x, y, z, yaw, pitch, roll] (the start camera before the first).</summary>
        public float[] Camera { get { return camera; } }

        /// <summary>G's frames stepped so far in this shot (one per 1/30 s of game time, the first at time 0).</summary>
        public int Frames { get { return stepped; } }

        /// <summary>Seconds the camera lags the game's time: one G step.</summary>
        public double Latency { get { return stream.Latency; } }

        /// <summary>Advances by <paramref name="dtSeconds"/> (ignored on the first frame) with <paramref name="pose"/>
        /// (126 floats) and updates Camera; returns whether the camera changed (false only for a paused frame,
        /// dt = 0). A gap over 0.5 s restarts G from the camera last shown.</summary>
        public bool Advance(float dtSeconds, ArraySegment<float> pose)
        {
            if (!(dtSeconds >= 0) || float.IsInfinity(dtSeconds)) throw new ArgumentOutOfRangeException("dtSeconds", "must be finite and >= 0");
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

        /// <summary>A cut: the next frame starts a new shot from the start camera, emotion and seed.</summary>
        public void Reset()
        {
            stream.Reset();
            elapsed = 0;
            stepped = 0;
        }

        public void Dispose() { stream.Dispose(); }
    }
}
