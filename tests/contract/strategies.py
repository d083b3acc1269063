"""Hypothesis strategies derived from the schemas' own msgspec type info, so every constraint a
schema declares (ranges, lengths, patterns, literals, unions) is what the generator respects."""

from __future__ import annotations

from typing import Any

import msgspec
import msgspec.inspect as mi
from hypothesis import strategies as st

_INT_BOUND = 2**62
_FLOAT_BOUND = 1e6


def _int(t: mi.IntType) -> st.SearchStrategy[int]:
    low = t.ge if t.ge is not None else (t.gt + 1 if t.gt is not None else -_INT_BOUND)
    high = t.le if t.le is not None else (t.lt - 1 if t.lt is not None else _INT_BOUND)
    return st.integers(min_value=low, max_value=high)


def _float(t: mi.FloatType) -> st.SearchStrategy[float]:
    low = t.ge if t.ge is not None else t.gt
    high = t.le if t.le is not None else t.lt
    low = -_FLOAT_BOUND if low is None else max(low, -_FLOAT_BOUND)
    high = _FLOAT_BOUND if high is None else min(high, _FLOAT_BOUND)
    return st.floats(
        min_value=low,
        max_value=high,
        exclude_min=t.gt is not None and low == t.gt,
        exclude_max=t.lt is not None and high == t.lt,
        allow_nan=False,
        allow_infinity=False,
    )


def _str(t: mi.StrType) -> st.SearchStrategy[str]:
    low, high = t.min_length or 0, min(t.max_length or 40, 40)
    if t.pattern:
        return st.from_regex(t.pattern, fullmatch=True).filter(lambda s: low <= len(s) <= (t.max_length or 10**9))
    return st.text(min_size=low, max_size=high)


def _fields(t: mi.StructType) -> st.SearchStrategy[dict[str, Any]]:
    required = {f.encode_name: builtins_for(f.type) for f in t.fields if f.required}
    optional = {f.encode_name: builtins_for(f.type) for f in t.fields if not f.required}
    strategy = st.fixed_dictionaries(required, optional=optional)
    if t.tag_field is not None:
        strategy = strategy.map(lambda d, tf=t.tag_field, tag=t.tag: {tf: tag, **d})
    return strategy


def builtins_for(t: mi.Type) -> st.SearchStrategy[Any]:
    """Values shaped like the msgpack-decoded builtins of type `t`."""
    match t:
        case mi.IntType():
            return _int(t)
        case mi.FloatType():
            return _float(t)
        case mi.StrType():
            return _str(t)
        case mi.BoolType():
            return st.booleans()
        case mi.BytesType():
            return st.binary(min_size=t.min_length or 0, max_size=min(t.max_length or 64, 64))
        case mi.NoneType():
            return st.none()
        case mi.LiteralType():
            return st.sampled_from(t.values)
        case mi.ListType() | mi.VarTupleType():
            low = t.min_length or 0
            return st.lists(builtins_for(t.item_type), min_size=low, max_size=max(low, min(t.max_length or 4, 4)))
        case mi.TupleType():
            return st.tuples(*(builtins_for(i) for i in t.item_types)).map(list)
        case mi.DictType():
            return st.dictionaries(builtins_for(t.key_type), builtins_for(t.value_type), max_size=3)
        case mi.StructType():
            if t.array_like:
                return st.tuples(*(builtins_for(f.type) for f in t.fields)).map(list)
            return _fields(t)
        case mi.UnionType():
            return st.one_of(*(builtins_for(member) for member in t.types))
        case mi.AnyType():
            return st.none()
    raise NotImplementedError(f"no strategy for {t!r}")


def messages(schema: type[msgspec.Struct]) -> st.SearchStrategy[msgspec.Struct]:
    """Valid messages of `schema`; candidates a __post_init__ rule refuses are discarded."""

    def build(raw: dict[str, Any]) -> msgspec.Struct | None:
        try:
            return msgspec.convert(raw, schema)
        except msgspec.ValidationError:
            return None

    return builtins_for(mi.type_info(schema)).map(build).filter(lambda m: m is not None)
