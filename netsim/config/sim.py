"""Stepping: the thread law, the solver, divergence limits, the reference integrator's tolerances, output."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator, model_validator

from netsim.config.base import ConfigModel


class DivergenceConfig(ConfigModel):
    """When a run counts as diverged (it then stops, keeps its log and reports why)."""

    max_speed: float = Field(1e3, gt=0, description="any node faster than this [m/s] is divergence")
    max_strain: float = Field(0.5, gt=0, description="any thread stretched beyond this fraction of its rest length [-]")


class SimConfig(ConfigModel):
    """Integration settings of the MuJoCo engine."""

    duration: float = Field(6.0, gt=0, description="simulated time t_f [s]")
    timestep: float = Field(5e-5, gt=0, le=0.1, description="physics step h [s]")
    thread_law: Literal["implicit", "predictive", "explicit"] = Field(
        "implicit",
        description="how tendon limits realise the Kelvin-Voigt thread: 'implicit' (backward-Euler spring, "
        "stable at large h), 'predictive' (implicit, and threads going taut within a step act in that step) "
        "or 'explicit' (exact force law, needs omega*h < ~0.6); see netsim/laws/tendon_limit.py",
    )
    thread_reach_speed: float = Field(
        0.0,
        ge=0,
        description="predictive law only: v_r [m/s]; a slack thread that a change of its rate by up "
        "to v_r within the step would carry taut, x + h (v + v_r) > 0, also gets its implicit row in the step, so a "
        "contact's or a cord's impulse within the step that carries it taut meets its spring in the same solve "
        "(0: only threads the start-of-step velocity carries taut; netsim/laws/tendon_limit.py, 'Reach')",
    )
    thread_retries: int = Field(
        0,
        ge=0,
        le=10,
        description="predictive law only: a step that ends with a thread stretched that started "
        "it slack without a row is taken again from the same state with that row, up to this many times (0: off; "
        "netsim/laws/tendon_limit.py, 'Retry')",
    )
    thread_retry_energy: float = Field(
        0.0,
        ge=0,
        description="with thread_retries: the step stands if the springs of the threads it carried taut "
        "without a row hold no more than this, sum of K x^2 / 2 [J] (0: any miss beyond 1 µm is taken again)",
    )
    thread_turning_stretch: bool = Field(
        False,
        description="predictive law only: add a turning chord's lengthening within the step, h^2 |w_perp|^2 "
        "/ (2 l), to the stretch each thread row is built for (MuJoCo's row is the length linearised at the step's "
        "start; a taut chord that turns ends every step longer than its row assumed, which pumps energy into short, "
        "fast-turning threads such as the cable net's sections; netsim/laws/tendon_limit.py, 'Turning')",
    )
    integrator: Literal["euler", "implicitfast"] = Field("euler", description="MuJoCo integrator")
    solver: Literal["cg", "newton", "pgs"] = Field(
        "newton",
        description="MuJoCo constraint solver (defaults from docs/notes/solver_study.md: newton converges in "
        "~2 iterations at 1e-3 s; see the configs for cg at 2e-5 s and pgs on the 533-node net)",
    )
    solver_iterations: int = Field(20, ge=1, description="maximum constraint-solver iterations [-]")
    solver_tolerance: float = Field(1e-10, gt=0, description="constraint-solver tolerance [-]")
    gravity: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="gravity vector [m/s^2]")
    arena_memory_mb: float | None = Field(
        None,
        gt=0,
        description="MuJoCo's arena for a step's contacts and constraint rows [MB]; default: MuJoCo's own "
        "estimate from the model (37 MB for the skinned headline). A step that fills it ends the run with "
        "mjWARN_CNSTRFULL, which names this field",
    )
    seed: int = Field(0, ge=0, description="random seed recorded with the run (stochastic inputs draw from it)")
    threads: int | None = Field(
        None,
        ge=1,
        le=64,
        description="MuJoCo's worker threads for one run (mju_threadpool: collision detection and "
        "the constraint solve across islands, which netsim turns off for the momentum books, so only the collision); default: the cores this process may use, at most "
        "netsim.sim.engine.THREADS_THAT_PAY, divided between a sweep's workers. A run is bit-identical at any count "
        "on MuJoCo 4.2 (tests/test_engine_threads.py); not part of a sweep point's key [-]",
    )
    divergence: DivergenceConfig = Field(default_factory=DivergenceConfig)

    @model_validator(mode="after")
    def _law_options_need_their_law(self) -> SimConfig:
        # the reach and the retries are the predictive law's: any other law would ignore them without a word
        if self.thread_law != "predictive":
            for key in ("thread_reach_speed", "thread_retries", "thread_retry_energy", "thread_turning_stretch"):
                if getattr(self, key) > 0:
                    raise ValueError(
                        f"sim.{key} is an option of sim.thread_law 'predictive', not of "
                        f"'{self.thread_law}': set it to 0 or use the predictive law"
                    )
        if self.thread_retry_energy > 0 and self.thread_retries == 0:
            raise ValueError(
                "sim.thread_retry_energy needs sim.thread_retries > 0: without retries no step is taken again"
            )
        return self


class ReferenceConfig(ConfigModel):
    """The independent reference integrator (``engine: reference``; netsim/reference)."""

    method: Literal["DOP853", "RK45", "RK23", "Radau", "BDF", "LSODA"] = Field(
        "DOP853", description="scipy ODE method (adaptive step)"
    )
    rtol: float = Field(1e-9, gt=0, lt=1, description="relative tolerance [-]")
    atol: float = Field(1e-12, gt=0, description="absolute tolerance [m, m/s, J]")
    hook_interval: float | None = Field(
        None, gt=0, description="interval of controller hooks and divergence checks [s]; default output.period"
    )
    compiled: bool = Field(
        True,
        description="run DOP853 in the compiled stepper (numba; same steps as scipy's) where it applies: "
        "no target; false: scipy's DOP853 class",
    )


class OutputConfig(ConfigModel):
    """What is logged and how often."""

    period: float = Field(0.01, gt=0, description="output period of node states and scalars [s]")
    progress: Literal["auto"] | bool = Field(
        "auto",
        description="progress on stderr: auto or true (a bar on a terminal, "
        "elsewhere a line every 30 s of wall time with the time left) or false",
    )
    checkpoints: list[float] = Field(
        default_factory=list,
        description="simulated times [s] at which the run writes its whole state to "
        "OUT/checkpoints/ (each rounded to a sample time); `netsim run CONFIG --from OUT@t` continues from one",
    )
    checkpoint_at_end: bool = Field(
        True,
        description="write a checkpoint when the run ends (completed, or stopped by SIGTERM: a killed long run "
        "leaves a resumable state)",
    )

    @field_validator("checkpoints")
    @classmethod
    def _checkpoints_in_run(cls, v: list[float]) -> list[float]:
        if any(t < 0 for t in v):
            raise ValueError("checkpoint times must be >= 0")
        return sorted(v)
