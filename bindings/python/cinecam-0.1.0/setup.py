"""Builds the cinecam wheel: cargo builds the runtime library, which is stripped and bundled in
the package, and the wheel is tagged py3-none-<platform> (ctypes needs no particular Python ABI).

The crate comes from this checkout (two folders up) or, in an sdist, from the copy `cargo
package` put in rust/. Environment, all optional:
  CINECAM_LIBRARY      an absolute path: bundle this prebuilt library instead of running cargo
  CINECAM_CARGO_BUILD  the build command (default "cargo build"; "cargo zigbuild" for manylinux)
  CINECAM_CARGO_TARGET a target for cargo --target (e.g. x86_64-unknown-linux-gnu.2.28 with zigbuild)
  CINECAM_DEBUG_DIR    keep the library's debug info there (LIBRARY.debug) instead of dropping it
scripts/build-wheel.sh uses them to make the manylinux wheel.
"""
import os
import shlex
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.command.sdist import sdist
from setuptools.dist import Distribution

try:
    from setuptools.command.bdist_wheel import bdist_wheel
except ImportError:  # setuptools < 70.1
    from wheel.bdist_wheel import bdist_wheel

HERE = Path(__file__).resolve().parent
NAMES = {"win32": "cinecam.dll", "darwin": "libcinecam.dylib"}
LIBRARY_NAME = NAMES.get(sys.platform, "libcinecam.so")
# Pythons with tarfile's extraction filters (3.8.17+, 3.11.4+) refuse links and paths out of dest.
SAFE_EXTRACT = {"filter": "data"} if hasattr(tarfile, "data_filter") else {}


def fail(message: str) -> None:
    sys.exit(f"cinecam wheel: {message}")


def crate_dir() -> Path:
    """The runtime crate: rust/ in an sdist, else the repository this package sits in."""
    for candidate in (HERE / "rust", HERE.parents[1]):
        if (candidate / "Cargo.toml").is_file() and (candidate / "src" / "ffi.rs").is_file():
            return candidate
    fail(f"no cinecam crate in {HERE / 'rust'} or {HERE.parents[1]}; build from the repository or from an sdist")


def cargo_build() -> Path:
    """Runs cargo on the crate and returns the release library it wrote."""
    crate = crate_dir()
    command = shlex.split(os.environ.get("CINECAM_CARGO_BUILD", "cargo build"))
    if shutil.which(command[0]) is None:
        fail(f"`{command[0]}` not found: building cinecam from source needs Rust (https://rustup.rs); "
             "or set CINECAM_LIBRARY to a prebuilt library")
    target = os.environ.get("CINECAM_CARGO_TARGET")
    target_dir = Path(os.environ.get("CARGO_TARGET_DIR", crate / "target"))
    command += ["--release", "--locked", "-p", "cinecam", "--lib", "--manifest-path", str(crate / "Cargo.toml")]
    if target:
        command += ["--target", target]
    print("cinecam wheel:", shlex.join(command), flush=True)
    subprocess.run(command, check=True, env={**os.environ, "CARGO_TARGET_DIR": str(target_dir)})
    # A zigbuild target's glibc suffix (".2.28") is not part of cargo's output folder.
    built = target_dir / (target.split(".")[0] if target else "") / "release" / LIBRARY_NAME
    if not built.is_file():
        fail(f"cargo finished but wrote no {built}")
    return built


def library() -> Path:
    explicit = os.environ.get("CINECAM_LIBRARY")
    if not explicit:
        return cargo_build()
    path = Path(explicit)
    if not path.is_absolute():
        fail(f"CINECAM_LIBRARY={explicit} must be an absolute path (pip builds in another folder)")
    if not path.is_file():
        fail(f"CINECAM_LIBRARY={explicit} is not a file; run `cargo build --release` or unset it to let cargo build")
    return path


def strip(lib: Path) -> None:
    """Strips the bundled copy (1.7 MB instead of 12): scripts/split-debug.sh's steps, portable."""
    objcopy = shutil.which("objcopy")
    if objcopy is None or sys.platform in NAMES:
        print(f"cinecam wheel: {lib.name} bundled unstripped (no objcopy on this platform)")
        return
    debug_dir = os.environ.get("CINECAM_DEBUG_DIR")
    if debug_dir:
        Path(debug_dir).mkdir(parents=True, exist_ok=True)
        debug = Path(debug_dir).resolve() / f"{lib.name}.debug"
        subprocess.run([objcopy, "--only-keep-debug", str(lib), str(debug)], check=True)
    subprocess.run([objcopy, "--strip-unneeded", "--remove-section=.comment", str(lib)], check=True)
    if debug_dir:
        subprocess.run([objcopy, f"--add-gnu-debuglink={debug}", str(lib)], check=True)
        print(f"cinecam wheel: debug info in {debug}")


class BuildPyWithLibrary(build_py):
    def run(self) -> None:
        super().run()
        # An editable install imports the source folder, so the library goes there.
        package = HERE / "cinecam" if getattr(self, "editable_mode", False) else Path(self.build_lib) / "cinecam"
        package.mkdir(parents=True, exist_ok=True)
        bundled = package / LIBRARY_NAME
        shutil.copyfile(library(), bundled)
        bundled.chmod(0o755)
        strip(bundled)


class SdistWithCrate(sdist):
    """Puts the runtime crate, as `cargo package` ships it, in rust/ so the sdist builds anywhere."""

    def make_release_tree(self, base_dir: str, files: list) -> None:
        super().make_release_tree(base_dir, files)
        dest = Path(base_dir) / "rust"
        if (HERE / "rust").is_dir():  # an sdist rebuilt from an sdist
            shutil.copytree(HERE / "rust", dest, dirs_exist_ok=True)
            return
        repo = crate_dir()
        with tempfile.TemporaryDirectory() as tmp:
            subprocess.run(["cargo", "package", "-p", "cinecam", "--locked", "--no-verify", "--allow-dirty",
                            "--manifest-path", str(repo / "Cargo.toml")],
                           check=True, env={**os.environ, "CARGO_TARGET_DIR": tmp})
            (crate,) = Path(tmp, "package").glob("cinecam-*.crate")
            with tarfile.open(crate) as archive:
                top = archive.getnames()[0].split("/")[0]
                for member in archive.getmembers():
                    member.name = member.name[len(top) + 1:]
                    if member.name:
                        archive.extract(member, dest, **SAFE_EXTRACT)


class PlatformWheel(bdist_wheel):
    def finalize_options(self) -> None:
        super().finalize_options()
        self.root_is_pure = False

    def get_tag(self) -> tuple:
        return "py3", "none", super().get_tag()[2]


class BinaryDistribution(Distribution):
    def has_ext_modules(self) -> bool:
        return True


setup(cmdclass={"build_py": BuildPyWithLibrary, "sdist": SdistWithCrate, "bdist_wheel": PlatformWheel},
      distclass=BinaryDistribution)
