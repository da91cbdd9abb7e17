"""Measured-vs-expected bookkeeping shared by the verification cases and the tests."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Check:
    """One physical quantity: measured value, expected value and the tolerance that decides it.

    ``rel_tol`` compares |measured - expected| / |expected|; ``abs_tol`` compares the difference itself
    (for expectations at or near zero). ``expected`` None means "at most ``abs_tol``".
    """

    quantity: str
    measured: float
    expected: float | None
    rel_tol: float | None = None
    abs_tol: float | None = None
    unit: str = ""

    @property
    def error(self) -> float:
        if self.expected is None:
            return self.measured
        diff = abs(self.measured - self.expected)
        return diff / abs(self.expected) if self.rel_tol is not None else diff

    @property
    def passed(self) -> bool:
        if self.expected is None:
            assert self.abs_tol is not None, f"{self.quantity}: 'at most' needs abs_tol"
            return self.measured <= self.abs_tol
        tol = self.rel_tol if self.rel_tol is not None else self.abs_tol
        assert tol is not None, f"{self.quantity}: a check needs rel_tol or abs_tol"
        return self.error <= tol

    def line(self) -> str:
        u = f" {self.unit}" if self.unit else ""
        if self.expected is None:
            return f"{self.quantity} = {self.measured:.6g}{u} (must be <= {self.abs_tol:g}{u}) {'ok' if self.passed else 'FAIL'}"
        tol = f"{100 * self.rel_tol:g} %" if self.rel_tol is not None else f"{self.abs_tol:g}{u}"
        err = f"{100 * self.error:.3g} %" if self.rel_tol is not None else f"{self.error:.3g}{u}"
        return (
            f"{self.quantity} = {self.measured:.6g}{u}, expected {self.expected:.6g}{u}, "
            f"error {err} (tolerance {tol}) {'ok' if self.passed else 'FAIL'}"
        )


@dataclass
class CaseResult:
    description: str
    checks: list[Check]
    extra: dict = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        """True when every check passed; a case that checked nothing has not passed."""
        return bool(self.checks) and all(c.passed for c in self.checks)

    def as_json(self) -> dict:
        """What ``netsim verify --json`` prints for the case: pass/fail, each check's measured and expected
        values with its tolerance, and the extra reported values."""

        def number(x):
            return None if x is None else float(x)

        return {
            "passed": bool(self.passed),
            "description": self.description,
            "checks": {
                c.quantity: {
                    "measured": number(c.measured),
                    "expected": number(c.expected),
                    "rel_tol": number(c.rel_tol),
                    "abs_tol": number(c.abs_tol),
                    "unit": c.unit,
                    "passed": bool(c.passed),
                }
                for c in self.checks
            },
            "extra": {k: (v.item() if hasattr(v, "item") else v) for k, v in self.extra.items()},
        }

    @property
    def values(self) -> dict[str, float]:
        """{quantity: measured} plus extra reported values (what ``netsim verify --json`` prints)."""
        out = {c.quantity: c.measured for c in self.checks}
        out.update(self.extra)
        return out
