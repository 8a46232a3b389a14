"""Starts one avatar worker process per room when the agent asks (POST /launch with the
connection info as JSON: url, token, room_name), like LiveKit's example dispatcher.

    python examples/livekit_avatar/dispatcher.py [--port 8089]

Listens on 127.0.0.1 only: the tokens it receives let anyone join the room.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

WORKER = Path(__file__).with_name("worker.py")
running: dict[str, subprocess.Popen[bytes]] = {}


class Launch(BaseHTTPRequestHandler):
    def do_POST(self) -> None:  # noqa: N802 (http.server's name)
        if self.path != "/launch":
            self.send_error(404)
            return
        try:
            info = json.loads(self.rfile.read(int(self.headers.get("Content-Length", 0))))
            url, token, room = str(info["url"]), str(info["token"]), str(info["room_name"])
        except (ValueError, KeyError, TypeError) as err:
            self.send_error(400, f"expected JSON with url, token, room_name: {err}")
            return
        old = running.get(room)
        if old is None or old.poll() is not None:
            running[room] = subprocess.Popen(
                [sys.executable, str(WORKER), "--url", url, "--token", token])
        self.send_response(200)
        self.end_headers()
        self.wfile.write(b'{"status": "launched"}')


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--port", type=int, default=8089)
    args = ap.parse_args()
    server = ThreadingHTTPServer(("127.0.0.1", args.port), Launch)
    print(f"dispatcher on http://127.0.0.1:{args.port}/launch")
    try:
        server.serve_forever()
    finally:
        for proc in running.values():
            proc.terminate()


if __name__ == "__main__":
    main()
