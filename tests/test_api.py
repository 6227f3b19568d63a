"""The top-level API of flexsc: lazy (``import flexsc`` imports no submodule), every public
name resolves, the tutorial docs/api.md runs as a doctest and the generated reference page
docs/api_reference.md is current."""
import doctest
import importlib
import json
import subprocess
import sys
from pathlib import Path

import pytest

import flexsc

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "workflow" / "flexsc"


def test_import_flexsc_imports_no_submodule_and_no_numerics():
    code = ("import sys, json; import flexsc; "
            "print(json.dumps(sorted(m for m in sys.modules if m == 'flexsc' or m.startswith('flexsc.') "
            "or m.split('.')[0] in ('numpy', 'scipy', 'numba'))))")
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True,
                         cwd=ROOT / "workflow").stdout
    assert json.loads(out) == ["flexsc"]


def test_every_public_name_resolves_to_its_defining_module():
    names = [n for _, section in flexsc.API_SECTIONS for n in section]
    assert names == flexsc.__all__ and len(set(names)) == len(names)
    for _, section in flexsc.API_SECTIONS:
        for name, target in section.items():
            module, attribute = target.split(":")
            assert module.startswith("flexsc.") and (PKG / Path(*module.split(".")[1:])).with_suffix(".py").exists(), \
                target
            obj = getattr(flexsc, name)
            assert obj is getattr(importlib.import_module(module), attribute)
            assert name in dir(flexsc)
    assert set(flexsc.__all__) <= set(dir(flexsc))


def test_unknown_names_raise_attribute_error_and_submodules_still_import():
    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        flexsc.not_a_name                                    # noqa: B018
    assert not hasattr(flexsc, "also_not_a_name")
    from flexsc import spacecraft as sc                      # a subpackage, not an API name
    assert sc.simulate is flexsc.simulate


def test_tutorial_doctests():
    result = doctest.testfile(str(ROOT / "docs" / "api.md"), module_relative=False, verbose=False, report=True,
                              optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 20 and result.failed == 0, result


def test_api_reference_page_is_current():
    from flexsc.io.api_reference import render

    page = (ROOT / "docs" / "api_reference.md").read_text()
    assert page == render(), ("docs/api_reference.md is stale: python -m flexsc.io.api_reference > "
                              "docs/api_reference.md")
    for name in flexsc.__all__:
        assert f"### `flexsc.{name}`" in page


def test_docstring_sections_parse_numpydoc():
    from flexsc.io.api_reference import docstring_sections, signature

    doc = ("Summary line\ncontinued.\n\nMore text.\n\nParameters\n----------\nx : float\n    The x.\n\n"
           "Returns\n-------\nint\n")
    summary, sections = docstring_sections(doc)
    assert summary == "Summary line continued."
    assert [line for line in sections["Parameters"] if line.strip()] == ["x : float", "    The x."]
    assert signature("build_wing_mesh", flexsc.build_wing_mesh) == "build_wing_mesh(params: WingParams) -> WingMesh"
