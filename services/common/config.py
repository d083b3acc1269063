"""Service settings: defaults < TOML file < MARVIN_* environment < command-line flags.

A service declares its settings as a msgspec Struct deriving from RuntimeConfig. A field is either a
leaf (a value) or a section: a nested Struct, one per concern, usually the very settings object a pure
core takes. Every source is derived from that one tree, by enumerating its leaves:

- TOML: sections are tables (`[mission]` then `t_fail_s = 3`);
- environment: `MARVIN_<SECTION>_<FIELD>` upper-case (`MARVIN_MISSION_T_FAIL_S`, `MARVIN_LAB`);
- flags: `--<section>.<field-with-dashes>` (`--mission.t-fail-s 3`), top-level leaves `--field-name`.

msgspec validates every value once, so a wrong setting fails with one line naming its path ("Expected
`float` >= 0.01, got -1 - at `$.mission.cycle_s`") before anything starts. `--help` lists every setting
with its docstring, default and environment name, one group per section.
"""

from __future__ import annotations

import argparse
import ast
import inspect
import itertools
import json
import os
import sys
import textwrap
import tomllib
import types
import typing
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar

import msgspec
from msgspec import Meta

from schemas.keys import CHUNK_PATTERN

ChunkId = Annotated[str, Meta(pattern=CHUNK_PATTERN, max_length=64)]
"""A setting naming one thing in the bus's keys (a lab, instance, camera, drone or service): one key chunk
(schemas.keys.CHUNK_PATTERN, never empty), at most 64 characters as the messages' ids (schemas.common.Id)."""
Port = Annotated[int, Meta(ge=0, le=65535)]
"""A UDP or TCP port number."""

ENV_PREFIX = "MARVIN_"
CONFIG_ENV = ENV_PREFIX + "CONFIG"
"""The TOML file, when `--config` names none."""

C = TypeVar("C", bound="RuntimeConfig")
S = TypeVar("S", bound=msgspec.Struct)


class ConfigError(ValueError):
    """A setting that is missing, malformed or out of range; the text names it."""


class ZenohSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The Zenoh session. With a `config` file, only the settings given explicitly (TOML, env, flag) or
    changed in code override what the file says."""

    mode: Literal["peer", "client", "router"] = "peer"
    """Zenoh mode of this process."""
    connect: list[str] = []
    """Endpoints to dial, such as `tcp/router:7447`."""
    listen: list[str] = []
    """Endpoints to listen on (a router's, or a peer others dial)."""
    multicast_scouting: bool = True
    """Find peers and routers by UDP multicast; off behind a router on a lab network."""
    config: str = ""
    """Optional Zenoh JSON5 config file (TLS, access control, ...); the base the other settings override."""
    insecure_reason: str = ""
    """Why a lab board opted out of the secure profile (deploy/compose: INSECURE_BUS_REASON); set, the
    session ignores `config` and speaks plain TCP, and every start logs a warning naming the reason."""
    lease_ms: Annotated[int, Meta(ge=200, le=60000)] = 2000
    """Liveliness lease: a frozen board is noticed within about this long."""


class LogSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """Logging on stderr."""

    level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = "INFO"
    """Least severity written."""
    format: Literal["text", "json"] = "text"
    """`json`: one object per line, for a log collector."""


class RuntimeConfig(msgspec.Struct, kw_only=True, forbid_unknown_fields=True, dict=True):
    """Settings every service shares."""

    lab: ChunkId = "lab"
    """Key-expression prefix `marvin/<lab>/`, so two labs can share a router."""
    instance: ChunkId = "0"
    """This process among several of one service; at most 64 characters: it travels in every message's
    `header.source` and in `ServiceHealth`."""
    clock: Literal["wall", "bus"] = "wall"
    """`bus` follows the simulated lab's clock topic (faster than real time)."""
    health_period_s: Annotated[float, Meta(gt=0.0, le=3600.0)] = 1.0
    """How often ServiceHealth is published."""
    zenoh: ZenohSettings = ZenohSettings()
    log: LogSettings = LogSettings()


@dataclass(frozen=True)
class Leaf:
    """One setting: where it sits in the tree and everything the sources and `--help` show of it."""

    path: tuple[str, ...]
    annotation: Any
    default: Any
    doc: str

    @property
    def name(self) -> str:
        """Dotted path, as errors and `explicit_settings` name it: `mission.t_fail_s`."""
        return ".".join(self.path)

    @property
    def env(self) -> str:
        return ENV_PREFIX + "_".join(self.path).upper()

    @property
    def flag(self) -> str:
        return "--" + ".".join(part.replace("_", "-") for part in self.path)

    @property
    def dest(self) -> str:
        return "__".join(self.path)


def _strip(annotation: Any) -> Any:
    while typing.get_origin(annotation) is Annotated:
        annotation = typing.get_args(annotation)[0]
    return annotation


def is_section(annotation: Any) -> bool:
    inner = _strip(annotation)
    return isinstance(inner, type) and issubclass(inner, msgspec.Struct)


def field_docs(cls: type) -> dict[str, str]:
    """The docstring under each field of `cls` and its bases (the string literal after the annotation)."""
    docs: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        if klass in (object, msgspec.Struct) or not isinstance(klass, type):
            continue
        try:
            source = textwrap.dedent(inspect.getsource(klass))
        except (OSError, TypeError):
            continue
        body = next((n for n in ast.parse(source).body if isinstance(n, ast.ClassDef)), None)
        if body is None:
            continue
        statements = body.body
        for here, after in itertools.pairwise(statements):
            if (
                isinstance(here, ast.AnnAssign)
                and isinstance(here.target, ast.Name)
                and isinstance(after, ast.Expr)
                and isinstance(after.value, ast.Constant)
                and isinstance(after.value.value, str)
            ):
                docs[here.target.id] = inspect.cleandoc(after.value.value)
    return docs


def _default(field: msgspec.structs.FieldInfo) -> Any:
    if field.default is not msgspec.NODEFAULT:
        return field.default
    if field.default_factory is not msgspec.NODEFAULT:
        return field.default_factory()
    return msgspec.NODEFAULT


def leaves(cls: type[msgspec.Struct], prefix: tuple[str, ...] = ()) -> Iterator[Leaf]:
    """Every setting of `cls`, sections expanded, in declaration order. A section's defaults are its own
    class's (a partial `[mission]` table fills the rest from MissionSettings, never from elsewhere)."""
    docs = field_docs(cls)
    for field in msgspec.structs.fields(cls):
        path = (*prefix, field.name)
        if is_section(field.type):
            yield from leaves(_strip(field.type), path)
        else:
            yield Leaf(path, field.type, _default(field), docs.get(field.name, ""))


def sections(cls: type[msgspec.Struct], prefix: tuple[str, ...] = ()) -> Iterator[tuple[tuple[str, ...], type]]:
    """(path, Struct class) of every section, depth first."""
    for field in msgspec.structs.fields(cls):
        if is_section(field.type):
            path = (*prefix, field.name)
            yield path, _strip(field.type)
            yield from sections(_strip(field.type), path)


def check_names(cls: type[msgspec.Struct]) -> list[Leaf]:
    """The leaves of `cls`; ConfigError when two of them share an environment name or flag (a section
    `a` with field `b_c` and a section `a_b` with field `c` would both be `MARVIN_A_B_C`)."""
    found = list(leaves(cls))
    for attribute in ("env", "flag"):
        seen: dict[str, str] = {}
        for leaf in found:
            other = seen.setdefault(getattr(leaf, attribute), leaf.name)
            if other != leaf.name:
                raise ConfigError(f"settings `{other}` and `{leaf.name}` both map to {getattr(leaf, attribute)}")
    return found


def field_names(cls: type[RuntimeConfig]) -> list[str]:
    """Dotted names of every setting."""
    return [leaf.name for leaf in leaves(cls)]


def env_names(cls: type[RuntimeConfig]) -> list[str]:
    """Every environment variable the service reads (MARVIN_CONFIG aside)."""
    return [leaf.env for leaf in check_names(cls)]


def env_for(cls: type[RuntimeConfig], values: Mapping[str, Any]) -> dict[str, str]:
    """A nested mapping of settings (as in TOML) -> the MARVIN_* environment that sets them, e.g.
    `{"track": {"v_max_mps": 1.5}}` -> `{"MARVIN_TRACK_V_MAX_MPS": "1.5"}`, a table-valued setting
    (`{"drones": {"d1": "10.0.0.11"}}`) as JSON; ConfigError for an unknown one."""
    env: dict[str, str] = {}
    known = {leaf.path for leaf in leaves(cls)}
    for leaf in leaves(cls):
        found, value = _lookup(values, leaf.path)
        if found:
            env[leaf.env] = value if isinstance(value, str) else json.dumps(value)
    unknown = _paths(values, known) - known
    if unknown:
        raise ConfigError(f"setting `{'.'.join(min(unknown))}`: Expected one of {cls.__name__}'s settings")
    return env


def _paths(
    values: Mapping[str, Any], known: set[tuple[str, ...]], prefix: tuple[str, ...] = ()
) -> set[tuple[str, ...]]:
    """The settings' paths in `values`: a table is a section unless its path is a known setting."""
    out: set[tuple[str, ...]] = set()
    for key, value in values.items():
        path = (*prefix, key)
        if path not in known and isinstance(value, Mapping) and value and all(isinstance(k, str) for k in value):
            out |= _paths(value, known, path)
        else:
            out.add(path)
    return out


def _lookup(values: Mapping[str, Any], path: tuple[str, ...]) -> tuple[bool, Any]:
    node: Any = values
    for part in path:
        if not isinstance(node, Mapping) or part not in node:
            return False, None
        node = node[part]
    return True, node


def _assign(values: dict[str, Any], path: tuple[str, ...], value: Any) -> None:
    node = values
    for depth, part in enumerate(path[:-1]):
        child = node.get(part)
        if child is None:
            child = node[part] = {}
        elif not isinstance(child, dict):
            # A TOML `mission = 3` must fail as it does without the override, not be replaced by it.
            name = ".".join(path[: depth + 1])
            raise ConfigError(f"setting `{name}`: Expected a table (a TOML section), got {child!r}")
        node = child
    node[path[-1]] = value


def renamed_settings(cls: type[RuntimeConfig], env: Mapping[str, str]) -> list[str]:
    """One line for each `MARVIN_*` variable in `env` that is not a setting of `cls` but names one of its
    section fields without the section (`MARVIN_T_FAIL_S` for `MARVIN_MISSION_T_FAIL_S`): a lab's env file
    from before the settings had sections would otherwise fall back to defaults without a word."""
    settings = {leaf.env for leaf in leaves(cls)}
    lines = []
    for leaf in leaves(cls):
        flat = ENV_PREFIX + leaf.path[-1].upper()
        if len(leaf.path) > 1 and flat in env and flat not in settings:
            lines.append(f"{flat} is not a setting (ignored); did you mean {leaf.env}?")
    return lines


def _container_kind(annotation: Any) -> str:
    """'list', 'dict', 'struct' or 'scalar', looking through Annotated and Optional."""
    origin = typing.get_origin(annotation)
    if origin is Annotated:
        return _container_kind(typing.get_args(annotation)[0])
    if origin in (list, tuple, set, frozenset):
        return "list"
    if origin is dict:
        return "dict"
    if origin in (typing.Union, types.UnionType):
        kinds = {_container_kind(a) for a in typing.get_args(annotation) if a is not type(None)}
        return kinds.pop() if len(kinds) == 1 else "scalar"
    if isinstance(annotation, type) and issubclass(annotation, msgspec.Struct):
        return "struct"
    return "scalar"


def _metavar(annotation: Any) -> str:
    inner = _strip(annotation)
    kind = _container_kind(inner)
    if kind != "scalar":
        return {"list": "A,B", "dict": "K=V,...", "struct": "JSON"}[kind]
    if typing.get_origin(inner) is Literal:
        return "{" + ",".join(str(v) for v in typing.get_args(inner)) + "}"
    return {bool: "BOOL", int: "INT", float: "FLOAT", str: "TEXT"}.get(inner, "VALUE")


def _parse_text(name: str, text: str, kind: str) -> Any:
    """A setting given as text (environment or flag) -> the builtin shape msgspec converts."""
    stripped = text.strip()
    if kind == "scalar":
        return text
    if stripped.startswith(("[", "{")):
        try:
            return json.loads(stripped)
        except json.JSONDecodeError as exc:
            raise ConfigError(f"setting `{name}`: Expected JSON, got {text!r} ({exc.msg})") from None
        except RecursionError:
            raise ConfigError(f"setting `{name}`: Expected JSON, got one nested too deep to read") from None
    if kind == "list":
        return [item.strip() for item in stripped.split(",") if item.strip()]
    if kind == "dict":
        pairs: dict[str, str] = {}
        for item in filter(None, (p.strip() for p in stripped.split(","))):
            key, sep, value = item.partition("=")
            if not sep or not key.strip():
                raise ConfigError(f"setting `{name}`: Expected `key=value[,key=value]`, got {text!r}")
            pairs[key.strip()] = value.strip()
        return pairs
    raise ConfigError(f"setting `{name}`: Expected a JSON object, got {text!r}")


def _shown(value: Any) -> str:
    if value is msgspec.NODEFAULT:
        return "required"
    if isinstance(value, str):
        return json.dumps(value)
    return json.dumps(msgspec.to_builtins(value))


def build_parser(cls: type[RuntimeConfig], prog: str | None = None) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=prog,
        description=(cls.__doc__ or "").strip() or None,
        epilog="Each setting also comes from a TOML file (sections as tables) or its MARVIN_* variable; "
        "flags win over the environment, the environment over the file, the file over the defaults.",
    )
    parser.add_argument("--config", metavar="FILE", help=f"TOML settings file (env {CONFIG_ENV})")
    groups: dict[tuple[str, ...], argparse._ArgumentGroup] = {}
    titles = {path: (klass.__doc__ or "").strip().splitlines()[0] for path, klass in sections(cls) if klass.__doc__}
    for leaf in check_names(cls):
        where = leaf.path[:-1]
        if where not in groups:
            title = "[" + ".".join(where) + "]" if where else "settings"
            groups[where] = parser.add_argument_group(title, titles.get(where))
        text = f"{leaf.doc} " if leaf.doc else ""
        text += f"(default {_shown(leaf.default)}; env {leaf.env})"
        groups[where].add_argument(
            leaf.flag,
            dest=leaf.dest,
            metavar=_metavar(leaf.annotation),
            default=None,
            help=text.replace("%", "%%"),
        )
    return parser


def load_config(
    cls: type[C],
    argv: Sequence[str] | None = None,
    env: Mapping[str, str] | None = None,
    *,
    prog: str | None = None,
) -> C:
    """Merge the sources in order of precedence and validate; raises ConfigError naming the setting."""
    env = os.environ if env is None else env
    args = build_parser(cls, prog).parse_args(list(argv) if argv is not None else [])
    for line in renamed_settings(cls, env):
        print(f"{prog or 'marvin'}: warning: {line}", file=sys.stderr, flush=True)
    merged: dict[str, Any] = {}
    config_path = args.config or env.get(CONFIG_ENV)
    if config_path:
        merged.update(read_toml(config_path))
    for leaf in leaves(cls):
        text = env.get(leaf.env)
        if text is not None:
            _assign(merged, leaf.path, _parse_text(leaf.name, text, _container_kind(leaf.annotation)))
    for leaf in leaves(cls):
        text = getattr(args, leaf.dest)
        if text is not None:
            _assign(merged, leaf.path, _parse_text(leaf.name, text, _container_kind(leaf.annotation)))
    return config_from_mapping(cls, merged)


def config_from_mapping(cls: type[C], values: Mapping[str, Any]) -> C:
    """Validate a nested mapping (as TOML gives it) into `cls`; its leaves count as set explicitly."""
    try:
        config = msgspec.convert(dict(values), cls, strict=False)
    except msgspec.ValidationError as exc:
        raise ConfigError(f"bad setting: {exc}") from None
    config.__dict__["_explicit"] = frozenset(leaf.name for leaf in leaves(cls) if _lookup(values, leaf.path)[0])
    return config


def explicit_settings(config: RuntimeConfig) -> frozenset[str]:
    """Dotted names of the settings a TOML file, the environment or a flag gave (empty for a config built
    in code)."""
    return config.__dict__.get("_explicit", frozenset())


def replace_config(config: C, **changes: Any) -> C:
    """msgspec.structs.replace that keeps the record of explicit settings (changed fields count as set)."""
    changed = msgspec.structs.replace(config, **changes)
    names = set(explicit_settings(config))
    for leaf in leaves(type(config)):
        if leaf.path[0] in changes and _value(changed, leaf.path) != _value(config, leaf.path):
            names.add(leaf.name)
    changed.__dict__["_explicit"] = frozenset(names)
    return changed


def _value(config: msgspec.Struct, path: tuple[str, ...]) -> Any:
    node: Any = config
    for part in path:
        node = getattr(node, part)
    return node


def read_toml(path: str | Path) -> dict[str, Any]:
    try:
        with open(path, "rb") as handle:
            return tomllib.load(handle)
    except OSError as exc:
        raise ConfigError(f"setting `config`: cannot read {path}: {exc.strerror}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"setting `config`: {path} is not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"setting `config`: {path} is not UTF-8 text (TOML must be): {exc.reason}") from None
