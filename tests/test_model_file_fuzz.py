"""Fuzzing model files: mutations of the two complete example files (values of every type in place of any value,
keys deleted, duplicated, renamed or moved into other tables, random bytes, truncated text) through ``flexmbd
check``, through ``flexmbd run`` with a short simulated time, and through the installed command. Every outcome is
exit 0, 1 or 2, a non-zero one with a one-paragraph message naming the file; never a traceback, a panic, an
internal error or a hang; and ``run`` refuses as bad input (exit 2) exactly what ``check`` refuses."""

from __future__ import annotations

import copy
import functools
import random
import subprocess
import sys
import time
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import tomli_w
from flexmbd.cli import app
from hypothesis import given, settings
from hypothesis import strategies as st
from reliability import tally
from typer.testing import CliRunner

pytestmark = pytest.mark.slow  # processes, fuzz cases, studies or examples: the full tier

ROOT = Path(__file__).resolve().parents[1]
SEEDS = {
    "seed.toml": ROOT / "examples" / "seed" / "seed.toml",
    "all_items.toml": Path(__file__).parent / "model_files" / "all_items.toml",
}
TEXTS = {name: path.read_text() for name, path in SEEDS.items()}
DOCUMENTS = {name: tomllib.loads(text) for name, text in TEXTS.items()}
# a short run: 20 steps of the seed (and of each of its four mesh-study runs), 4 of all_items
SHORT_RUN = ["--set", "solver.t_end=0.002", "--set", "report.times=[0.001]", "--no-report"]
RUN_TIME_LIMIT = 60.0  # s per case
WHAT = "mutations of seed.toml and all_items.toml: values of every type, keys deleted/renamed/moved, bytes, truncation"


Gen = Callable[[random.Random], Any]  # a generator of values from a random source


def one_of(*options: Any) -> Gen:
    """One of ``options``, each equally likely; an option that is itself a generator is called."""
    return lambda rnd: (lambda o: o(rnd) if callable(o) else o)(rnd.choice(options))


def floats(rnd: random.Random) -> float:
    """A float of any magnitude and sign (subnormal to 1e308)."""
    return rnd.choice([-1, 1]) * 10.0 ** rnd.uniform(-323, 308)


def text(rnd: random.Random) -> str:
    """Up to 12 characters: letters, digits, punctuation, control characters, non-ASCII letters."""
    pool = "azAZ09_-.=/,;:#[]{}\"' \t\n\x00\x1b\x7fé€σ𝔁"
    return "".join(rnd.choice(pool) for _ in range(rnd.randint(0, 12)))


SPECIAL = (0, 1, -1, 2, 3, 12, 0.0, -0.0, 0.5, 1e-3, 1e308, -1e308, 1e-308, 5e-324, 2**63 - 1, 16**1200)
NUMBERS = one_of(
    one_of(*SPECIAL),
    one_of(float("nan"), float("inf"), float("-inf")),
    lambda rnd: rnd.randint(-(2**70), 2**70),
    lambda rnd: rnd.randint(-20, 20),
    floats,
)
UNITS = (
    *("", "m", "mm", "kg", "g", "s", "ms", "Hz", "rpm", "rad/s", "deg", "rad", "N", "N*m", "Pa", "GPa", "kg/m^3"),
    *("m/s", "m/s^2", "N/m", "N*s/m", "N*m/rad", "kg*m^2", "m^2", "m^4", "1/s", "degC", "%", "furlong", "mm mm"),
    *("m**9**9", "/", "(", "m^(2)"),
)
AMOUNTS = ("0", "1", "-1", "2.5", "0.4", "1e308", "1e-308", "1e999", "nan", "inf", "1,5", "9**9**9", "")
QUANTITIES = lambda rnd: f"{rnd.choice(AMOUNTS)} {rnd.choice(UNITS)}".strip()  # noqa: E731
WORDS = one_of(
    *("", " ", "FB", "RB", "steel", "wire", "arm", "hub", "slider", "rod", "clamp", "weld", "tip_y", "tip_x"),
    *("start", "end", "top", "bottom", "harmonic", "ramp", "tabulated", "constant", "general", "circular"),
    *("force", "moment", "distributed", "stress", "strain", "reaction", "position", "revolute", "prescribed_node"),
    *("eurocode3:160e6", "basquin:900e6,-0.09", "goodman:nan", "16 rad/s", "960 rpm", "x" * 300),
)
ODD_NAMES = ("a.b", "a=b", ".", "..", "a/b", "a,b", "[/x]", "[bold]", "a\nb", " ", "", "x" * 300)
KEYS = one_of(
    *("type", "kind", "shape", "at", "a", "b", "beam", "body", "ground", "local", "s", "element", "xi"),
    *("elements", "points", "section", "material", "fibre", "joint", "sensor", "t_end", "dt", "frequency"),
    *("mass", "inertia", "position", "velocity", "function", "times", "values", "mesh_study", "report"),
    *ODD_NAMES,
    text,
)
SCALARS = one_of(
    NUMBERS, NUMBERS, NUMBERS, QUANTITIES, QUANTITIES, WORDS, one_of(*ODD_NAMES), text, one_of(True, False)
)


def values(rnd: random.Random, depth: int = 0) -> Any:
    """A scalar, or an array or inline table of values (nested at most twice)."""
    kind = rnd.choice(["scalar", "scalar", "array", "table"] if depth < 2 else ["scalar"])
    if kind == "scalar":
        return SCALARS(rnd)
    if kind == "array":
        return [values(rnd, depth + 1) for _ in range(rnd.randint(0, 4))]
    return {KEYS(rnd): values(rnd, depth + 1) for _ in range(rnd.randint(0, 3))}


def _paths(node: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every key path (and list index) of a document, depth first."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    found = []
    for key, value in items:
        found.append((*prefix, key))
        found.extend(_paths(value, (*prefix, key)))
    return found


def _tables(node: dict[str, Any], prefix: tuple[str, ...] = ()) -> list[tuple[str, ...]]:
    """The path of every table of a document, the document itself first."""
    found = [prefix]
    for key, value in node.items():
        if isinstance(value, dict):
            found.extend(_tables(value, (*prefix, key)))
    return found


def _numeric(value: Any) -> bool:
    """Whether ``value`` is a number or a quantity string."""
    if isinstance(value, str):
        return value[:1] in tuple("-0123456789")
    return isinstance(value, int | float) and not isinstance(value, bool)


def _nearby(rnd: random.Random, value: Any) -> Any:
    """A value near a number or quantity string ``value``: scaled, or (a quantity) with another unit."""
    if isinstance(value, str):
        return f"{value.split()[0]} {rnd.choice(UNITS)}"
    return value * rnd.choice([0, -1, 0.5, 2, 10, 1e3, 1e-3, 1e6, 1e-6])


def _at(doc: Any, path: tuple[Any, ...]) -> Any:
    for key in path:
        doc = doc[key]
    return doc


def mutated_document(rnd: random.Random, gentle: bool) -> tuple[str, dict[str, Any], list[str]]:
    """A seed document changed by 1–3 mutations, or ``gentle``: by one value changed to a number, a quantity or a
    value near it; (seed name, document, what was done)."""
    name = rnd.choice(sorted(DOCUMENTS))
    doc = copy.deepcopy(DOCUMENTS[name])
    done = []
    for _ in range(1 if gentle else rnd.choice([1, 1, 1, 2, 3])):
        paths = _paths(doc)
        kind = "change" if gentle else rnd.choice(["change"] * 4 + ["replace", "delete", "rename", "move", "insert"])
        leaves = [
            p for p in paths if not isinstance(_at(doc, p), dict | list) and (not gentle or _numeric(_at(doc, p)))
        ]
        if kind == "change" and leaves:  # a single value changed to another scalar
            path = rnd.choice(leaves)
            parent = _at(doc, path[:-1])
            near = functools.partial(_nearby, value=parent[path[-1]])
            parent[path[-1]] = rnd.choice([NUMBERS, QUANTITIES, near, near])(rnd) if gentle else SCALARS(rnd)
            done.append(f"change {'.'.join(map(str, path))!r} to {parent[path[-1]]!r:.60}")
            continue
        if kind == "insert" or not paths:
            table = rnd.choice(_tables(doc))
            key = KEYS(rnd)
            _at(doc, table)[key] = values(rnd)
            done.append(f"insert {'.'.join((*table, key))!r}")
            continue
        path = rnd.choice(paths)
        parent, key = _at(doc, path[:-1]), path[-1]
        if kind in ("change", "replace"):
            parent[key] = values(rnd)
        elif kind == "delete":
            del parent[key]
        elif isinstance(parent, dict):  # rename or move a key of a table
            value = parent.pop(key)
            target = parent if kind == "rename" else _at(doc, rnd.choice(_tables(doc)))
            target[KEYS(rnd) if kind == "rename" else key] = value
        done.append(f"{kind} {'.'.join(map(str, path))!r}")
    return name, doc, done


def mutated_file(rnd: random.Random, gentle: bool = False) -> tuple[bytes, str]:
    """The bytes of a mutated model file and what was done to it: a mutated document (see ``mutated_document``),
    written as TOML, and then, unless ``gentle``, perhaps a line duplicated (duplicate keys and tables), deleted or
    swapped, random bytes inserted or the text truncated."""
    name, doc, done = mutated_document(rnd, gentle)
    text = tomli_w.dumps(doc).encode()
    edit = "none" if gentle else rnd.choice(["none"] * 9 + ["duplicate", "delete", "swap", "bytes", "truncate"])
    lines = text.splitlines(keepends=True)
    i, j, position = rnd.randrange(len(lines)), rnd.randrange(len(lines)), rnd.randint(0, len(text))
    if edit == "duplicate":
        lines.insert(i, lines[i])
    elif edit == "delete":
        del lines[i]
    elif edit == "swap":
        lines[i], lines[j] = lines[j], lines[i]
    if edit in ("duplicate", "delete", "swap"):
        text = b"".join(lines)
        done.append(f"{edit} line {i + 1}")
    elif edit == "bytes":
        text = text[:position] + rnd.randbytes(rnd.randint(1, 8)) + text[position:]
        done.append(f"bytes at {position}")
    elif edit == "truncate":
        text = text[:position]
        done.append(f"truncate at {position}")
    return text, f"{name}: {'; '.join(done)}"


# Each case comes from its own random source: hypothesis picks the seeds (fixed by the profile), the mutation is
# drawn from them uniformly over the whole file; hypothesis' own strategies would favour the first fields of a file
# and repeat near-identical cases.
SOURCES = st.randoms(use_true_random=True)


def _check_message(what: str, code: int, stderr: str, names: tuple[str, ...]) -> None:
    """A clean outcome of the case ``what``: exit 0, 1 or 2; no traceback, panic or internal error; a failure said
    in one paragraph that names the file (or, for a failed simulation, where its outputs are)."""
    assert code in (0, 1, 2), (what, code, stderr)
    for bad in ("Traceback", "internal error", "panicked"):
        assert bad not in stderr, (what, stderr)
    if code:
        assert stderr.startswith("error: ") and stderr.strip().count("\n") == 0, (what, stderr)
        assert any(name in stderr for name in names), (what, stderr)


def _invoke(what: str, args: list[str]) -> tuple[int, str]:
    """The exit code and stderr of the command ``args`` run in this process on the case ``what``; an exception
    escaping the command fails the test."""
    result = CliRunner().invoke(app, args)
    assert result.exception is None or isinstance(result.exception, SystemExit), (what, repr(result.exception))
    return result.exit_code, result.stderr


@pytest.mark.timeout(600)  # a case that hangs fails the test instead of stopping the suite
@settings(max_examples=600)
@given(SOURCES)
def test_check_survives_mutated_files(tmp_path_factory, rnd):
    text, what = mutated_file(rnd)
    path = tmp_path_factory.mktemp("check") / "model.toml"
    path.write_bytes(text)
    code, stderr = _invoke(what, ["check", str(path)])
    _check_message(what, code, stderr, (str(path),))
    tally("model files: flexmbd check", f"exit {code}", WHAT)


@pytest.mark.timeout(600)
@settings(max_examples=100)
@given(SOURCES)
def test_run_survives_mutated_files_and_agrees_with_check(tmp_path_factory, rnd):
    text, what = mutated_file(rnd, gentle=True)
    directory = tmp_path_factory.mktemp("run")
    path, out = directory / "model.toml", directory / "out"
    path.write_bytes(text)
    checked, _ = _invoke(what, ["check", str(path), *SHORT_RUN[:-1]])
    start = time.perf_counter()
    code, stderr = _invoke(what, ["run", str(path), "--out", str(out), *SHORT_RUN])
    assert time.perf_counter() - start < RUN_TIME_LIMIT, what
    _check_message(what, code, stderr, (str(path), str(out)))
    assert (checked == 2) == (code == 2), (what, checked, code, stderr)
    tally("model files: flexmbd run (0.002 s simulated)", f"exit {code}", WHAT)


@settings(max_examples=15)
@given(SOURCES, st.sampled_from(["check", "run"]))
def test_the_installed_command_survives_mutated_files(tmp_path_factory, rnd, command):
    text, what = mutated_file(rnd, gentle=command == "run")
    directory = tmp_path_factory.mktemp("process")
    path, out = directory / "model.toml", directory / "out"
    path.write_bytes(text)
    args = [str(path)] if command == "check" else [str(path), "--out", str(out), *SHORT_RUN]
    done = subprocess.run(
        [sys.executable, "-m", "flexmbd", command, *args],
        capture_output=True,
        text=True,
        timeout=RUN_TIME_LIMIT,
        check=False,
    )
    _check_message(what, done.returncode, done.stderr, (str(path), str(out)))
    tally(f"model files: {command} as a process", f"exit {done.returncode}", WHAT)
