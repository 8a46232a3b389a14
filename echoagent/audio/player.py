"""`MusicPlayer`: mixes a looping track into the step stream, with fades and ducking.

The player is a pure function of an immutable `MusicState`: ``render(state, speech)``
returns one step of music and the next state. The motion client snapshots the state per
step, so a barge-in rollback rewinds the music exactly (no skip, no repeat).

Ducking: while the agent speaks in a step, the music gain glides down to ``duck_to``; it
glides back up in silence. Fades are linear ramps of ``fade_seconds``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLE_RATE

if TYPE_CHECKING:
    from echoagent.audio.library import Track

FloatArray = npt.NDArray[np.float32]

_SPEECH_RMS = 1e-3  # a step louder than this counts as speech (ducks the music)


@dataclass(frozen=True, eq=False)
class MusicState:
    track: Track | None = None
    audio: FloatArray | None = None  # the whole track at 24 kHz (looped)
    pos: int = 0  # next sample of the track
    fade: float = 0.0  # current fade gain in [0, 1]
    target: float = 0.0  # 1 while playing, 0 while fading out
    duck: float = 1.0  # current ducking gain

    @property
    def title(self) -> str | None:
        return self.track.title if self.track is not None else None

    @property
    def playing(self) -> bool:
        return self.track is not None and self.target > 0


class MusicPlayer:
    """gain: music level under no speech; duck_to: relative level under speech."""

    def __init__(
        self,
        *,
        gain: float = 0.5,
        fade_seconds: float = 0.4,
        duck_to: float = 0.3,
        duck_seconds: float = 0.15,
    ) -> None:
        self.gain = gain
        self.fade_seconds = fade_seconds
        self.duck_to = duck_to
        self.duck_seconds = duck_seconds

    def initial_state(self) -> MusicState:
        return MusicState()

    def start(self, state: MusicState, track: Track, audio: FloatArray) -> MusicState:
        """Start ``track`` from its beginning, fading in (a running track is replaced)."""
        if audio.size == 0:
            raise ValueError(f"track {track.title!r} has no audio")
        return MusicState(track, np.asarray(audio, dtype=np.float32), 0, 0.0, 1.0, state.duck)

    def stop(self, state: MusicState) -> MusicState:
        """Fade out; the track is dropped once silent."""
        return replace(state, target=0.0) if state.track is not None else state

    def _ramp(self, start: float, target: float, n: int, seconds: float) -> FloatArray:
        rate = 1.0 / max(1.0, seconds * SAMPLE_RATE)  # gain change per sample
        steps = np.arange(1, n + 1, dtype=np.float64) * rate
        if target >= start:
            ramp = np.minimum(start + steps, target)
        else:
            ramp = np.maximum(start - steps, target)
        return ramp.astype(np.float32)

    def render(self, state: MusicState, speech: FloatArray) -> tuple[FloatArray | None, MusicState]:
        """One block of music (``speech``'s length) and the next state; None when silent."""
        if state.track is None or state.audio is None:
            return None, state
        n = speech.size
        track = state.audio
        idx = (state.pos + np.arange(n)) % track.size
        block = track[idx]
        speaking = float(np.sqrt(np.mean(speech.astype(np.float64) ** 2))) > _SPEECH_RMS
        fade = self._ramp(state.fade, state.target, n, self.fade_seconds)
        duck = self._ramp(state.duck, self.duck_to if speaking else 1.0, n, self.duck_seconds)
        out = (block * fade * duck * self.gain).astype(np.float32)
        new = replace(
            state,
            pos=int((state.pos + n) % track.size),
            fade=float(fade[-1]),
            duck=float(duck[-1]),
        )
        if new.target == 0.0 and new.fade <= 0.0:
            new = MusicState(duck=new.duck)
        return out, new


__all__ = ["MusicPlayer", "MusicState"]
