"""``python -m netsim.replay.rerun_replay RUN.mcap [--save OUT.rrd] [--no-spawn]``."""

from netsim.replay.rerun_replay.recording import main

if __name__ == "__main__":
    raise SystemExit(main())
