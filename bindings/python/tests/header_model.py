"""Parses include/cinecam.h (cbindgen output) into constants, enums, opaque types, structs
and functions, for the drift test."""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Set


@dataclass(frozen=True)
class CType:
    base: str
    pointers: int
    const: bool

    @staticmethod
    def parse(text: str) -> "CType":
        t = re.sub(r"\b(struct|enum)\b", " ", text)
        pointers = t.count("*")
        t = t.replace("*", " ")
        const = re.search(r"\bconst\b", t) is not None
        base = re.sub(r"\bconst\b", " ", t).strip()
        if " " in base or not base:
            raise ValueError(f"cannot read C type {text!r}")
        return CType(base, pointers, const)

    def __str__(self) -> str:
        return ("const " if self.const else "") + self.base + "*" * self.pointers


@dataclass
class Header:
    constants: Dict[str, int] = field(default_factory=dict)
    enums: Dict[str, Dict[str, int]] = field(default_factory=dict)
    opaque: Set[str] = field(default_factory=set)
    structs: Dict[str, List[tuple]] = field(default_factory=dict)  # name -> [(field, CType, array_len or None)]
    functions: Dict[str, tuple] = field(default_factory=dict)  # name -> (CType, [(param, CType)])


def parse(text: str) -> Header:
    h = Header()
    for name, value in re.findall(r"^#define\s+(\w+)\s+(-?\d+)\s*$", text, re.M):
        h.constants[name] = int(value)
    code = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    code = re.sub(r"//[^\n]*", " ", code)
    code = re.sub(r"^#[^\n]*", " ", code, flags=re.M)
    code = re.sub(r'extern\s+"C"\s*\{|^\s*\}\s*$', " ", code, flags=re.M)
    for name, body in re.findall(r"typedef\s+enum\s+(\w+)\s*\{(.*?)\}\s*\w+\s*;", code, re.S):
        members, nxt = {}, 0
        for item in filter(None, (s.strip() for s in body.split(","))):
            m = re.fullmatch(r"(\w+)(?:\s*=\s*(-?\d+))?", item)
            if not m:
                raise ValueError(f"cannot read enum member {item!r}")
            nxt = int(m.group(2)) if m.group(2) else nxt
            members[m.group(1)] = nxt
            nxt += 1
        h.enums[name] = members
    h.opaque.update(re.findall(r"typedef\s+struct\s+(\w+)\s+\w+\s*;", code))
    for name, body in re.findall(r"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*\w+\s*;", code, re.S):
        fields = []
        for decl in filter(None, (d.strip() for d in body.split(";"))):
            m = re.fullmatch(r"(.*?)(\w+)\s*(?:\[(\d+)\])?", decl, re.S)
            if not m:
                raise ValueError(f"cannot read field {decl!r}")
            fields.append((m.group(2), CType.parse(m.group(1)), int(m.group(3)) if m.group(3) else None))
        h.structs[name] = fields
    rest = re.sub(r"typedef[^;{]*(\{.*?\})?[^;]*;", " ", code, flags=re.S)
    for ret, name, params in re.findall(r"([\w\s\*]+?)\b(\w+)\s*\(([^)]*)\)\s*;", rest, re.S):
        ps = []
        if params.strip() != "void":
            for p in params.split(","):
                m = re.fullmatch(r"(.*?)(\w+)", p.strip(), re.S)
                ps.append((m.group(2), CType.parse(m.group(1))))
        h.functions[name] = (CType.parse(ret), ps)
    if not (h.functions and h.structs and h.enums):
        raise ValueError("the header parser found nothing; has the header's style changed?")
    return h


def count_declarations(text: str) -> Optional[int]:
    """'cinecam_xxx(' occurrences outside comments: what the parser must have found."""
    return len(re.findall(r"\bcinecam_\w+\s*\(", re.sub(r"/\*.*?\*/", " ", text, flags=re.S)))
