"""The PEP 517 backend of `pip install .`: maturin, after packing the FMUs.

The wheel carries the FMUs of the library it was built with (FMI 2.0 and 3.0, with
every platform's binary that target/ holds), so that `suspension_fmu.fmu_path()`
needs no build step. Before handing over to maturin this builds the FMU library and
the packer with cargo (in the repository's target/, so a `scripts/build-fmu` already
run is reused) and packs every model into python/suspension_fmu/fmus/.

SUSPENSION_WHEEL_PROFILE picks the cargo profile of both (default release; the
tests' fast loop uses quick)."""

import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig
import tempfile

import maturin

# maturin's hooks run the `maturin` program: find it beside this interpreter even when
# the environment was not activated.
os.environ["PATH"] = sysconfig.get_path("scripts") + os.pathsep + os.environ.get("PATH", "")

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "python" / "suspension_fmu"


def _fail(message):
    print(f"suspension_build: {message}", file=sys.stderr)
    raise SystemExit(1)


def _pack_fmus():
    profile = os.environ.get("SUSPENSION_WHEEL_PROFILE", "release")
    cargo = shutil.which("cargo")
    if cargo is None:
        _fail("building suspension_fmu needs Rust's cargo on PATH (https://rustup.rs)")
    build = [cargo, "build", "--locked", "--profile", profile, "-p", "suspension-fmu"]
    if subprocess.run(build, cwd=ROOT).returncode != 0:
        _fail(f"`{' '.join(build[1:])}` failed")
    folder = ROOT / "target" / profile
    fmus = PACKAGE / "fmus"
    shutil.rmtree(fmus, ignore_errors=True)
    with tempfile.TemporaryDirectory(prefix="suspension-ssp-") as ssp:
        pack = [str(folder / "suspension"), "pack", "--out", str(fmus), "--ssp-out", ssp]
        if subprocess.run(pack, cwd=ROOT, stdout=subprocess.DEVNULL).returncode != 0:
            _fail("`suspension pack` failed")
    if profile != "release":
        os.environ.setdefault("MATURIN_PEP517_ARGS", f"--profile {profile}")


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    _pack_fmus()
    return maturin.build_wheel(wheel_directory, config_settings, metadata_directory)


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    _pack_fmus()
    return maturin.build_editable(wheel_directory, config_settings, metadata_directory)


def build_sdist(sdist_directory, config_settings=None):
    return maturin.build_sdist(sdist_directory, config_settings)


get_requires_for_build_wheel = maturin.get_requires_for_build_wheel
get_requires_for_build_editable = getattr(maturin, "get_requires_for_build_editable", maturin.get_requires_for_build_wheel)
get_requires_for_build_sdist = maturin.get_requires_for_build_sdist
prepare_metadata_for_build_wheel = maturin.prepare_metadata_for_build_wheel
prepare_metadata_for_build_editable = getattr(
    maturin, "prepare_metadata_for_build_editable", maturin.prepare_metadata_for_build_wheel
)
