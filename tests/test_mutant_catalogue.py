"""The mutation catalogue stays runnable: every mutant's find text occurs exactly once
in its file (a refactor that moves the code must move the mutant too), checked with
scripts/mutants' own loader."""

import sys

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import mutants  # noqa: E402


def test_every_mutant_applies_to_exactly_one_place():
    catalogue = mutants.load(ROOT / "tests" / "mutants.toml", [])
    assert len(catalogue) >= 40
    names = [m["name"] for m in catalogue]
    assert len(names) == len(set(names))
