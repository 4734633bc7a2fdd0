// Where the tests find their inputs. From the repository (scripts/test-bindings.sh sets
// CINECAM_REPO and CINECAM_TEST_WEIGHTS): examples/*.json and untrained weight files. In the Unity
// Test Runner: the example take shipped in the package's Samples~ and the networks embedded in the
// library; a test whose input is unavailable there is ignored, not failed.
using System;
using System.IO;
using Cinecam.Shots;
using NUnit.Framework;

namespace Cinecam.Tests
{
    public static class TestFiles
    {
        const string Package = "Packages/com.cinecam.camera";

        /// <summary>The cinecam repository, or null (in a Unity project).</summary>
        public static string Repo
        {
            get
            {
                string repo = Environment.GetEnvironmentVariable("CINECAM_REPO");
                return string.IsNullOrEmpty(repo) ? null : repo;
            }
        }

        /// <summary>A file of the repository (e.g. docs/CONVENTIONS.md); ignores the test outside it.</summary>
        public static string RepoFile(string relative)
        {
            string path = Repo != null ? Path.Combine(Repo, relative) : null;
            if (path == null || !File.Exists(path)) Assert.Ignore(relative + " is read from the cinecam repository (set CINECAM_REPO)");
            return path;
        }

        /// <summary>Whether an example take is available here (all four in the repository; standing_talk in a Unity project).</summary>
        public static bool HasExample(string name) { return ExamplePath(name) != null; }

        static string ExamplePath(string name)
        {
            if (Repo != null)
            {
                string path = Path.Combine(Path.Combine(Repo, "examples"), name + ".json");
                if (File.Exists(path)) return path;
            }
            // In the Unity Editor, Packages/<name> resolves to the package's folder.
            string sample = Path.GetFullPath(Path.Combine(Package, "Samples~/SampleScene/Takes/" + name + ".json"));
            return File.Exists(sample) ? sample : null;
        }

        public static Take Example(string name)
        {
            string path = ExamplePath(name);
            if (path == null) Assert.Ignore("the example take " + name + " is not available here");
            return Take.FromJson(File.ReadAllText(path), name);
        }

        /// <summary>An untrained weight file from $CINECAM_TEST_WEIGHTS; ignores the test without one.</summary>
        public static string Weights(string file)
        {
            string dir = Environment.GetEnvironmentVariable("CINECAM_TEST_WEIGHTS");
            if (string.IsNullOrEmpty(dir)) Assert.Ignore("needs CINECAM_TEST_WEIGHTS (a folder made by `cargo run --example write_test_weights -- DIR`)");
            return Path.Combine(dir, file);
        }

        /// <summary>G from $CINECAM_TEST_WEIGHTS, else the library's embedded G; ignores the test without either.</summary>
        public static Generator G()
        {
            string dir = Environment.GetEnvironmentVariable("CINECAM_TEST_WEIGHTS");
            if (!string.IsNullOrEmpty(dir)) return Generator.FromFile(Path.Combine(dir, "g.safetensors"));
            Generator g = Networks.LoadGenerator(null);
            if (g == null) Assert.Ignore("no G: this library embeds none and CINECAM_TEST_WEIGHTS is not set");
            return g;
        }

        /// <summary>ψ as <see cref="G"/> finds G.</summary>
        public static Adjustor Psi()
        {
            string dir = Environment.GetEnvironmentVariable("CINECAM_TEST_WEIGHTS");
            if (!string.IsNullOrEmpty(dir)) return Adjustor.FromFile(Path.Combine(dir, "psi.safetensors"));
            Adjustor psi = Networks.LoadAdjustor(null);
            if (psi == null) Assert.Ignore("no ψ: this library embeds none and CINECAM_TEST_WEIGHTS is not set");
            return psi;
        }
    }
}
