"""The component lifecycle: every physical part of a scene (net, chaser, winch, tether, target, and
later closing cords and mesh targets) is a :class:`Component` built from its config section.

Lifecycle, in the order the scene builder and the engine call it:

1. ``add_to_spec(spec, scene)``: add bodies, joints, tendons, actuators, equalities to the MjSpec,
   under the component's ``prefix`` when there can be several instances.
2. ``after_compile(model)``: set what needs the compiled model (solver parameters that depend on
   ``*_invweight0``); the builder then copies the model back into the spec, so the saved MJCF is
   the model that runs.
3. ``bind(model, data)``: look up ids by name and build index tables and views, once.
4. ``initialize(engine)``: write the initial state (velocities, run-time masses) into ``data``.
5. ``before_step(engine)`` / ``after_step(engine)``: per-step physics that lives outside ``mj_step``.
   They are the runner's hook points; a component that does not override one is never called there
   (dm_control's rule: hooks that do nothing are skipped), so a passive part costs nothing per step.
   ``mid_step(engine)``: between ``mj_step1`` (the constraint rows and their references built) and
   ``mj_step2`` (solved, integrated), for a row law MuJoCo's solver parameters cannot express
   (netsim.laws.tendon_limit, "Reach"); the engine splits the step only when a component has it.
   ``missed_rows(engine)``: after the step, rows the step showed missing (a thread it carried taut
   without one); when a component with ``retries`` > 0 offers any, the engine restores MuJoCo's
   integration state and takes the step again (netsim.laws.tendon_limit, "Retry").
6. ``observables()``: the component's typed outputs (netsim.observe), read once per
   output period; everything that writes, reads or books the log iterates over these declarations.
   ``problems(engine)``: a reason to stop the run, or None.
7. ``join_at(engine)``: on a resume that adds the component (netsim.sim.checkpoint.restore), instead of
   restoring its state: it starts at the checkpoint's time.

Components find each other through the :class:`SceneParts` they are built into (``parts.get(kind)``),
never by importing each other's modules' internals; the engine imports no component at all.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar

from netsim.observe.observables import Publisher

if TYPE_CHECKING:  # pragma: no cover
    import mujoco


class Component(Publisher):
    """Base class: every hook is optional (the observables' hooks come from Publisher). ``kind`` names
    the component's role (one registry entry); ``prefix`` namespaces its MJCF names when there can be
    several instances."""

    kind: ClassVar[str] = "component"
    #: True if a hook adds forces to ``qfrc_applied`` (or the body's own smooth forces do work): the
    #: engine then books the smooth forces' work (netsim.sim.engine.step_work)
    applies_forces: bool = False  # (a class constant, or set per instance where the build decides it)
    #: how many times a step whose ``missed_rows`` offers rows may be taken again (0: it is never checked)
    retries: int = 0
    prefix: str = ""

    @property
    def needs_mid_step(self) -> bool:
        """True (known at bind) if this scene needs the component's ``mid_step``: the engine then splits
        MuJoCo's step."""
        return False

    def add_to_spec(self, spec: mujoco.MjSpec, parts: SceneParts) -> None:
        pass

    def after_compile(self, model: mujoco.MjModel) -> None:
        pass

    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        pass

    def initialize(self, engine: Any) -> None:
        pass

    def before_step(self, engine: Any) -> None:
        pass

    def mid_step(self, engine: Any) -> None:
        pass

    def missed_rows(self, engine: Any) -> int:
        """After a step: how many rows the component offers for taking it again (0: the step stands)."""
        return 0

    def after_step(self, engine: Any) -> None:
        pass

    def problems(self, engine: Any) -> str | None:
        return None

    def join_at(self, engine: Any) -> None:
        """Called instead of a restore when a resumed run adds this component (the checkpoint has no state
        of it: a later phase's orbit field or propulsion): it starts at the checkpoint's time, engine.time."""
        pass


class SceneParts:
    """The components of one scene, in build order, with lookup by kind."""

    def __init__(self, components: list[Component]):
        self.components = list(components)
        kinds = [c.kind for c in self.components]
        for k in set(kinds):
            prefixes = [c.prefix for c in self.components if c.kind == k]
            if len(set(prefixes)) < len(prefixes):
                raise ValueError(
                    f"{len(prefixes)} components of kind {k!r}: each needs its own prefix (one may have none)"
                )

    def get(self, kind: str, prefix: str | None = None) -> Component | None:
        """The component of this kind (and prefix), or None."""
        for c in self.components:
            if c.kind == kind and (prefix is None or c.prefix == prefix):
                return c
        return None

    def require(self, kind: str, by: str) -> Component:
        c = self.get(kind)
        if c is None:
            raise ValueError(f"{by} needs a {kind} component in the scene")
        return c

    def __iter__(self):
        return iter(self.components)

    def with_hook(self, hook: str) -> list:
        """Bound methods of the components that implement ``hook``, in build order."""
        return [getattr(c, hook) for c in self.components if c.overrides(hook)]
