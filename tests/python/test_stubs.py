"""The shipped type stubs describe the compiled module as it is."""

import ast
import pathlib

import matgrasp
from matgrasp import _core


def test_stub_names_every_public_class_and_function():
    stub = pathlib.Path(matgrasp.__file__).with_name("_core.pyi")
    assert stub.exists() and pathlib.Path(matgrasp.__file__).with_name("py.typed").exists()
    tree = ast.parse(stub.read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {name for name in dir(_core) if not name.startswith("__")
              and (isinstance(getattr(_core, name), type) or callable(getattr(_core, name)))}
    missing = public - declared
    assert not missing, f"_core.pyi is stale (run scripts/generate-stubs): missing {sorted(missing)}"
