#!/usr/bin/env python3
"""A load test of `coverbal serve` on loopback (docs/serve.md, docs/benchmarks.md), bounded in time.

    python3 scripts/loadtest.py --coverbal build/coverbal [--agents 200] [--seconds 60] [--speech]

Starts the server, connects --agents agents, and has each perform block after block for --seconds: a BEAT
gesture with a nod and a smile (with --speech, also a sentence; espeak-ng is serialized across the
process, so speech bounds how many agents can talk at once). Then prints, from the clients and from
/metrics: the latency from a block's message being sent to its blockProgress start arriving (p50, p99, max,
for blocks that start at 0), the frames and frame-loop deadline misses during the run, the agent frames
left out, and the server's memory per agent (resident, from /proc). Needs python3-websockets.
"""
import argparse
import asyncio
import os
import random
import re
import subprocess
import sys
import time
import urllib.request

import websockets

GESTURE = ('<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="{id}">'
           '<gesture id="g1" lexeme="BEAT" start="0"/><head id="h1" lexeme="NOD" start="0.2"/>'
           '<faceLexeme id="f1" lexeme="RAISE_BROWS" start="0" end="1.5" amount="0.6"/></bml>')
SPEECH = ('<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="{id}">'
          '<speech id="s1"><text>Agent {agent} says sentence number {n} <sync id="a"/> right now.</text></speech>'
          '<gesture id="g1" lexeme="BEAT" stroke="s1:a"/><head id="h1" lexeme="NOD" start="s1:end"/></bml>')


def metrics(port):
    text = urllib.request.urlopen(f"http://127.0.0.1:{port}/metrics", timeout=10).read().decode()
    values = {m.group(1): float(m.group(2)) for m in re.finditer(r"^(\w+) ([0-9.e+-]+)$", text, re.M)}
    for m in re.finditer(r'^coverbal_feedback_latency_seconds_bucket\{le="([^"]+)"\} (\d+)$', text, re.M):
        values[f"latency_le_{m.group(1)}"] = float(m.group(2))
    return values


def histogram_quantile(q, deltas):
    """The q-quantile of the server's latency histogram over the run, interpolated linearly within its bucket
    (as Prometheus' histogram_quantile does), in ms."""
    buckets = sorted((float(k[len("latency_le_"):]), v) for k, v in deltas.items()
                     if k.startswith("latency_le_") and not k.endswith("+Inf"))
    total = deltas.get("latency_le_+Inf", 0)
    if total <= 0:
        return float("nan")
    rank, lower, below = q * total, 0.0, 0.0
    for bound, cumulative in buckets:
        if cumulative >= rank:
            inside = cumulative - below
            return (lower + (bound - lower) * ((rank - below) / inside if inside else 1.0)) * 1e3
        lower, below = bound, cumulative
    return float("inf")


def resident_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        return int(re.search(r"VmRSS:\s+(\d+)", f.read()).group(1))


async def agent(port, k, until, speech, delay, latencies, errors):
    try:
        async with websockets.connect(f"ws://127.0.0.1:{port}/bml", max_size=None, open_timeout=30) as ws:
            await ws.recv()  # the hello
            await asyncio.sleep(delay)
            n = 0
            while time.monotonic() < until:
                n += 1
                block = f"a{k}b{n}"
                sent = time.monotonic()
                template = SPEECH if speech else GESTURE
                await ws.send(template.format(id=block, agent=k, n=n))
                started = None
                while True:
                    m = await asyncio.wait_for(ws.recv(), 60)
                    if started is None and m.startswith(f'<blockProgress id="{block}:start"'):
                        started = time.monotonic()
                        latencies.append(started - sent)
                    if m.startswith(f'<blockProgress id="{block}:end"'):
                        break
                    if m.startswith("<warningFeedback"):
                        errors.append(m[:200])
    except Exception as e:  # noqa: BLE001 (a load test reports every failure and goes on)
        errors.append(f"agent {k}: {e!r}")


async def run(args, port, pid):
    start_metrics = metrics(port)
    began = time.monotonic()
    until = time.monotonic() + args.seconds
    latencies, errors = [], []
    phases = random.Random(1)  # the same phases every run
    tasks = [asyncio.create_task(agent(port, k, until, args.speech, phases.uniform(0, args.stagger), latencies, errors))
             for k in range(args.agents)]
    await asyncio.sleep(min(args.seconds / 2, 10))
    rss_loaded = resident_kib(pid)
    await asyncio.gather(*tasks)
    end_metrics = metrics(port)
    elapsed = time.monotonic() - began
    latencies.sort()

    def pct(p):
        return latencies[min(len(latencies) - 1, int(p * len(latencies)))] * 1e3 if latencies else float("nan")

    d = {k: end_metrics.get(k, 0) - start_metrics.get(k, 0) for k in end_metrics}
    print(f"agents {args.agents}, {args.seconds} s, {'speech and gestures' if args.speech else 'gestures, head and face'}, "
          + (f"first blocks spread over {args.stagger} s" if args.stagger else "every agent sending at the same instant"))
    print(f"blocks started {len(latencies)}; latency send -> start: p50 {pct(0.5):.1f} ms, p99 {pct(0.99):.1f} ms, "
          f"max {latencies[-1] * 1e3 if latencies else float('nan'):.1f} ms")
    print(f"server, block's arrival -> start sent: p50 {histogram_quantile(0.5, d):.1f} ms, "
          f"p99 {histogram_quantile(0.99, d):.1f} ms")
    print(f"frames {d.get('coverbal_frames_total', 0):.0f} ({d.get('coverbal_frames_total', 0) / elapsed:.1f}/s over {elapsed:.1f} s), "
          f"deadline misses {d.get('coverbal_frame_deadline_misses_total', 0):.0f}, "
          f"agent frames {d.get('coverbal_agent_frames_total', 0):.0f}, "
          f"skipped {d.get('coverbal_agent_frames_skipped_total', 0):.0f}")
    print(f"server resident {rss_loaded} KiB with {args.agents} agents performing "
          f"({(rss_loaded - args.rss_idle) / max(1, args.agents):.0f} KiB per agent above the idle server's {args.rss_idle} KiB)")
    print(f"warnings and errors: {len(errors)}")
    for e in errors[:5]:
        print("  " + e)
    return 0 if not errors else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--coverbal", default="build/coverbal")
    parser.add_argument("--agents", type=int, default=200)
    parser.add_argument("--seconds", type=float, default=60)
    parser.add_argument("--speech", action="store_true")
    parser.add_argument("--stagger", type=float, default=1.5,
                        help="each agent's first block waits a random time up to this (seconds), as independent "
                             "clients would; 0 sends every agent's blocks at the same instant, block after block")
    args = parser.parse_args()
    server = subprocess.Popen([args.coverbal, "serve", "--port", "0", "--max-agents", str(args.agents + 1),
                               "--for", str(args.seconds + 120)], stdout=subprocess.PIPE, text=True)
    try:
        line = server.stdout.readline()
        port = int(re.search(r":(\d+)$", line.strip()).group(1))
        time.sleep(0.5)
        args.rss_idle = resident_kib(server.pid)
        return asyncio.run(run(args, port, server.pid))
    finally:
        server.terminate()
        server.wait(10)


if __name__ == "__main__":
    sys.exit(main())
