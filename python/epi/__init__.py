"""epi - read epi-cil's LCM logs from Python, without an LCM Python module.

Debian ships no LCM binding for Python, so this package reads the event-log format itself
(eventlog.py) and decodes the messages with the Python classes that `lcm-gen -p` generates
from lcmtypes/*.lcm at build time (the build copies them into this package).

    import epi
    for m in epi.read_log("run.lcmlog"):          # decoded STATE / PARAMS / PROFILE messages
        print(m.channel, m.kind, m.msg.cycle)
    for s in epi.states("run.lcmlog"):            # numpy arrays per cycle
        print(s.cycle, s.vertices.shape, s.basal.shape, s.traction.shape)
    ck = epi.read_checkpoint("run.ckpt")          # a checkpoint file (checkpoint.py)
    print(ck.cycle, dict(zip(ck.move_name, ck.move_accepted)))

In the source tree: PYTHONPATH=build/python (after a build).  Installed: see README.
"""
from .eventlog import Event, LogError, read_events
from .messages import (DecodeError, Message, decode, kind_of, profile_columns, profile_scalars,
                       read_log, type_for)
from .checkpoint import CheckpointError, checkpoint_vertices, decode_checkpoint, read_checkpoint
from .states import State, states

__all__ = ["Event", "LogError", "read_events", "DecodeError", "Message", "decode", "kind_of",
           "profile_columns", "profile_scalars", "read_log", "type_for", "State", "states",
           "CheckpointError", "checkpoint_vertices", "decode_checkpoint", "read_checkpoint"]
