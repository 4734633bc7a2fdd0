"""Checks the Unity package's .meta files without Unity.

    check_meta.py                      the package in unity-sample/ and the sample project's Assets/
    check_meta.py --built PACKAGE_DIR  an assembled package (an extracted tarball's package/, a clone
                                       of the upm branch): also no stray file and every plugin built

Every asset (file or folder, Samples~ content included; other ~ folders and dot files are hidden
from Unity and need none) has a .meta with the importer its kind needs, every .meta has its asset
(in the source tree a plugin's .meta may wait for its library), GUIDs are unique wherever Unity
sees them together, and each native plugin is enabled for exactly its own Editor OS, CPU and
standalone platform. In a built package no debug file (*.debug) is shipped and Runtime/Bindings
holds the C# bindings.
"""
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
PROJECT = REPO / "unity-sample"
PACKAGE = PROJECT / "Packages/com.cinecam.camera"
COPIED_SAMPLE = "Assets/CinecamSample"  # the sample copied into the project by build-unity-plugin.sh

# plugin path in the package -> (Editor OS, standalone platform, CPU)
PLUGINS = {
    "Plugins/Linux/x86_64/libcinecam.so": ("Linux", "Linux64", "x86_64"),
    "Plugins/Windows/x86_64/cinecam.dll": ("Windows", "Win64", "x86_64"),
    "Plugins/macOS/libcinecam.dylib": ("OSX", "OSXUniversal", "AnyCPU"),
}
IMPORTERS = {".cs": "MonoImporter", ".asmdef": "AssemblyDefinitionImporter", ".md": "TextScriptImporter",
             ".json": "TextScriptImporter", ".txt": "TextScriptImporter", ".playable": "NativeFormatImporter"}


def visible(rel: Path) -> bool:
    """Whether Unity imports this package path (Samples~/<sample>/... is imported once a sample is)."""
    parts = rel.parts
    if any(p.startswith(".") for p in parts):
        return False
    if parts and parts[0] == "Samples~":
        return len(parts) > 2 and not any(p.endswith("~") for p in parts[1:])
    return not any(p.endswith("~") for p in parts)


def guid_of(meta: Path, errors: list) -> str:
    m = re.search(r"^guid: ([0-9a-f]{32})$", meta.read_text(), re.M)
    if not m:
        errors.append(f"{meta}: no guid")
        return ""
    return m.group(1)


def check_tree(root: Path, label: str, built: bool, errors: list, skip=()) -> dict:
    """Metas of every visible asset under root; returns {guid: path} (errors on duplicates)."""
    guids = {}
    for path in sorted(root.rglob("*")):
        rel = path.relative_to(root)
        if any(rel.as_posix().startswith(s) for s in skip) or not visible(rel):
            continue
        name = f"{label}/{rel.as_posix()}"
        if path.suffix == ".meta":
            asset = path.with_suffix("")
            if not asset.exists() and not (not built and rel.with_suffix("").as_posix() in PLUGINS):
                errors.append(f"{name}: no asset for this .meta")
            continue
        if path.suffix == ".debug":
            errors.append(f"{name}: debug info must not be in the package (it ships separately)")
            continue
        meta = Path(str(path) + ".meta")
        if not meta.is_file():
            errors.append(f"{name}: no .meta")
            continue
        text = meta.read_text()
        g = guid_of(meta, errors)
        if g in guids:
            errors.append(f"{name}.meta: guid also used by {guids[g]}")
        guids[g] = name
        if path.is_dir():
            want = "folderAsset: yes"
        elif rel.as_posix() in PLUGINS:
            want = "PluginImporter:"
        elif path.name == "package.json" and len(rel.parts) == 1:
            want = "PackageManifestImporter:"
        else:
            want = IMPORTERS.get(path.suffix, "") and IMPORTERS[path.suffix] + ":"
        if want and want not in text:
            errors.append(f"{name}.meta: expected {want.rstrip(':')}")
    return guids


def check_plugins(package: Path, built: bool, errors: list) -> None:
    for plugin, (editor_os, standalone, cpu) in PLUGINS.items():
        meta = package / (plugin + ".meta")
        lib = package / plugin
        if not meta.is_file():
            if lib.exists() or not built:
                errors.append(f"{plugin}.meta: missing")
            continue
        if built and not lib.is_file():
            errors.append(f"{plugin}.meta: shipped without its library")
        text = meta.read_text()
        enabled = re.findall(r"- first:\n\s+(\w+): (\w*)\s*\n\s+second:\n\s+enabled: 1", text)
        if sorted(enabled) != sorted([("Editor", "Editor"), ("Standalone", standalone)]):
            errors.append(f"{plugin}.meta: enabled for {enabled}, want the Editor and Standalone {standalone} only")
        if f"OS: {editor_os}" not in text:
            errors.append(f"{plugin}.meta: the Editor setting must name OS {editor_os}")
        if f"Exclude {standalone}: 0" not in text:
            errors.append(f"{plugin}.meta: must not exclude {standalone}")
        m = re.search(r"Standalone: " + standalone + r"\n\s+second:\n\s+enabled: 1\n\s+settings:\n\s+CPU: (\w+)", text)
        if not m or m.group(1) != cpu:
            errors.append(f"{plugin}.meta: Standalone {standalone} CPU must be {cpu}")
        m = re.search(r"Editor: Editor\n\s+second:\n\s+enabled: 1\n\s+settings:\n\s+CPU: (\w+)", text)
        if not m or m.group(1) != cpu:
            errors.append(f"{plugin}.meta: Editor CPU must be {cpu}")


def main(argv: list) -> int:
    errors: list = []
    built = len(argv) > 1 and argv[1] == "--built"
    package = Path(argv[2]).resolve() if built else PACKAGE
    if not (package / "package.json").is_file():
        print(f"FAIL {package}: no package.json")
        return 1
    visible_guids = check_tree(package, "package", built, errors)
    if built:
        if not list((package / "Runtime/Bindings").glob("*.cs")):
            errors.append("Runtime/Bindings: no C# bindings")
        for lib in PLUGINS:
            if (package / lib).exists() and (package / (lib + ".debug")).exists():
                errors.append(f"{lib}.debug: shipped")
    else:
        # The sample project's own assets, apart from the copy of the package's sample.
        for g, name in check_tree(PROJECT / "Assets", "Assets", built, errors, skip=(COPIED_SAMPLE[len("Assets/"):],)).items():
            if g in visible_guids:
                errors.append(f"{name}.meta: guid also used by {visible_guids[g]}")
    check_plugins(package, built, errors)
    for e in errors:
        print("FAIL", e)
    print(f"{len(visible_guids)} package assets checked ({'built package' if built else 'source tree'}), {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
