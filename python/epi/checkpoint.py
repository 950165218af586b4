"""Checkpoint files (sim_node --checkpoint-out, `simctl checkpoint NAME`): one encoding of
epi.checkpoint_t (lcmtypes/checkpoint_t.lcm), read with lcm-gen's Python class after the
checks the C reader makes first (io/checkpoint.c): the fingerprint, the format version and
the checksum, its last 8 bytes (FNV-1a 64 of every byte before them).

    ck = epi.read_checkpoint("run.ckpt")
    print(ck.cycle, ck.nc, dict(zip(ck.move_name, ck.move_accepted)))
    xy = epi.checkpoint_vertices(ck)            # numpy (nv, 2)
"""
import struct

import numpy as np

from .checkpoint_t import checkpoint_t

# what the programs before checkpoint_t wrote (format versions 1 to 5)
_LEGACY_MAGIC = b"EPICKPT\n"


class CheckpointError(Exception):
    pass


def _fnv1a64(data):
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def decode_checkpoint(data, what="checkpoint"):
    """The checkpoint_t in `data` (bytes); CheckpointError names `what` and the reason."""
    data = bytes(data)
    if data[:8] == _LEGACY_MAGIC:
        ver = struct.unpack("=I", data[8:12])[0] if len(data) >= 12 else 0
        # as the C reader says it (io/checkpoint.c; docs/clients.md says why)
        raise CheckpointError("%s: checkpoint version %d, this reader reads version %d "
                              "(epi.checkpoint_t): a checkpoint of the binary layout of earlier "
                              "programs is not converted; finish that run with the program that "
                              "wrote it, or start it again (docs/clients.md)"
                              % (what, ver, checkpoint_t.VERSION))
    if data[:8] != checkpoint_t._get_packed_fingerprint():
        raise CheckpointError("%s: not an epi.checkpoint_t (fingerprint 0x%s)"
                              % (what, data[:8].hex()))
    ver = struct.unpack(">i", data[8:12])[0] if len(data) >= 12 else None
    if ver != checkpoint_t.VERSION:
        raise CheckpointError("%s: checkpoint version %s, this reader reads version %d"
                              % (what, ver, checkpoint_t.VERSION))
    if len(data) < 20 or _fnv1a64(data[:-8]) != struct.unpack(">Q", data[-8:])[0]:
        raise CheckpointError("%s: checksum mismatch: the file is damaged or truncated" % what)
    try:
        return checkpoint_t.decode(data)
    except Exception as e:  # struct.error, UnicodeError: a body the checksum did not catch
        raise CheckpointError("%s: does not decode: %s" % (what, e)) from None


def read_checkpoint(path):
    """The checkpoint_t of a checkpoint file (see decode_checkpoint)."""
    with open(path, "rb") as f:
        return decode_checkpoint(f.read(), path)


def checkpoint_vertices(ck):
    """The vertex positions of a checkpoint as a numpy array (nv, 2)."""
    return np.column_stack([np.asarray(ck.vx, dtype=float), np.asarray(ck.vy, dtype=float)])
