"""netsim: tether-net simulation for active space-debris removal, on MuJoCo.

Public API: load a scenario with :func:`load_config`, run it with :func:`simulate`, read a log with
:func:`read_log`.
"""
__version__ = "0.1.0"

from netsim.config import Config, ConfigError  # noqa: E402

from netsim.config_io import load_config
from netsim.log.reader import read_log  # noqa: E402
from netsim.sim.simulate import simulate  # noqa: E402

__all__ = ["Config", "ConfigError", "__version__", "load_config", "read_log", "simulate"]
