"""Every Python snippet of the README and docs/python.md runs as written, from the
repository's root, so that the docs and the module cannot drift apart."""

import os
import re

import pytest

import htloops  # noqa: F401  (the snippets import it themselves; fail here if it is missing)
from conftest import REPO

SNIPPETS = [(doc, i, code) for doc in ("README.md", "docs/python.md")
            for i, code in enumerate(re.findall(r"```python\n(.*?)```",
                                                (REPO / doc).read_text(), re.S))]


def test_there_are_snippets():
    assert {doc for doc, _, _ in SNIPPETS} == {"README.md", "docs/python.md"}


@pytest.mark.parametrize("doc,i,code", SNIPPETS, ids=[f"{d}-{i}" for d, i, _ in SNIPPETS])
def test_snippet_runs(doc, i, code, monkeypatch):
    monkeypatch.chdir(REPO)
    exec(compile(code, f"{doc} snippet {i}", "exec"), {"__name__": "snippet"})
