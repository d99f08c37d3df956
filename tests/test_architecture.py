"""The package's shape: no import cycles between its modules (counting imports inside functions too, but not those
for type checking only), and the layers import only downwards."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "python" / "flexmbd"


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _type_checking_only(node: ast.If) -> bool:
    return isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"


def _imports(tree: ast.AST, modules: set[str]) -> set[str]:
    """The package's modules imported anywhere in ``tree`` but under ``if TYPE_CHECKING:``."""
    found: set[str] = set()

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.If) and _type_checking_only(node):
            for child in node.orelse:
                visit(child)
            return
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name in modules)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for a in node.names:
                target = f"{node.module}.{a.name}"
                found.add(target if target in modules else node.module)
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return {m for m in found if m in modules}


def _graph() -> dict[str, set[str]]:
    paths = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    modules = {*paths, "flexmbd._core"}  # the compiled core imports nothing of the package
    graph = {name: _imports(ast.parse(path.read_text()), modules) - {name} for name, path in paths.items()}
    return graph | {"flexmbd._core": set()}


def test_the_package_has_no_import_cycle() -> None:
    graph = _graph()
    assert len(graph) > 20 and "flexmbd.model.model" in graph
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(module: str) -> None:
        state[module] = 1
        path.append(module)
        for target in sorted(graph[module]):
            if state.get(target) == 1:
                cycle = [*path[path.index(target) :], target]
                raise AssertionError("import cycle: " + " → ".join(cycle))
            if target not in state:
                visit(target)
        path.pop()
        state[module] = 2

    for module in sorted(graph):
        if module not in state:
            visit(module)


def test_the_cycle_check_finds_a_cycle(tmp_path: Path) -> None:
    """The check itself: a module importing a module that imports it back is a cycle."""
    modules = {"flexmbd.a", "flexmbd.b"}
    a = _imports(ast.parse("def f():\n    from flexmbd.b import x\n"), modules)
    b = _imports(
        ast.parse("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    import flexmbd.c\nimport flexmbd.a\n"),
        modules,
    )
    assert a == {"flexmbd.b"} and b == {"flexmbd.a"}


def test_lower_layers_do_not_import_higher_ones() -> None:
    """post ← model ← io ← report ← job ← study ← cli: post-processing works on arrays and the compiled system, the
    model-building API returns its results and knows nothing of files' readers, reports or studies. Three imports go
    up on purpose: a simulation writes its results file while it runs, results write their CSV, and their tables
    take the units of the results file's datasets."""
    order = ["flexmbd.post", "flexmbd.model", "flexmbd.io", "flexmbd.report", "flexmbd.job", "flexmbd.study"]
    allowed_upwards = {
        ("flexmbd.model.model", "flexmbd.io.results_writer"),
        ("flexmbd.post.results", "flexmbd.io.sensors_csv"),
        ("flexmbd.post.tables", "flexmbd.io.results_format"),
    }
    for module, targets in _graph().items():
        layer = next((k for k, prefix in enumerate(order) if module.startswith(prefix)), None)
        if layer is None:
            continue
        for target in targets:
            above = [k for k, prefix in enumerate(order) if target.startswith(prefix) and k > layer]
            assert not above or (module, target) in allowed_upwards, f"{module} imports {target} from a layer above"


def test_every_study_statistic_has_its_function() -> None:
    """The study file's statistic names (a Literal type) and the functions computing them are the same set."""
    import typing

    from flexmbd.study.study import STATISTICS, Statistic

    assert list(typing.get_args(Statistic)) == list(STATISTICS)
