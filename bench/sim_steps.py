"""Steps per second of the whole kitchen (robot, furniture, all objects) beside an empty world.

Measures, never asserts: prints both rates and their ratio, measured in one run. The
kitchen is measured idle after its objects came to rest (and fell asleep), and with the
base driving, which keeps the robot and its controllers busy.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import pybullet as p

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))

from sim import FaultProfile, Sim  # noqa: E402


def rate(step, count: int) -> float:
    """Steps per wall-clock second of `count` calls of `step`."""
    start = time.perf_counter()
    step(count)
    return count / (time.perf_counter() - start)


def empty_world(count: int) -> float:
    client = p.connect(p.DIRECT)
    try:
        p.setTimeStep(1.0 / 240.0, physicsClientId=client)
        p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client), physicsClientId=client)

        def step(n: int) -> None:
            for _ in range(n):
                p.stepSimulation(physicsClientId=client)
        return rate(step, count)
    finally:
        p.disconnect(physicsClientId=client)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=4800)
    args = parser.parse_args(argv)
    baseline = empty_world(args.steps)
    sim = Sim(seed=0, faults=FaultProfile.none())
    try:
        sim.step(720)
        idle = rate(sim.step, args.steps)
        sim.robot.start("base_navigate", {"x": 3.3, "y": 2.3, "yaw": math.pi / 2, "max_vel": 0.3})
        driving = rate(sim.step, min(args.steps, 600))
    finally:
        sim.close()
    print(f"empty world        {baseline:10.0f} steps/s")
    print(f"kitchen, idle      {idle:10.0f} steps/s  ({idle / 240:.1f}x real time at 240 Hz)")
    print(f"kitchen, driving   {driving:10.0f} steps/s  ({driving / 240:.1f}x real time)")
    print(f"ratio empty/kitchen idle {baseline / idle:.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
