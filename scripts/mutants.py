"""Mutation testing through the built library: apply each mutant of a catalogue
(tests/mutants.toml) to a private copy of the tree, rebuild the FMUs, run the fast
part of the suite (pytest first, where most bugs are caught, then cargo's unit
tests, unit and integration), and report caught / missed with the first failing test.

The working tree is never touched: the copy lives in target/mutants/tree and keeps
its own build directory, so later runs rebuild incrementally."""

import os
import pathlib
import re
import shutil
import subprocess
import sys
import time
import tomllib
import script_cli

ROOT = pathlib.Path(__file__).resolve().parent.parent
WORK = ROOT / "target" / "mutants"
TREE = WORK / "tree"
VENV_PIP = ROOT / ".venv" / "bin" / "pip"


def fail(message):
    script_cli.fail("mutants", message)


def load(catalogue, only):
    try:
        mutants = tomllib.loads(catalogue.read_text())["mutant"]
    except (OSError, KeyError, tomllib.TOMLDecodeError) as e:
        fail(f"cannot read the catalogue {catalogue}: {e}")
    names = [m.get("name") for m in mutants]
    unknown = sorted(set(only) - set(names))
    if unknown:
        fail(f"no mutant named {', '.join(unknown)} in {catalogue}")
    for m in mutants:
        for key in ("name", "why", "file", "find", "replace"):
            if not isinstance(m.get(key), str):
                fail(f"mutant {m.get('name', '?')} in {catalogue} lacks the text field {key!r}")
        source = ROOT / m["file"]
        if not source.is_file():
            fail(f"mutant {m['name']}: {m['file']} does not exist")
        count = source.read_text().count(m["find"])
        if count != 1:
            fail(f"mutant {m['name']}: its find text occurs {count} times in {m['file']} "
                 "(it must occur exactly once; update the catalogue)")
    return [m for m in mutants if not only or m["name"] in only]


def sync_tree():
    """Copy the working tree's files (tracked and untracked, not ignored) into TREE."""
    listed = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT,
                            capture_output=True, check=True).stdout.decode().split("\0")
    wanted = {name for name in listed if name and (ROOT / name).is_file()}
    wanted |= {str(p.relative_to(ROOT)) for p in (ROOT / "fmi-headers").glob("*.h")}
    for name in sorted(wanted):
        source, target = ROOT / name, TREE / name
        if not target.is_file() or target.read_bytes() != source.read_bytes():
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source, target)  # a fresh mtime, so that cargo rebuilds
            shutil.copymode(source, target)
    venv = TREE / ".venv"
    if not venv.exists():
        venv.symlink_to(ROOT / ".venv")
    for path in TREE.rglob("*"):
        relative = path.relative_to(TREE)
        if relative.parts[0] in ("target", ".venv"):
            continue
        if path.is_file() and str(relative) not in wanted:
            path.unlink()


def run(command, env=None, timeout=1800):
    try:
        return subprocess.run(command, cwd=TREE, capture_output=True, text=True,
                              env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        return subprocess.CompletedProcess(command, 124, "", "timed out")


def build():
    """The quick build (release arithmetic, no LTO: an edit rebuilds in seconds), packed
    into target/quick/ as scripts/test --quick packs it."""
    result = run(["cargo", "build", "--profile", "quick", "--locked", "--quiet"])
    if result.returncode == 0:
        result = run(["target/quick/suspension", "pack", "--out", "target/quick/fmu", "--ssp-out", "target/quick/ssp"])
    if result.returncode == 0:
        # The Python package of the mutated tree, where its tests import it from.
        shutil.rmtree(TREE / "target" / "quick" / "python", ignore_errors=True)
        result = run([str(VENV_PIP), "install", "--quiet", "--no-deps", "--no-build-isolation",
                      "--target", "target/quick/python", "."],
                     env=dict(os.environ, SUSPENSION_WHEEL_PROFILE="quick"))
    return result


def first_failure(output, pattern):
    match = re.search(pattern, output, re.MULTILINE)
    return match.group(1) if match else "(see the log)"


def suite(python, with_valgrind):
    """The suite on the quick build, without the cross platforms, the browser and (unless
    the mutant asks) valgrind; returns (caught, first failing test)."""
    # The copy packs linux64 only (no cross build per mutant): skip the Windows and arm64 tests.
    env = dict(os.environ, SUSPENSION_SKIP_CROSS="1", SUSPENSION_BUILD="quick")
    selection = [] if with_valgrind else ["-k", "not valgrind"]
    # The catalogue's own check fails under every mutant (its find text is gone), so it
    # would "catch" them all: leave it out, it tests the catalogue, not the code.
    # The browser test needs the page's WebAssembly build (minutes a mutant); the same
    # computations run natively in the explorer crate's tests.
    tests = run([python, "-m", "pytest", "tests", "-x", "-q", "-p", "no:cacheprovider", "-n", "auto",
                 "--ignore", "tests/test_mutant_catalogue.py", "--ignore", "tests/test_explorer.py",
                 *selection], env=env)
    if tests.returncode != 0:
        return True, first_failure(tests.stdout, r"^FAILED (\S+)") if "FAILED" in tests.stdout \
            else first_failure(tests.stdout + tests.stderr, r"^(ERROR \S+)")
    unit = run(["cargo", "test", "--profile", "quick", "--locked", "--quiet",
                "-p", "suspension-fmu", "-p", "suspension-fmu-explorer"])
    if unit.returncode != 0:
        return True, "cargo test: " + first_failure(unit.stdout + unit.stderr, r"^---- (\S+) stdout ----")
    return False, ""


def main():
    parser = script_cli.Parser(prog="mutants",
        description="Run the mutation catalogue against the fast test suite "
                    "(pytest through the built FMUs, then cargo's unit tests).")
    parser.add_argument("--catalogue", type=pathlib.Path, default=ROOT / "tests" / "mutants.toml",
                        help="the catalogue to run (default: tests/mutants.toml)")
    parser.add_argument("--only", action="append", default=[], metavar="NAME",
                        help="run only this mutant (repeatable)")
    parser.add_argument("--list", action="store_true", help="list the mutants and exit")
    args = parser.parse_args()
    mutants = load(args.catalogue, args.only)
    if args.list:
        for m in mutants:
            print(f"{m['name']:28s} {m['file']:36s} {m['why']}")
        return 0
    if shutil.which("cargo") is None:
        fail("cargo is not installed")
    if not (ROOT / "fmi-headers" / "fmi2Functions.h").is_file():
        fail("fmi-headers/ has no FMI headers: run scripts/copy-fmi-headers (scripts/test does)")
    TREE.mkdir(parents=True, exist_ok=True)
    sync_tree()
    print(f"== baseline: building the unmutated copy in {TREE.relative_to(ROOT)}", flush=True)
    baseline = build()
    if baseline.returncode != 0:
        fail("the unmutated tree does not build:\n" + baseline.stderr[-2000:])
    caught, why = suite(sys.executable, with_valgrind=False)
    if caught:
        fail(f"the unmutated tree fails its own tests ({why}); fix that first")
    results = []
    for m in mutants:
        path = TREE / m["file"]
        pristine = path.read_text()
        start = time.monotonic()
        try:
            path.write_text(pristine.replace(m["find"], m["replace"], 1))
            built = build()
            if built.returncode != 0:
                verdict, detail = "unviable", "does not build"
            else:
                was_caught, detail = suite(sys.executable, m.get("valgrind", False))
                verdict = "caught" if was_caught else "MISSED"
        finally:
            path.write_text(pristine)
        results.append((m, verdict, detail))
        print(f"{verdict:8s} {m['name']:28s} {time.monotonic() - start:5.0f} s  {detail}", flush=True)
    build()  # leave the copy built unmutated
    counted = [r for r in results if r[1] != "unviable"]
    caught = sum(r[1] == "caught" for r in counted)
    print(f"\nscore: {caught}/{len(counted)} caught"
          + (f", {len(results) - len(counted)} unviable" if len(counted) < len(results) else ""))
    for m, verdict, _ in results:
        if verdict == "MISSED":
            print(f"  missed: {m['name']}: {m['why']} ({m['file']})")
    return 0 if caught == len(counted) else 1


if __name__ == "__main__":
    sys.exit(main())
