"""The capture and towing thresholds of a run: its ``capture:`` section over the defaults."""

from __future__ import annotations

import yaml

from netsim.log.reader import RunLog

DEFAULT_THRESHOLDS = {
    "closure_time_required": 10.0,
    "contact_loss_time": 1.0,
    "fly_away_distance": 2.0,
    "closed_mouth_radius": 1.0,
    "envelopment": "quality_index",
    "envelopment_threshold": 0.8,
    "quality_period": 0.1,
    "tow_strength_factor": 3.0,
    "tow_keep_out_distance": 2.5,
}


def thresholds(log: RunLog) -> dict:
    """The run's capture and towing thresholds: the ``capture:`` section over the defaults."""
    cfg = yaml.safe_load(log.config_yaml) if log.config_yaml else {}
    return {**DEFAULT_THRESHOLDS, **((cfg or {}).get("capture") or {})}
