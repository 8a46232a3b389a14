"""The avatar half: joins the room as the avatar participant and runs echoagent's
`AvatarWorker` (audio from the agent over LiveKit's data stream, packets out as an audio
track plus renderer-stream messages on the "echoagent.avatar-stream" text topic).

    python examples/livekit_avatar/worker.py --url $LIVEKIT_URL --token TOKEN

The dispatcher (dispatcher.py) starts it with the token the agent made. Without one, make
a token by hand: ``python -c "from adapters.livekit import worker_token; print(worker_token(
'ROOM', 'AGENT_IDENTITY', api_key='...', api_secret='...'))"``.
"""

from __future__ import annotations

import argparse
import asyncio
import logging

from adapters.livekit import run_worker


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--url", required=True, help="LiveKit server URL (ws:// or wss://)")
    ap.add_argument("--token", required=True, help="the worker's join token")
    ap.add_argument("--generator", default=None,
                    help="ws://host:port of a remote generator (default: the bundled model)")
    ap.add_argument("--record", default=None, help="also record the session to this folder")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO)
    generator = None
    if args.generator:
        from echoagent.generator.remote import RemoteGenerator

        generator = RemoteGenerator(args.generator)
    sinks = []
    if args.record:
        from echoagent.sinks.recorder import Recorder

        sinks.append(Recorder(args.record))
    asyncio.run(run_worker(args.url, args.token, generator, sinks=sinks))


if __name__ == "__main__":
    main()
