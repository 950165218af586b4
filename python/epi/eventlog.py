"""The LCM event-log format, read strictly.

Each event: sync word 0xEDA1DA01 (4 bytes), event number (8), timestamp in microseconds
(8), channel length (4), data length (4), then the channel name and the data; all integers
big-endian.  LCM's own reader skips bytes up to the next sync word and stops at a short
read, so a damaged log reads as a shorter one; here anything that is not a whole event
raises LogError with its byte offset and event index instead.
"""
import collections
import mmap
import os
import struct

SYNC = 0xEDA1DA01
_HEADER = struct.Struct(">IqqII")  # sync, event number, timestamp, channel len, data len
MAX_CHANNEL = 1000  # LCM's own bound on channel names

Event = collections.namedtuple("Event", "offset eventnum timestamp channel data")


class LogError(Exception):
    """A log that is not a sequence of whole events: .offset and .event say where."""

    def __init__(self, path, offset, event, what):
        super().__init__("%s: offset %d (event %d): %s" % (path, offset, event, what))
        self.path, self.offset, self.event, self.what = path, offset, event, what


def read_events(path):
    """Yield every Event of the log at path, in order; raise LogError at the first damage.
    The file is mapped, not read whole, so a log larger than memory can be walked."""
    with open(path, "rb") as f:
        if os.fstat(f.fileno()).st_size == 0:
            return
        with mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as data:
            yield from _events(path, data)


def _events(path, data):
    off, k, n = 0, 0, len(data)
    while off < n:
        if n - off < _HEADER.size:
            raise LogError(path, off, k, "truncated event header (%d of %d bytes)"
                           % (n - off, _HEADER.size))
        sync, num, ts, clen, dlen = _HEADER.unpack_from(data, off)
        if sync != SYNC:
            raise LogError(path, off, k, "no sync word (0x%08x, expected 0x%08X)" % (sync, SYNC))
        if not 0 < clen < MAX_CHANNEL or dlen >= 1 << 31:
            raise LogError(path, off, k, "channel length %d or data length %d out of range"
                           % (clen, dlen))
        end = off + _HEADER.size + clen + dlen
        if end > n:
            raise LogError(path, off, k, "truncated event (%d bytes of %d)" % (n - off, end - off))
        start = off + _HEADER.size
        try:
            channel = data[start:start + clen].decode("ascii")
        except UnicodeDecodeError:
            raise LogError(path, off, k, "channel name is not ASCII") from None
        yield Event(off, num, ts, channel, bytes(data[start + clen:end]))
        off, k = end, k + 1
