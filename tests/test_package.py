"""Section 6: the archive's contents, the library's exports and dependencies, and the
packer's refusals."""

import os
import re
import shutil
import subprocess
import zipfile

import pytest

from conftest import FMU_DIR, LIBRARY, ROOT, SUSPENSION

PACKER = SUSPENSION
# The libraries scripts/cross-build makes, by the FMU folder they are packed into.
CROSS = {"win64": ("x86_64-pc-windows-gnu", "suspension_fmu.dll", ".dll"),
         "aarch64-linux": ("aarch64-unknown-linux-gnu", "libsuspension_fmu.so", ".so")}


def newest_source():
    """The last change to what the library is built from."""
    files = [ROOT / "Cargo.toml", ROOT / "Cargo.lock", *(ROOT / "src").rglob("*")]
    return max(f.stat().st_mtime for f in files if f.is_file())


def binaries(model):
    """The library members an FMU must hold: linux64 always, and each cross build that
    exists and is as new as the sources (an older one is left out, and said so), with
    the bytes each must have."""
    members = {f"binaries/linux64/{model}.so": LIBRARY}
    for folder, (triple, name, suffix) in CROSS.items():
        built = ROOT / "target" / "cross" / triple / "release" / name
        if built.is_file() and built.stat().st_mtime >= newest_source():
            members[f"binaries/{folder}/{model}{suffix}"] = built
    return members
ALLOWED_LIBRARIES = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "ld-linux-x86-64.so.2", "linux-vdso.so.1"}


def test_archive_layout(quarter_car_fmu):
    with zipfile.ZipFile(quarter_car_fmu) as z:
        names = set(z.namelist())
        libraries = binaries("QuarterCar")
        assert names == {"modelDescription.xml", "documentation/index.html"} | set(libraries)
        assert all(i.compress_type == zipfile.ZIP_DEFLATED for i in z.infolist())
        for member, built in libraries.items():
            assert z.read(member) == built.read_bytes(), member
        assert z.read("modelDescription.xml") == (ROOT / "modelDescription" / "QuarterCar.xml").read_bytes()
        page = z.read("documentation/index.html").decode()
    for text in ["Ms zs'' = Ks (zu - zs)", "Van Loan", "<code>tire_force</code>", "250.0", "passenger-car corner"]:
        assert text in page


def test_library_exports_the_fmi2_and_fmi3_functions_only():
    out = subprocess.run(["nm", "-D", "--defined-only", str(LIBRARY)], capture_output=True, text=True, check=True).stdout
    symbols = {line.split()[-1] for line in out.splitlines() if line.strip()}
    assert symbols, "no exported symbols"
    declared = set()
    for version, least in (("2", 44), ("3", 75)):
        header = (ROOT / "fmi-headers" / f"fmi{version}Functions.h").read_text()
        found = set(re.findall(rf"FMI{version}_Export\s+fmi{version}\w+TYPE\s+(fmi{version}\w+);", header))
        assert len(found) >= least
        declared |= found
    assert declared == symbols, sorted(declared ^ symbols)


def test_library_needs_only_libc_libm_libgcc():
    out = subprocess.run(["ldd", str(LIBRARY)], capture_output=True, text=True, check=True).stdout
    needed = {os.path.basename(line.split()[0]) for line in out.splitlines() if line.strip()}
    assert needed <= ALLOWED_LIBRARIES, needed - ALLOWED_LIBRARIES


def pack(*args, cwd):
    return subprocess.run([str(PACKER), "pack", *args], capture_output=True, text=True, cwd=cwd)


@pytest.mark.slow
def test_pack_works_from_any_directory_and_reports(tmp_path):
    # Its own folders for both outputs: the default target/ssp is what other tests read.
    run = pack("--out", str(tmp_path / "out"), "--ssp-out", str(tmp_path / "ssp"), cwd="/")
    assert run.returncode == 0, run.stderr
    fmu = tmp_path / "out" / "QuarterCar.fmu"
    size = os.path.getsize(fmu)
    assert f"wrote {fmu} ({size} bytes)" in run.stdout
    # Equal inputs give an equal archive.
    again = pack("--out", str(tmp_path / "again"), "--ssp-out", str(tmp_path / "ssp-again"), cwd=tmp_path)
    assert again.returncode == 0
    assert (tmp_path / "again" / "QuarterCar.fmu").read_bytes() == fmu.read_bytes()


def test_pack_refuses_a_missing_library(tmp_path):
    run = pack("--lib", str(tmp_path / "nothing.so"), "--out", str(tmp_path), cwd=tmp_path)
    assert run.returncode == 2
    assert "is missing" in run.stderr and "cargo build --release" in run.stderr
    assert not (tmp_path / "QuarterCar.fmu").exists()


def test_pack_refuses_a_library_older_than_the_sources(tmp_path):
    old = tmp_path / "old.so"
    shutil.copyfile(LIBRARY, old)
    os.utime(old, (0, 0))
    run = pack("--lib", str(old), "--out", str(tmp_path), cwd=tmp_path)
    assert run.returncode == 2
    assert "older than the sources" in run.stderr


def test_pack_refuses_unknown_arguments(tmp_path):
    run = pack("--bogus", "1", cwd=tmp_path)
    assert run.returncode == 2 and "unknown argument" in run.stderr


def test_road_archive_layout_and_shared_library():
    road = FMU_DIR / "Road.fmu"
    with zipfile.ZipFile(road) as z:
        assert set(z.namelist()) == {"modelDescription.xml", "documentation/index.html"} | set(binaries("Road"))
        # One library serves both FMUs; fmi2Instantiate picks the model by GUID.
        assert z.read("binaries/linux64/Road.so") == LIBRARY.read_bytes()
        assert z.read("modelDescription.xml") == (ROOT / "modelDescription" / "Road.xml").read_bytes()
        page = z.read("documentation/index.html").decode()
    assert "ISO 8608" in page and "<code>zr_dot</code>" in page
