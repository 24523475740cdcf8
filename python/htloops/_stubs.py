"""The type stubs of the package (__init__.pyi) and docs/options.md, both made from the option
table (htloops.OPTIONS, the library's src/htloops/api/option_table.cpp) and the functions'
signatures, which are made from it too:

    python3 -m htloops._stubs --pyi python/htloops/__init__.pyi --docs docs/options.md
        rewrites both files (run it after changing the table or a function);
    python3 -m htloops._stubs --check --pyi ... --docs ...
        exits 1, naming the file, when one is not what the table makes (a test runs it).
"""

import argparse
import inspect
import sys

import htloops

# The parameters that are not the table's (they come before its keywords) and what each
# function returns, for the stubs.
POSITIONAL = {"V": "ArrayLike | Any", "F": "ArrayLike | None", "loops": "Any | None",
              "volume": "ArrayLike", "iso": "float", "path": "str | os.PathLike[str]"}
Result = "dict[str, Any]"
Mesh = "tuple[NDArray[np.float64], NDArray[np.int64]]"
RETURNS = {
    "loops": Result, "loops_file": Result, "loops_iso": Result, "read_mesh": Mesh,
    "repair": "tuple[NDArray[np.float64], NDArray[np.int64], dict[str, Any]]",
    "classify": "list[dict[str, Any]]", "features": Result,
    "simplify": "tuple[NDArray[np.float64], NDArray[np.int64], dict[str, Any]]",
    "simplify_iso": "tuple[NDArray[np.float64], NDArray[np.int64], dict[str, Any], "
                    "NDArray[np.float64] | None]",
    "render": "NDArray[np.uint8]", "write_loops": "None", "write_viewer": "None",
    "write_mesh": "None", "to_json": "Any",
}
HEADER = '''\
# Type stubs of htloops, made by `python3 -m htloops._stubs` from the option table
# (src/htloops/api/option_table.cpp): do not edit by hand.
import os
from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str
ERROR_KINDS: dict[str, int]
OPTIONS: list[dict[str, Any]]

class Error(ValueError):
    kind: str
    exit_code: int
    def __init__(self, message: str, kind: str, exit_code: int) -> None: ...

class HtloopsWarning(UserWarning): ...

def keywords(function: str) -> list[dict[str, Any]]: ...
'''


def _parameter(p):
    if p.name in POSITIONAL and p.kind != p.KEYWORD_ONLY:
        text = f"{p.name}: {POSITIONAL[p.name]}"
    elif p.annotation is not p.empty:
        text = f"{p.name}: {p.annotation}"
    else:
        text = f"{p.name}: Any"
    if p.default is not p.empty:
        text += f" = {p.default!r}"
    return text


def stub_text():
    out = [HEADER]
    for name in RETURNS:
        sig = inspect.signature(getattr(htloops, name))
        params, star = [], False
        for p in sig.parameters.values():
            if p.kind == p.KEYWORD_ONLY and not star:
                params.append("*")
                star = True
            params.append(_parameter(p))
        out.append(f"def {name}({', '.join(params)}) -> {RETURNS[name]}: ...")
    return "\n".join(out) + "\n"


def _cell(text):
    return text.replace("|", "\\|").replace("\n", " ")


def _join(names, fmt):
    return ", ".join(fmt.format(n) for n in names)


def docs_text():
    out = ["# Options: the CLI and Python side by side", "",
           "<!-- Made by `python3 -m htloops._stubs --docs docs/options.md` from the option table",
           "     (src/htloops/api/option_table.cpp); a test checks that it is current. -->", "",
           "Every option of every subcommand and function, once. The CLI registers its options "
           "from this table and the Python package takes and documents its keywords from it, "
           "so a word means the same on both sides: the same default, the same values, the "
           "same refusals. A flag `--no-X` stands for the keyword being False. Where Python "
           "has no keyword, the last column says what it has instead.", "",
           "| Python keyword = default | CLI flag = default | values | meaning | "
           "CLI subcommands | Python functions |",
           "|---|---|---|---|---|---|"]
    for row in htloops.OPTIONS:
        if row["functions"]:
            default = f" = `{row['python_default']}`" if row["python_default"] else " (required)"
            keyword = f"`{row['keyword']}`{default}"
        else:
            keyword = "-"
        if row["flag"]:
            flag = f"`{row['flag']}`" + (f" = `{row['cli_default']}`" if row["cli_default"] else "")
        else:
            flag = "-"
        functions = _join(row["functions"], "`{}()`") if row["functions"] else _cell(row["python_instead"])
        out.append(f"| {keyword} | {flag} | {_cell(row['values'])} | {_cell(row['help'])} | "
                   f"{_join(row['commands'], '`{}`')} | {functions} |")
    return "\n".join(out) + "\n"


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m htloops._stubs")
    p.add_argument("--pyi", help="the stubs file to write or check")
    p.add_argument("--docs", help="docs/options.md to write or check")
    p.add_argument("--check", action="store_true", help="check the files, write nothing")
    a = p.parse_args(argv)
    if not a.pyi and not a.docs:
        sys.stdout.write(stub_text())
        return 0
    stale = []
    for path, text in ((a.pyi, stub_text), (a.docs, docs_text)):
        if not path:
            continue
        made = text()
        if a.check:
            with open(path, encoding="utf-8") as f:
                if f.read() != made:
                    stale.append(path)
        else:
            with open(path, "w", encoding="utf-8") as f:
                f.write(made)
    for path in stale:
        print(f"{path}: not what the option table makes; run python3 -m htloops._stubs "
              "--pyi python/htloops/__init__.pyi --docs docs/options.md", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
