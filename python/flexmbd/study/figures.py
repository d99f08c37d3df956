"""Figures of a study (matplotlib, PNG): every response against every numeric parameter, and the sensitivity ranking
by Spearman's rank correlation ρ between each parameter and each response over the completed cases. Values SI."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from pandas.api.types import is_numeric_dtype

from flexmbd.post.results import COMPLETED

RESPONSE_EXCLUDED = ("wall_time",)


def responses(table: Any, parameters: list[str]) -> list[str]:
    """The numeric collected columns (not parameters, not bookkeeping, not the times and places of extremes)."""
    return [
        c
        for c in table.columns
        if c not in parameters
        and c not in RESPONSE_EXCLUDED
        and not c.endswith(("_time", "_arc_length", "_fibre"))
        and is_numeric_dtype(table[c])
    ]


def sensitivity(table: Any, parameters: list[str]) -> Any:
    """Spearman ρ of every numeric parameter (rows) with every response (columns) over the completed cases; NaN
    where a column does not vary."""
    done = table[table["status"].isin(COMPLETED)]
    numeric = [p for p in parameters if is_numeric_dtype(done[p])]
    ranks = done[numeric + responses(done, parameters)].rank()
    return ranks.corr().loc[numeric, responses(done, parameters)]


def _file_name(column: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", column)


PASSAGE_LINES = (
    ("mean", "-", "F_m"),
    ("statistical_max", "--", "F_m ± 3σ"),
    ("statistical_min", "--", None),
    ("max", ":", "max, min"),
    ("min", ":", None),
)
"""The contact-force statistics drawn in one plot per pantograph, collected as ``P_mean`` … (``passages = true``)."""


def _per_parameter(
    done: Any, numeric: list[str], draw: Callable[[Any, str], None], ylabel: str, title: str, path: Path
) -> Path:
    """One panel per numeric parameter, each drawn by ``draw(axes, parameter)``, saved to ``path``."""
    fig, axes = plt.subplots(1, len(numeric), figsize=(3.8 * len(numeric), 3.4), squeeze=False, sharey=True)
    for ax, p in zip(axes[0], numeric, strict=True):
        draw(ax, p)
        ax.set_xlabel(f"{p} [SI]")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel(ylabel)
    fig.suptitle(f"{title} ({len(done)} completed cases)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def passage_figures(done: Any, numeric: list[str], directory: Path) -> list[Path]:
    """``passage_<P>.png`` per pantograph P whose statistics were collected: F_m, F_m ± 3σ and the filtered
    extremes [N] against each numeric parameter, in one panel each."""
    written = []
    for name in (c.removesuffix("_statistical_max") for c in done.columns if c.endswith("_statistical_max")):

        def draw(ax: Any, p: str, name: str = name) -> None:
            ordered = done.sort_values(p)
            for key, style, label in PASSAGE_LINES:
                ax.plot(ordered[p], ordered[f"{name}_{key}"], style, marker="o", color="tab:blue", label=label)
            ax.legend(fontsize="small")

        path = directory / f"passage_{_file_name(name)}.png"
        title = f"EN 50318 statistics of {name}"
        written.append(_per_parameter(done, numeric, draw, f"contact force of {name} [N]", title, path))
    return written


def write_study_figures(table: Any, parameters: list[str], directory: Path) -> list[Path]:
    """``response_<column>.png`` per response (one panel per parameter; failed cases left out), ``passage_<P>.png``
    per pantograph whose statistics were collected, and
    ``sensitivity.png`` (|ρ| per parameter, the most influential first, one group per response), plus
    ``sensitivity.csv``. Returns the files written."""
    directory.mkdir(parents=True, exist_ok=True)
    done = table[table["status"].isin(COMPLETED)]
    written: list[Path] = []
    numeric = [p for p in parameters if is_numeric_dtype(table[p])]
    if done.empty or not numeric:
        return written
    for response in responses(done, parameters):

        def draw(ax: Any, p: str, response: str = response) -> None:
            ax.plot(done[p], done[response], "o", color="tab:blue")

        path = directory / f"response_{_file_name(response)}.png"
        title = f"{response} against each parameter"
        written.append(_per_parameter(done, numeric, draw, f"{response} [SI]", title, path))
    written += passage_figures(done, numeric, directory)
    rho = sensitivity(table, parameters)
    rho.to_csv(directory / "sensitivity.csv")
    written.append(directory / "sensitivity.csv")
    order = rho.abs().max(axis=1).sort_values(ascending=False).index
    fig, ax = plt.subplots(figsize=(7, 0.5 + 0.45 * len(order) * max(1, len(rho.columns)) ** 0.5))
    height = 0.8 / max(1, len(rho.columns))
    y = np.arange(len(order))
    for k, response in enumerate(rho.columns):
        ax.barh(y + k * height, rho.loc[order, response].abs().fillna(0.0), height, label=response)
    ax.set_yticks(y + 0.4 - height / 2, list(order))
    ax.invert_yaxis()
    ax.set_xlim(0, 1)
    ax.set_xlabel("|Spearman ρ| between parameter and response")
    ax.set_title("sensitivity ranking (most influential first)")
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    path = directory / "sensitivity.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    written.append(path)
    return written
