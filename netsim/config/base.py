"""The schema's base: the one-line error and the frozen, strict model every section derives from."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict


class ConfigError(Exception):
    """A configuration problem, already formatted as one line naming the file, field and reason."""


class ConfigModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)
