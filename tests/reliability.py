"""The ledger of the reliability tests: what each fuzz, kill and fault test tried and how every case ended.

Tests call ``tally(target, outcome)`` once per case; when the whole suite has run and passed with
``--reliability-ledger PATH``, ``conftest`` writes the table to PATH (``docs/reliability.md`` is the published one,
written by ``pytest --reliability-ledger docs/reliability.md``), so the document states what the tests themselves
did and an ordinary test run changes no tracked file.
"""

from __future__ import annotations

import datetime
from collections import Counter
from pathlib import Path

LEDGER: dict[str, Counter[str]] = {}
WHAT: dict[str, str] = {}
DOC = Path(__file__).resolve().parent.parent / "docs" / "reliability.md"

HEADER = """# Reliability: what was tried and what held

Written by the test suite (`tests/reliability.py`) at the end of a full, passing
`pytest --reliability-ledger docs/reliability.md`; do not edit by hand.
Every fuzz target runs a fixed number of cases with a fixed seed (hypothesis, derandomized), so the same run gives
the same cases. An outcome counted here is one the test accepted: a row with a traceback, a panic, a hang, NaN in a
successful result or a silent wrong answer would have failed the suite instead.

"""


def tally(target: str, outcome: str, what: str = "") -> None:
    """Counts one case of ``target`` that ended with ``outcome`` (e.g. ``"exit 2"``); ``what`` describes the target
    (kept from the first call)."""
    LEDGER.setdefault(target, Counter())[outcome] += 1
    if what:
        WHAT.setdefault(target, what)


def write_document(path: Path = DOC) -> None:
    """Writes the ledger as a Markdown table."""
    lines = [
        HEADER + f"Last written {datetime.date.today().isoformat()}.\n",
        "| target | what was tried | cases | outcomes |",
        "|---|---|---:|---|",
    ]
    for target in sorted(LEDGER):
        counts = LEDGER[target]
        outcomes = ", ".join(f"{k}: {v}" for k, v in sorted(counts.items()))
        lines.append(f"| {target} | {WHAT.get(target, '')} | {sum(counts.values())} | {outcomes} |")
    path.write_text("\n".join(lines) + "\n")
