# The type stubs (chatter/__init__.pyi) against the module: every public name has a stub, every
# function's parameters are those of the binding, in order and kind, and every class's
# attributes exist on the binding.
import ast
import pathlib
import re

import pytest

import chatter

STUBS = ast.parse((pathlib.Path(chatter.__file__).parent / "__init__.pyi").read_text())
DEFINED = {node.name: node for node in STUBS.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}


def binding_parameters(function):
    """(positional, keyword-only) parameter names from pybind11's signature line."""
    line = function.__doc__.splitlines()[0]
    inside = re.match(r"^\w+\((.*)\) -> ", line).group(1)
    names = [part.split(":")[0].strip() for part in re.split(r", (?![^\[]*\])", inside) if part]
    if "*" in names:
        at = names.index("*")
        return names[:at], names[at + 1:]
    return names, []


def test_every_public_name_has_a_stub():
    assert sorted(chatter.__all__) == sorted(DEFINED)


@pytest.mark.parametrize("name", [n for n in chatter.__all__ if not isinstance(getattr(chatter, n), type)])
def test_function_parameters_match(name):
    stub = DEFINED[name]
    positional, keyword = binding_parameters(getattr(chatter, name))
    assert [a.arg for a in stub.args.args] == positional
    assert [a.arg for a in stub.args.kwonlyargs] == keyword


@pytest.mark.parametrize("name", [n for n in chatter.__all__ if isinstance(getattr(chatter, n), type)])
def test_class_attributes_exist(name):
    stub = DEFINED[name]
    members = [node.name for node in stub.body if isinstance(node, ast.FunctionDef) and node.name != "__init__"]
    members += [node.target.id for node in stub.body if isinstance(node, ast.AnnAssign)]
    assert members, name
    for member in members:
        assert hasattr(getattr(chatter, name), member), f"{name}.{member}"
