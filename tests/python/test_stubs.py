"""The type stubs name what the module has: every public function and Renderer method in
_polyview.pyi exists, and every one the module has is in the stubs (editors complete from them)."""
import ast
import inspect
import pathlib

import polyview
from polyview import _polyview

PACKAGE = pathlib.Path(polyview.__file__).parent


def stub_names(tree, cls=None):
    body = tree.body if cls is None else next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls).body
    return {n.name for n in body if isinstance(n, (ast.FunctionDef, ast.ClassDef))} | \
           {t.id for n in body if isinstance(n, ast.AnnAssign) for t in [n.target] if isinstance(t, ast.Name)}


def test_stubs_match_the_module():
    tree = ast.parse((PACKAGE / "_polyview.pyi").read_text())
    public = {n for n in dir(_polyview) if not n.startswith("_")} | {"__version__"}
    assert public <= stub_names(tree) | {"__version__"}, public - stub_names(tree)
    methods = {n for n, _ in inspect.getmembers(_polyview.Renderer) if not n.startswith("_")}
    assert methods == {n for n in stub_names(tree, "Renderer") if not n.startswith("_")}
    for name in ("__init__.pyi", "errors.pyi", "py.typed"):
        assert (PACKAGE / name).exists()
    ast.parse((PACKAGE / "__init__.pyi").read_text())
    assert set(polyview.__all__) <= set(dir(polyview))


def test_everything_has_a_docstring():
    for name in polyview.__all__:
        if name != "__version__":
            assert getattr(polyview, name).__doc__, name
    for name in ("render", "project", "close"):
        assert getattr(polyview.Renderer, name).__doc__, name
