#!/usr/bin/env python3
"""Sends BML blocks or MURML files to `coverbal serve` and prints the feedback as it arrives.

    python3 examples/clients/client.py [--url ws://127.0.0.1:8080/bml] FILE [FILE ...]

Each file is one message, sent in order; the client prints every feedback element with the seconds since
it connected, and ends once every block it sent has ended (or after --wait seconds of silence). Needs only
Python 3 and Debian's python3-websockets.
"""
import argparse
import asyncio
import re
import sys
import time

import websockets


async def run(url, files, wait):
    async with websockets.connect(url, max_size=None) as ws:
        hello = await ws.recv()
        agent = re.search(r'id="(\d+)"', hello)
        print(f"agent {agent.group(1) if agent else '?'}: {hello}", flush=True)
        t0 = time.monotonic()
        open_blocks = set()
        for path in files:
            with open(path, encoding="utf-8") as f:
                text = f.read()
            block = re.search(r'<(?:\w+:)?bml\b[^>]*\bid="([^"]+)"', text)
            if block:
                open_blocks.add(block.group(1))
            await ws.send(text)
        while True:
            try:
                message = await asyncio.wait_for(ws.recv(), wait)
            except asyncio.TimeoutError:
                print(f"nothing for {wait} s: done", flush=True)
                return 0
            print(f"{time.monotonic() - t0:8.3f}  {message}", flush=True)
            end = re.match(r'<blockProgress id="([^"]+):end"', message)
            if end:
                open_blocks.discard(end.group(1))
                if not open_blocks:
                    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", default="ws://127.0.0.1:8080/bml")
    parser.add_argument("--wait", type=float, default=10.0, help="seconds of silence before giving up")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    try:
        return asyncio.run(run(args.url, args.files, args.wait))
    except (OSError, websockets.WebSocketException) as e:
        print(f"client.py: error: {args.url}: {e}", file=sys.stderr)
        return 3


if __name__ == "__main__":
    sys.exit(main())
