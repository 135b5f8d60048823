"""The project's documents as the tests read them: the README and every page of docs/,
and the fenced code blocks in them."""

import re

from conftest import ROOT


def pages():
    """README.md and docs/**/*.md, relative paths first to last."""
    return [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md"))


def blocks(language):
    """(page, code) of every ```language block."""
    return [(page.relative_to(ROOT), code) for page in pages()
            for code in re.findall(rf"```{language}\n(.*?)```", page.read_text(), re.S)]
