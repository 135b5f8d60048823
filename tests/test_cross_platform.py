"""Issue 12, part 4: the Windows and Linux-arm64 libraries packed in the FMUs, run
where this machine can run them: the C driver and the hostile catalogue compiled with
mingw and run under Wine, compiled for aarch64 and run under qemu-user. The driver's
output must be bit-identical to the native build's. Skipped, with the reason, when the
cross tools are not installed (scripts/test installs them as root)."""

import os
import shutil
import subprocess
import zipfile

import pytest

from conftest import BUILD, FMU_DIR, HEADERS, LIBRARY, ROOT
from test_robustness import LAYOUT, layout_of

C_DIR = ROOT / "tests" / "c"
CROSS_BUILD = ROOT / "scripts" / "cross-build"
WINE_PREFIX = ROOT / "target" / "wine-prefix"
pytestmark = pytest.mark.slow  # Wine and qemu


def cross_tools():
    if os.environ.get("SUSPENSION_SKIP_CROSS") == "1":
        pytest.skip("cross-platform tests skipped: SUSPENSION_SKIP_CROSS=1")
    if BUILD != "release":
        pytest.skip("cross-platform tests skipped: the quick build packs linux64 only")
    check = subprocess.run([str(CROSS_BUILD), "--check"], capture_output=True, text=True)
    runners = [tool for tool in ("wine", "qemu-aarch64") if shutil.which(tool) is None]
    if check.returncode != 0 or runners:
        reason = check.stdout.strip() if check.returncode != 0 else ""
        if runners:
            reason += f" missing runners: {', '.join(runners)} (apt-get install wine qemu-user)"
        pytest.skip(f"cross-platform tests skipped: {reason.strip()}")


class Platform:
    """How to build the C tests for a platform, run them, and find its library."""

    def __init__(self, name, folder, fmi3_folder, suffix, compiler, flags, runner, env=None):
        self.name, self.folder, self.fmi3_folder, self.suffix = name, folder, fmi3_folder, suffix
        self.compiler, self.flags, self.runner, self.env = compiler, flags, runner, env or {}

    def library(self, model, directory, fmi3=False):
        """The model's library for this platform, taken out of its FMU (FMI 2.0, or the
        FMI 3.0 one with its platform-tuple folder)."""
        archive = FMU_DIR / "fmi3" / f"{model}.fmu" if fmi3 else FMU_DIR / f"{model}.fmu"
        folder = self.fmi3_folder if fmi3 else self.folder
        with zipfile.ZipFile(archive) as fmu:
            member = f"binaries/{folder}/{model}{self.suffix}"
            assert member in fmu.namelist(), f"{archive.name} has no {member}: run scripts/build-fmu"
            path = directory / f"{model}{'-fmi3' if fmi3 else ''}{self.suffix}"
            path.write_bytes(fmu.read(member))
        return path

    def run(self, exe, *args, env=None):
        command = [*self.runner, str(exe), *map(str, args)]
        return subprocess.run(command, capture_output=True, text=True, timeout=600,
                              env={**os.environ, **self.env, **(env or {})})


PLATFORMS = {
    "win64": Platform("win64", "win64", "x86_64-windows", ".dll", "x86_64-w64-mingw32-gcc",
                      ["-static", "-D__USE_MINGW_ANSI_STDIO=1", f"-I{C_DIR / 'windows'}"], ["wine"],
                      {"WINEPREFIX": str(WINE_PREFIX), "WINEDEBUG": "-all"}),
    "aarch64-linux": Platform("aarch64-linux", "aarch64-linux", "aarch64-linux", ".so", "aarch64-linux-gnu-gcc", ["-ldl"],
                              ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"]),
}


@pytest.fixture(scope="module", params=sorted(PLATFORMS))
def platform(request, tmp_path_factory):
    cross_tools()
    p = PLATFORMS[request.param]
    p.dir = tmp_path_factory.mktemp(p.name)
    for source, exe in (("drive_quarter_car.c", "drive"), ("robustness.c", "robustness"),
                        ("drive_fmi3.c", "drive_fmi3")):
        output = p.dir / (exe + (".exe" if p.name == "win64" else ""))
        subprocess.run([p.compiler, "-std=c11", "-D_GNU_SOURCE", "-Wall", "-Wextra", "-Werror", "-pthread",
                        f"-I{HEADERS}", str(C_DIR / source), "-o", str(output), *p.flags, "-lm"], check=True)
        setattr(p, exe, output)
    if p.name == "win64":
        # Wine 8.0 lacks bcryptprimitives.dll; ours sits beside the programs.
        subprocess.run([p.compiler, "-shared", "-O2", "-o", str(p.dir / "bcryptprimitives.dll"),
                        str(C_DIR / "windows" / "bcryptprimitives.c"), "-ladvapi32"], check=True)
        prepare_wine_prefix(p)
    return p


def prepare_wine_prefix(p):
    """Make the shared Wine prefix once, under a lock: pytest's workers run beside each
    other, and Wine serves many processes in one prefix but must not make it twice."""
    import fcntl

    WINE_PREFIX.parent.mkdir(parents=True, exist_ok=True)
    with open(WINE_PREFIX.parent / "wine-prefix.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        subprocess.run(["wineboot", "--init"], capture_output=True, timeout=600,
                       env={**os.environ, **p.env})


@pytest.mark.parametrize("h", [1e-3, 5e-3])
def test_driver_output_is_bit_identical_to_the_native_build(platform, tmp_path, quarter_car_description, h):
    guid = quarter_car_description.guid
    native_exe = tmp_path / "drive_native"
    subprocess.run(["gcc", "-std=c11", "-D_GNU_SOURCE", "-Wall", "-Wextra", "-Werror", f"-I{HEADERS}",
                    str(C_DIR / "drive_quarter_car.c"), "-o", str(native_exe), "-ldl", "-lm"], check=True)
    native = subprocess.run([str(native_exe), str(LIBRARY), guid, repr(h)], capture_output=True, text=True)
    assert native.returncode == 0, native.stderr
    library = platform.library("QuarterCar", platform.dir)
    run = platform.run(platform.drive, library, guid, repr(h))
    assert run.returncode == 0, run.stderr
    assert "unknown value reference 4242" in run.stderr
    ours = run.stdout.replace("\r\n", "\n")
    assert len(ours.splitlines()) == 1001
    assert ours == native.stdout


@pytest.mark.parametrize("model", sorted(LAYOUT))
def test_hostile_catalogue_on_the_platform(platform, model):
    guid, layout = layout_of(model)
    library = platform.library(model, platform.dir)
    run = platform.run(platform.robustness, library, guid, "hostile", env={"ROBUSTNESS_LAYOUT": layout})
    assert run.returncode == 0, run.stdout + run.stderr
    assert "0 failed" in run.stdout and "hostile: " in run.stdout, run.stdout


def test_fmi3_driver_and_hostile_catalogue_on_the_platform(platform, tmp_path):
    import fmpy

    token = fmpy.read_model_description(str(FMU_DIR / "fmi3" / "QuarterCar.fmu")).instantiationToken
    native_exe = tmp_path / "drive_fmi3_native"
    subprocess.run(["gcc", "-std=c11", "-D_GNU_SOURCE", "-Wall", "-Wextra", "-Werror", f"-I{HEADERS}",
                    str(C_DIR / "drive_fmi3.c"), "-o", str(native_exe), "-ldl", "-lm"], check=True)
    native = subprocess.run([str(native_exe), "run", str(LIBRARY), token, "0.001"], capture_output=True, text=True)
    assert native.returncode == 0, native.stderr
    library = platform.library("QuarterCar", platform.dir, fmi3=True)
    run = platform.run(platform.drive_fmi3, "run", library, token, "0.001")
    assert run.returncode == 0, run.stderr
    assert run.stdout.replace("\r\n", "\n") == native.stdout
    hostile = platform.run(platform.drive_fmi3, "hostile", library, token)
    assert hostile.returncode == 0, hostile.stdout + hostile.stderr
    assert len(hostile.stdout.splitlines()) >= 40


def test_windows_library_exports_fmi2_and_fmi3_and_has_no_timestamp(tmp_path):
    cross_tools()
    library = PLATFORMS["win64"].library("QuarterCar", tmp_path)
    dump = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(library)], capture_output=True, text=True,
                          check=True).stdout
    exported = {line.split()[-1] for line in dump.splitlines()
                if line.strip().startswith("[") and ("fmi2" in line or "fmi3" in line)}
    native = subprocess.run(["nm", "-D", "--defined-only", str(LIBRARY)], capture_output=True, text=True,
                            check=True).stdout
    assert exported == {line.split()[-1] for line in native.splitlines() if line.strip()}
    assert "Time/Date\t\tThu Jan  1 00:00:00 1970" in dump  # reproducible: no link timestamp
