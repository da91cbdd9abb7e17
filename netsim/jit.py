"""``njit``: numba's compiler, or a pass-through when ``NETSIM_NO_JIT`` is set (debugging, coverage).

Every per-step kernel of netsim goes through this one switch, so the whole engine can be run as
plain Python to step into a kernel."""

from __future__ import annotations

import os

if os.environ.get("NETSIM_NO_JIT"):

    def njit(*args, **kwargs):
        if args and callable(args[0]):
            return args[0]
        return lambda f: f
else:
    from numba import njit  # noqa: F401
