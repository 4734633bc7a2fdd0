"""The ctypes declarations must agree with include/cinecam.h: every function (restype and
argtypes), struct (field names, types, offsets, size), enum value and constant. A new header
function fails here until bindings/python/cinecam/_native.py declares it and __init__.py uses it."""
from __future__ import annotations

import ctypes
import os
import re
from pathlib import Path
from typing import Any

import pytest

import cinecam
from cinecam import _native as n

from header_model import CType, count_declarations, parse

SCALARS = {
    "float": ctypes.c_float, "double": ctypes.c_double, "int8_t": ctypes.c_int8, "uint8_t": ctypes.c_uint8,
    "int16_t": ctypes.c_int16, "uint16_t": ctypes.c_uint16, "int32_t": ctypes.c_int32, "uint32_t": ctypes.c_uint32,
    "int64_t": ctypes.c_int64, "uint64_t": ctypes.c_uint64, "size_t": ctypes.c_size_t, "bool": ctypes.c_bool,
}


def header_path() -> Path:
    # CINECAM_HEADER lets scripts/test-bindings.sh prove this test fails on a mutated header.
    return Path(os.environ.get("CINECAM_HEADER", Path(__file__).resolve().parents[3] / "include" / "cinecam.h"))


@pytest.fixture(scope="module")
def header():
    return parse(header_path().read_text())


def expected(c: CType, h) -> Any:
    """The ctypes type the raw layer must use for a C type (rules in _native.py)."""
    if c.base == "void" and c.pointers == 0:
        return None
    if c.base == "char" and c.pointers == 1:
        return ctypes.c_char_p if c.const else ctypes.POINTER(ctypes.c_char)
    if c.base in h.enums and c.pointers == 0:
        return ctypes.c_int
    t = SCALARS.get(c.base) or getattr(n, c.base)
    for _ in range(c.pointers):
        t = ctypes.POINTER(t)
    return t


def test_every_header_function_is_declared_with_matching_types(header):
    errors = []
    for name, (ret, params) in header.functions.items():
        if name not in n.FUNCTIONS:
            errors.append(f"{name}: missing from _native.FUNCTIONS")
            continue
        fn = getattr(cinecam._lib, name)
        if fn.restype is not expected(ret, header):
            errors.append(f"{name}: restype {fn.restype}, header says {ret}")
        if len(fn.argtypes) != len(params):
            errors.append(f"{name}: {len(fn.argtypes)} argtypes, header has {len(params)} parameters")
            continue
        for (pname, ptype), actual in zip(params, fn.argtypes):
            if actual is not expected(ptype, header):
                errors.append(f"{name}({pname}): {actual.__name__}, header says {ptype}")
        if ret.base == "cinecam_status" and fn.errcheck is None:
            errors.append(f"{name}: returns a status but has no errcheck")
    errors += [f"{name}: declared but not in the header" for name in set(n.FUNCTIONS) - set(header.functions)]
    assert not errors, "ctypes declarations disagree with include/cinecam.h:\n" + "\n".join(errors)


def test_every_struct_matches_field_for_field(header):
    errors = []
    for name, fields in header.structs.items():
        cls = getattr(n, name, None)
        if cls is None:
            errors.append(f"{name}: missing")
            continue
        actual = [(f[0], f[1]) for f in cls._fields_]
        want = []
        for fname, ftype, length in fields:
            t = expected(ftype, header)
            want.append((fname, t * length if length else t))
        if [a[0] for a in actual] != [w[0] for w in want]:
            errors.append(f"{name}: fields {[a[0] for a in actual]}, header has {[w[0] for w in want]}")
            continue
        for (fname, a), (_, w) in zip(actual, want):
            same = a is w or (issubclass(a, ctypes.Array) and issubclass(w, ctypes.Array)
                              and a._type_ is w._type_ and a._length_ == w._length_)
            if not same:
                errors.append(f"{name}.{fname}: {a.__name__}, header needs {w.__name__}")
    assert not errors, "ctypes structs disagree with include/cinecam.h:\n" + "\n".join(errors)


def test_struct_sizes_match_a_c_compiler(header, tmp_path):
    """ctypes computes C layout itself; cross-check it against the real compiler's sizeof/offsetof."""
    import shutil
    import subprocess

    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    lines = ['#include "cinecam.h"', "#include <stdio.h>", "#include <stddef.h>", "int main(void) {"]
    for name, fields in header.structs.items():
        lines.append(f'printf("{name} %zu\\n", sizeof({name}));')
        for fname, _, _ in fields:
            lines.append(f'printf("{name}.{fname} %zu\\n", offsetof({name}, {fname}));')
    lines += ["return 0;", "}"]
    src = tmp_path / "layout.c"
    src.write_text("\n".join(lines))
    exe = tmp_path / "layout"
    subprocess.run([cc, "-I", str(header_path().parent), str(src), "-o", str(exe)], check=True)
    c_layout = dict(line.split() for line in subprocess.run([str(exe)], check=True, capture_output=True,
                                                            text=True).stdout.splitlines())
    errors = []
    for name, fields in header.structs.items():
        cls = getattr(n, name)
        if ctypes.sizeof(cls) != int(c_layout[name]):
            errors.append(f"{name}: ctypes {ctypes.sizeof(cls)} bytes, C {c_layout[name]}")
        for fname, _, _ in fields:
            if getattr(cls, fname).offset != int(c_layout[f"{name}.{fname}"]):
                errors.append(f"{name}.{fname}: offset {getattr(cls, fname).offset}, C {c_layout[name + '.' + fname]}")
    assert not errors, "\n".join(errors)


def test_every_enum_value_matches_in_both_layers(header):
    errors = []
    for name, members in header.enums.items():
        if n.ENUMS.get(name) != members:
            errors.append(f"_native.{name} = {n.ENUMS.get(name)}, header has {members}")
        py = getattr(cinecam, "".join(p.title() for p in name.split("_")[1:]), None)
        prefix = name.upper() + "_"
        want = {k[len(prefix):]: v for k, v in members.items()}
        if py is None or {m.name: m.value for m in py} != want:
            errors.append(f"cinecam enum for {name} must be {want}")
    assert not errors, "\n".join(errors)


def test_every_constant_matches(header):
    wrong = {k: v for k, v in header.constants.items() if getattr(n, k, None) != v}
    assert not wrong, f"_native constants disagree with the header: {wrong}"


def test_every_opaque_type_is_declared(header):
    missing = [name for name in header.opaque if not issubclass(getattr(n, name, int), ctypes.Structure)]
    assert not missing, f"opaque types without a ctypes Structure: {missing}"


def test_the_idiomatic_layer_calls_every_function(header):
    source = (Path(cinecam.__file__).parent / "__init__.py").read_text()
    unused = [f for f in header.functions if not re.search(r"_lib\." + f + r"\b", source)]
    assert not unused, f"functions the idiomatic layer (cinecam/__init__.py) does not wrap: {unused}"


def test_the_parser_sees_the_whole_header(header):
    # Guards the guard: a header style the parser misreads must not make the checks above pass vacuously.
    text = header_path().read_text()
    assert count_declarations(text) == len(header.functions)
    assert len(re.findall(r"typedef struct \w+ \{", text)) == len(header.structs)


def test_no_name_is_defined_twice() -> None:
    """A merge of near-copies once left two `Scene`s and two `Adjustor`s in the package and the later
    silently won (calling the exact adjuster for ψ); every top-level and class-level name is unique."""
    import ast

    tree = ast.parse((Path(__file__).resolve().parents[1] / "cinecam" / "__init__.py").read_text())

    def dupes(body: list) -> list:
        names = [n.name for n in body if isinstance(n, (ast.ClassDef, ast.FunctionDef))]
        return sorted({n for n in names if names.count(n) > 1})

    assert dupes(tree.body) == []
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef)):
        assert dupes(cls.body) == [], cls.name
