"""netsim: tether-net simulation for active space-debris removal, on MuJoCo.

Public API: load a scenario with :func:`load_config`, run it with :func:`simulate` (it returns the
metrics and the log), read a log with :func:`read_log`, compute a log's metrics with
:func:`metrics_from_log`.
"""

__version__ = "0.1.0"

from netsim.config import Config, ConfigError  # noqa: E402
from netsim.config_io import load_config
from netsim.log.reader import RunLog, read_log  # noqa: E402
from netsim.metrics.summary import metrics_from_log  # noqa: E402
from netsim.sim.simulate import simulate  # noqa: E402

__all__ = ["Config", "ConfigError", "RunLog", "__version__", "load_config", "metrics_from_log", "read_log", "simulate"]
