"""The .pyi stub and the docstrings cover the whole public module."""

import ast
import pathlib

import vigil

STUB = pathlib.Path(vigil.__file__).with_name("__init__.pyi")


def stub_names():
    tree = ast.parse(STUB.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return names


def public_names():
    return {name for name in dir(vigil._vigil) if not name.startswith("_")}


def test_stub_declares_every_public_name():
    assert public_names() - stub_names() == set()


def test_every_public_function_and_class_has_a_docstring():
    undocumented = [name for name in public_names()
                    if not (getattr(vigil, name).__doc__ or "").strip()]
    assert undocumented == []


def test_every_attribute_has_a_docstring():
    undocumented = []
    for name in public_names():
        cls = getattr(vigil, name)
        if (not isinstance(cls, type) or issubclass(cls, BaseException) or
                hasattr(cls, "__members__")):  # pybind11's enums
            continue
        for attribute, value in vars(cls).items():
            if (isinstance(value, property) and not attribute.startswith("_")
                    and not (value.__doc__ or "").strip()):
                undocumented.append(f"{name}.{attribute}")
    assert undocumented == []
