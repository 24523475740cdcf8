"""One table of options behind the CLI and Python (src/htloops/api/option_table.cpp): each
side takes what the table says, with its defaults, and the files made from it are current."""

import inspect
import re
import subprocess
import sys
from pathlib import Path

import pytest

import htloops
from conftest import BINARY, GOOD, REPO

FUNCTIONS = ["loops", "loops_file", "loops_iso", "classify", "features", "simplify", "simplify_iso",
             "render", "write_viewer", "repair"]
COMMANDS = ["loops", "simplify", "features", "classify", "render", "view", "repair"]


def cli_flags(command):
    """Every flag `htloops COMMAND --help` lists (the long name where there are two)."""
    text = subprocess.run([str(BINARY), command, "--help"], capture_output=True, text=True,
                          check=True).stdout
    flags = set()
    for line in text.splitlines():
        m = re.match(r"\s+((?:-\w,)?--[a-z0-9-]+)", line)
        if m:
            flags.add(m.group(1))
    return flags - {"-h,--help"}, text


@pytest.mark.parametrize("command", COMMANDS)
def test_every_cli_flag_is_a_row_of_the_table_and_back(command):
    flags, text = cli_flags(command)
    rows = [r for r in htloops.OPTIONS if command in r["commands"]]
    assert flags == {r["flag"] for r in rows}
    for r in rows:
        # the table's help and default are what --help shows (CLI11 folds long lines)
        assert " ".join(r["cli_help"].split()[:6]) in " ".join(text.split()), (command, r["flag"])
        if r["cli_default"]:
            shown = re.escape(r["flag"].split(",")[-1]) + r" [^\n]*=" + re.escape(r["cli_default"]) + r"\b"
            assert re.search(shown, text), (command, r["flag"], r["cli_default"])


@pytest.mark.parametrize("function", FUNCTIONS)
def test_every_keyword_is_in_the_signature_with_the_tables_default(function):
    fn = getattr(htloops, function)
    params = inspect.signature(fn).parameters
    rows = [r for r in htloops.OPTIONS if function in r["functions"]]
    for r in rows:
        p = params[r["keyword"]]
        if r["python_default"]:
            assert p.default == eval(r["python_default"]), (function, r["keyword"])
            assert r["keyword"] + "=" in fn.__doc__, (function, r["keyword"])
    # and nothing else but the function's own arguments
    own = {n for n, p in params.items() if p.kind != p.KEYWORD_ONLY}
    assert own <= {"V", "F", "loops", "volume", "iso", "path"}
    assert set(params) - own == {r["keyword"] for r in rows if r["python_default"]}


def test_each_function_takes_every_keyword_of_the_table_at_its_default(shared):
    """The binding takes each keyword the table lists (and only those: it asserts every name
    it looks up is in the table), and the table's defaults are the library's: spelling them
    out changes nothing."""
    V, F = htloops.read_mesh(GOOD / "igltests__TinyTorus.obj")

    def defaults(function, drop=()):
        return {r["keyword"]: eval(r["python_default"]) for r in htloops.OPTIONS
                if function in r["functions"] and r["python_default"] and r["keyword"] not in drop}

    plain = htloops.loops(V, F)
    spelled = htloops.loops(V, F, **defaults("loops"))
    assert htloops.to_json(plain["loops"]) == htloops.to_json(spelled["loops"])
    path = str(GOOD / "igltests__TinyTorus.obj")
    assert htloops.to_json(htloops.loops_file(path, **defaults("loops_file"))["loops"]) == \
        htloops.to_json(htloops.loops_file(path)["loops"])
    a = htloops.features(V, F, **defaults("features"))
    assert htloops.to_json(a["features"]) == htloops.to_json(htloops.features(V, F)["features"])
    a = htloops.simplify(V, F, **dict(defaults("simplify"), count=1))
    b = htloops.simplify(V, F, count=1)
    assert (a[0] == b[0]).all() and (a[1] == b[1]).all()
    assert htloops.classify(V, F, plain, **defaults("classify")) == htloops.classify(V, F, plain)
    assert htloops.repair(V, F, **defaults("repair"))[2] == htloops.repair(V, F)[2]
    import numpy as np
    x, y, z = np.mgrid[-2:2:24j, -2:2:24j, -1:1:12j]
    volume = 0.5 ** 2 - (np.hypot(x, y) - 1.2) ** 2 - z ** 2
    a = htloops.loops_iso(volume, 0.0, **defaults("loops_iso"))
    assert htloops.to_json(a["loops"]) == htloops.to_json(htloops.loops_iso(volume, 0.0)["loops"])
    a = htloops.simplify_iso(volume, 0.0, **dict(defaults("simplify_iso"), genus0=True))
    b = htloops.simplify_iso(volume, 0.0, genus0=True)
    assert (a[1] == b[1]).all() and (a[3] == b[3]).all()
    try:
        image = htloops.render(V, F, plain, **dict(defaults("render"), width=64, height=48))
    except htloops.Error as e:
        pytest.skip(f"no pictures in this build: {e}")
    assert (image == htloops.render(V, F, plain, width=64, height=48)).all()


def test_an_unknown_keyword_is_a_type_error_naming_it():
    V, F = htloops.read_mesh(GOOD / "igltests__TinyTorus.obj")
    with pytest.raises(TypeError, match="'max_hole_edge'"):
        htloops.loops(V, F, max_hole_edge=3)
    with pytest.raises(TypeError, match="'ratio'"):  # features' keyword, not loops'
        htloops.loops(V, F, ratio=2)


def test_messages_spell_options_as_the_caller_does():
    """A refusal names the option as the side that was asked writes it."""
    V, F = htloops.read_mesh(GOOD / "igltests__TinyTorus.obj")
    with pytest.raises(htloops.Error, match=r"genus0=True, count=K, max_length=L or max_relative_length=F"):
        htloops.simplify(V, F)
    c = subprocess.run([str(BINARY), "simplify", str(GOOD / "igltests__TinyTorus.obj"), "-o",
                        "/tmp/never.ply"], capture_output=True, text=True)
    assert c.returncode == 2
    assert "--genus0, --count K, --max-length L or --max-relative-length F" in c.stderr


def test_the_stubs_and_the_options_page_are_what_the_table_makes():
    c = subprocess.run([sys.executable, "-m", "htloops._stubs", "--check",
                        "--pyi", str(REPO / "python" / "htloops" / "__init__.pyi"),
                        "--docs", str(REPO / "docs" / "options.md")], capture_output=True, text=True)
    assert c.returncode == 0, c.stderr


def test_the_stubs_are_valid_python_that_names_every_public_function():
    import ast
    tree = ast.parse((REPO / "python" / "htloops" / "__init__.pyi").read_text())
    defined = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    public = {n for n in htloops.__all__ if callable(getattr(htloops, n)) and not isinstance(getattr(htloops, n), type)}
    assert public <= defined
