"""The stepping loop. The runner owns the clock: it advances the engine in output intervals, calls
controllers at the hook points (before/after every physics step, inside the engine's loop), guards
against divergence, and hands one :class:`~netsim.log.sinks.Sample` per output period to the sinks.
"""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from netsim.config import DivergenceConfig
from netsim.log.sinks import RunHeader, Sample, Sink
from netsim.metrics.energy import kinetic_energy, linear_momentum, strain_energy, thread_lengths
from netsim.net.model import LumpedNet
from netsim.sim.engine import Controller


@dataclass
class RunResult:
    """How a run ended. ``status`` is 'completed', 'diverged' or 'interrupted'."""

    status: str
    message: str
    t_end: float
    samples: int
    steps: int
    wall_time_s: float
    extra: dict = field(default_factory=dict)

    def as_status(self) -> dict[str, str]:
        return {"status": self.status, "message": self.message, "t_end_s": repr(self.t_end),
                "samples": str(self.samples), "steps": str(self.steps), "wall_time_s": repr(self.wall_time_s)}


class Runner:
    """Run ``engine`` for ``duration`` seconds, writing a sample every ``output_period`` seconds.

    Args:
        engine: a stepping engine (netsim.sim.engine.MujocoEngine or one with the same interface).
        net: the lumped net the engine simulates (masses, links, rest lengths, stiffness).
        duration: simulated time [s]. output_period: [s], a whole number of physics steps.
        sinks: where the samples go. controllers: plug-ins at the before/after-step hooks.
        divergence: thresholds that stop the run. progress: show a progress bar.
    """

    def __init__(self, engine, net: LumpedNet, duration: float, output_period: float,
                 sinks: Sequence[Sink], controllers: Sequence[Controller] = (),
                 divergence: DivergenceConfig | None = None, progress: bool = False):
        h = engine.timestep
        self.steps_per_output = int(round(output_period / h))
        if self.steps_per_output < 1 or abs(self.steps_per_output * h - output_period) > 1e-9 * output_period:
            raise ValueError(f"output period {output_period:g} s is not a whole number of {h:g} s steps")
        self.total_steps = int(round(duration / h))
        self.engine, self.net, self.sinks = engine, net, list(sinks)
        self.controllers = list(controllers)
        self.divergence = divergence or DivergenceConfig()
        self.progress = progress
        self._free = ~net.fixed

    def sample(self) -> Sample:
        e, net = self.engine, self.net
        pos, vel, ten = e.positions(), e.velocities(), e.tensions()
        ke = float(kinetic_energy(net.masses[self._free], vel[self._free]))
        se = float(strain_energy(pos, net.links, net.rest_length, net.stiffness))
        p = linear_momentum(net.masses[self._free], vel[self._free])
        scalars = {
            "t_s": e.time, "kinetic_energy_J": ke, "strain_energy_J": se, "mechanical_energy_J": ke + se,
            "thread_work_J": e.thread_work, "external_work_J": e.external_work,
            "max_tension_N": float(ten.max(initial=0.0)), "peak_tension_since_last_N": e.take_peak_tension(),
            "taut_threads": float(np.count_nonzero(ten > 0)),
            "momentum_x_Ns": float(p[0]), "momentum_y_Ns": float(p[1]), "momentum_z_Ns": float(p[2]),
        }
        extra = e.extra_sample() if hasattr(e, "extra_sample") else {}
        if "tether_scalars" in extra:
            extra["tether_scalars"] = {"t_s": e.time, **extra["tether_scalars"]}
        if "contact" not in extra and hasattr(e, "contact_state"):  # engines without components
            contact = e.contact_state()
            if contact is not None:
                extra["contact"] = contact
        return Sample(t=e.time, positions=pos, velocities=vel, tensions=ten, scalars=scalars, extra=extra)

    def check(self, sample: Sample) -> str | None:
        """Why the state counts as diverged, or None."""
        problem = self.engine.problems()
        if problem:
            return problem
        if not (np.all(np.isfinite(sample.positions)) and np.all(np.isfinite(sample.velocities))):
            bad = int(np.flatnonzero(~np.isfinite(sample.positions).all(1) | ~np.isfinite(sample.velocities).all(1))[0])
            return f"non-finite state of node {bad + 1} at t = {sample.t:.6g} s"
        if "tether_shape" in sample.extra and not (np.all(np.isfinite(sample.extra["tether_shape"]))
                                                   and np.all(np.isfinite(sample.extra["chaser_pose"]))):
            return f"non-finite tether or chaser state at t = {sample.t:.6g} s"
        speed = np.linalg.norm(sample.velocities, axis=1)
        if speed.max() > self.divergence.max_speed:
            i = int(speed.argmax())
            return (f"node {i + 1} moves at {speed[i]:.4g} m/s > sim.divergence.max_speed = "
                    f"{self.divergence.max_speed:g} m/s at t = {sample.t:.6g} s")
        strain = thread_lengths(sample.positions, self.net.links) / self.net.rest_length - 1.0
        if strain.max(initial=0.0) > self.divergence.max_strain:
            k = int(strain.argmax())
            return (f"thread {k + 1} is stretched {100 * strain[k]:.3g} % > sim.divergence.max_strain = "
                    f"{100 * self.divergence.max_strain:g} % at t = {sample.t:.6g} s")
        return None

    def run(self, header: RunHeader) -> RunResult:
        for s in self.sinks:
            s.begin(header)
        status, message, samples = "completed", "", 0
        bar = _Progress(self.total_steps * self.engine.timestep) if self.progress else None
        wall0 = time.perf_counter()
        try:
            first = self.sample()
            message = self.check(first) or ""
            if message:
                status = "diverged"
            else:
                self._write(first)
                samples = 1
            done = 0
            while status == "completed" and done < self.total_steps:
                n = min(self.steps_per_output, self.total_steps - done)
                self.engine.advance(n, self.controllers)
                done += n
                smp = self.sample()
                problem = self.check(smp)
                if problem:
                    status, message = "diverged", problem
                    break
                self._write(smp)
                samples += 1
                if bar:
                    bar.update(self.engine.time)
        except KeyboardInterrupt:
            status, message = "interrupted", f"interrupted at t = {self.engine.time:.6g} s"
        finally:
            wall = time.perf_counter() - wall0
            if bar:
                bar.close()
            result = RunResult(status=status, message=message, t_end=self.engine.time, samples=samples,
                               steps=self.engine.steps, wall_time_s=wall)
            for s in self.sinks:
                s.end(result.as_status())
        return result

    def _write(self, sample: Sample) -> None:
        for s in self.sinks:
            s.write(sample)


class _Progress:
    """A minimal progress bar on stderr (rich), updated once per output sample."""

    def __init__(self, total_s: float):
        from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

        self._p = Progress(TextColumn("simulating"), BarColumn(), TextColumn("{task.completed:.2f}/{task.total:.2f} s"),
                           TimeRemainingColumn(), transient=True)
        self._p.start()
        self._task = self._p.add_task("sim", total=total_s)
        self._last = 0.0

    def update(self, t: float) -> None:
        now = time.perf_counter()
        if now - self._last > 0.1:
            self._p.update(self._task, completed=t)
            self._last = now

    def close(self) -> None:
        self._p.stop()


def progress_wanted(setting: str | bool) -> bool:
    return setting is True or (setting == "auto" and sys.stderr.isatty())
