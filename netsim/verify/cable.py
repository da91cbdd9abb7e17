"""Cable and winch benchmarks B1, B2, B4 of docs/models/chaser_tether_winch.md#chaser on the real tether/winch model (bead chain,
reel segment, winch controller), with the chaser as a fixed test stand."""

from __future__ import annotations

import numpy as np

from netsim.components import tethered_system
from netsim.components.net import NetComponent
from netsim.config import ChaserConfig, TetherConfig, WinchConfig, WinchPhase
from netsim.log.sinks import MemorySink, RunHeader
from netsim.net.model import LumpedNet
from netsim.scene.builder import SceneSettings, build_scene
from netsim.sim.engine import MujocoEngine
from netsim.sim.runner import Runner
from netsim.slender.beam import cantilever_frequency
from netsim.tether import spool as spool_law
from netsim.verify.checks import CaseResult, Check

G = 9.81
STAND = ChaserConfig(side=0.2, mass=1.0, standoff=0.0, fixed=True)


def _tip(position, mass) -> LumpedNet:
    return LumpedNet(
        positions=np.asarray([position], float),
        velocities=np.zeros((1, 3)),
        masses=np.array([mass]),
        radii=np.array([0.03]),
        fixed=np.zeros(1, bool),
        links=np.zeros((0, 2), np.int64),
        rest_length=np.zeros(0),
        stiffness=np.zeros(0),
        damping=np.zeros(0),
        is_corner_mass=np.zeros(1, bool),
    )


def _run(
    net,
    tether: TetherConfig,
    winch: WinchConfig,
    timestep: float,
    duration: float,
    rings=(),
    gravity=(0.0, 0.0, -G),
    clamped=False,
    extra_controllers=(),
    output_period: float = 0.01,
):
    """Run the real chaser/winch/tether components on the fixed stand with ``net`` as the load."""
    settings = SceneSettings(timestep=timestep, thread_law="implicit", gravity=gravity)
    components = [
        NetComponent(net, settings.thread_law, timestep),
        *tethered_system(STAND, winch, tether, net, settings.thread_law, timestep, rings=rings, clamped=clamped),
    ]
    engine = MujocoEngine(build_scene(net, settings, components))
    sink = MemorySink()
    Runner(engine, net, duration, output_period=output_period, sinks=[sink], controllers=list(extra_controllers)).run(
        RunHeader(config_yaml="", scene_xml="", topology={}, metadata={})
    )
    return engine, sink, engine.component("tether").design


class _RampedTipForce:
    """Hook plug-in: a transverse tip force ramped up slowly (quasi-static loading), then held."""

    def __init__(self, force, ramp_s: float):
        self.force, self.ramp = np.asarray(force, float), ramp_s

    def before_step(self, engine) -> None:
        body = engine.model.body("node_1").id
        engine.data.xfrc_applied[body, :3] = self.force * min(1.0, engine.time / self.ramp)

    def after_step(self, engine) -> None:
        pass


CANTILEVER_STEP_S = 1e-4


def _stable_linear_density(EI: float, l_s: float, h: float = CANTILEVER_STEP_S) -> float:
    """rho_l [kg/m] of the test stand's cantilever tether. The bead mass does not change the statics (no
    gravity); it is chosen so that the explicit bending springs stay well inside their stability limit,
    omega h <= 0.2 with omega^2 ~ k_b / (m l_s^2), k_b = EI / l_s."""
    return max(1.0, EI / l_s * h**2 / (0.2**2 * l_s**2) / l_s)


def _clamped_cantilever(
    EI: float,
    L0: float,
    segments: int,
    duration: float,
    tip_force,
    bending_damping_ratio: float | None = None,
    output_period: float = 0.01,
):
    """Run the tether clamped at the fixed stand (no gravity, a locked winch, a 0.1 kg tip, CANTILEVER_STEP_S)
    with the controller ``tip_force`` on the tip: (engine, sink, tether design). ``bending_damping_ratio``:
    the tether's xi_b (None: the config's default)."""
    radius = 1e-3
    area = np.pi * radius**2
    l_s = L0 / segments
    rho_l = _stable_linear_density(EI, l_s)
    damping = {} if bending_damping_ratio is None else {"bending_damping_ratio": bending_damping_ratio}
    tether = TetherConfig(
        enabled=True,
        radius=radius,
        density=rho_l / area,
        young_modulus=EI / (np.pi * radius**4 / 4),
        axial_damping_ratio=1.0,
        bending=True,
        segment_length=l_s,
        max_length=L0,
        attach_node=1,
        **damping,
    )
    winch = WinchConfig(schedule=(WinchPhase(start=0.0, mode="locked"),))
    return _run(
        _tip([0.0, 0.0, -L0], 0.1),
        tether,
        winch,
        CANTILEVER_STEP_S,
        duration,
        gravity=(0.0, 0.0, 0.0),
        clamped=True,
        extra_controllers=[tip_force],
        output_period=output_period,
    )


def cantilever_tip_deflection(force: float = 10.0, EI: float = 50.0, L0: float = 1.0, segments: int = 10) -> float:
    """Tip deflection [m] of the tether clamped at a fixed stand (no gravity) under a transverse tip
    force, loaded quasi-statically (ramped over 10 s, then the deflection averaged over 2 s)."""
    _, sink, _ = _clamped_cantilever(EI, L0, segments, 12.0, _RampedTipForce([force, 0.0, 0.0], 10.0))
    t = np.array([s.t for s in sink.samples])
    x = np.array([s.positions[0, 0] for s in sink.samples])
    return float(x[t >= 10.0].mean())


class _ReleasedTipForce(_RampedTipForce):
    """A transverse tip force ramped up, held, then let go at ``release_s`` (free vibration from rest)."""

    def __init__(self, force, ramp_s: float, release_s: float):
        super().__init__(force, ramp_s)
        self.release = release_s

    def before_step(self, engine) -> None:
        if engine.time < self.release:
            super().before_step(engine)
        else:  # xfrc_applied persists between steps: let go explicitly
            engine.data.xfrc_applied[engine.model.body("node_1").id, :3] = 0.0


def _free_vibration(damping_ratio: float, EI: float, L0: float, segments: int, force: float, duration: float):
    """(t [s], tip deflection [m], the tether's beta [s], the dampers' work [J]) of the clamped tether's free
    vibration after a static tip force is let go at 2.5 s."""
    _, sink, design = _clamped_cantilever(
        EI,
        L0,
        segments,
        duration,
        _ReleasedTipForce([force, 0.0, 0.0], 2.0, 2.5),
        bending_damping_ratio=damping_ratio,
        output_period=1e-3,
    )
    t = np.array([s.t for s in sink.samples])
    x = np.array([s.positions[0, 0] for s in sink.samples])
    return t, x, design.bending_beta, float(sink.series("tether", "bending_damping_work_J")[-1])


def _log_decrement(t: np.ndarray, x: np.ndarray, start: float) -> tuple[float, float]:
    """(period [s], logarithmic decrement per cycle) of a decaying oscillation about 0 after ``start``:
    the maxima, each refined by a parabola through its three samples, and a least-squares line through
    their logarithms."""
    keep = t >= start
    t, x = t[keep], x[keep]
    i = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]) & (x[1:-1] > 0)) + 1
    a, b, c = x[i - 1], x[i], x[i + 1]
    shift = 0.5 * (a - c) / (a - 2 * b + c)
    peaks_t = t[i] + shift * (t[1] - t[0])
    peaks_x = b - 0.25 * (a - c) * shift
    period = float(np.mean(np.diff(peaks_t)))
    slope = np.polyfit(peaks_t, np.log(peaks_x), 1)[0]
    return period, float(-slope * period)


def damped_cantilever(
    modal_damping: float = 0.01, EI: float = 50.0, L0: float = 1.0, segments: int = 10, force: float = 1.0
) -> CaseResult:
    """The tether clamped at the stand (B3's cantilever, 10 segments, a 0.1 kg tip) deflected by a static
    tip force and let go: its first mode rings down. The joints' dampers are stiffness-proportional
    (netsim.slender.chain_bending), so the mode's damping ratio is xi = beta omega / 2 and its logarithmic
    decrement 2 pi xi / sqrt(1 - xi^2), with omega the undamped frequency (from the measured period,
    omega = 2 pi / T / sqrt(1 - xi^2)), within 1 % (the explicit dampers' lag over a step, h omega = 2e-3,
    and the peaks' refinement). xi_b is set so that the first mode has about ``modal_damping``.
    The same run without the dampers rings down by the segments' axial damping alone: it must decrement
    by less than a tenth as much."""
    l_s = L0 / segments
    rho_l = _stable_linear_density(EI, l_s)
    omega_estimate = np.sqrt(3 * EI / L0**3 / (0.1 + 0.2357 * rho_l * L0))  # a cantilever with a tip mass
    omega_b = cantilever_frequency(EI, rho_l, l_s)
    xi_b = modal_damping * omega_b / omega_estimate  # beta = 2 xi_b / omega_b = 2 modal_damping / omega
    duration = 6.0
    t, x, beta, damper_work = _free_vibration(xi_b, EI, L0, segments, force, duration)
    period, delta = _log_decrement(t, x, 2.55)
    # xi = beta omega / 2 with omega = omega_d / sqrt(1 - xi^2): solved for xi
    omega_d = 2 * np.pi / period
    xi = 0.5 * beta * omega_d / np.sqrt(1 + (0.5 * beta * omega_d) ** 2)
    delta_expected = 2 * np.pi * xi / np.sqrt(1 - xi**2)
    t0, x0, _, _ = _free_vibration(0.0, EI, L0, segments, force, duration)
    _, delta_undamped = _log_decrement(t0, x0, 2.55)
    return CaseResult(
        description=(
            f"damped cantilever: the clamped tether ({segments} segments, EI = {EI:g} N m^2, L0 = {L0:g} m, "
            f"0.1 kg tip) let go from a {force:g} N tip force, xi_b = {xi_b:.3g}"
        ),
        checks=[
            Check("log_decrement", delta, delta_expected, rel_tol=0.01, unit="1"),
            Check("log_decrement_without_dampers", delta_undamped, None, abs_tol=0.1 * delta_expected, unit="1"),
        ],
        extra={
            "period_s": period,
            "beta_s": beta,
            "modal_damping_ratio": float(xi),
            "bending_damping_ratio": float(xi_b),
            "damper_work_J": damper_work,
        },
    )


def cable_B3(segments: int = 10) -> CaseResult:
    """B3: cable with EI = 50 N m^2, L0 = 1 m, clamped at the winch, 10 N transverse tip force, no
    gravity: tip deflection F L^3 / (3 EI) = 0.0667 m (linear theory). Also 4 N, 30 N and L0 = 0.8 m."""
    checks, extra = [], {}
    for label, F, L in (("", 10.0, 1.0), ("_4N", 4.0, 1.0), ("_30N", 30.0, 1.0), ("_L0.8m", 10.0, 0.8)):
        delta = cantilever_tip_deflection(F, 50.0, L, segments)
        expected = F * L**3 / (3 * 50.0)
        if label in ("", "_4N", "_L0.8m"):
            checks.append(Check(f"tip_deflection{label}_m", delta, expected, rel_tol=0.02, unit="m"))
        else:  # 20 % of the length: beyond linear theory, reported against it without a pass/fail claim
            extra[f"tip_deflection{label}_m"] = delta
            extra[f"tip_deflection{label}_linear_theory_m"] = expected
    return CaseResult(
        description=f"B3: {segments}-segment cantilever tether, EI = 50 N m^2, tip force", checks=checks, extra=extra
    )


def hanging_cable(
    linear_density: float, segments: int = 10, EA: float = 100.0, L0: float = 1.0, tip_mass: float = 1.0
) -> tuple[float, float, float]:
    """Static elongation [m], tension at the winch [N] and largest segment tension [N] of a cable of
    rest length L0 hanging from a locked winch with a tip mass (critically damped to settle)."""
    radius = 1e-3
    area = np.pi * radius**2
    l_s = L0 / segments
    # damping: the tip mode (k = EA/L0, m = tip + cable) critically damped; the segments' dampers are
    # in series, so each gets n times the total
    c_total = 2.0 * np.sqrt(EA / L0 * (tip_mass + linear_density * L0))
    k_seg, m_bead = EA / l_s, linear_density * l_s
    xi = segments * c_total / np.sqrt(2.0 * k_seg * m_bead)
    tether = TetherConfig(
        enabled=True,
        radius=radius,
        density=linear_density / area,
        young_modulus=EA / area,
        axial_damping_ratio=xi,
        bending=False,
        segment_length=l_s,
        max_length=L0,
        attach_node=1,
    )
    winch = WinchConfig(schedule=(WinchPhase(start=0.0, mode="locked"),))
    net = _tip([0.0, 0.0, -L0], tip_mass)  # the stand's port is at the origin
    h = 1e-3 if m_bead >= 1e-3 else 2e-4
    engine, sink, _ = _run(net, tether, winch, h, 12.0)
    tether = engine.component("tether")
    last = sink.samples[-1]
    # the cable's own elongation: tip distance from the port less the paid-out length (the locked drum
    # is a servo that gives way by T / K_s, which is the winch's compliance, not the cable's)
    paid_out = engine.component("winch").length
    elongation = float(np.linalg.norm(last.positions[0] - engine.component("chaser").port_position()) - paid_out)
    return elongation, tether.winch_tension(), tether.max_tension()


def cable_B1(segments: int = 10) -> CaseResult:
    """B1: tip mass 1 kg, EA = 100 N, L0 = 1 m, near-massless cable (10 g/m) from a locked winch:
    elongation (m g L0 + rho_l g L0^2/2)/EA = 0.0986 m (0.0981 m for a massless cable), tension 9.81 N
    at the tip (+ the cable's weight at the winch)."""
    rho = 0.01
    e, t_winch, _ = hanging_cable(rho, segments)
    return CaseResult(
        description=f"B1: 1 kg on a {segments}-segment cable, EA = 100 N, L0 = 1 m, 10 g/m, locked winch",
        checks=[
            Check("elongation_m", e, (1.0 * G + rho * G / 2) / 100.0, rel_tol=0.01, unit="m"),
            Check("tension_N", t_winch, G * (1.0 + rho), rel_tol=0.01, unit="N"),
        ],
        extra={"massless_elongation_m": 0.0981},
    )


def cable_B2(segments: int = 10) -> CaseResult:
    """B2: as B1 with 1 kg/m: tension at the winch m g + rho_l g L0 = 19.62 N, tip elongation
    (m g L0 + rho_l g L0^2/2)/EA = 0.1472 m."""
    e, t_winch, _ = hanging_cable(1.0, segments)
    return CaseResult(
        description=f"B2: 1 kg on a {segments}-segment 1 kg/m cable, EA = 100 N, L0 = 1 m, locked winch",
        checks=[
            Check("max_tension_N", t_winch, 2 * G, rel_tol=0.02, unit="N"),
            Check("tip_elongation_m", e, (G + G / 2) / 100.0, rel_tol=0.02, unit="m"),
        ],
    )


def winch_B4(rate: float = -0.1) -> CaseResult:
    """B4: the winch reels a cord in at 0.1 m/s through two rings on a fixed body, a 1 kg load
    hanging from the second ring: the measured cord length follows the command."""
    rings = [(1.0, 0.0, 0.0), (1.0, 0.0, -1.0)]
    net = _tip([1.0, 0.0, -1.5], 1.0)
    tether = TetherConfig(
        enabled=True, radius=1e-3, young_modulus=1e9, max_length=0.0, segment_length=0.5, bending=False, attach_node=1
    )
    winch = WinchConfig(schedule=(WinchPhase(start=0.0, mode="locked"), WinchPhase(start=0.5, mode="rate", rate=rate)))
    engine, sink, d = _run(net, tether, winch, 1e-3, 5.5, rings=rings)
    # measured cord length: port -> rings -> load, from the logged positions
    t = np.array([s.t for s in sink.samples])
    tip = np.array([s.positions[0] for s in sink.samples])
    port = engine.component("chaser").port_position()
    path = np.linalg.norm(np.asarray(rings[0]) - port) + np.linalg.norm(np.subtract(rings[1], rings[0]))
    length = path + np.linalg.norm(tip - np.asarray(rings[1]), axis=1)
    steady = t >= 1.5  # after the start transient
    achieved = float(np.polyfit(t[steady], length[steady], 1)[0])
    return CaseResult(
        description="B4: 1 kg load reeled in at 0.1 m/s through two rings",
        checks=[Check("length_rate_error_rel", abs(achieved - rate) / abs(rate), None, abs_tol=0.02)],
        extra={
            "length_rate_achieved_m_s": achieved,
            "length_rate_commanded_m_s": rate,
            "length_start_m": float(length[0]),
            "length_end_m": float(length[-1]),
        },
    )


def _pulled_line(
    linear_density: float,
    EA: float,
    segment_length: float,
    winch: WinchConfig,
    timestep: float,
    duration: float,
    pull: float,
    load_mass: float,
    L0: float = 0.5,
    max_length: float = 20.0,
):
    """The fixed stand's line pulled off its winch: a 2 mm (radius 1 mm) tether of ``linear_density`` [kg/m] and
    axial stiffness ``EA`` [N] (axial damping ratio 0.5, no bending) to a load of ``load_mass`` [kg] at ``L0`` [m]
    below the port, pulled along -z with a constant ``pull`` [N], no gravity. Returns ``_run``'s (engine, sink,
    tether design) and the tether's cross-section area [m^2]."""
    radius = 1e-3
    area = np.pi * radius**2
    tether = TetherConfig(
        enabled=True,
        radius=radius,
        density=linear_density / area,
        young_modulus=EA / area,
        axial_damping_ratio=0.5,
        bending=False,
        segment_length=segment_length,
        max_length=max_length,
        attach_node=1,
    )
    engine, sink, d = _run(
        _tip([0.0, 0.0, -L0], load_mass),
        tether,
        winch,
        timestep,
        duration,
        gravity=(0.0, 0.0, 0.0),
        extra_controllers=[_ConstantPull([0.0, 0.0, -pull])],
    )
    return engine, sink, d, area


def winch_reel_in(timestep: float = 1e-3, pull: float = 5.0, speed: float = 0.5, spool: str = "static") -> CaseResult:
    """A 0.5 kg load pulled with ``pull`` on S6's tether (17.5 g beads on 1 m segments, EA 880 kN; no gravity):
    the winch pays out at ``speed`` for 8 s under rate control, then reels in at the same speed. The line
    stays taut, so every bead leaves and returns moving with the line: a release gives it, and a stow takes
    from it, its kinetic energy at the reel speed, m_b v^2 / 2, booked as the release transfer (the static
    store is at rest). The tension is the pull while the line moves steadily."""
    turn = 8.0  # [s] pay-out, then reel-in
    winch = WinchConfig(
        schedule=(WinchPhase(start=0.0, mode="rate", rate=speed), WinchPhase(start=turn, mode="rate", rate=-speed)),
        spool=spool,
    )
    # S6's 2 mm tether (configs/zenit_tether_controls.yaml): 17.5 g/m, EA 880 kN
    _, sink, d, _ = _pulled_line(0.0174672, 879645.943, 1.0, winch, timestep, 2.0 * turn - 2.0, pull, 0.5)
    t = np.array([s.t for s in sink.samples])
    release = sink.series("tether", "release_energy_J")
    beads = sink.series("tether", "released_beads")
    tension = sink.series("tether", "max_tension_N")
    change, booked = np.diff(beads), np.diff(release)
    # steady: after the start's take-up (a bead released at t = 0 leaves at rest), and before the turn's wave
    # (a 2v step of the drum) runs along the line
    steady = (t > 1.0) & (t < turn)
    gains, stows = booked[(change > 0) & steady[1:]], -booked[change < 0]
    bead_ke = 0.5 * d.bead_mass * speed**2
    return CaseResult(
        description=f"pay-out then reel-in at {speed:g} m/s against a {pull:g} N pull, {spool} spool, h = {timestep:g} s",
        checks=[
            Check("release_energy_per_bead_J", float(np.mean(gains)), bead_ke, rel_tol=0.01, unit="J"),
            Check("stow_energy_per_bead_J", float(np.mean(stows)), bead_ke, rel_tol=0.01, unit="J"),
            Check("stow_energy_spread_J", float(np.ptp(stows)), None, abs_tol=0.01 * bead_ke, unit="J"),
            Check("steady_line_tension_N", float(np.mean(tension[steady])), pull, rel_tol=0.05, unit="N"),
        ],
        extra={"releases": len(gains), "stows": len(stows), "stow_losses_J": stows.tolist()},
    )


class _ConstantPull:
    """Hook plug-in: a constant world force on the load node (the line's far end)."""

    def __init__(self, force):
        self.force = np.asarray(force, float)

    def before_step(self, engine) -> None:
        engine.data.xfrc_applied[engine.model.body("node_1").id, :3] = self.force

    def after_step(self, engine) -> None:
        pass


def winch_drum(
    pull: float = 10.0,
    load_mass: float = 0.2,
    drum_mass: float = 2.0,
    drum_radius: float = 0.1,
    brake: float = 2.0,
    hold_at: float = 0.5,
) -> CaseResult:
    """A drum of inertia I = m_w r^2 / 2 on a fixed stand, free spooling against a dry brake B, is
    unwound by a load of mass m pulled away with a constant force F (no gravity, massless cord): the
    line pays out at the constant acceleration a = (F - B) / (I / r^2 + m), with line tension
    T = F - m a, i.e. the drum's own equation I/r^2 a = T - B. At ``hold_at`` the winch locks and
    the drum holds: it pays out no more (the servo's elastic offset F / K_s aside)."""
    I_over_r2 = 0.5 * drum_mass  # I / r^2 of a solid cylinder: independent of r
    a = (pull - brake) / (I_over_r2 + load_mass)
    T = pull - load_mass * a
    # a massless cord (no beads); the drum's capacity, L(0) + one segment length, is not reached
    tether = TetherConfig(
        enabled=True, radius=1e-3, young_modulus=1e10, max_length=0.0, segment_length=2.0, bending=False, attach_node=1
    )
    winch = WinchConfig(
        schedule=(WinchPhase(start=0.0, mode="free"), WinchPhase(start=hold_at, mode="locked")),
        brake_force=brake,
        mass=drum_mass,
        radius=drum_radius,
    )
    net = _tip([0.0, 0.0, -0.5], load_mass)
    engine, sink, _ = _run(
        net,
        tether,
        winch,
        1e-3,
        hold_at + 0.75,
        gravity=(0.0, 0.0, 0.0),
        extra_controllers=[_ConstantPull([0.0, 0.0, -pull])],
    )
    t = np.array([s.t for s in sink.samples])
    L = sink.series("winch", "length_m")
    tension = sink.series("tether", "winch_tension_N")
    free = (t > 0.05) & (t < hold_at - 0.02)
    a_meas = float(np.polyfit(t[free], L[free], 2)[0] * 2.0)
    # the lock stops the drum at once; the load bounces on the cord (slack, then a snap at ~0.1 s) and
    # settles: from 0.25 s after the lock the drum must sit still within its servo compliance
    held = t > hold_at + 0.25
    excursion = float(np.ptp(L[held]))
    compliance = 2.0 * pull / winch.servo_stiffness  # a suddenly applied load F moves a servo K_s by <= 2 F/K_s
    return CaseResult(
        description=f"winch drum: I/r^2 = {I_over_r2:g} kg, brake {brake:g} N, {load_mass:g} kg load pulled by {pull:g} N",
        checks=[
            Check("payout_acceleration_m_s2", a_meas, a, rel_tol=1e-3, unit="m/s^2"),
            Check("line_tension_N", float(np.mean(tension[free])), T, rel_tol=1e-3, unit="N"),
            Check("held_length_excursion_m", excursion, None, abs_tol=compliance, unit="m"),
        ],
        extra={"drum_inertia_over_r2_kg": I_over_r2},
    )


def spool_payout_ode(
    pull: float,
    load_mass: float,
    winch: WinchConfig,
    linear_density: float,
    area: float,
    stored_length: float,
    L0: float,
    times: np.ndarray,
    pickup_force: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """(L [m], v [m/s]) at ``times`` of a load of mass m pulled by a constant force F from rest at L0,
    paying a cable out of the winch (quadrature, DOP853).

    static spool: (m + m_d + rho_l L) dv/dt = F - rho_l v^2, m_d = m_w / 2.
    split spool: (m + m_d + rho_l L) dv/dt = F (the new cable brings its own momentum rho_l v^2).
    drum: the rim speed v = w r; the drum obeys I dw/dt = T r (a leaving piece takes its own angular
    momentum), the line (m + rho_l L) dv/dt = F - T, so (m_e + m + rho_l L) dv/dt = F + m_e v^2 r'(L) / r
    with m_e = I / r^2 and r'(L) = -A / (2 pi h_w p r) as the windings shrink (netsim.tether.spool)."""
    from scipy.integrate import solve_ivp

    m_d = spool_law.static_spool_inertia(winch.mass)

    def rhs(_t, y):
        L, v = y
        line = load_mass + linear_density * L
        if winch.spool in ("static", "split"):
            picked_up = winch.spool == "static" and pickup_force  # False: what the static check must resolve
            pickup = linear_density * v * v if picked_up else 0.0
            return [v, (pull - pickup) / (line + m_d)]
        stored = max(stored_length - (L - L0), 0.0)
        r = spool_law.drum_radius(winch.radius, winch.height, winch.cable_packing, stored * area)
        m_e = spool_law.drum_moment_of_inertia(winch.mass, winch.radius, linear_density * stored, r) / r**2
        dr_dL = -area / (2.0 * np.pi * winch.height * winch.cable_packing * r) if stored > 0 else 0.0
        return [v, (pull + m_e * v * v * dr_dL / r) / (m_e + line)]

    sol = solve_ivp(rhs, (0.0, float(times[-1])), [L0, 0.0], method="DOP853", t_eval=times, rtol=1e-11, atol=1e-12)
    return sol.y[0], sol.y[1]


def _pulled_off_spool(
    spool: str, pull: float, load_mass: float, linear_density: float, segment_length: float, duration: float
):
    """The fixed-stand run of :func:`spool_pickup` with one spool model: (t, L, v, booked pick-up loss,
    the ODE's L and v at the samples, the winch config)."""
    L0 = 0.5
    EA = 1e4  # stiff against the 10 N pull (strain 1e-3); the implicit law holds it at any step
    winch = WinchConfig(schedule=(WinchPhase(start=0.0, mode="free"),), spool=spool)
    engine, sink, d, area = _pulled_line(linear_density, EA, segment_length, winch, 2e-4, duration, pull, load_mass, L0)
    t = np.array([s.t for s in sink.samples])
    L = sink.series("winch", "length_m")
    v = sink.series("winch", "speed_m_s")
    release = sink.series("tether", "release_energy_J")
    loss = -(sink.series("winch", "pickup_work_J") + release)
    # the books at the end: the energy the system holds (every body's and the drum's kinetic energy, the
    # segments' strain) less the pull's work F (z0 - z) on the load, against the release transfer booked
    load = engine.model.body("node_1").id
    pull_work = pull * (-L0 - float(engine.data.xpos[load, 2]))  # the load starts at z = -L0, pulled along -z
    held = engine.system_kinetic_energy() + float(sink.series("tether", "strain_energy_J")[-1])
    books = {"energy_gained_J": held - pull_work, "release_energy_J": float(release[-1])}
    # the store holds every bead at first; those within L0 leave at t = 0 (the ODE's rho_l L0 out)
    stored0 = d.n_beads * d.segment_length - L0
    L_exp, v_exp = spool_payout_ode(pull, load_mass, winch, linear_density, area, stored0, L0, t)
    return t, L, v, loss, L_exp, v_exp, winch, books


def _cable_kinetic_flux(pull: float, load_mass: float, winch: WinchConfig, linear_density: float, duration: float):
    """rho_l/2 * integral of v^3 dt [J] over ``duration`` along the quadrature of :func:`spool_payout_ode` (0.5 m
    out at rest): the static spool's pick-up loss, the split spool's energy brought by the new cable."""
    t_fine = np.linspace(0.0, duration, 20001)
    _, v_fine = spool_payout_ode(pull, load_mass, winch, linear_density, 0.0, 0.0, 0.5, t_fine)
    return float(np.trapezoid(0.5 * linear_density * v_fine**3, t_fine))


def spool_pickup(
    pull: float = 10.0,
    load_mass: float = 1.0,
    linear_density: float = 0.1,
    segment_length: float = 0.1,
    duration: float = 2.0,
) -> CaseResult:
    """A load of mass m pulled away by a constant force F pays a cable of linear density rho_l out of
    the winch on a fixed stand (no gravity, free winch without brake), with either spool model
    (netsim.tether.spool). Static: (m + m_d + rho_l L) dv/dt = F - rho_l v^2, and the booked pick-up
    loss is rho_l/2 * integral of v^3 dt. Drum: the cable wound on the turning drum, its radius and
    inertia shrinking as it unwinds, and no loss. The bead chain must follow each quadrature within 1 %."""
    t, L, v, loss, L_exp, v_exp, winch, _ = _pulled_off_spool(
        "static", pull, load_mass, linear_density, segment_length, duration
    )
    loss_exp = _cable_kinetic_flux(pull, load_mass, winch, linear_density, duration)
    _, Ld, vd, lossd, Ld_exp, vd_exp, _, _ = _pulled_off_spool(
        "drum", pull, load_mass, linear_density, segment_length, duration
    )
    return CaseResult(
        description=(
            f"spools: {load_mass:g} kg pulled by {pull:g} N, rho_l = {linear_density:g} kg/m, "
            f"{segment_length:g} m segments, {duration:g} s"
        ),
        checks=[
            Check("static_paid_out_length_m", float(L[-1]), float(L_exp[-1]), rel_tol=0.01, unit="m"),
            Check("static_payout_speed_m_s", float(v[-1]), float(v_exp[-1]), rel_tol=0.01, unit="m/s"),
            Check("static_pickup_loss_J", float(loss[-1]), loss_exp, rel_tol=0.01, unit="J"),
            Check("drum_paid_out_length_m", float(Ld[-1]), float(Ld_exp[-1]), rel_tol=0.01, unit="m"),
            Check("drum_payout_speed_m_s", float(vd[-1]), float(vd_exp[-1]), rel_tol=0.01, unit="m/s"),
            Check("drum_release_energy_abs_J", float(abs(lossd[-1])), None, abs_tol=0.01 * loss_exp, unit="J"),
        ],
        extra={
            "terminal_speed_m_s": float(np.sqrt(pull / linear_density)),
            "static_paid_out_length_ode_without_pickup_force_m": float(
                spool_payout_ode(pull, load_mass, winch, linear_density, 0.0, 0.0, 0.5, t, pickup_force=False)[0][-1]
            ),
        },
    )


def spool_split(
    pull: float = 10.0,
    load_mass: float = 1.0,
    linear_density: float = 0.1,
    segment_length: float = 0.1,
    duration: float = 2.0,
) -> CaseResult:
    """The run of :func:`spool_pickup` off a split spool (netsim.tether.spool): the cable paid out is split
    off the line at the port with the line's speed, so the line feels no pick-up force,
    (m + m_d + rho_l L) dv/dt = F, and the new cable brings its kinetic energy, rho_l/2 * integral of v^3 dt,
    which the tether books as the release transfer. The load must follow the quadrature within 1 %, the
    booked transfer must be the quadrature's energy within 1 %, and the system must gain exactly the booked
    energy beyond the pull's work (1e-3 of it: the segments' strain and the release steps' discreteness)."""
    t, L, v, _, L_exp, v_exp, winch, books = _pulled_off_spool(
        "split", pull, load_mass, linear_density, segment_length, duration
    )
    brought = _cable_kinetic_flux(pull, load_mass, winch, linear_density, duration)
    return CaseResult(
        description=(
            f"split spool: {load_mass:g} kg pulled by {pull:g} N, rho_l = {linear_density:g} kg/m, "
            f"{segment_length:g} m segments, {duration:g} s"
        ),
        checks=[
            Check("split_paid_out_length_m", float(L[-1]), float(L_exp[-1]), rel_tol=0.01, unit="m"),
            Check("split_payout_speed_m_s", float(v[-1]), float(v_exp[-1]), rel_tol=0.01, unit="m/s"),
            Check("split_release_energy_J", books["release_energy_J"], brought, rel_tol=0.01, unit="J"),
            Check(
                "split_energy_gained_J",
                books["energy_gained_J"],
                books["release_energy_J"],
                rel_tol=1e-3,
                unit="J",
            ),
        ],
        extra={
            "split_energy_brought_quadrature_J": brought,
            "static_paid_out_length_ode_m": float(
                spool_payout_ode(
                    pull, load_mass, winch.model_copy(update={"spool": "static"}), linear_density, 0.0, 0.0, 0.5, t
                )[0][-1]
            ),
        },
    )
