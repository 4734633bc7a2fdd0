"""Cinecam.csproj cannot be built where the tests run (no .NET SDK), so check that it asks for the
build that build.sh performs and scripts/test-bindings.sh tests: the same sources (src/*.cs and
nothing else), the same language version, unsafe code, an XML documentation file, and CS1591 as
an error. Run from anywhere; exits non-zero with the differences."""
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

here = pathlib.Path(__file__).resolve().parent.parent
build = (here / "build.sh").read_text()
project = ET.parse(here / "Cinecam.csproj").getroot()
props = {e.tag: (e.text or "").strip() for group in project.iter("PropertyGroup") for e in group}
compiled = [c.get("Include") for c in project.iter("Compile")]
errors = []


def expect(ok, what):
    if not ok:
        errors.append(what)


mcs = re.search(r"^mcs (.*?)(?<!\\)$", build, re.M | re.S)
expect(mcs is not None, "build.sh: no mcs command found")
flags = mcs.group(1) if mcs else ""
lang = re.search(r"-langversion:(\S+)", flags)
expect(project.get("Sdk") == "Microsoft.NET.Sdk", "Cinecam.csproj: not an SDK-style project (Sdk=\"Microsoft.NET.Sdk\")")
expect(lang is not None and props.get("LangVersion") == lang.group(1),
       f"LangVersion {props.get('LangVersion')!r} differs from build.sh's {lang.group(1) if lang else None!r}")
expect("-unsafe" in flags and props.get("AllowUnsafeBlocks") == "true", "unsafe code: build.sh -unsafe and AllowUnsafeBlocks true")
expect("-doc:" in flags and props.get("GenerateDocumentationFile") == "true", "XML docs: build.sh -doc: and GenerateDocumentationFile true")
expect("-warnaserror" in flags and "CS1591" in props.get("WarningsAsErrors", ""), "CS1591 an error: build.sh -warnaserror and WarningsAsErrors CS1591")
expect("-nowarn" not in flags, "build.sh must not silence warnings (-nowarn)")
expect('"$here"/src/*.cs' in flags, "build.sh: compiles something other than \"$here\"/src/*.cs")
expect(props.get("EnableDefaultCompileItems") == "false", "EnableDefaultCompileItems must be false (else tests/*.cs is compiled too)")
expect(compiled == ["src/*.cs"], f"Cinecam.csproj compiles {compiled}, build.sh compiles src/*.cs")
if errors:
    sys.exit("Cinecam.csproj and build.sh disagree:\n  " + "\n  ".join(errors))
print(f"Cinecam.csproj matches build.sh: src/*.cs ({len(list((here / 'src').glob('*.cs')))} files), C# {props['LangVersion']}, "
      "unsafe, XML docs, CS1591 an error")
