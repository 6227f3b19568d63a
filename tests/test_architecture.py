"""The package's layers: dependencies point one way (core <- io, fe <- modal <- structures/spacecraft <-
control/shaping/testbed <- stages <- reports; every layer may import core), checked by parsing every
module's imports."""
import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "workflow" / "flexsc"
NUMERICS = ("core", "fe", "modal", "structures", "spacecraft", "control", "shaping", "testbed")
# what each layer may import from flexsc (besides itself)
ALLOWED = {
    "core": set(),
    "io": {"core"},
    "fe": {"core"},
    "modal": {"core", "fe"},
    "structures": {"core", "fe", "modal"},
    "spacecraft": {"core", "fe", "modal"},
    "control": {"core", "fe", "modal", "structures", "spacecraft"},
    "shaping": {"core", "fe", "modal", "structures", "spacecraft", "control"},
    "testbed": {"core", "fe", "modal", "structures", "spacecraft", "control", "shaping"},
    "stages": {"core", "io", "fe", "modal", "structures", "spacecraft", "control", "shaping", "testbed"},
    "reports": {"core", "io", "fe", "modal", "structures", "spacecraft", "control", "shaping", "testbed", "stages"},
}


def _flexsc_imports(path: Path, root: Path = PKG) -> set[str]:
    """Dotted flexsc modules (without the 'flexsc.' prefix) that a module imports; ``root`` is the
    flexsc package directory the module sits in (relative imports are resolved against it)."""
    rel = path.relative_to(root).with_suffix("")
    here = list(rel.parts[:-1])
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
                names = [mod + "." + a.name if not node.module else mod for a in node.names]
            elif node.module and node.module.startswith("flexsc"):
                names = [node.module[len("flexsc."):]] if node.module != "flexsc" else [a.name for a in node.names]
            else:
                continue
            out.update(n.strip(".") for n in names)
        elif isinstance(node, ast.Import):
            out.update(a.name[len("flexsc."):] for a in node.names if a.name.startswith("flexsc."))
    return {n for n in out if n}


MODULES = sorted(p for p in PKG.rglob("*.py") if len(p.relative_to(PKG).parts) > 1)


def test_every_module_sits_in_a_layer():
    stray = [p.name for p in PKG.glob("*.py") if p.name != "__init__.py"]
    assert not stray, f"modules outside the layer packages: {stray}"
    layers = {p.relative_to(PKG).parts[0] for p in MODULES}
    assert layers <= set(ALLOWED), layers - set(ALLOWED)


def _layer_violations(path: Path, root: Path = PKG) -> list[str]:
    """The flexsc modules ``path`` imports against the layer order (:data:`ALLOWED`)."""
    layer = path.relative_to(root).parts[0]
    bad = []
    for dep in sorted(_flexsc_imports(path, root)):
        top = dep.split(".")[0]
        if top == layer:
            continue
        if not any(dep == a or dep.startswith(a + ".") or top == a for a in ALLOWED[layer]):
            bad.append(dep)
    return bad


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PKG)))
def test_imports_point_one_way(path):
    bad = _layer_violations(path)
    assert not bad, f"{path.relative_to(PKG)} ({path.relative_to(PKG).parts[0]}) imports " + \
        ", ".join(f"flexsc.{d}" for d in bad)


@pytest.mark.parametrize("path", [p for p in MODULES if p.relative_to(PKG).parts[0] in NUMERICS],
                         ids=lambda p: str(p.relative_to(PKG)))
def test_numerics_never_import_stages_reports_or_config(path):
    bad = {d for d in _flexsc_imports(path) if d.split(".")[0] in ("stages", "reports") or d.startswith("io.config")}
    assert not bad, f"{path.relative_to(PKG)} imports {sorted(bad)}"
    tree = ast.parse(path.read_text())
    mods = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names} | \
        {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert not {m for m in mods if m.split(".")[0] == "snakemake"}, f"{path.relative_to(PKG)} imports snakemake"


def test_the_import_parser_sees_a_violation(tmp_path):
    """The checks above can fail: a numerics module importing a stage is caught (the fake module
    sits in a package tree under tmp_path, never in the checkout)."""
    root = tmp_path / "flexsc"
    fake = root / "control" / "_fake_violation.py"
    fake.parent.mkdir(parents=True)
    fake.write_text("from ..stages.smart_beam import model_data\nfrom flexsc.io.config import ConfigError\n")
    deps = _flexsc_imports(fake, root)
    assert "stages.smart_beam" in deps and "io.config" in deps
    assert _layer_violations(fake, root) == ["io.config", "stages.smart_beam"]
