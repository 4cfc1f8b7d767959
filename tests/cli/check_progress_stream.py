#!/usr/bin/env python3
"""Checks the stdout of `shard run --progress json` against docs/progress-stream.md.

Usage: check_progress_stream.py STREAM [--status TEXT] [--exit-code N] [--outputs N]
                                [--every-step] [--restart-of PATH] [--checkpoints]

Every line must be one JSON object with an "event"; the first `start` (version 1, its fields),
the last `finish`, at most one of each; step events in order of step with finite energies and
`dimension` momentum entries; output events numbered in turn, each at or after the last step
event's step. Prints each problem found and exits 1 if there is any.
"""
import argparse
import json
import math
import sys


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("stream")
    parser.add_argument("--status", help="the finish event's status, or its start (prefix:)")
    parser.add_argument("--exit-code", type=int)
    parser.add_argument("--outputs", type=int, help="number of output events")
    parser.add_argument("--every-step", action="store_true",
                        help="a step event at every step (--progress-interval 0)")
    parser.add_argument("--restart-of", help="the start event's restart_of")
    parser.add_argument("--checkpoints", action="store_true", help="at least one checkpoint event")
    args = parser.parse_args()

    problems = []
    events = []
    with open(args.stream, encoding="utf-8") as stream:
        text = stream.read()
    if text and not text.endswith("\n"):
        problems.append("the last line is not complete")
    for number, line in enumerate(text.splitlines(), 1):
        try:
            event = json.loads(line)
        except ValueError as error:
            problems.append(f"line {number} is not JSON ({error}): {line[:80]}")
            continue
        if not isinstance(event, dict) or not isinstance(event.get("event"), str):
            problems.append(f"line {number} is not an object with an event: {line[:80]}")
            continue
        events.append(event)
    if not events:
        problems.append("no events")
    else:
        check(events, args, problems)
    for problem in problems:
        print("problem:", problem)
    return 1 if problems else 0


def check(events, args, problems):
    start, finish = events[0], events[-1]
    names = [e["event"] for e in events]
    if start["event"] != "start":
        problems.append(f"the first event is {start['event']}, not start")
    if finish["event"] != "finish":
        problems.append(f"the last event is {finish['event']}, not finish")
    for name in ("start", "finish"):
        if names.count(name) != 1:
            problems.append(f"{names.count(name)} {name} events")
    for key in ("version", "case", "title", "dimension", "formulation", "particles", "bodies",
                "end_time", "result", "restart_of", "step", "t", "units"):
        if key not in start:
            problems.append(f"the start event has no {key}")
    if start.get("version") != 1:
        problems.append(f"version {start.get('version')}")
    dimension = start.get("dimension")
    if args.restart_of is not None and start.get("restart_of") != args.restart_of:
        problems.append(f"restart_of {start.get('restart_of')!r}, not {args.restart_of!r}")
    if args.restart_of is None and start.get("restart_of") is not None:
        problems.append(f"restart_of {start.get('restart_of')!r} for a fresh run")

    steps = [e for e in events if e["event"] == "step"]
    if not steps or steps[0].get("step") != start.get("step"):
        problems.append("no step event at the start's step")
    if steps and steps[-1].get("step") != finish.get("steps"):
        problems.append(f"the last step event is step {steps[-1].get('step')}, the run "
                        f"{finish.get('steps')}")
    previous = None
    for e in steps:
        for key in ("t", "dt", "fraction", "wall", "particle_steps_per_second"):
            if not isinstance(e.get(key), (int, float)) or not math.isfinite(e[key]):
                problems.append(f"step {e.get('step')}: {key} = {e.get(key)!r}")
        for key in ("kinetic", "internal", "contact", "potential", "total", "boundary_work",
                    "relative_error"):
            if not isinstance(e.get("energy", {}).get(key), (int, float)):
                problems.append(f"step {e.get('step')}: energy.{key} missing")
        if len(e.get("momentum", [])) != dimension:
            problems.append(f"step {e.get('step')}: momentum {e.get('momentum')}")
        if previous is not None and e["step"] <= previous:
            problems.append(f"step {e['step']} after step {previous}")
        previous = e.get("step")
    if args.every_step and len(steps) != finish.get("steps", 0) - start.get("step", 0) + 1:
        problems.append(f"{len(steps)} step events for steps {start.get('step')} to "
                        f"{finish.get('steps')}")

    outputs = [e for e in events if e["event"] == "output"]
    if args.outputs is not None and len(outputs) != args.outputs:
        problems.append(f"{len(outputs)} output events, not {args.outputs}")
    last_step = None
    for e in events:
        if e["event"] == "step":
            last_step = e["step"]
        elif e["event"] == "output" and last_step is not None and e["step"] < last_step:
            problems.append(f"output step {e['output_step']} at step {e['step']} after the step "
                            f"event of step {last_step}")
    numbers = [e.get("output_step") for e in outputs]
    if numbers and numbers != list(range(numbers[0], numbers[0] + len(numbers))):
        problems.append(f"output steps {numbers} not in turn")
    if any(e.get("result") != start.get("result") for e in outputs):
        problems.append("an output event names another result")
    if args.checkpoints and "checkpoint" not in names:
        problems.append("no checkpoint event")

    if args.status is not None:
        status = finish.get("status", "")
        if args.status.endswith(":") and not status.startswith(args.status):
            problems.append(f"status {status!r}, not {args.status}...")
        elif not args.status.endswith(":") and status != args.status:
            problems.append(f"status {status!r}, not {args.status!r}")
    if args.exit_code is not None and finish.get("exit_code") != args.exit_code:
        problems.append(f"exit_code {finish.get('exit_code')}, not {args.exit_code}")


if __name__ == "__main__":
    sys.exit(main())
