"""Checks the Unity project's .meta files without Unity: every asset has one, GUIDs are unique,
and each native plugin is enabled for exactly its own Editor OS and standalone platform."""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]  # unity-sample/
PLUGINS = {
    "Packages/com.cinecam.camera/Plugins/Linux/x86_64/libcinecam.so": ("Linux", "Linux64"),
    "Packages/com.cinecam.camera/Plugins/Windows/x86_64/cinecam.dll": ("Windows", "Win64"),
    "Packages/com.cinecam.camera/Plugins/macOS/libcinecam.dylib": ("OSX", "OSXUniversal"),
}
COPIED = ("Runtime/Bindings", "Assets/CinecamSample/Takes")  # made by build-unity-plugin.sh, ignored by git


def main() -> int:
    errors, guids = [], {}
    for base in ("Packages/com.cinecam.camera", "Assets"):
        for path in sorted((ROOT / base).rglob("*")):
            rel = path.relative_to(ROOT).as_posix()
            if any(part.endswith("~") for part in path.parts) or any(c in rel for c in COPIED) or path.suffix == ".meta":
                continue
            if path.name in PLUGINS or rel in PLUGINS:
                continue
            if not Path(str(path) + ".meta").is_file():
                errors.append(f"{rel}: no .meta")
    for meta in sorted(ROOT.rglob("*.meta")):
        rel = meta.relative_to(ROOT).as_posix()
        if any(c in rel for c in COPIED):
            continue
        text = meta.read_text()
        m = re.search(r"^guid: ([0-9a-f]{32})$", text, re.M)
        if not m:
            errors.append(f"{rel}: no guid")
            continue
        if m.group(1) in guids:
            errors.append(f"{rel}: guid also used by {guids[m.group(1)]}")
        guids[m.group(1)] = rel
    for plugin, (editor_os, standalone) in PLUGINS.items():
        text = (ROOT / (plugin + ".meta")).read_text()
        enabled = re.findall(r"- first:\n\s+(\w+): (\w*)\s*\n\s+second:\n\s+enabled: 1", text)
        if sorted(enabled) != sorted([("Editor", "Editor"), ("Standalone", standalone)]):
            errors.append(f"{plugin}.meta: enabled for {enabled}, want the Editor and Standalone {standalone} only")
        if f"OS: {editor_os}" not in text:
            errors.append(f"{plugin}.meta: the Editor setting must name OS {editor_os}")
        if f"Exclude {standalone}: 0" not in text:
            errors.append(f"{plugin}.meta: must not exclude {standalone}")
    for e in errors:
        print("FAIL", e)
    print(f"{len(guids)} meta files checked, {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
