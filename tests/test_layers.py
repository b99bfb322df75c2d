"""Dependency direction (ARCHITECTURE.md), checked on the source: the models import nothing of
each other or of the layers above them, only traffic/sumo.py imports libsumo, and the shared
modules import no layer."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import drivermodel

SRC = Path(drivermodel.__file__).parent
SHARED = (
    "drivermodel._jit",
    "drivermodel.polyline",
    "drivermodel.rates",
    "drivermodel.errors",
    "drivermodel.io",
)
#: what each model package may import of drivermodel besides itself
ALLOWED = {
    "cognition": SHARED,
    "body": SHARED,
    "vehicle": SHARED,
    "traffic": SHARED,
    "metrics": SHARED,
}
SUMO_MODULES = ("libsumo", "traci")


def _imports(path: Path) -> list[str]:
    names: list[str] = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.append(node.module)
    return names


def _files(package: str | None = None) -> list[Path]:
    root = SRC / package if package else SRC
    return sorted(root.rglob("*.py"))


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_model_imports_only_itself_and_shared_modules(package: str) -> None:
    own = f"drivermodel.{package}"
    for path in _files(package):
        for name in _imports(path):
            if name == "drivermodel" or name.startswith("drivermodel."):
                ok = name == own or name.startswith(own + ".") or name in ALLOWED[package]
                assert ok, f"{path.relative_to(SRC)} imports {name}"


def test_only_traffic_sumo_imports_libsumo() -> None:
    for path in _files():
        if path == SRC / "traffic" / "sumo.py":
            continue
        for name in _imports(path):
            assert name.split(".")[0] not in SUMO_MODULES, f"{path.relative_to(SRC)} imports {name}"


def test_shared_modules_import_no_layer() -> None:
    for mod in SHARED:
        path = SRC / f"{mod.split('.')[1]}.py"
        for name in _imports(path):
            if name.startswith("drivermodel."):
                assert name in SHARED, f"{path.name} imports {name}"
