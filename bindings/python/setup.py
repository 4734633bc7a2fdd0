"""Bundles the cdylib into the wheel, which is then tagged for this platform (py3-none-<plat>).

The library is taken from $CINECAM_LIBRARY, else ../../target/release. The build fails when
neither exists rather than producing a wheel that cannot load.
"""
import os
import shutil
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

try:
    from setuptools.command.bdist_wheel import bdist_wheel
except ImportError:  # setuptools < 70.1
    from wheel.bdist_wheel import bdist_wheel

NAMES = {"win32": "cinecam.dll", "darwin": "libcinecam.dylib"}
LIBRARY_NAME = NAMES.get(sys.platform, "libcinecam.so")


def library() -> Path:
    explicit = os.environ.get("CINECAM_LIBRARY")
    path = Path(explicit) if explicit else Path(__file__).resolve().parents[2] / "target" / "release" / LIBRARY_NAME
    if not path.is_file():
        sys.exit(f"cinecam wheel: no library at {path}; run `cargo build --release` or set CINECAM_LIBRARY")
    return path


class BuildPyWithLibrary(build_py):
    def run(self):
        super().run()
        shutil.copy2(library(), Path(self.build_lib) / "cinecam" / LIBRARY_NAME)


class PlatformWheel(bdist_wheel):
    def finalize_options(self):
        super().finalize_options()
        self.root_is_pure = False

    def get_tag(self):
        # ctypes needs no particular Python ABI, only this platform's library.
        return "py3", "none", super().get_tag()[2]


class BinaryDistribution(Distribution):
    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": BuildPyWithLibrary, "bdist_wheel": PlatformWheel}, distclass=BinaryDistribution)
