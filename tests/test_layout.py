"""The shape of the code: imports flow one way, no cycles, no private names borrowed across modules.

    runtime <- corpus <- compiler <- evaluation      (simulation beside the compiler: corpus and runtime only)

Every import counts, also those inside functions: a cycle hidden in a deferred
import is still a cycle.
"""

import ast
import os

import pytest
from helpers import ROOT

PACKAGES = {
    "cuecard": "cuecard",
    "runtime": "cuecard.runtime",
    "corpus": "cuecard.corpus",
    "simulation": "cuecard.simulation",
    "compiler": "cuecard.compiler",
    "evaluation": "cuecard.evaluation",
}
# what each layer may import (besides itself); cuecard/ (CLI, REPL, public API) may import everything
MAY_IMPORT = {
    "cuecard.runtime": {"cuecard.grammars"},
    "cuecard.corpus": {"cuecard.runtime"},
    "cuecard.simulation": {"cuecard.runtime", "cuecard.corpus"},
    "cuecard.compiler": {"cuecard.runtime", "cuecard.corpus"},
    "cuecard.evaluation": {"cuecard.runtime", "cuecard.corpus", "cuecard.compiler"},
}


def _modules():
    """Module name -> parsed source, for every module of the installed packages."""
    out = {}
    for folder, package in PACKAGES.items():
        for parent, dirs, files in os.walk(os.path.join(ROOT, folder)):
            dirs[:] = [d for d in dirs if d != "__pycache__"]
            rel = os.path.relpath(parent, os.path.join(ROOT, folder))
            prefix = package if rel == "." else package + "." + rel.replace(os.sep, ".")
            for name in files:
                if name.endswith(".py"):
                    module = prefix if name == "__init__.py" else f"{prefix}.{name[:-3]}"
                    with open(os.path.join(parent, name), encoding="utf-8") as fh:
                        out[module] = (ast.parse(fh.read()), name == "__init__.py")
    return out


MODULES = _modules()


def _imports(module: str):
    """(imported module, names imported from it) for every import statement of ``module``."""
    tree, is_package = MODULES[module]
    here = module if is_package else module.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, ()
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = here.split(".")
                anchor = ".".join(parts[: len(parts) - node.level + 1])
                base = f"{anchor}.{base}" if base else anchor
            names = tuple(a.name for a in node.names)
            submodules = [f"{base}.{n}" for n in names if f"{base}.{n}" in MODULES]
            if submodules:
                yield from ((s, ()) for s in submodules)
            else:
                yield base, names


def _layer(module: str) -> str:
    for layer in MAY_IMPORT:
        if module == layer or module.startswith(layer + "."):
            return layer
    return "cuecard"


def test_the_modules_are_found():
    assert {
        "cuecard.cli",
        "cuecard.runtime.interpreter",
        "cuecard.corpus.readers",
        "cuecard.simulation.simulator",
        "cuecard.compiler.pipeline",
        "cuecard.compiler.stages.rules",
        "cuecard.evaluation.offline",
    } <= set(MODULES)


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_flow_one_way(module):
    layer = _layer(module)
    if layer == "cuecard":
        return
    allowed = MAY_IMPORT[layer] | {layer}
    for imported, _ in _imports(module):
        if imported.startswith("cuecard.") and imported != "cuecard":
            target = next((a for a in allowed if imported == a or imported.startswith(a + ".")), None)
            assert target is not None, f"{module} ({layer}) imports {imported}"
        assert imported != "cuecard", f"{module} imports the top-level package (the public API imports it, not back)"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_private_names_cross_modules(module):
    for imported, names in _imports(module):
        if imported.startswith("cuecard"):
            private = [n for n in names if n.startswith("_") and not n.startswith("__")]
            assert not private, f"{module} imports {private} from {imported}"


def test_no_import_cycles():
    graph = {m: {i for i, _ in _imports(m) if i in MODULES and i != m} for m in MODULES}
    state: dict[str, int] = {}  # 1: on the stack, 2: done

    def visit(module, path):
        state[module] = 1
        for nxt in sorted(graph[module]):
            if state.get(nxt) == 1:
                raise AssertionError("import cycle: " + " -> ".join(path[path.index(nxt) :] + [nxt]))
            if nxt not in state:
                visit(nxt, path + [nxt])
        state[module] = 2

    for module in sorted(graph):
        if module not in state:
            visit(module, [module])


def test_tests_and_benchmarks_use_no_private_names():
    for folder in ("tests", "benchmarks"):
        for parent, _, files in os.walk(os.path.join(ROOT, folder)):
            for name in files:
                if not name.endswith(".py"):
                    continue
                path = os.path.join(parent, name)
                with open(path, encoding="utf-8") as fh:
                    tree = ast.parse(fh.read())
                for node in ast.walk(tree):
                    if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("cuecard"):
                        private = [a.name for a in node.names if a.name.startswith("_") and not a.name.startswith("__")]
                        assert not private, f"{path} imports {private} from {node.module}"


def test_every_package_folder_is_installed():
    """A folder of modules missing from pyproject's package list works in a checkout and not in a wheel."""
    import tomllib

    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as fh:
        listed = set(tomllib.load(fh)["tool"]["setuptools"]["packages"])
    packages = {module for module, (_, is_package) in MODULES.items() if is_package}
    assert packages - listed == set()


def test_the_bundled_scenarios_are_installed():
    """`cuecard simulate camera-shop` finds its scenario beside the package in a wheel as in a checkout."""
    import tomllib

    from cuecard.simulation.scenario import bundled_scenarios_dir

    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as fh:
        setuptools = tomllib.load(fh)["tool"]["setuptools"]
    folder = setuptools["package-dir"]["cuecard.examples.scenarios"]
    assert os.path.samefile(os.path.join(ROOT, folder), bundled_scenarios_dir())
    # in a wheel the folder lands at cuecard/examples/scenarios, which is where the simulation package looks
    assert setuptools["package-dir"]["cuecard.simulation"] == "simulation" and folder == "examples/scenarios"
    assert "cuecard.examples.scenarios" in setuptools["packages"]
    assert "*.yaml" in setuptools["package-data"]["cuecard.examples.scenarios"]
