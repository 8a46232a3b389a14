from __future__ import annotations

import numpy as np

from echoagent.audio.library import Track
from echoagent.audio.player import MusicPlayer

TRACK = Track("T", "pop", 100)
N = 6400


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(x.astype(np.float64) ** 2)))


def test_fade_in_loop_and_fade_out() -> None:
    player = MusicPlayer(gain=1.0, fade_seconds=0.1, duck_to=0.5)
    audio = np.ones(10_000, np.float32)
    state = player.start(player.initial_state(), TRACK, audio)
    silence = np.zeros(N, np.float32)
    block, state = player.render(state, silence)
    assert block is not None
    assert block[0] < 0.01 and block[-1] == 1.0  # faded in within the block
    assert np.all(np.diff(block[:2400]) >= 0)
    block, state = player.render(state, silence)
    assert state.pos == (2 * N) % audio.size  # it loops
    state = player.stop(state)
    block, state = player.render(state, silence)
    assert block is not None and block[-1] == 0.0
    assert state.track is None  # dropped once silent
    block, state = player.render(state, silence)
    assert block is None


def test_speech_ducks_the_music() -> None:
    player = MusicPlayer(gain=1.0, fade_seconds=0.01, duck_to=0.3, duck_seconds=0.05)
    state = player.start(player.initial_state(), TRACK, np.ones(N * 4, np.float32))
    loud, state = player.render(state, np.zeros(N, np.float32))
    speech = 0.2 * np.sin(np.arange(N) / 5.0).astype(np.float32)
    ducked, state = player.render(state, speech)
    assert loud is not None and ducked is not None
    assert abs(ducked[-1] - 0.3) < 1e-3
    back, state = player.render(state, np.zeros(N, np.float32))
    assert back is not None and abs(back[-1] - 1.0) < 1e-3


def test_render_is_pure() -> None:
    player = MusicPlayer()
    state = player.start(player.initial_state(), TRACK, np.random.default_rng(0).random(9000).astype(np.float32))
    a, _ = player.render(state, np.zeros(N, np.float32))
    b, _ = player.render(state, np.zeros(N, np.float32))
    assert a is not None and b is not None
    np.testing.assert_array_equal(a, b)
