// The networks in the Unity package: loading ψ and G (the trained weights compiled into the
// library when it has them, else a weight file, else none: the shot then falls back to the exact
// adjuster and refuses flag 1), and the live mode, G frame by frame through a GeneratorStream.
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

    /// <summary>Live mode: feed the actor's current pose every game frame with the elapsed time; one pose is
    /// pushed into G's stream per 30 fps model frame (the first at time 0) and Camera holds the latest camera.
    /// The stream's cameras equal Generator.Generate on the pushed poses. One thread at a time.</summary>
    public sealed class LiveGeneration : IDisposable
    {
        public const float ModelFps = 30f;
        readonly GeneratorStream stream;
        readonly float[] camera = new float[6];
        double elapsed;
        int pushed;

        /// <param name="startCamera">Already adjusted (ψ or the exact adjuster), 6 floats.</param>
        public LiveGeneration(Generator generator, float[] startCamera, float emotion, ulong seed)
        {
            stream = generator.CreateStream(startCamera, emotion, seed);
            Array.Copy(startCamera, camera, 6);
        }

        /// <summary>The latest camera [x, y, z, yaw, pitch, roll] (the start camera before the first frame).</summary>
        public float[] Camera { get { return camera; } }

        /// <summary>Model frames pushed so far.</summary>
        public int Frames { get { return pushed; } }

        /// <summary>Advances by <paramref name="dtSeconds"/> with <paramref name="pose"/> (126 floats); returns
        /// whether a model frame was due and pushed (Camera changed).</summary>
        public bool Advance(float dtSeconds, ArraySegment<float> pose)
        {
            if (!(dtSeconds >= 0) || float.IsInfinity(dtSeconds)) throw new ArgumentOutOfRangeException("dtSeconds", "must be finite and >= 0");
            if (pushed > 0) elapsed += dtSeconds;
            int due = (int)Math.Floor(elapsed * ModelFps + 1e-6) + 1;
            bool any = false;
            for (; pushed < due; pushed++, any = true)
                stream.Push(new ReadOnlySpan<float>(pose.Array, pose.Offset, pose.Count), camera);
            return any;
        }

        /// <summary>Starts a new shot from the same start camera, emotion and seed.</summary>
        public void Reset()
        {
            stream.Reset();
            elapsed = 0;
            pushed = 0;
        }

        public void Dispose() { stream.Dispose(); }
    }
}
