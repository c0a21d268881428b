# SPDX-License-Identifier: GPL-3.0-or-later
"""The one function table: it declares exactly the library's exports, with signatures that
agree with the public headers, and nothing undeclared can be called."""
import ctypes
import pathlib
import re
import shutil
import subprocess

import pytest

import quasifluid
from quasifluid import _api, _structs
from quasifluid._lib import api

PACKAGE = pathlib.Path(quasifluid.__file__).parent


def map_symbols(root):
    text = (root / "lib" / "libquasifluid.map").read_text()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return set(re.findall(r"^\s*(qf_\w+);", text, flags=re.M))


def test_table_equals_the_version_script(root):
    assert set(_api.FUNCTIONS) == map_symbols(root)


def test_table_equals_the_exports_of_the_loaded_library():
    nm = shutil.which("nm")
    if nm is None:
        pytest.skip("nm (binutils) is not installed")
    out = subprocess.run([nm, "-D", "--defined-only", api.path], capture_output=True,
                         text=True, check=True).stdout
    exported = {line.split()[-1].split("@")[0] for line in out.splitlines()
                if line.split() and line.split()[-1].startswith("qf_")}
    assert exported == set(_api.FUNCTIONS)


def test_every_declared_function_binds_with_its_declaration():
    api.bind_all()
    for name, (restype, argtypes) in _api.FUNCTIONS.items():
        fn = getattr(api, name)
        assert fn.restype is restype and list(fn.argtypes) == list(argtypes), name


def test_undeclared_names_raise():
    for name in ("qf_chain_secret", "printf", "qf_wear_create_typo"):
        with pytest.raises(AttributeError) as info:
            getattr(api, name)
        assert "not declared in quasifluid._api.FUNCTIONS" in str(info.value)


def test_package_calls_only_declared_functions_through_the_table():
    used = set()
    for path in PACKAGE.glob("*.py"):
        source = path.read_text()
        used |= set(re.findall(r"\bapi\.(qf_\w+)", source))
        if path.name not in ("_api.py", "_loader.py"):
            assert "CDLL" not in source and "_cdll" not in source, path.name
    assert used and used <= set(_api.FUNCTIONS)


def test_every_model_has_its_families():
    for model in _api.MODELS:
        for family in (_api.config_family(model), _api.handle_family(model, stepping=False)):
            assert set(family) <= set(_api.FUNCTIONS), model


# -- signatures against the headers ---------------------------------------------------------
SCALARS = {
    "double": ctypes.c_double, "int": ctypes.c_int, "size_t": ctypes.c_size_t,
    "uint64_t": ctypes.c_uint64, "qf_status": _structs.c_status, "void": None,
    "const char *": ctypes.c_char_p, "char *": ctypes.c_char_p,
}
POINTERISH = (ctypes.c_void_p, ctypes.c_char_p, ctypes._Pointer, ctypes._CFuncPtr)


def declarations(root):
    text = ""
    for header in sorted((root / "include" / "quasifluid").glob("qf_*.h")):
        text += header.read_text()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    for ret, name, args in re.findall(r"QF_API\s+([\w\s\*]+?)\s*\b(qf_\w+)\s*\(([^)]*)\)\s*;",
                                      text):
        params = [] if args.strip() in ("", "void") else [a.strip() for a in args.split(",")]
        yield name, ret.strip(), params


def test_signatures_agree_with_the_public_headers(root):
    found = {}
    for name, ret, params in declarations(root):
        found[name] = (ret, params)
    assert set(found) == set(_api.FUNCTIONS)
    for name, (ret, params) in found.items():
        restype, argtypes = _api.FUNCTIONS[name]
        assert len(params) == len(argtypes), name
        ret = re.sub(r"\s+", " ", ret)
        if ret.endswith("*"):
            assert restype is ctypes.c_char_p, name  # the library returns only strings
        else:
            assert restype is SCALARS[ret], name
        for decl, argtype in zip(params, argtypes):
            # an array parameter (double stress[3]) is a pointer in C
            if "*" in decl or "[" in decl or "_fn " in decl + " ":
                assert isinstance(argtype, type) and issubclass(argtype, POINTERISH), \
                    (name, decl, argtype)
            else:
                base = " ".join(decl.split()[:-1]).replace("const ", "")
                expected = SCALARS.get(base, _structs.c_status if base.startswith("qf_") else
                                       None)
                assert argtype is expected, (name, decl, argtype)


def test_meson_installs_every_module(root):
    listed = set(re.findall(r"'quasifluid/(\w+\.py)'",
                            (root / "bindings" / "python" / "meson.build").read_text()))
    assert listed == {p.name for p in PACKAGE.glob("*.py")}
