"""The shipped stubs name exactly what the extension has."""
import ast
import pathlib

import objsearch
from objsearch import _core

TYPE_HINTS_FILE = pathlib.Path(objsearch.__file__).with_name("_core.pyi")


def stub_names():
    tree = ast.parse(TYPE_HINTS_FILE.read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
            members[node.name] |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
    return top, members


def test_stub_is_shipped_and_true():
    assert TYPE_HINTS_FILE.exists()
    assert TYPE_HINTS_FILE.with_name("py.typed").exists()
    top, members = stub_names()
    public = {n for n in dir(_core) if not n.startswith("_")} | {"__version__"}
    assert top == public
    for cls, names in members.items():
        actual = {n for n in vars(getattr(_core, cls)) if not n.startswith("_")}  # own members, not inherited
        assert names <= actual, (cls, names - actual)
        assert actual <= names, (cls, actual - names)
