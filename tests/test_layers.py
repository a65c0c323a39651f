"""The package's imports run one way only: from a layer to the same or a lower one (lazy imports included)."""

import ast
from pathlib import Path

import lbc

# lowest first; a module's layer is the longest entry its dotted name starts with
LAYERS: tuple[tuple[str, ...], ...] = (
    ("lbc.errors", "lbc.fileio", "lbc.geometry", "lbc.runtime", "lbc.overrides", "lbc.executor"),
    ("lbc.sim",),
    ("lbc.sensors",),
    ("lbc.env",),
    ("lbc.profiles",),
    ("lbc.agents",),
    ("lbc.data",),
    ("lbc.train",),
    ("lbc.benchmark", "lbc.speed", "lbc.drive"),
    ("lbc.reproduce",),
    ("lbc.cli",),
)
PACKAGE = Path(lbc.__file__).parent


def layer_of(module: str) -> int:
    if module == "lbc" or module.startswith("lbc.__"):  # the package itself (it registers the env by name only)
        return 0
    best, level = "", None
    for i, names in enumerate(LAYERS):
        for name in names:
            if (module == name or module.startswith(name + ".")) and len(name) > len(best):
                best, level = name, i
    assert level is not None, f"{module} is in no layer: add it to LAYERS"
    return level


def module_name(path: Path) -> str:
    parts = ("lbc",) + path.relative_to(PACKAGE).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def lbc_imports(path: Path) -> set[str]:
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "lbc"}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").split(".")[0] == "lbc":
            found |= {f"{node.module}.{a.name}" for a in node.names}  # a submodule or a name in the module
    return found


def test_every_import_runs_down_the_layers():
    upward = []
    for path in sorted(PACKAGE.rglob("*.py")):
        source = module_name(path)
        for target in sorted(lbc_imports(path)):
            if layer_of(target) > layer_of(source):
                upward.append(f"{source} -> {target}")
    assert not upward, "imports up the layers:\n" + "\n".join(upward)


def test_the_layer_walk_sees_lazy_imports(tmp_path):
    probe = tmp_path / "probe.py"
    probe.write_text("def f():\n    from lbc.cli import main\n")
    assert "lbc.cli.main" in lbc_imports(probe)
    assert layer_of("lbc.cli.main") > layer_of("lbc.sim.world")
