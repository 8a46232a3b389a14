"""The simulated agent's brain: user text in, agent speech text and tool calls out.

`ScriptedBrain` is a small rule-based responder (the offline demo); `LLMBrain` asks any
OpenAI-compatible chat-completions endpoint with echoagent's exported tool schemas. Both
produce the same `AgentTurn`, which the fake voice agent then speaks and performs.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from echoagent.errors import ConfigurationError, ConnectionError_


@dataclass(frozen=True)
class PlannedToolCall:
    name: str
    arguments: dict[str, Any]
    after_words: int = 0  # emit the call once this many words of the reply have been spoken
    call_id: str | None = None  # the LLM's id, when one made the call


@dataclass(frozen=True)
class AgentTurn:
    text: str
    tool_calls: tuple[PlannedToolCall, ...] = ()


@dataclass(frozen=True)
class ActionInfo:
    name: str
    description: str = ""


class Brain(Protocol):
    async def respond(self, user_text: str) -> AgentTurn: ...

    async def aclose(self) -> None: ...


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9']+", text.lower())


# Extra phrasings for the built-in actions; plugin actions match by their own name words.
_ACTION_PHRASES: dict[str, tuple[str, ...]] = {
    "raise_up_both_hands": ("both hands", "hands up", "raise your hands", "arms up", "hands in the air"),
    "raise_up_left_hand": ("left hand", "left arm"),
    "raise_up_right_hand": ("right hand", "right arm"),
    "look_around": ("look around", "looking around", "look about"),
    "thinking": ("think", "thinking", "ponder", "wonder"),
    "disagree": ("disagree", "shake your head", "no way"),
    "give_up": ("give up", "shrug", "i give up"),
    "point_to_left": ("point left", "point to the left", "point to your left", "to the left"),
    "point_to_right": ("point right", "point to the right", "point to your right", "to the right"),
    "angry": ("angry", "mad", "furious", "annoyed"),
    "sad": ("sad", "unhappy", "down today", "upset"),
    "neutral": ("neutral", "calm down", "relax", "normal"),
}

_MUSIC_WORDS = ("music", "song", "track", "dance", "tune", "play")
_GENERIC_TITLE_WORDS = {
    "some", "music", "a", "the", "song", "track", "tune", "something", "me", "us", "please",
    "for", "and", "dance", "let's", "lets", "can", "you", "could", "would", "put", "on",
    "play", "start", "any", "nice", "good", "to", "with", "that",
}


class ScriptedBrain:
    """A rule-based responder good enough for a demo and for tests.

    - asking for music or a dance -> `play_music` (with the title if one is named);
    - "stop" -> `stop_music`;
    - an action phrase -> `send_action` (plugin actions match by their names);
    - small talk -> speech only.
    """

    def __init__(self, actions: Sequence[ActionInfo] = (), agent_name: str = "Echo") -> None:
        self.actions = list(actions)
        self.agent_name = agent_name
        self._turn = 0

    async def aclose(self) -> None:
        return None

    def _match_action(self, text: str) -> str | None:
        low = " " + " ".join(_words(text)) + " "
        known = {a.name for a in self.actions} or set(_ACTION_PHRASES)
        # Longest phrase wins, so "both hands" beats "left hand" in "both hands, not the left hand".
        candidates: list[tuple[int, str]] = []
        for name in known:
            phrases = list(_ACTION_PHRASES.get(name, ()))
            phrases.append(" ".join(name.split("_")))
            for ph in phrases:
                if f" {ph} " in low or (len(ph.split()) == 1 and re.search(rf"\b{re.escape(ph)}\w*", low)):
                    candidates.append((len(ph), name))
        return max(candidates)[1] if candidates else None

    @staticmethod
    def _music_title(text: str) -> str | None:
        quoted = re.search(r"[\"“']([^\"”']{2,})[\"”']", text)
        if quoted:
            return quoted.group(1).strip()
        words = _words(text)
        if "play" in words:
            rest = [w for w in words[words.index("play") + 1:] if w not in _GENERIC_TITLE_WORDS]
            if rest:
                return " ".join(rest)
        return None

    async def respond(self, user_text: str) -> AgentTurn:
        self._turn += 1
        words = set(_words(user_text))
        low = user_text.lower()
        if "stop" in words and ("music" in words or "song" in words or "dancing" in words or len(words) <= 3):
            return AgentTurn(
                "Okay, stopping the music. That was fun!",
                (PlannedToolCall("stop_music", {}, after_words=0),),
            )
        if words & set(_MUSIC_WORDS) and not self._match_action(user_text):
            title = self._music_title(user_text)
            args: dict[str, Any] = {"title": title} if title else {}
            line = f"Sure, here is {title}. Let's dance!" if title else "Sure, let me put on some music. Let's dance!"
            return AgentTurn(line, (PlannedToolCall("play_music", args, after_words=2),))
        action = self._match_action(user_text)
        if action is not None:
            spoken = action.replace("_", " ")
            line = (
                f"Alright, I'll be {spoken} for a while."
                if action in ("angry", "sad", "neutral")
                else f"Of course! Watch this: {spoken}. How does that look?"
            )
            return AgentTurn(
                line,
                (PlannedToolCall("send_action", {"action": action}, after_words=3),),
            )
        if words & {"story", "tell"}:
            return AgentTurn(
                "Well, I come from a small studio full of microphones and motion capture suits. "
                "Every morning the engineers would play music, and I would try to dance along, "
                "usually stepping on my own feet. Then one day somebody asked me a question, and "
                "I realised I could talk with my hands as much as with my voice. Since then I "
                "have met thousands of people, and every single one of them taught me a new move."
            )
        if words & {"hello", "hi", "hey", "greetings"}:
            return AgentTurn(
                f"Hello there! I'm {self.agent_name}, your avatar. It's really nice to meet you. "
                "Ask me to move, to dance, or just chat with me.",
                (PlannedToolCall("send_action", {"action": "raise_up_right_hand"}, after_words=2),)
                if "raise_up_right_hand" in {a.name for a in self.actions} or not self.actions else (),
            )
        if words & {"bye", "goodbye", "later"} or "see you" in low:
            return AgentTurn("Goodbye! It was lovely talking with you. Come back soon.")
        if "?" in user_text:
            return AgentTurn(
                "That's a great question. I think the honest answer is that it depends, "
                "but I'm happy to talk it through with you."
            )
        return AgentTurn("I hear you. Tell me more about that, I'm listening.")


class LLMBrain:
    """Any OpenAI-compatible chat-completions endpoint, with echoagent's tools.

    ``base_url`` is like ``http://127.0.0.1:8000/v1`` (``/chat/completions`` is appended).
    The model's text becomes speech; its tool calls become planned calls after the first
    few words. Tool results are fed back into the conversation on the next turn.
    """

    def __init__(
        self,
        base_url: str,
        tools: list[dict[str, Any]],
        model: str = "gpt-4o-mini",
        api_key: str | None = None,
        system_prompt: str = (
            "You are Echo, a friendly 3D avatar in a voice conversation. Reply in one or two "
            "short spoken sentences. Use the tools to move, to play music and to stop it."
        ),
        timeout: float = 30.0,
    ) -> None:
        import httpx

        if not base_url.startswith(("http://", "https://")):
            raise ConfigurationError(f"--llm must be an http(s) URL, got {base_url!r}")
        self.url = base_url.rstrip("/") + "/chat/completions"
        self.tools = tools
        self.model = model
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        self._http = httpx.AsyncClient(timeout=timeout, headers=headers)
        self.messages: list[dict[str, Any]] = [{"role": "system", "content": system_prompt}]
        self.pending_results: list[dict[str, Any]] = []

    async def aclose(self) -> None:
        await self._http.aclose()

    def add_tool_result(self, call_id: str, content: str) -> None:
        self.messages.append({"role": "tool", "tool_call_id": call_id, "content": content})

    async def respond(self, user_text: str) -> AgentTurn:
        import httpx

        self.messages.append({"role": "user", "content": user_text})
        body = {"model": self.model, "messages": self.messages, "tools": self.tools}
        try:
            resp = await self._http.post(self.url, json=body)
        except httpx.HTTPError as err:
            raise ConnectionError_(f"LLM endpoint {self.url} unreachable: {err}") from err
        if resp.status_code != 200:
            raise ConnectionError_(f"LLM endpoint {self.url} answered {resp.status_code}: {resp.text[:300]}")
        try:
            message = resp.json()["choices"][0]["message"]
        except (ValueError, KeyError, IndexError, TypeError) as err:
            raise ConnectionError_(f"LLM endpoint {self.url} sent no chat completion: {resp.text[:300]}") from err
        text = message.get("content") or ""
        calls: list[PlannedToolCall] = []
        for tc in message.get("tool_calls") or []:
            fn = tc.get("function", {})
            try:
                args = json.loads(fn.get("arguments") or "{}")
            except ValueError:
                args = {"_raw": fn.get("arguments")}
            calls.append(
                PlannedToolCall(
                    str(fn.get("name", "")),
                    args if isinstance(args, dict) else {},
                    after_words=2,
                    call_id=tc.get("id"),
                )
            )
        self.messages.append({k: v for k, v in message.items() if k in ("role", "content", "tool_calls")})
        if not text and calls:
            text = "Okay!"
        return AgentTurn(text or "Hmm.", tuple(calls))


__all__ = ["ActionInfo", "AgentTurn", "Brain", "LLMBrain", "PlannedToolCall", "ScriptedBrain"]
