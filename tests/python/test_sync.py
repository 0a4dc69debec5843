"""The bindings cover the whole C API: every function in include/sedem/sedem.h is in sedem.capi
and has a bind(C) interface in the Fortran module, handle calls report the handle's message,
every enumerator has the same value in Python and Fortran, and the Python dataclasses have every
field of their C structs."""
import os
import re

import pytest

import sedem
from sedem import capi
from sedem._convert import struct_fields


def read(source_dir, *parts):
    with open(os.path.join(source_dir, *parts), encoding="utf-8") as f:
        return f.read()


def header_functions(header):
    """(name, return type, first parameter) of every SEDEM_API function."""
    text = re.sub(r"/\*.*?\*/", "", header, flags=re.S)
    out = []
    for m in re.finditer(r"SEDEM_API\s+([\w\s\*]+?)\b(sedem_\w+)\s*\(([^)]*)\)", text):
        params = " ".join(m.group(3).split())
        out.append((m.group(2), " ".join(m.group(1).split()), params.split(",")[0].strip()))
    return out


def header_enumerators(header):
    text = re.sub(r"/\*.*?\*/", "", header, flags=re.S)
    return [name for name in re.findall(r"\b(SEDEM_[A-Z0-9_]+)\s*=", text) if not name.endswith("_")]


# C calls the Python module leaves out on purpose (sedem.i ignores them), with the reason.
NOT_WRAPPED = {
    "sedem_set_cancel_callback": "takes a C function pointer; a Python host interrupts between its own calls",
}


def test_every_function_is_wrapped(source_dir):
    funcs = header_functions(read(source_dir, "include", "sedem", "sedem.h"))
    assert len(funcs) >= 50
    missing = [name for name, _, _ in funcs if name not in NOT_WRAPPED and not hasattr(capi, name[len("sedem_"):])]
    assert missing == []
    for name in NOT_WRAPPED:
        assert f"%ignore {name};" in read(source_dir, "bindings", "python", "sedem.i")


def test_handle_calls_report_the_handle_message(source_dir):
    """sedem.i must list every call whose first argument is the handle (else its errors would
    carry sedem_last_error(NULL))."""
    interface = read(source_dir, "bindings", "python", "sedem.i")
    listed = set(re.findall(r"^%sedem_handle_call\((\w+)\)", interface, flags=re.M))
    funcs = header_functions(read(source_dir, "include", "sedem", "sedem.h"))
    want = [name for name, ret, first in funcs
            if ret == "sedem_status" and re.match(r"(const\s+)?sedem_sim\s*\*\s*sim$", first) and name not in NOT_WRAPPED]
    assert len(want) > 25
    missing = [n for n in want if n not in listed and n.replace("sedem_", "sedem_py_", 1) not in listed]
    assert missing == []


def test_fortran_interfaces_cover_the_api(source_dir):
    fortran = read(source_dir, "bindings", "fortran", "sedem.f90")
    bound = set(re.findall(r'bind\(C,\s*name="(sedem_\w+)"\)', fortran))
    funcs = [name for name, _, _ in header_functions(read(source_dir, "include", "sedem", "sedem.h"))]
    assert [n for n in funcs if n not in bound] == []


def test_enumerators_agree(source_dir):
    header = read(source_dir, "include", "sedem", "sedem.h")
    fortran = read(source_dir, "bindings", "fortran", "sedem.f90")
    names = header_enumerators(header)
    assert "SEDEM_FIELD_TORQUE" in names and "SEDEM_OK" in names
    for name in names:
        value = getattr(capi, name[len("SEDEM_"):])
        m = re.search(r"\b" + name + r"\s*=\s*(-?\d+)", fortran)
        assert m, f"{name} missing in sedem.f90"
        assert int(m.group(1)) == value, name


def test_error_classes_cover_every_status(source_dir):
    header = read(source_dir, "include", "sedem", "sedem.h")
    from sedem.errors import _CLASSES
    codes = [getattr(capi, n[len("SEDEM_"):]) for n in header_enumerators(header) if n.startswith("SEDEM_ERR_")]
    assert sorted(codes) == sorted(_CLASSES)


@pytest.mark.parametrize("dataclass,struct", [
    (sedem.Diagnostics, capi.diagnostics), (sedem.Front, capi.front), (sedem.Instability, capi.instability),
    (sedem.AreaBalance, capi.area_balance)])
def test_dataclasses_have_every_struct_field(dataclass, struct):
    assert list(dataclass.__dataclass_fields__) == struct_fields(struct)


def test_fortran_types_have_every_struct_field(source_dir):
    header = re.sub(r"/\*.*?\*/", "", read(source_dir, "include", "sedem", "sedem.h"), flags=re.S)
    fortran = read(source_dir, "bindings", "fortran", "sedem.f90")
    for m in re.finditer(r"typedef struct (sedem_\w+) \{(.*?)\}", header, flags=re.S):
        fields = re.findall(r"(\w+)\s*(?:\[\d+\])?\s*[;,]", m.group(2).replace(",", ";"))
        block = re.search(r"type, bind\(C\), public :: " + m.group(1) + r"\n(.*?)end type", fortran, flags=re.S)
        assert block, f"type {m.group(1)} missing in sedem.f90"
        declared = re.findall(r"::\s*(.*)", re.sub(r"!.*", "", block.group(1)))
        names = [re.sub(r"\(.*?\)", "", d).split("=")[0].strip() for line in declared for d in line.split(",")]
        names = [n for n in names if n]
        assert names == fields, m.group(1)
