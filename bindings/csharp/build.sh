#!/usr/bin/env bash
# Builds the C# bindings with Mono's C# compiler: Cinecam.dll and its XML documentation,
# Cinecam.xml, from src/*.cs into OUT (default bindings/csharp/bin).
#   bindings/csharp/build.sh [OUT]
# Every warning is an error, CS1591 (a public member without an XML doc comment) included, so a
# new public member without docs fails the build. Put Cinecam.xml next to Cinecam.dll for IDEs.
# scripts/test-bindings.sh builds the assembly it tests with this script. Cinecam.csproj is the
# same build for the .NET SDK (dotnet build); tests/check_csproj.py keeps the two in step.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here/bin}
if ! command -v mcs >/dev/null; then
  echo "build.sh: mcs (Mono's C# compiler) is not installed; on Debian or Ubuntu: apt-get install mono-mcs" >&2
  echo "          (with the .NET SDK instead: dotnet build $here/Cinecam.csproj)" >&2
  exit 1
fi
mkdir -p "$out"
mcs -langversion:7.2 -unsafe -warnaserror -target:library \
  -doc:"$out/Cinecam.xml" -out:"$out/Cinecam.dll" "$here"/src/*.cs
echo "built $out/Cinecam.dll and $out/Cinecam.xml"
