"""The capture and towing thresholds of a run: its ``capture:`` section over the defaults."""

from __future__ import annotations

import yaml

from netsim.config.target import CaptureConfig
from netsim.log.reader import RunLog

# one place owns the defaults: the config model (netsim/config/target.py), so a run without a capture: section
# is judged by the same thresholds a validated config would get
DEFAULT_THRESHOLDS = CaptureConfig().model_dump()


def thresholds(log: RunLog) -> dict:
    """The run's capture and towing thresholds: the ``capture:`` section over the defaults."""
    cfg = yaml.safe_load(log.config_yaml) if log.config_yaml else {}
    return {**DEFAULT_THRESHOLDS, **((cfg or {}).get("capture") or {})}
