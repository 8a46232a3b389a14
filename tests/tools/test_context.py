from __future__ import annotations

import anyio
import pytest

from echoagent.errors import ToolError
from echoagent.tools import AvatarControl, HeadlessAvatar, ToolContext, builtin_actions


def run(coro_fn, *args):
    return anyio.run(coro_fn, *args)


def test_headless_avatar_implements_avatar_control():
    avatar = HeadlessAvatar(builtin_actions())
    assert isinstance(avatar, AvatarControl)
    assert ToolContext(avatar).extras == {}


def test_gestures_fall_back_to_the_current_posture_and_postures_persist():
    avatar = HeadlessAvatar(builtin_actions())
    assert run(avatar.send_action, "sad")["kind"] == "posture"
    assert avatar.posture == "sad"
    gesture = run(avatar.send_action, "give_up")
    assert gesture == {
        "status": "started", "action": "give_up", "kind": "gesture", "duration_s": 2.0,
        "then": "back to posture 'sad'",
    }
    assert avatar.posture == "sad"  # a gesture does not change the mood
    run(avatar.send_action, "neutral")
    assert avatar.posture == "neutral"


def test_unknown_action_raises_a_tool_error_listing_the_actions():
    avatar = HeadlessAvatar(builtin_actions())
    with pytest.raises(ToolError, match="unknown action 'moonwalk'; available actions: raise_up_left_hand"):
        run(avatar.send_action, "moonwalk")
    assert avatar.calls[-1].arguments == {"action": "moonwalk"}  # failed calls are recorded


def test_music_matching_and_stopping():
    avatar = HeadlessAvatar(builtin_actions(), tracks=["Slow Waltz", "Funky Beat"])
    assert run(avatar.play_music, "funk") == {"status": "playing", "track": "Funky Beat"}
    assert run(avatar.play_music, None) == {"status": "playing", "track": "Slow Waltz"}
    with pytest.raises(ToolError, match=r"no track matches 'opera'; available tracks: Slow Waltz, Funky Beat"):
        run(avatar.play_music, "opera")
    assert avatar.playing == "Slow Waltz"  # a failed request changes nothing
    assert run(avatar.stop_music) == {"status": "stopped", "track": "Slow Waltz"}
    assert run(avatar.stop_music) == {"status": "not_playing"}
    assert [c.method for c in avatar.calls] == [
        "play_music", "play_music", "play_music", "stop_music", "stop_music",
    ]


def test_an_avatar_with_no_music():
    avatar = HeadlessAvatar(builtin_actions(), tracks=[])
    with pytest.raises(ToolError, match="no music is available"):
        run(avatar.play_music, None)
    assert run(HeadlessAvatar(builtin_actions()).play_music, "anything")["track"] == "anything"
