"""RIHS01 type hashes (REP 2011), computed from a type's description as rosidl does.

The hash is the SHA-256 of a JSON rendering of the type and every type it refers to: for each, its
name and its fields' names and types (a type id, array capacity, string bound and nested type name),
the referenced types sorted by name, default values and comments left out. rmw_zenoh puts it in every
key expression and liveliness token, so a subscriber sees a publisher only when the two agree.
"""

from __future__ import annotations

import hashlib
import json
from typing import Any

from rosbags.typesys.base import Nodetype
from rosbags.typesys.store import Typestore

# type_description_interfaces/msg/FieldType: one id per primitive; a fixed array adds 48, a bounded
# sequence 96, an unbounded sequence 144.
_PRIMITIVE_IDS = {
    "nested": 1,
    "int8": 2,
    "uint8": 3,
    "int16": 4,
    "uint16": 5,
    "int32": 6,
    "uint32": 7,
    "int64": 8,
    "uint64": 9,
    "float32": 10,
    "float64": 11,
    "float128": 12,
    "char": 13,
    "wchar": 14,
    "bool": 15,
    "byte": 16,
    "string": 17,
    "wstring": 18,
    "bounded_string": 21,
    "bounded_wstring": 22,
}
_ARRAY, _BOUNDED_SEQUENCE, _SEQUENCE = 48, 96, 144
_EMPTY_MEMBER = ("structure_needs_at_least_one_member", (Nodetype.BASE, ("uint8", 0)))
"""rosidl gives a message with no fields this one placeholder field, and hashes it."""


def _field_type(desc: tuple[Any, Any], nested: list[str]) -> dict[str, Any]:
    kind, rest = desc
    offset, capacity = 0, 0
    if kind == Nodetype.ARRAY:
        (kind, rest), capacity = rest
        offset = _ARRAY
    elif kind == Nodetype.SEQUENCE:
        (kind, rest), capacity = rest
        offset = _BOUNDED_SEQUENCE if capacity else _SEQUENCE
    string_capacity, nested_name = 0, ""
    if kind == Nodetype.NAME:
        type_id = _PRIMITIVE_IDS["nested"]
        nested_name = rest
        nested.append(rest)
    else:
        name, bound = rest
        if name in ("string", "wstring") and bound:
            type_id, string_capacity = _PRIMITIVE_IDS[f"bounded_{name}"], bound
        else:
            type_id = _PRIMITIVE_IDS[name]
    return {
        "type_id": offset + type_id,
        "capacity": capacity,
        "string_capacity": string_capacity,
        "nested_type_name": nested_name,
    }


def _individual_description(store: Typestore, name: str, nested: list[str]) -> dict[str, Any]:
    fields = store.fielddefs[name][1] or [_EMPTY_MEMBER]
    return {
        "type_name": name,
        "fields": [{"name": field, "type": _field_type(desc, nested)} for field, desc in fields],
    }


def type_description(store: Typestore, name: str) -> dict[str, Any]:
    """The hashed form of `name`'s TypeDescription: the type, then every type it refers to, by name."""
    nested: list[str] = []
    main = _individual_description(store, name, nested)
    referenced: dict[str, dict[str, Any]] = {}
    while nested:
        child = nested.pop()
        if child not in referenced:
            referenced[child] = _individual_description(store, child, nested)
    return {
        "type_description": main,
        "referenced_type_descriptions": [referenced[key] for key in sorted(referenced)],
    }


def rihs01(store: Typestore, name: str) -> str:
    """`RIHS01_<sha256 hex>` of a message type known to `store` (e.g. `std_msgs/msg/String`)."""
    # rosidl renders the JSON with these separators and no indentation; the hash depends on every byte.
    text = json.dumps(type_description(store, name), separators=(", ", ": "), ensure_ascii=True)
    return "RIHS01_" + hashlib.sha256(text.encode()).hexdigest()
