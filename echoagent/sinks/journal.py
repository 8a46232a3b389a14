"""The recorder's journal: an append-only file of packets and flushes, crash-safe.

``packets.journal`` in a recording directory holds one record per packet and one per
flush, in arrival order. Each record is framed so that a reader can tell a finished
record from one a crash cut short:

    magic b"EAJ1" | kind u8 (1 packet, 2 flush) | 3 zero bytes | seq i32
    | payload length u32 | crc32 of the payload u32 | payload

A packet's payload: pts f64 | samples u32 | frames u32 | joints u32 | blendshapes u32
| events JSON length u32 | audio f32[samples] | root_pos f32[frames, 3]
| rotations f32[frames, joints, 4] | face f32[frames, blendshapes] | events JSON (UTF-8).
A flush has no payload (its seq is ``from_seq``). All little-endian.

Every record is handed to the OS as soon as it is written (a killed process loses
nothing it wrote); ``fsync`` runs at most every ``sync_interval`` seconds (a power cut
loses at most that much). `read_journal` stops at the first torn or corrupt record.
"""

from __future__ import annotations

import json
import os
import struct
import time
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np
import numpy.typing as npt

JOURNAL_NAME = "packets.journal"
MAGIC = b"EAJ1"
KIND_PACKET = 1
KIND_FLUSH = 2
_HEAD = struct.Struct("<4sB3xiII")  # magic, kind, seq, payload length, crc32
_PACKET_HEAD = struct.Struct("<dIIIII")  # pts, samples, frames, joints, blendshapes, events length

FloatArray = npt.NDArray[np.float32]


@dataclass(frozen=True)
class JournalPacket:
    """One packet as the journal keeps it (what the media files are made of)."""

    seq: int
    pts: float
    audio: FloatArray  # (samples,)
    root_pos: FloatArray  # (frames, 3)
    rotations: FloatArray  # (frames, joints, 4)
    face: FloatArray  # (frames, blendshapes)
    events: tuple[dict[str, Any], ...]  # each as `packets.event_to_dict` writes it


@dataclass(frozen=True)
class JournalFlush:
    from_seq: int


def _f32(a: npt.ArrayLike) -> bytes:
    return np.ascontiguousarray(a, dtype="<f4").tobytes()


def encode_packet_record(p: JournalPacket) -> bytes:
    events = json.dumps(list(p.events), default=str, separators=(",", ":")).encode()
    frames, joints = p.rotations.shape[0], p.rotations.shape[1]
    payload = b"".join([
        _PACKET_HEAD.pack(p.pts, p.audio.shape[0], frames, joints, p.face.shape[1], len(events)),
        _f32(p.audio), _f32(p.root_pos), _f32(p.rotations), _f32(p.face), events,
    ])
    return _HEAD.pack(MAGIC, KIND_PACKET, p.seq, len(payload), zlib.crc32(payload)) + payload


def encode_flush_record(from_seq: int) -> bytes:
    return _HEAD.pack(MAGIC, KIND_FLUSH, from_seq, 0, zlib.crc32(b""))


def _decode_packet(seq: int, payload: bytes) -> JournalPacket:
    pts, samples, frames, joints, shapes, n_events = _PACKET_HEAD.unpack_from(payload)
    offset = _PACKET_HEAD.size
    arrays = []
    for count, shape in ((samples, (samples,)), (frames * 3, (frames, 3)),
                         (frames * joints * 4, (frames, joints, 4)), (frames * shapes, (frames, shapes))):
        arrays.append(np.frombuffer(payload, "<f4", count, offset).reshape(shape).astype(np.float32))
        offset += 4 * count
    events = json.loads(payload[offset : offset + n_events].decode())
    return JournalPacket(seq, pts, arrays[0], arrays[1], arrays[2], arrays[3], tuple(events))


def read_journal(path: str | Path) -> tuple[list[JournalPacket | JournalFlush], int]:
    """Every finished record, in order, and how many trailing bytes were not (a torn or
    corrupt tail: a crash mid-write). Reading stops at the first bad record."""
    data = Path(path).read_bytes()
    records: list[JournalPacket | JournalFlush] = []
    offset = 0
    while offset + _HEAD.size <= len(data):
        magic, kind, seq, length, crc = _HEAD.unpack_from(data, offset)
        start = offset + _HEAD.size
        payload = data[start : start + length]
        if magic != MAGIC or len(payload) < length or zlib.crc32(payload) != crc:
            break
        try:
            if kind == KIND_PACKET:
                records.append(_decode_packet(seq, payload))
            elif kind == KIND_FLUSH:
                records.append(JournalFlush(seq))
            else:
                break
        except (struct.error, ValueError):  # a CRC-valid record we cannot parse: stop here
            break
        offset = start + length
    return records, len(data) - offset


def played(records: list[JournalPacket | JournalFlush]) -> list[JournalPacket]:
    """What was finally played: a flush drops every packet from its seq on (as live)."""
    packets: dict[int, JournalPacket] = {}
    for r in records:
        if isinstance(r, JournalFlush):
            for seq in [s for s in packets if s >= r.from_seq]:
                del packets[seq]
        else:
            packets[r.seq] = r
    return [packets[s] for s in sorted(packets)]


def iter_played(path: str | Path) -> Iterator[JournalPacket]:
    records, _ = read_journal(path)
    yield from played(records)


class JournalWriter:
    """Appends records to ``path``; each reaches the OS at once, fsync every interval."""

    def __init__(self, path: str | Path, sync_interval: float = 1.0) -> None:
        self.path = Path(path)
        self.sync_interval = sync_interval
        self._file: BinaryIO | None = self.path.open("ab", buffering=0)
        self._last_sync = time.monotonic()
        self.records = 0

    def append(self, record: bytes) -> None:
        if self._file is None:
            raise ValueError(f"journal {self.path} is closed")
        view = memoryview(record)
        while view:  # unbuffered: straight to the OS (a raw write may be partial)
            written = self._file.write(view)
            view = view[written or 0 :]
        self.records += 1
        if time.monotonic() - self._last_sync >= self.sync_interval:
            self.sync()

    def sync(self) -> None:
        if self._file is not None:
            os.fsync(self._file.fileno())
            self._last_sync = time.monotonic()

    def close(self) -> None:
        if self._file is not None:
            self.sync()
            self._file.close()
            self._file = None


__all__ = ["JOURNAL_NAME", "JournalFlush", "JournalPacket", "JournalWriter", "encode_flush_record",
           "encode_packet_record", "iter_played", "played", "read_journal"]
