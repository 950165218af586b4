"""The project's message types, told apart by their fingerprint (the first eight bytes of an
LCM encoding) whatever the channel is called, and decoded with lcm-gen's Python classes.

Logs written before a change of a type keep its old fingerprint: the old definitions
(lcmtypes/legacy/, when there are any) are generated too, and a message is decoded with
the class whose fingerprint it carries.
"""
import collections
import importlib
import pkgutil

from .eventlog import read_events

Message = collections.namedtuple("Message", "channel timestamp kind version msg")

# kind -> the name of the generated module and class
_KINDS = {"state": "state_t", "params": "params_t", "profile": "profile_t",
          "control": "control_t", "reply": "reply_t"}


class DecodeError(Exception):
    pass


def _registry():
    """fingerprint (8 bytes) -> (kind, version, class): today's types, then the legacy ones."""
    reg = {}
    packages = [(__name__.rsplit(".", 1)[0], "current")]
    legacy = __name__.rsplit(".", 1)[0] + ".legacy"
    try:
        pkg = importlib.import_module(legacy)
        for info in pkgutil.iter_modules(pkg.__path__):
            if info.ispkg:
                packages.append((legacy + "." + info.name, info.name))
    except ImportError:
        pass
    for package, version in packages:
        for kind, name in _KINDS.items():
            try:
                cls = getattr(importlib.import_module(package + "." + name), name)
            except (ImportError, AttributeError):
                continue
            reg.setdefault(cls._get_packed_fingerprint(), (kind, version, cls))
    if not reg:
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


def type_for(kind, version="current"):
    """The generated class of a kind ('state' ...) in a version ('current' or a legacy one)."""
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
