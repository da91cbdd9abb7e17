"""The stepping loop. The runner owns the clock: it advances the engine in output intervals, calls
controllers at the hook points (before/after every physics step, inside the engine's loop), guards
against divergence, and hands one :class:`~netsim.log.sinks.Sample` per output period to the sinks.
"""

from __future__ import annotations

import signal
import sys
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from netsim.config import DivergenceConfig
from netsim.laws.tendon_limit import ThreadMappingError
from netsim.log.schemas import LAYOUT_VERSION
from netsim.log.sinks import RunHeader, Sample, Sink
from netsim.metrics.energy import thread_lengths
from netsim.net.model import LumpedNet
from netsim.sim.protocol import Controller, EngineStopped


@dataclass
class RunResult:
    """How a run ended. ``status`` is 'completed', 'diverged', 'interrupted' or 'failed' (a force law can no
    longer represent the state: a cord reeled so short that its stiffness is beyond the step)."""

    status: str
    message: str
    t_end: float
    samples: int
    steps: int
    wall_time_s: float
    extra: dict = field(default_factory=dict)

    def as_status(self) -> dict[str, str]:
        return {
            "status": self.status,
            "message": self.message,
            "t_end_s": repr(self.t_end),
            "samples": str(self.samples),
            "steps": str(self.steps),
            "wall_time_s": repr(self.wall_time_s),
        }


@dataclass
class CheckpointPlan:
    """Where a run writes its checkpoints (``folder``), at which simulated times [s], and whether at its end
    (completed, or stopped by SIGTERM); ``config_yaml`` the run's config, kept in each checkpoint."""

    folder: Path
    times: Sequence[float] = ()
    at_end: bool = True
    config_yaml: str = ""

    def steps(self, h: float, steps_per_output: int) -> set[int]:
        """The step counts of the checkpoints: each time rounded to the nearest sample."""
        return {int(round(t / (h * steps_per_output))) * steps_per_output for t in self.times}


class Runner:
    """Run ``engine`` for ``duration`` seconds, writing a sample every ``output_period`` seconds.

    Args:
        engine: a stepping engine (netsim.sim.protocol.Engine).
        net: the lumped net the engine simulates (masses, links, rest lengths, stiffness).
        duration: simulated time [s]. output_period: [s], a whole number of physics steps.
        sinks: where the samples go. controllers: plug-ins at the before/after-step hooks.
        divergence: thresholds that stop the run. progress: show a progress bar.
        checkpoints: where and when to write the whole state (:class:`CheckpointPlan`), or None.

    An engine restored from a checkpoint (netsim.sim.checkpoint) continues from its step count to the
    same end, in the same output intervals, so the two halves of a split run equal the unsplit one.
    """

    def __init__(
        self,
        engine,
        net: LumpedNet,
        duration: float,
        output_period: float,
        sinks: Sequence[Sink],
        controllers: Sequence[Controller] = (),
        divergence: DivergenceConfig | None = None,
        progress: bool = False,
        checkpoints: CheckpointPlan | None = None,
    ):
        h = engine.timestep
        self.steps_per_output = int(round(output_period / h))
        if self.steps_per_output < 1 or abs(self.steps_per_output * h - output_period) > 1e-9 * output_period:
            raise ValueError(f"output period {output_period:g} s is not a whole number of {h:g} s steps")
        self.total_steps = int(round(duration / h))
        self.start_step = int(getattr(engine, "steps", 0))
        if self.start_step % self.steps_per_output:
            raise ValueError(
                f"the engine resumes at step {self.start_step}, not a sample of the {output_period:g} s output period"
            )
        self.checkpoints = checkpoints
        self._checkpoint_steps = checkpoints.steps(h, self.steps_per_output) if checkpoints else set()
        self.written_checkpoints: list = []
        self._stop_requested = False
        self.engine, self.net, self.sinks = engine, net, list(sinks)
        self.controllers = list(controllers)
        self.divergence = divergence or DivergenceConfig()
        self.progress = progress
        self._publishers = list(engine.publishers())
        keys = [c.key for c in self._publishers]
        if len(set(keys)) < len(keys):
            raise ValueError(f"two publishers share a log key: {keys}")
        if "net" not in keys:
            raise ValueError("an engine must publish the net (key 'net')")
        self._published = [(c.key, c.observables()) for c in self._publishers]
        self._before_sample = [c.before_sample for c in self._publishers if c.overrides("before_sample")]

    def sample(self) -> Sample:
        """Every publisher's observables now (netsim.observe)."""
        e = self.engine
        for hook in self._before_sample:
            hook(e)
        return Sample(t=e.time, values={key: {o.name: o.read(e) for o in obs} for key, obs in self._published})

    def parts_record(self, first: Sample) -> dict:
        """The topology attachment: per component key its kind, prefix, whether it anchors the system
        to the world, its own record (netsim.lifecycle.Component.topology) and its declared
        observables, with each array's shape as the first sample has it."""
        parts = {}
        for c, (key, obs) in zip(self._publishers, self._published):
            decls = []
            for o in obs:
                d = o.declaration()
                if o.encoding == "value":
                    d["shape"] = list(np.shape(first.values[key][o.name]))
                decls.append(d)
            parts[key] = {
                "kind": c.kind,
                "prefix": c.prefix,
                "anchored": bool(c.anchored),
                **c.topology(),
                "observables": decls,
            }
        return {"layout": LAYOUT_VERSION, "parts": parts}

    def check(self, sample: Sample) -> str | None:
        """Why the state counts as diverged, or None."""
        problem = self.engine.problems()
        if problem:
            return problem
        for key, values in sample.values.items():
            for name, v in values.items():
                if not np.all(np.isfinite(v)) and not _nan_allowed(v):
                    if key == "net" and name == "nodes":
                        bad = int(np.flatnonzero(~np.isfinite(v).all(1))[0])
                        return f"non-finite state of node {bad + 1} at t = {sample.t:.6g} s"
                    return f"non-finite {key} {name} at t = {sample.t:.6g} s"
        speed = np.linalg.norm(sample.velocities, axis=1)
        if speed.max() > self.divergence.max_speed:
            i = int(speed.argmax())
            return (
                f"node {i + 1} moves at {speed[i]:.4g} m/s > sim.divergence.max_speed = "
                f"{self.divergence.max_speed:g} m/s at t = {sample.t:.6g} s"
            )
        strain = thread_lengths(sample.positions, self.net.links) / self.net.rest_length - 1.0
        if strain.max(initial=0.0) > self.divergence.max_strain:
            k = int(strain.argmax())
            return (
                f"thread {k + 1} is stretched {100 * strain[k]:.3g} % > sim.divergence.max_strain = "
                f"{100 * self.divergence.max_strain:g} % at t = {sample.t:.6g} s"
            )
        return None

    def run(self, header: RunHeader) -> RunResult:
        """Step to the end, writing every sample. ``header.topology`` gets the parts' record (their
        declarations, with the shapes of the first sample) before the sinks begin. A SIGTERM stops the run
        at the end of the output interval it arrives in, with a checkpoint there if the plan writes one
        at the end; Ctrl-C stops it at once (the log is kept, no checkpoint: the state is mid-interval)."""
        status, message, samples = "completed", "", 0
        bar = _Progress(self.total_steps * self.engine.timestep) if self.progress else None
        wall0 = time.perf_counter()
        begun = False
        previous_handler = self._catch_sigterm()
        try:
            done = self.start_step
            if done in self._checkpoint_steps:
                self._checkpoint()
            first = self.sample()
            header.topology = {**header.topology, **self.parts_record(first)}
            for s in self.sinks:
                s.begin(header)
            begun = True
            message = self.check(first) or ""
            if message:
                status = "diverged"
            else:
                self._write(first)
                samples = 1
            while status == "completed" and done < self.total_steps:
                n = min(self.steps_per_output, self.total_steps - done)
                self.engine.advance(n, self.controllers)
                done += n
                stop = self._stop_requested
                at_end = done >= self.total_steps or stop
                # the state goes to disk before the sample is read: reading takes peaks and resets trackers,
                # and the resumed run's first sample must read the same
                if done in self._checkpoint_steps or (at_end and self.checkpoints and self.checkpoints.at_end):
                    self._checkpoint()
                smp = self.sample()
                problem = self.check(smp)
                if problem:
                    status, message = "diverged", problem
                    break
                self._write(smp)
                samples += 1
                if bar:
                    bar.update(self.engine.time)
                if stop:
                    status, message = "interrupted", f"stopped by SIGTERM at t = {self.engine.time:.6g} s"
                    break
        except KeyboardInterrupt:
            status, message = "interrupted", f"interrupted at t = {self.engine.time:.6g} s"
        except ThreadMappingError as err:  # raised mid-run by a law re-mapped as the state changes
            status, message = "failed", f"{err} (at t = {self.engine.time:.6g} s)"
        except EngineStopped as err:  # the engine gave up inside a step (MuJoCo's arena ran out)
            status, message = "failed", str(err)
        finally:
            self._release_sigterm(previous_handler)
            wall = time.perf_counter() - wall0
            if bar:
                bar.close()
            result = RunResult(
                status=status,
                message=message,
                t_end=self.engine.time,
                samples=samples,
                steps=self.engine.steps,
                wall_time_s=wall,
            )
            if begun:
                for s in self.sinks:
                    s.end(result.as_status())
        return result

    def _checkpoint(self) -> None:
        from netsim.sim import checkpoint

        plan = self.checkpoints
        assert plan is not None, "checkpoint steps come from a plan"
        state = checkpoint.capture(self.engine, plan.config_yaml)
        path = checkpoint.save(plan.folder / checkpoint.checkpoint_name(self.engine.time), state)
        self.written_checkpoints.append(path)

    def _catch_sigterm(self):
        """With an end checkpoint planned, SIGTERM sets a flag the loop reads once an interval (main thread
        only), so a killed run ends on a whole state; a second SIGTERM, or one without that plan (a
        reference-engine interval can take minutes), interrupts at once as Ctrl-C does. Returns the
        handler it replaced (None where it could not install one)."""
        if threading.current_thread() is not threading.main_thread():
            return None
        deferrable = self.checkpoints is not None and self.checkpoints.at_end

        def request_stop(signum, frame):
            if not deferrable or self._stop_requested:
                raise KeyboardInterrupt
            self._stop_requested = True

        return signal.signal(signal.SIGTERM, request_stop)

    @staticmethod
    def _release_sigterm(previous) -> None:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)

    def _write(self, sample: Sample) -> None:
        for s in self.sinks:
            s.write(sample)


class _Progress:
    """Progress on stderr, updated once per output sample: a bar (rich) on a terminal; elsewhere (a job's log,
    a pipe) one line every ``LINE_PERIOD_S`` of wall time with the simulated time and an estimate of the time
    left."""

    LINE_PERIOD_S = 30.0

    def __init__(self, total_s: float):
        self._total, self._wall0 = total_s, time.perf_counter()
        self._last = 0.0
        self._p = None
        if sys.stderr.isatty():
            from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

            self._p = Progress(
                TextColumn("simulating"),
                BarColumn(),
                TextColumn("{task.completed:.2f}/{task.total:.2f} s"),
                TimeRemainingColumn(),
                transient=True,
            )
            self._p.start()
            self._task = self._p.add_task("sim", total=total_s)
        self._t0: float | None = None

    def update(self, t: float) -> None:
        now = time.perf_counter()
        if self._p is not None:
            if now - self._last > 0.1:
                self._p.update(self._task, completed=t)
                self._last = now
            return
        if self._t0 is None:  # a resumed run starts at its checkpoint's time
            self._t0, self._last = t, now
            return
        if now - self._last >= self.LINE_PERIOD_S:
            self._last = now
            elapsed = now - self._wall0
            rate = (t - self._t0) / elapsed if elapsed > 0 else 0.0
            left = f", about {(self._total - t) / rate:.0f} s left" if rate > 0 else ""
            print(
                f"simulated {t:.2f}/{self._total:.2f} s ({100 * t / self._total:.0f} %), {elapsed:.0f} s of wall{left}",
                file=sys.stderr,
                flush=True,
            )

    def close(self) -> None:
        if self._p is not None:
            self._p.stop()


def _nan_allowed(value) -> bool:
    """A scalar NaN is a legitimate reading (a commanded rate while free, a closure not yet active);
    non-finite arrays and infinities are not."""
    return np.ndim(value) == 0 and bool(np.isnan(value))


def progress_wanted(setting: str | bool) -> bool:
    """``output.progress``: true or auto show progress (auto: a bar on a terminal, a line every 30 s elsewhere)."""
    return setting is True or setting == "auto"
