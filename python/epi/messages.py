"""The project's message types, told apart by their fingerprint (the first eight bytes of an
LCM encoding) whatever the channel is called, and decoded with lcm-gen's Python classes.

Logs written before a change of a type keep its old fingerprint: the old definitions
(lcmtypes/legacy/X_vN_t.lcm) are generated too, and a message is decoded with the class
whose fingerprint it carries; Message.version says which (2 today's, 1 before types v2;
profile_t is at version 3, named columns, with its version 2 in lcmtypes/legacy/ too).
A version-1 message simply lacks the fields added since (state_t's instance and counters).
profile_columns() and profile_scalars() read a PROFILE of any version by name.
"""
import collections
import importlib
import pkgutil
import re

from .eventlog import read_events

Message = collections.namedtuple("Message", "channel timestamp kind version msg")

_KINDS = ("state", "params", "profile", "control", "reply")
# generated modules: state_t (today's types) and state_v1_t (lcmtypes/legacy/)
_MODULE = re.compile(r"^(%s)(?:_v([0-9]+))?_t$" % "|".join(_KINDS))
# the version of today's type of a kind (the others are at 2)
_CURRENT = {"profile": 3}


class DecodeError(Exception):
    pass


def _registry():
    """fingerprint (8 bytes) -> (kind, version, class) of every generated type here."""
    reg = {}
    pkg = importlib.import_module(__name__.rsplit(".", 1)[0])
    for info in pkgutil.iter_modules(pkg.__path__):
        m = _MODULE.match(info.name)
        if not m:
            continue
        cls = getattr(importlib.import_module(pkg.__name__ + "." + info.name), info.name)
        version = int(m.group(2)) if m.group(2) else _CURRENT.get(m.group(1), 2)
        reg[cls._get_packed_fingerprint()] = (m.group(1), version, cls)
    if not any(k == "state" for k, _, _ in reg.values()):
        raise ImportError("epi: the generated types are missing (build the project: lcm-gen -p "
                          "writes them into build/python/epi)")
    return reg


_REG = None


def _reg():
    global _REG
    if _REG is None:
        _REG = _registry()
    return _REG


def kind_of(data):
    """'state', 'params', 'profile', 'control', 'reply', or None for another type."""
    hit = _reg().get(bytes(data[:8]))
    return hit[0] if hit else None


def type_for(kind, version=None):
    """The generated class of a kind ('state' ...) in a version (default today's)."""
    if version is None:
        version = _CURRENT.get(kind, 2)
    for k, v, cls in _reg().values():
        if k == kind and v == version:
            return cls
    raise KeyError("no type for %s in version %s" % (kind, version))


def decode(data):
    """(kind, version, message) of an encoding of one of the project's types."""
    hit = _reg().get(bytes(data[:8]))
    if not hit:
        raise DecodeError("unknown fingerprint 0x%s" % bytes(data[:8]).hex())
    kind, version, cls = hit
    try:
        return kind, version, cls.decode(bytes(data))
    except Exception as e:  # a short or damaged body: struct.error, UnicodeError, ...
        raise DecodeError("%s (%s) does not decode: %s" % (cls.__name__, version, e)) from None


def read_log(path, kinds=("state", "params", "profile"), channels=None):
    """Yield a Message (channel, timestamp, kind, version, msg) for every event of the log
    whose type is one of `kinds` (and whose channel is in `channels`, if given).  Events of
    other types are skipped; a damaged log raises epi.LogError, a message of a known type
    that does not decode raises DecodeError naming the event."""
    for ev in read_events(path):
        if channels is not None and ev.channel not in channels:
            continue
        kind = kind_of(ev.data)
        if kind is None or kind not in kinds:
            continue
        try:
            kind, version, msg = decode(ev.data)
        except DecodeError as e:
            raise DecodeError("%s: event %d at offset %d on %s: %s"
                              % (path, ev.eventnum, ev.offset, ev.channel, e)) from None
        yield Message(ev.channel, ev.timestamp, kind, version, msg)


# profile_t before version 3: fixed fields, in profile.csv's column order (the Fig. 4e
# columns from version 2 on) and the scalars it carried
_PROFILE_V2_COLUMNS = ("n_cells", "traction", "traction_sem", "stress", "stress_sem", "offset",
                       "offset_normal", "offset_parallel", "cos2theta", "abscos", "tension",
                       "tension_sem", "n_junctions")
_PROFILE_V2_SHAPE = ("cos2theta_sem", "abscos_sem", "aspect", "aspect_sem")
_PROFILE_V2_SCALARS = ("mean_tension", "mean_tension_sem", "tension_positive_fraction",
                       "hexagon_fraction", "lewis_slope")


def profile_columns(m):
    """{column name: list of nrows values, row 1 first} of a decoded PROFILE (Message or
    its msg) of any version, in profile.csv's order."""
    p = getattr(m, "msg", m)
    if hasattr(p, "column"):  # version 3: named columns, value[c * nrows + r - 1]
        n = p.nrows
        return {c: list(p.value[k * n:(k + 1) * n]) for k, c in enumerate(p.column)}
    names = _PROFILE_V2_COLUMNS + (_PROFILE_V2_SHAPE if getattr(p, "nshape", 0) == p.nrows else ())
    return {c: [float(x) for x in getattr(p, c)] for c in names}


def profile_scalars(m):
    """{name: value} of a decoded PROFILE's per-tissue numbers, any version."""
    p = getattr(m, "msg", m)
    if hasattr(p, "scalar"):
        return dict(zip(p.name, p.scalar))
    return {k: getattr(p, k) for k in _PROFILE_V2_SCALARS}
