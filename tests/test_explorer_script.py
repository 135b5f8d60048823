"""scripts/explorer's command line: a bad argument is one line on stderr and exit 2,
before anything is built or written (the page itself: tests/test_explorer.py)."""

import os
import subprocess

import pytest

from conftest import ROOT

SCRIPT = ROOT / "scripts" / "explorer"


@pytest.mark.parametrize("args, says", [
    (["--out"], "--out needs a folder"),
    (["--fast"], "unknown option --fast"),
    (["--out", "{file}/explorer"], "is not a writable folder"),
])
def test_bad_arguments_are_one_line_before_any_work(tmp_path, args, says):
    (tmp_path / "file").write_text("not a folder")
    args = [a.format(file=tmp_path / "file") for a in args]
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    run = subprocess.run([str(SCRIPT), *args], capture_output=True, text=True, timeout=60,
                         env=dict(os.environ, TMPDIR=str(scratch)))
    assert run.returncode == 2
    assert run.stderr.startswith("explorer: ") and says in run.stderr, run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
    assert not list(scratch.iterdir()), "it left files in its temporary folder"


def test_help_says_what_it_builds():
    run = subprocess.run([str(SCRIPT), "--help"], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0
    for text in ("target/explorer/", "wasm-bindgen", "npm ci", "index.html"):
        assert text in run.stdout, text
