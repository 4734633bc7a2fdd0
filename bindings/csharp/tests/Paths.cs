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
    }
}
