"""Metrics from logged states: deployment, conservation, analytic bounds (docs/models/metrics.md)."""

from netsim.metrics.deployment import deployment_metrics

__all__ = ["deployment_metrics"]
