"""Capture assessment of a run with a target (docs/models/metrics.md "Capture"; docs/models/capture.md#capture-events), from its log.

Works for the fixed analytic cylinder (S4) and any rigid target (its pose over time is logged). Event
times are sample times (resolution: ``output.period``); None where the event does not happen.

- ``first_contact_s``: the first sample with a node pressing on the target.
- Envelopment (per sample), while the net is in contact with the target (it touched it within the last
  ``capture.contact_loss_time``: knots bounce, a wrapped net's contacts come and go from step to step),
  by ``capture.envelopment``: 'quality_index' (default), the capture-quality index is at least
  ``capture.envelopment_threshold`` (0.8, from the S5 study in docs/notes/validation.md); the index is the
  area-weighted share of the target's surface samples (its hulls' facets) inside the convex hull of all
  nodes *and* on the bag's side of the mouth (the plane through the perimeter knots, oriented towards
  the central knot), so a target beside the bag does not count; 'com_in_hull', the target's centre of
  mass inside the nodes' convex hull (fires at first contact when the corner masses lead the net by
  metres: every S5 case). Both verdicts are reported. ``envelopment_s``: its first sample;
  ``envelopment_intervals_s``; ``envelopment_duration_s``: the longest interval;
  ``sufficient_for_closure``: that interval lasts at least ``capture.closure_time_required``.
- ``slip_off_s``: after envelopment began, the start of the first window of at least
  ``capture.contact_loss_time`` with no contact and no envelopment (the net let go with its mouth open).
- ``fly_away``: after slip-off, the distance between the net's and the target's centres of mass grew by
  more than ``capture.fly_away_distance`` and is still growing over the last second.
- ``beyond_distal_s``: the intervals [start, end] with all four corner masses beyond the target's
  distal plane (``distal_plane`` says which): for a cylinder (S4) or a cylinder-like stage whose axis
  is along the shot, the plane through its far face, as the source defines it (an engine bell beyond
  the face does not count); otherwise the plane normal to the shot through the target's farthest
  point (its support plane), recomputed each sample for a tumbling body.
- Closure / re-opening, where the target is a cylinder (S4, or a rigid target with a bounding cylinder
  whose axis is within ``AXIS_ALIGNMENT_DEG`` of the ejection direction): ``closure_s`` the first sample
  with all four corner masses beyond the cylinder's distal face and within R/2 of its axis;
  ``reopening_s`` after closure, the first with all four farther than R from the axis.
- With a closing mechanism (or any run): the mouth is *closed* while the RMS distance of the
  perimeter knots from their centroid is below ``capture.closed_mouth_radius`` times the target's
  bounding radius (its farthest point from its centre of mass): the mouth is drawn in around the
  target, not just folded (a folded loop's area can vanish while it is wide open); the target is
  *enclosed* while it is enveloped and the mouth is closed. ``closure_time_s``: the first enclosed sample; ``enclosed_duration_s``: from then until
  the target stops being enclosed for ``contact_loss_time`` (or the end); ``captured``: enclosed from
  closure to the end of the run. Peak cord tensions, and the chaser's attitude excursion (largest
  rotation from its initial attitude) for safety.
- Contact counts (peak simultaneous node-target and node-node contacts, samples in contact), peak
  normal and friction forces on the chosen nodes (S4: node 15 on the top face, node 9 on the side),
  and with a tether the chaser's smallest clearance to the target's hulls (a lower bound from the hull
  planes, measured from the chaser's centre).
"""

from __future__ import annotations

from netsim.metrics.capture.assessment import REPORTED_NODES, capture_metrics, net_centre_of_mass
from netsim.metrics.capture.closure import AXIS_ALIGNMENT_DEG
from netsim.metrics.capture.crossings import THREAD_CHECK_PERIOD_S, thread_crossings
from netsim.metrics.capture.envelopment import capture_quality, envelopment_series, hull_margin, mouth_side
from netsim.metrics.capture.mouth import mouth_radius, mouth_radius_ratio
from netsim.metrics.capture.outcome import SUFFIXED, in_contact_window
from netsim.metrics.capture.thresholds import DEFAULT_THRESHOLDS, thresholds
from netsim.metrics.capture.track import CYLINDER_SURFACE_RINGS, TargetTrack, surface_samples

__all__ = [
    "AXIS_ALIGNMENT_DEG",
    "CYLINDER_SURFACE_RINGS",
    "DEFAULT_THRESHOLDS",
    "REPORTED_NODES",
    "SUFFIXED",
    "THREAD_CHECK_PERIOD_S",
    "TargetTrack",
    "capture_metrics",
    "capture_quality",
    "envelopment_series",
    "hull_margin",
    "in_contact_window",
    "mouth_radius",
    "mouth_radius_ratio",
    "mouth_side",
    "net_centre_of_mass",
    "surface_samples",
    "thread_crossings",
    "thresholds",
]
