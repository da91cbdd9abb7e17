"""Metrics from logged states: deployment, conservation, analytic bounds (metrics.md)."""
from netsim.metrics.deployment import deployment_metrics

__all__ = ["deployment_metrics"]
