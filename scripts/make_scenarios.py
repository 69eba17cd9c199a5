#!/usr/bin/env python3
"""Writes the benchmark's random scenarios, bench/scenarios/rNN.yaml, as ROS 2 parameter files.

Seeded: the same seed gives the same files. Each scenario draws a source, a destination, one
to three eavesdroppers (at least 150 m from both ground nodes), start and final points no
farther apart than 20 m/s times the horizon, source and relay power budgets in 0-30 dBm, and a
horizon of 60-400 s; everything else is the paper's scenario. Secrecy is not always possible:
in some short missions the UAV cannot come near both ground nodes. A larger --count with the
same seed keeps the earlier scenarios (only their header line, "i of count", changes).

    python3 scripts/make_scenarios.py [--seed 2026] [--count 70] [--out bench/scenarios]
"""
import argparse
import math
import pathlib
import random


def point(rng):
    return [round(rng.uniform(-1000.0, 1000.0), 1), round(rng.uniform(-1000.0, 1000.0), 1)]


def far(p, others, d):
    return all(math.dist(p, o) >= d for o in others)


def scenario(rng):
    horizon = 10 * rng.randint(6, 40)
    source, destination = point(rng), point(rng)
    eves = []
    while len(eves) < rng.randint(1, 3) or not eves:
        e = point(rng)
        if far(e, [source, destination], 150.0):
            eves.append(e)
    while True:
        start, final = point(rng), point(rng)
        if math.dist(start, final) <= 20.0 * horizon:
            break
    return {
        "horizon_s": float(horizon),
        "source_xy_m": source,
        "destination_xy_m": destination,
        "eavesdroppers_xy_m": [c for e in eves for c in e],
        "start_xy_m": start,
        "final_xy_m": final,
        "source_power_avg_dbm": round(rng.uniform(0.0, 30.0), 1),
        "relay_power_avg_dbm": round(rng.uniform(0.0, 30.0), 1),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--count", type=int, default=70)
    ap.add_argument("--out", default="bench/scenarios")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    for i in range(1, a.count + 1):
        params = scenario(rng)
        lines = [
            f"# Random benchmark scenario {i} of {a.count} (scripts/make_scenarios.py --seed {a.seed}).",
            "relay_planner:",
            "  ros__parameters:",
        ]
        for k, v in params.items():
            if isinstance(v, list):
                v = "[" + ", ".join(f"{x:.1f}" for x in v) + "]"
            else:
                v = f"{v:.1f}"
            lines.append(f"    {k}: {v}")
        (out / f"r{i:02d}.yaml").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
