"""Run logs: sinks (MCAP, memory), schemas, reading and export."""

from netsim.log.reader import LogError, RunLog, export_npz, read_log
from netsim.log.sinks import MemorySink, RunHeader, Sample

__all__ = ["LogError", "MemorySink", "RunHeader", "RunLog", "Sample", "export_npz", "read_log"]
