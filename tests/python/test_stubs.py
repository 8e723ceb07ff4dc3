"""The shipped type stubs (_core.pyi) describe the compiled module as it is: every class and
function, member by member, with the parameter names of each signature, and every name the
stub uses is imported or defined in it. Regenerate with scripts/generate-stubs."""

import ast
import builtins
import pathlib
import re

import pytest

import matgrasp
from matgrasp import _core

STUB = pathlib.Path(matgrasp.__file__).with_name("_core.pyi")
HINT = "_core.pyi is stale: run scripts/generate-stubs"


def _tree():
    assert STUB.exists() and STUB.with_name("py.typed").exists()
    return ast.parse(STUB.read_text())


def _params(node: ast.FunctionDef):
    a = node.args
    return [p.arg for p in a.posonlyargs + a.args + a.kwonlyargs if p.arg != "self"]


def _runtime_params(doc: str, name: str):
    """Parameter names of every overload in a pybind11 docstring ("name(a: T, b: U) -> R")."""
    out = []
    for m in re.finditer(rf"^(?:\d+\. )?{re.escape(name)}\((.*)\) ->", doc or "", re.M):
        args = m.group(1)
        depth, names, cur = 0, [], ""
        for ch in args + ",":
            depth += ch in "[(" and 1 or 0
            depth -= ch in "])" and 1 or 0
            if ch == "," and depth == 0:
                if cur.strip():
                    names.append(cur.split(":")[0].strip())
                cur = ""
            else:
                cur += ch
        out.append([n for n in names if n != "self"])
    return out


def _members(cls):
    return {n for n in vars(cls) if not n.startswith("_") or n == "__len__"}


def test_every_class_and_function_is_declared():
    tree = _tree()
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n in dir(_core) if not n.startswith("__") and callable(getattr(_core, n))}
    assert public <= declared, f"{HINT}: missing {sorted(public - declared)}"
    assert declared <= public | {"MeshError"}, f"{HINT}: declares what the module lacks: {sorted(declared - public)}"


def test_functions_have_the_runtime_parameters():
    for node in _tree().body:
        if isinstance(node, ast.FunctionDef) and hasattr(_core, node.name):
            runtime = _runtime_params(getattr(_core, node.name).__doc__, node.name)
            assert _params(node) in runtime, f"{HINT}: {node.name}{tuple(_params(node))} vs {runtime}"


def test_classes_have_the_runtime_members_and_no_static_impostors():
    for node in _tree().body:
        if not isinstance(node, ast.ClassDef) or not isinstance(getattr(_core, node.name, None), type):
            continue
        cls = getattr(_core, node.name)
        if issubclass(cls, BaseException):
            continue
        stub_members = set()
        for item in node.body:
            if isinstance(item, ast.FunctionDef):
                stub_members.add(item.name)
                decorators = {getattr(d, "id", getattr(d, "attr", "")) for d in item.decorator_list}
                if "staticmethod" in decorators:
                    assert isinstance(vars(cls).get(item.name), staticmethod), f"{HINT}: {node.name}.{item.name}"
            elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                stub_members.add(item.target.id)
        runtime = _members(cls)
        if hasattr(cls, "__members__"):  # enums: values are class attributes
            runtime |= set(cls.__members__)
            stub_members |= set(cls.__members__)
            runtime = {m for m in runtime if m not in ("name", "value")}
            stub_members = {m for m in stub_members if m not in ("name", "value")}
        missing = runtime - stub_members
        assert not missing, f"{HINT}: {node.name} lacks {sorted(missing)}"


def test_every_name_the_stub_uses_is_imported_or_defined():
    tree = _tree()
    known = set(dir(builtins)) | {"typing", "numpy", "annotations"}
    for n in ast.walk(tree):
        if isinstance(n, ast.Import):
            known |= {a.asname or a.name.split(".")[0] for a in n.names}
        elif isinstance(n, ast.ImportFrom):
            known |= {a.asname or a.name for a in n.names}
        elif isinstance(n, (ast.ClassDef, ast.FunctionDef)):
            known.add(n.name)
        elif isinstance(n, ast.Assign):
            known |= {t.id for t in n.targets if isinstance(t, ast.Name)}
        elif isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name):
            known.add(n.target.id)
    used = set()
    for n in ast.walk(tree):
        if isinstance(n, ast.Attribute):
            root = n
            while isinstance(root, ast.Attribute):
                root = root.value
            if isinstance(root, ast.Name):
                used.add(root.id)
    unknown = {u for u in used if u not in known}
    assert not unknown, f"{HINT}: uses names it never imports: {sorted(unknown)}"
