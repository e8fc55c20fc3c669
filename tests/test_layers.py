"""The package's layers: no module imports from a layer above its own, anywhere in its source
(inside functions too), and the configuration layer loads without the compiled code.

Lowest first (docs/model.md, "Map of the modules"):
foundation (the configuration, its parameters and vocabulary, the errors, the version) <
numerics < model < solvers < analysis < study < application (files, outputs, command line) <
the package itself (``sftrail``, the public API, which may import anything).
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PACKAGE = SRC / "sftrail"

FOUNDATION = {"version", "errors", "config", "params", "keys", "factors"}
APPLICATION = {"io", "outputs", "cli", "warmup", "api", "batch", "__main__"}
LAYERS = ["foundation", "numerics", "model", "solvers", "analysis", "study", "application", "package"]


def module_name(path: Path, root: Path = SRC) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def layer(module: str) -> str:
    parts = module.split(".")
    if parts == ["sftrail"]:
        return "package"
    if len(parts) >= 2 and parts[1] in LAYERS:
        return parts[1]
    if parts[1] in FOUNDATION:
        return "foundation"
    if parts[1] in APPLICATION:
        return "application"
    raise AssertionError(f"{module}: in no layer; add it to one (tests/test_layers.py and docs/model.md)")


def imports(path: Path, root: Path = SRC) -> list[tuple[int, str]]:
    """(line, module) of every sftrail module the file imports, relative imports resolved (``root``:
    the directory that holds the package)."""
    here = module_name(path, root)
    package = here if path.name == "__init__.py" else here.rsplit(".", 1)[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names if a.name.split(".")[0] == "sftrail"]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                target = f"{base}.{node.module}" if node.module else base
            else:
                target = node.module or ""
            if target.split(".")[0] != "sftrail":
                continue
            for alias in node.names:   # 'from . import fast' imports the module sftrail.solvers.fast
                candidate = f"{target}.{alias.name}"
                is_module = (SRC / Path(*candidate.split("."))).with_suffix(".py").exists() or \
                    (SRC / Path(*candidate.split(".")) / "__init__.py").exists()
                out.append((node.lineno, candidate if is_module else target))
    return out


MODULES = sorted(PACKAGE.rglob("*.py"))


def test_every_module_is_in_a_layer():
    for path in MODULES:
        layer(module_name(path))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: module_name(p))
def test_no_module_imports_from_a_layer_above_its_own(path):
    own = layer(module_name(path))
    upward = [f"line {line}: {target} ({layer(target)})" for line, target in imports(path)
              if LAYERS.index(layer(target)) > LAYERS.index(own)]
    assert not upward, f"{module_name(path)} ({own}) imports from above: {'; '.join(upward)}"


def test_the_resolver_sees_relative_and_in_function_imports(tmp_path):
    """The check itself: an upward import written relatively inside a function is found."""
    probe = PACKAGE / "numerics" / "banded.py"
    found = dict((t, n) for n, t in imports(probe))
    assert not any(layer(t) != "numerics" for t in found)
    # beside a stand-in package, not in the source tree that other tests read meanwhile
    fake = tmp_path / "sftrail" / "numerics" / "_probe_for_test.py"
    fake.parent.mkdir(parents=True)
    fake.write_text("def f():\n    from ..solvers import fast\n    from .. import outputs\n")
    targets = [t for _, t in imports(fake, root=tmp_path)]
    assert targets == ["sftrail.solvers.fast", "sftrail.outputs"]


def test_the_configuration_loads_without_the_compiled_code():
    """The workflow parses the configuration on every start (and every cluster job): the
    foundation must not pull numba or the solvers in."""
    code = ("import sys; import sftrail.params, sftrail.factors, sftrail.config, sftrail.keys; "
            "print(sorted(m for m in sys.modules if m == 'numba' or m.startswith('sftrail.')))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "numba" not in loaded and "sftrail.solvers" not in loaded, loaded


def test_the_map_of_the_modules_in_docs_matches_the_code():
    """docs/model.md, "Map of the modules": each layer's row names exactly its modules, and every
    `module.function` the rows cite exists."""
    import importlib
    import re

    text = (SRC.parent / "docs" / "model.md").read_text().split("## Map of the modules", 1)[1].split("\n## ", 1)[0]
    rows = [line.split("|")[1:-1] for line in text.splitlines() if line.startswith("| ") and "---" not in line][1:]
    by_layer = {}
    for path in MODULES:
        name = module_name(path)
        if path.name != "__init__.py" and name.count(".") >= 1:
            by_layer.setdefault(layer(name), set()).add(name.rsplit(".", 1)[1])
    by_layer["application"].discard("__main__")
    listed = {}
    for cells in rows:
        row_layer = cells[0].strip().split()[0].strip("`/")
        listed[row_layer] = set(re.findall(r"`(\w+)`", cells[1]))
    assert listed == by_layer
    modules = {m.rsplit(".", 1)[1]: m for m in map(module_name, MODULES) if "." in m}
    for cells in rows:
        for owner, function in re.findall(r"`(\w+)\.(\w+)", "|".join(cells[1:])):
            assert hasattr(importlib.import_module(modules[owner]), function), f"{owner}.{function}"
