using System;
using System.IO;

namespace Cinecam.Tests
{
    /// <summary>Where the tests find the repository; CINECAM_REPO overrides the working directory.</summary>
    public static class Paths
    {
        public static string Repo
        {
            get { return Environment.GetEnvironmentVariable("CINECAM_REPO") ?? Directory.GetCurrentDirectory(); }
        }

        public static string Header { get { return Path.Combine(Repo, "include/cinecam.h"); } }

        public static string Example(string name) { return Path.Combine(Repo, "examples", name + ".json"); }

        /// <summary>A network weight file for the tests (g.safetensors, psi.safetensors) in $CINECAM_TEST_WEIGHTS,
        /// which scripts/test-bindings.sh fills with `cargo run --example write_test_weights`.</summary>
        public static string Weights(string file)
        {
            string dir = Environment.GetEnvironmentVariable("CINECAM_TEST_WEIGHTS");
            if (string.IsNullOrEmpty(dir)) throw new Exception("set CINECAM_TEST_WEIGHTS to a folder made by `cargo run --example write_test_weights -- DIR`");
            return Path.Combine(dir, file);
        }
    }
}
