"""Reading scenario files into a :class:`~netsim.config.Config`: YAML with duplicate keys refused,
named variants, ``--set`` overrides, one-line errors ``file:line: a.b.c: reason``; the resolved-config
dump and the generated config reference (docs/configuration.md)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from netsim.config import Config, ConfigError

# libyaml's parser where PyYAML was built with it: the same documents, parsed ~10x faster (a study plans
# thousands of points, each a config file read)
YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def parse_yaml(text: str) -> tuple[yaml.Node | None, Any]:
    """(the node tree, for duplicate keys and line numbers; the data) of a YAML document."""
    return yaml.compose(text, Loader=YAML_LOADER), yaml.load(text, Loader=YAML_LOADER)


def read_yaml_file(path: Path, what: str, example: str) -> Any:
    """The data of a YAML file named ``what`` (a sweep file, a study file), or a one-line ConfigError: a folder
    given instead (``example`` shows a file), a missing file, text that is not UTF-8, invalid YAML, a key set
    twice. An empty file reads as {}."""
    src = str(path)
    if path.is_dir():
        raise ConfigError(f"{src}: is a folder, not a {what} (e.g. {example})")
    if not path.is_file():
        raise ConfigError(f"{src}: no such {what}")
    try:
        root, data = parse_yaml(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise ConfigError(f"{src}: not a YAML text file (it is not UTF-8 text)") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{src}: invalid YAML: {getattr(exc, 'problem', exc)}") from None
    refuse_duplicate_keys(root, src)
    return data or {}


def refuse_duplicate_keys(root: yaml.Node | None, source: str) -> None:
    """ConfigError naming the first key set twice in one mapping (YAML would silently keep the last)."""
    found = duplicate_key(root)
    if found is not None:
        line, key, first = found
        raise ConfigError(
            f"{source}:{line}: {key}: duplicate key (first set on line {first}; YAML would silently keep the last)"
        )


def duplicate_key(node: yaml.Node | None, prefix: str = "") -> tuple[int, str, int] | None:
    """(line, dotted key, line of its first setting) of the first key set twice in one mapping, or None."""
    if isinstance(node, yaml.MappingNode):
        seen: dict[str, int] = {}
        for key_node, value_node in node.value:
            key = f"{prefix}{key_node.value}"
            if key in seen:
                return key_node.start_mark.line + 1, key, seen[key]
            seen[key] = key_node.start_mark.line + 1
            found = duplicate_key(value_node, f"{key}.")
            if found is not None:
                return found
    elif isinstance(node, yaml.SequenceNode):
        for k, item in enumerate(node.value):
            found = duplicate_key(item, f"{prefix.rstrip('.')}[{k}].")
            if found is not None:
                return found
    return None


def _yaml_line(root: yaml.Node | None, path: tuple[Any, ...]) -> int | None:
    """1-based line of the YAML node at ``path`` (or of its deepest existing parent)."""
    node, line = root, (root.start_mark.line + 1 if root is not None else None)
    for key in path:
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                if k.value == str(key):
                    node, line = v, k.start_mark.line + 1
                    break
            else:
                return line
        elif isinstance(node, yaml.SequenceNode) and isinstance(key, int) and key < len(node.value):
            node = node.value[key]
            line = node.start_mark.line + 1
        else:
            return line
    return line


def _format_validation_error(err: ValidationError, source: str, root: yaml.Node | None, overridden: set[str]) -> str:
    first = err.errors()[0]
    loc = tuple(x for x in first["loc"] if not (isinstance(x, str) and x.startswith("function-")))
    dotted = ".".join(str(x) for x in loc) or "<root>"
    msg = first["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    if first["type"] == "extra_forbidden":
        msg = "unknown key"
    elif "input" in first and first["type"] not in ("missing",) and not isinstance(first["input"], dict):
        msg = f"{msg} (got {first['input']!r})"
    where = "--set" if dotted in overridden else source
    line = None if dotted in overridden else _yaml_line(root, loc)
    prefix = f"{where}:{line}" if line else where
    more = f" (and {len(err.errors()) - 1} more)" if len(err.errors()) > 1 else ""
    return f"{prefix}: {dotted}: {msg}{more}"


def parse_override(text: str) -> tuple[list[str], Any]:
    """Parse ``a.b.c=value`` (value in YAML syntax) into (path, value)."""
    if "=" not in text:
        raise ConfigError(f"--set {text}: expected KEY=VALUE with a dotted key, e.g. sim.timestep=1e-4")
    key, raw = text.split("=", 1)
    path = [p for p in key.strip().split(".")]
    if not all(path):
        raise ConfigError(f"--set {text}: empty component in key {key!r}")
    try:
        value = yaml.load(raw, Loader=YAML_LOADER) if raw.strip() else None
    except yaml.YAMLError as exc:
        raise ConfigError(f"--set {text}: value is not valid YAML ({exc.__class__.__name__})") from None
    return path, value


def set_dotted(data: dict, path: list[str], value: Any, where: str) -> None:
    """Set ``data[p0][p1]...[pn] = value``, creating missing sections; ``where`` prefixes the error
    when a part of the path is not a section."""
    node = data
    for part in path[:-1]:
        child = node.get(part)
        if child is None:
            child = node[part] = {}
        if not isinstance(child, dict):
            raise ConfigError(f"{where}: {part} is not a section")
        node = child
    node[path[-1]] = value


def apply_overrides(data: dict, overrides: list[str]) -> tuple[dict, set[str]]:
    """Apply dotted ``--set`` overrides to a raw config mapping; returns (data, dotted keys set)."""
    touched: set[str] = set()
    for text in overrides:
        path, value = parse_override(text)
        set_dotted(data, path, value, f"--set {text}")
        touched.add(".".join(path))
    return data, touched


def apply_variants(data: dict, names: list[str], source: str) -> set[str]:
    """Apply the named entries of ``data['variants']`` (dotted key -> value), in order; returns the keys set."""
    table = data.get("variants") or {}
    if not isinstance(table, dict):
        raise ConfigError(f"{source}: variants: expected a mapping of names to overrides")
    touched: set[str] = set()
    for name in names:
        if name not in table:
            known = ", ".join(table) or "none"
            raise ConfigError(f"--variant {name}: no such variant in {source} (known: {known})")
        entry = table[name] or {}
        if not isinstance(entry, dict):
            raise ConfigError(f"{source}: variants.{name}: expected a mapping of dotted keys to values")
        for key, value in entry.items():
            set_dotted(data, str(key).split("."), value, f"{source}: variants.{name}: {key}")
            touched.add(str(key))
    if names:
        data["variant"] = "+".join(names)
    return touched


def load_config(
    path: str | Path | None, overrides: list[str] | None = None, variants: list[str] | None = None
) -> Config:
    """Read, apply the named ``variants`` and the ``--set`` overrides, and validate a scenario. Raises
    :class:`ConfigError` with a one-line message."""
    overrides = overrides or []
    root = None
    source = "<defaults>"
    data: dict = {}
    if path is not None:
        source = str(path)
        p = Path(path)
        if p.is_dir():
            raise ConfigError(
                f"{source}: is a folder, not a config file (give a scenario's .yaml, e.g. configs/zenit.yaml)"
            )
        if not p.is_file():
            raise ConfigError(f"{source}: no such config file")
        try:
            text = p.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            raise ConfigError(f"{source}: not a YAML text file (it is not UTF-8 text)") from None
        except OSError as exc:
            raise ConfigError(f"{source}: cannot be read ({exc.strerror})") from None
        try:
            root, data = parse_yaml(text)
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            line = f":{mark.line + 1}" if mark is not None else ""
            problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
            raise ConfigError(f"{source}{line}: invalid YAML: {problem}") from None
        refuse_duplicate_keys(root, source)
        if data is None:  # an empty file would otherwise run the schema's default 6 s scenario unasked
            raise ConfigError(
                f"{source}: the config file is empty (a scenario needs at least one section, e.g. net: or sim:)"
            )
        if not isinstance(data, dict):
            raise ConfigError(f"{source}:1: <root>: expected a mapping of sections, got {type(data).__name__}")
    from_variants = apply_variants(data, list(variants or []), source)
    data, touched = apply_overrides(data, overrides)
    touched |= from_variants
    _resolve_mesh_path(data, Path(path).parent if path is not None else None)
    try:
        return Config.model_validate(data)
    except ValidationError as err:
        raise ConfigError(_format_validation_error(err, source, root, touched)) from None


def _resolve_mesh_path(data: dict, base: Path | None) -> None:
    """A relative ``target.mesh`` names a file next to the config (or in the working directory)."""
    target = data.get("target")
    if not isinstance(target, dict) or not isinstance(target.get("mesh"), str) or base is None:
        return
    mesh = Path(target["mesh"])
    if not mesh.is_absolute() and not mesh.is_file() and (base / mesh).is_file():
        target["mesh"] = str((base / mesh).resolve())


def dump_config(cfg: Config) -> str:
    """The resolved config as YAML (every field, defaults filled in); loads back to an equal Config."""
    data = cfg.model_dump(mode="json")
    return yaml.safe_dump(data, sort_keys=False)


#: the line of docs/configuration.md below which the page is :func:`config_reference`'s table
CONFIG_REFERENCE_MARKER = "Every key (generated by `netsim config-reference`):\n\n"


def config_reference_page(page: str) -> str:
    """``page`` with everything below its marker line replaced by the config reference (ValueError: no marker)."""
    if CONFIG_REFERENCE_MARKER not in page:
        raise ValueError(f"the page has no line {CONFIG_REFERENCE_MARKER.strip()!r} to write below")
    return page.split(CONFIG_REFERENCE_MARKER, 1)[0] + CONFIG_REFERENCE_MARKER + config_reference().rstrip("\n") + "\n"


def config_reference() -> str:
    """Markdown table of every config key with its default and description (units included)."""
    rows = ["| key | default | meaning |", "|---|---|---|"]

    def walk(model: type[BaseModel], prefix: str) -> None:
        for name, field in model.model_fields.items():
            ann = field.annotation
            if isinstance(ann, type) and issubclass(ann, BaseModel):
                walk(ann, f"{prefix}{name}.")
                continue
            default = field.get_default(call_default_factory=True)
            if isinstance(default, tuple) and default and isinstance(default[0], BaseModel):
                default = [d.model_dump() for d in default]
            text = (field.description or "").replace("|", "\\|")
            rows.append(f"| `{prefix}{name}` | `{default!r}` | {text} |")

    walk(Config, "")
    return "\n".join(rows)
