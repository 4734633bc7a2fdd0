// The networks (ψ Adjustor, G Generator, GeneratorStream) against the real cdylib, on untrained
// weight files from $CINECAM_TEST_WEIGHTS: loading, determinism, batch = per shot, stream =
// generate, errors with the native status and message, threads, handle lifetimes.
using System;
using System.IO;
using System.Linq;
using System.Threading;
using Cinecam.Native;

namespace Cinecam.Tests
{
    public static class NetworkTests
    {
        static Scene Load(string name) { return Scene.FromJson(File.ReadAllText(Paths.Example(name))); }

        static Generator G() { return Generator.FromFile(Paths.Weights("g.safetensors")); }

        static Adjustor Psi() { return Adjustor.FromFile(Paths.Weights("psi.safetensors")); }

        static bool Bits(float[] a, float[] b)
        {
            if (a.Length != b.Length) return false;
            for (int i = 0; i < a.Length; i++)
                if (BitConverter.ToInt32(BitConverter.GetBytes(a[i]), 0) != BitConverter.ToInt32(BitConverter.GetBytes(b[i]), 0)) return false;
            return true;
        }

        static float MaxDiff(float[] a, float[] b) { return a.Zip(b, (x, y) => Math.Abs(x - y)).Max(); }

        [Test]
        static void DefaultsAreNotAvailableOrLoad()
        {
            try
            {
                using (var g = Generator.Default()) Assert.True(g.MetadataJson.Contains("\"model\":\"g\""), "an embedded G is a G");
            }
            catch (CinecamException e)
            {
                Assert.Equal(Status.NotAvailable, e.Status, "status of a build without a trained G");
                Assert.True(e.NativeMessage.Contains("no trained"), "message: " + e.NativeMessage);
            }
            try
            {
                using (var a = Adjustor.Default()) Assert.True(a.MetadataJson.Contains("\"model\":\"psi\""), "an embedded ψ is a ψ");
            }
            catch (CinecamException e)
            {
                Assert.Equal(Status.NotAvailable, e.Status, "status of a build without a trained ψ");
                Assert.True(e.NativeMessage.Contains("no trained"), "message: " + e.NativeMessage);
            }
        }

        [Test]
        static void WeightFilesLoadFromPathOrBytesWithMetadata()
        {
            using (var scene = Load("standing_talk"))
            using (var g = G())
            using (var g2 = Generator.FromBytes(File.ReadAllBytes(Paths.Weights("g.safetensors"))))
            using (var psi = Psi())
            {
                Assert.True(g.MetadataJson.Contains("\"model\":\"g\"") && g.MetadataJson.Contains("\"trained\":false"), "G metadata: " + g.MetadataJson);
                Assert.True(psi.MetadataJson.Contains("\"model\":\"psi\""), "ψ metadata: " + psi.MetadataJson);
                var frames = scene.GetFrames();
                Assert.True(Bits(g.Generate(scene.Intrinsics, frames, 1.5f, scene.Camera, 42), g2.Generate(scene.Intrinsics, frames, 1.5f, scene.Camera, 42)),
                    "the same weights from a path and from bytes generate the same cameras");
            }
        }

        [Test]
        static void GenerateIsDeterministicPerSeedWithConstantOrPerFrameEmotion()
        {
            using (var scene = Load("standing_talk"))
            using (var g = G())
            using (var psi = Psi())
            {
                var frames = scene.GetFrames();
                var i = scene.Intrinsics;
                var a = g.Generate(i, frames, 1.5f, scene.Camera, 42);
                Assert.Equal(scene.FrameCount * 6, a.Length, "T x 6 floats");
                Assert.True(a.All(v => !float.IsNaN(v) && !float.IsInfinity(v)), "finite cameras");
                Assert.True(Bits(a, g.Generate(i, frames, 1.5f, scene.Camera, 42)), "same seed, same bits");
                Assert.True(!Bits(a, g.Generate(i, frames, 1.5f, scene.Camera, 43)), "another seed samples other cameras");
                var perFrame = Enumerable.Repeat(1.5f, scene.FrameCount).ToArray();
                Assert.True(MaxDiff(a, g.Generate(i, frames, perFrame, scene.Camera, 42)) <= 1e-5f, "a constant per-frame emotion equals the constant");
                var rising = Enumerable.Range(0, scene.FrameCount).Select(t => 0.5f + 2f * t / scene.FrameCount).ToArray();
                Assert.Equal(a.Length, g.Generate(i, frames, rising, scene.Camera, 42).Length, "per-frame emotion");
                var exact = g.Generate(i, frames, 1.5f, scene.Camera, 42, adjust: true);
                var raw = g.Generate(i, frames, 1.5f, scene.Camera, 42, adjust: false);
                var byPsi = g.Generate(i, frames, 1.5f, scene.Camera, 42, adjust: true, adjustor: psi);
                Assert.True(Bits(a, exact), "adjust defaults to true");
                Assert.True(!Bits(exact, raw), "the adjust flag moves the start camera");
                Assert.Equal(a.Length, byPsi.Length, "ψ as the adjustor");
                // With adjust off, the start camera is the one given: equal to the exact adjuster's result adjusted first by hand.
                using (var exactAdjustor = new ExactAdjustor())
                {
                    AdjustReport r;
                    var start = exactAdjustor.Adjust(i, scene.Camera, frames.Take(126).ToArray(), out r);
                    Assert.True(Bits(exact, g.Generate(i, frames, 1.5f, start, 42, adjust: false)), "adjust = exact adjuster, then G");
                    AdjustReport pr;
                    var psiStart = psi.Adjust(i, scene.Camera, frames.Take(126).ToArray(), out pr);
                    Assert.True(Bits(byPsi, g.Generate(i, frames, 1.5f, psiStart, 42, adjust: false)), "adjust with ψ = ψ, then G");
                }
                var into = new float[a.Length];
                g.GenerateInto(i, frames, new[] { 1.5f }, scene.Camera, into, 42);
                Assert.True(Bits(a, into), "GenerateInto");
            }
        }

        [Test]
        static void Bf16GeneratorIsANewHandleCloseToF32()
        {
            using (var scene = Load("standing_talk"))
            using (var g = G())
            using (var half = g.WithPrecision(Precision.Bf16))
            {
                var frames = scene.GetFrames();
                var a = g.Generate(scene.Intrinsics, frames, 1.5f, scene.Camera, 3);
                var b = half.Generate(scene.Intrinsics, frames, 1.5f, scene.Camera, 3);
                Assert.True(MaxDiff(a, b) <= 5e-3f, "bf16 within 5e-3 of f32, got " + MaxDiff(a, b));
                var e = Assert.Throws<CinecamException>(() => half.WithPrecision(Precision.F32), "f32 from bf16");
                Assert.True(e.Message.Contains("bf16 already"), e.Message);
            }
        }

        [Test]
        static void BatchEqualsShotByShotWithSeedPlusK()
        {
            using (var g = G())
            {
                var shots = new[] { "standing_talk", "walking_past", "sitting" }.Select(Load).ToList();
                int frames = shots.Min(s => s.FrameCount);
                var i = shots[0].Intrinsics;
                var motion = shots.SelectMany(s => s.GetFrames().Take(frames * 126)).ToArray();
                var emotions = new[] { 0.5f, 1.5f, 2.5f };
                var cameras = shots.SelectMany(s => s.Camera).ToArray();
                foreach (int threads in new[] { 0, 1, 2, 3 })
                {
                    var batch = g.GenerateBatch(i, frames, motion, emotions, cameras, 7, threads: threads);
                    Assert.Equal(3 * frames * 6, batch.Length, "batch x frames x 6");
                    for (int k = 0; k < 3; k++)
                    {
                        var one = g.Generate(i, new ReadOnlySpan<float>(motion, k * frames * 126, frames * 126), emotions[k], shots[k].Camera, 7 + (ulong)k);
                        Assert.True(Bits(one, batch.Skip(k * frames * 6).Take(frames * 6).ToArray()), "shot " + k + " with " + threads + " threads");
                    }
                }
                var e = Assert.Throws<CinecamException>(() => g.GenerateBatch(i, frames, motion, emotions, cameras.Take(12).ToArray()), "2 cameras for 3 shots");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("cameras"), e.NativeMessage);
                Assert.Equal(0, g.GenerateBatch(i, frames, new float[0], new float[0], new float[0]).Length, "an empty batch");
            }
        }

        [Test]
        static void StreamEqualsGenerateAndOutlivesItsGenerator()
        {
            using (var scene = Load("walking_past"))
            {
                var frames = scene.GetFrames();
                var g = G();
                AdjustReport r;
                float[] start;
                using (var exact = new ExactAdjustor()) start = exact.Adjust(scene.Intrinsics, scene.Camera, frames.Take(126).ToArray(), out r);
                var expected = g.Generate(scene.Intrinsics, frames, 1.2f, start, 9, adjust: false);
                using (var stream = g.CreateStream(start, 1.2f, 9))
                {
                    g.Dispose();  // the stream shares the weights
                    Assert.True(g.IsDisposed && !stream.IsDisposed, "generator disposed, stream alive");
                    var got = new float[expected.Length];
                    for (int t = 0; t < scene.FrameCount; t++)
                        stream.Push(new ReadOnlySpan<float>(frames, t * 126, 126), new Span<float>(got, t * 6, 6));
                    Assert.True(MaxDiff(expected, got) <= 1e-4f, "stream = generate within 1e-4, worst " + MaxDiff(expected, got));
                    stream.Reset();
                    var again = stream.Push(new ReadOnlySpan<float>(frames, 0, 126));
                    Assert.True(MaxDiff(again, got.Take(6).ToArray()) <= 1e-6f, "Reset starts the shot over");
                    var bad = frames.Take(126).ToArray();
                    bad[7] = float.NaN;
                    var e = Assert.Throws<CinecamException>(() => stream.Push(bad), "NaN pose");
                    Assert.Equal(Status.NonFinite, e.Status, "status");
                    e = Assert.Throws<CinecamException>(() => stream.Push(frames.Take(125).ToArray()), "125 floats");
                    Assert.Equal(Status.InvalidLength, e.Status, "status");
                    Assert.True(e.NativeMessage.Contains("pose"), e.NativeMessage);
                }
                Assert.Throws<ObjectDisposedException>(() => new GeneratorStream(g, start, 1f), "a stream from a disposed generator");
            }
        }

        [Test]
        static void ErrorsCarryTheNativeStatusAndMessage()
        {
            using (var scene = Load("standing_talk"))
            using (var g = G())
            {
                var frames = scene.GetFrames();
                var i = scene.Intrinsics;
                var e = Assert.Throws<CinecamException>(() => g.Generate(i, frames, 0f, scene.Camera), "emotion 0");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("emotion[0]"), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => g.Generate(i, frames, new[] { 1f, 1f }, scene.Camera), "2 emotions for 150 frames");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("emotion"), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => g.Generate(i, frames.Take(125).ToArray(), 1f, scene.Camera), "125-float motion");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("motion"), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => g.Generate(i, frames, 1f, new float[5]), "5-float camera");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("camera: expected 6"), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => g.CreateStream(scene.Camera, -1f), "negative stream emotion");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                long live = CinecamLibrary.LiveHandles;
                e = Assert.Throws<CinecamException>(() => Generator.FromFile(Paths.Weights("psi.safetensors")), "a ψ file as G");
                Assert.Equal(Status.ParseError, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("expected \"g\""), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => Adjustor.FromFile(Paths.Weights("g.safetensors")), "a G file as ψ");
                Assert.Equal(Status.ParseError, e.Status, "status");
                e = Assert.Throws<CinecamException>(() => Generator.FromFile("/no/such/file"), "a missing file");
                Assert.Equal(Status.InvalidArgument, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("/no/such/file"), e.NativeMessage);
                e = Assert.Throws<CinecamException>(() => Generator.FromBytes(new byte[] { 1, 2 }), "two bytes");
                Assert.Equal(Status.ParseError, e.Status, "status");
                Assert.Equal(live, CinecamLibrary.LiveHandles, "no handle leaks from failed loads");
            }
        }

        [Test]
        static void AdjustorIsTheNetworkAndBatchEqualsOneByOne()
        {
            using (var scene = Load("sitting"))
            using (var psi = Psi())
            {
                var frames = scene.GetFrames();
                AdjustReport r;
                var one = psi.Adjust(scene.Intrinsics, scene.Camera, frames.Take(126).ToArray(), out r);
                Assert.Equal(AdjustMethod.Network, r.Method, "report method");
                Assert.True(one.All(v => !float.IsNaN(v)), "finite camera");
                var cameras = Enumerable.Range(0, 4).SelectMany(_ => scene.Camera).ToArray();
                var batch = psi.AdjustBatch(scene.Intrinsics, cameras, new ReadOnlySpan<float>(frames, 0, 4 * 126));
                for (int k = 0; k < 4; k++)
                {
                    var single = new float[6];
                    psi.Adjust(scene.Intrinsics, scene.Camera, new ReadOnlySpan<float>(frames, k * 126, 126), single);
                    Assert.True(Bits(single, batch.Skip(6 * k).Take(6).ToArray()), "pair " + k);
                }
                var e = Assert.Throws<CinecamException>(() => psi.AdjustBatch(scene.Intrinsics, cameras, new ReadOnlySpan<float>(frames, 0, 3 * 126)), "3 poses for 4 cameras");
                Assert.Equal(Status.InvalidLength, e.Status, "status");
                Assert.True(e.NativeMessage.Contains("poses"), e.NativeMessage);
            }
        }

        [Test]
        static void ThreadsShareOneGeneratorBitForBit()
        {
            using (var scene = Load("standing_talk"))
            using (var g = G())
            using (var psi = Psi())
            {
                var frames = scene.GetFrames();
                var i = scene.Intrinsics;
                var expected = Enumerable.Range(0, 4).Select(s => g.Generate(i, frames, 0.5f + 0.8f * s, scene.Camera, (ulong)s, adjustor: s % 2 == 0 ? psi : null)).ToArray();
                int mismatches = 0, wrongMessages = 0;
                var threads = Enumerable.Range(0, 6).Select(k => new Thread(() =>
                {
                    for (int round = 0; round < 3; round++)
                        for (int s = 0; s < 4; s++)
                        {
                            int shot = (s + k) % 4;
                            if (!Bits(expected[shot], g.Generate(i, frames, 0.5f + 0.8f * shot, scene.Camera, (ulong)shot, adjustor: shot % 2 == 0 ? psi : null)))
                                Interlocked.Increment(ref mismatches);
                            try { g.Generate(i, frames, new float[k + 2], scene.Camera); }
                            catch (CinecamException e) { if (!e.NativeMessage.Contains("got " + (k + 2))) Interlocked.Increment(ref wrongMessages); }
                        }
                })).ToList();
                threads.ForEach(t => t.Start());
                threads.ForEach(t => t.Join());
                Assert.Equal(0, mismatches, "generations differing from the single-threaded run");
                Assert.Equal(0, wrongMessages, "messages from another thread");
            }
        }

        [Test]
        static void NetworkHandlesAreSafeHandlesThatRefuseUseAfterDispose()
        {
            long before = CinecamLibrary.LiveHandles;
            var g = G();
            var psi = Psi();
            Assert.True(g is System.Runtime.InteropServices.SafeHandle && psi is cinecam_adjustor, "SafeHandles of the raw types");
            Assert.Equal(before + 2, CinecamLibrary.LiveHandles, "two handles alive");
            var stream = g.CreateStream(new float[] { 0, 1.5f, 3, 180, 0, 0 }, 1f);
            g.Dispose();
            g.Dispose();
            psi.Dispose();
            Assert.Throws<ObjectDisposedException>(() => g.Generate(Intrinsics.Default, new float[126], 1f, new float[6]), "G after Dispose");
            AdjustReport r;
            Assert.Throws<ObjectDisposedException>(() => psi.Adjust(Intrinsics.Default, new float[6], new float[126], out r), "ψ after Dispose");
            Assert.Equal(before + 1, CinecamLibrary.LiveHandles, "the stream is alive");
            stream.Dispose();
            Assert.Throws<ObjectDisposedException>(() => stream.Reset(), "stream after Dispose");
            Assert.Equal(before, CinecamLibrary.LiveHandles, "every handle released");
        }
    }
}
