"""Benchmark: entity designators through janus against a pure-Python scan.

Measures, in one run, (1) the first solution of a type-bound entity designator over
10, 10^3 and 10^5 believed objects: in Prolog (the cost a plan's expansion pays, the
heuristics resolving their designators there) and through janus from Python (one
``query_once`` round trip, the executive's cost), beside a pure-Python scan of the same
beliefs (the most recently seen object of the type); (2) all solutions of a type-bound
designator against the number of matches, with the total number of objects fixed.

Target (issue 13): ``designator_first_solution_us`` at most 10 at 100,000 objects.
Prints times and ratios, merges ``designator_first_solution_us`` and
``designator_first_solution_janus_us`` (dicts from the number of objects to
microseconds) into bench/results.json; asserts nothing about time.

Run:  SWI_HOME_DIR=... PYTHONPATH=python .venv/bin/python bench/designators.py
"""
from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import janus_swi as janus

ROOT = Path(__file__).resolve().parents[1]
KB = ROOT / "prolog" / "kb.pl"
RESULTS = ROOT / "bench" / "results.json"
FILLER = ["plate", "fork", "knife", "spoon", "bowl"]
Q_FIRST = "designators:designator_solution(some(entity, [type(T)]), S)"
Q_ALL = "findall(_S, designators:designator_solution(some(entity, [type(T)]), _S), _L), length(_L, N)"
Q_PERCEIVE = "beliefs:belief_percepts(P, Time, _Objects)"
# N first solutions in a failure-driven loop, the loop's own cost (the same loop over
# `true`) taken off; the median of five rounds, in microseconds per solution.
Q_IN_PROLOG = ("numlist(1, 5, _Rs), findall(_U, (member(_, _Rs), "
               "statistics(cputime, _T0), forall(between(1, N, _), true), statistics(cputime, _T1), "
               "forall(between(1, N, _), once(designators:designator_solution(some(entity, [type(T)]), _))), "
               "statistics(cputime, _T2), _U is ((_T2 - _T1) - (_T1 - _T0)) / N * 1e6), _Us), "
               "msort(_Us, _Sorted), nth1(3, _Sorted, Us)")


def make_beliefs(total: int, matches: int, kind: str) -> list[dict]:
    """Percept dicts for `total` objects on a 0.5 m grid, `matches` of them of `kind`."""
    step = max(1, total // max(1, matches))
    side = int(total ** 0.5) + 1
    percepts = []
    for i in range(total):
        x, y = 10.0 + 0.5 * (i % side), 10.0 + 0.5 * (i // side)
        t = kind if (i % step == 0 and i // step < matches) else FILLER[i % len(FILLER)]
        percepts.append({"type": t, "pose": [x, y, 0.8, 0.0], "properties": {"status": "clean"},
                         "name": None})
    return percepts


def load(percepts: list[dict], chunk: int = 2000) -> list[dict]:
    """Feed the percepts to the KB; return the Python side's copy of the beliefs."""
    janus.query_once("kb_reset")
    beliefs = []
    for start in range(0, len(percepts), chunk):
        part = percepts[start:start + chunk]
        stamp = float(start // chunk)
        janus.query_once(Q_PERCEIVE, {"P": part, "Time": stamp})
        beliefs.extend({"type": p["type"], "seen": stamp, "order": start + k} for k, p in enumerate(part))
    return beliefs


def python_first(beliefs: list[dict], kind: str) -> dict | None:
    """The most recently seen object of `kind`: a scan over every belief."""
    best = None
    for b in beliefs:
        if b["type"] == kind and (best is None or (b["seen"], b["order"]) > (best["seen"], best["order"])):
            best = b
    return best


def timed(fn, repeat: int) -> float:
    """Median seconds per call over five rounds of `repeat` calls."""
    rounds = []
    for _ in range(5):
        start = time.perf_counter()
        for _ in range(repeat):
            fn()
        rounds.append((time.perf_counter() - start) / repeat)
    return statistics.median(rounds)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-objects", type=int, default=100_000)
    args = parser.parse_args(argv)
    janus.query_once("ensure_loaded(F)", {"F": str(KB)})

    sizes = [n for n in (10, 1_000, 100_000) if n <= args.max_objects]
    print("first solution of some(entity, [type(cup)]), by number of believed objects")
    print(f"{'objects':>9} {'prolog us':>10} {'janus us':>9} {'python us':>10} {'python/janus':>13} {'vs N=10':>8}")
    base = None
    in_prolog: dict[str, float] = {}
    through_janus: dict[str, float] = {}
    for n in sizes:
        beliefs = load(make_beliefs(n, max(1, n // 10), "cup"))
        answer = janus.query_once(Q_FIRST, {"T": "cup"})
        assert answer["truth"], "no cup found"
        repeat = 2000
        t_kb = timed(lambda: janus.query_once(Q_FIRST, {"T": "cup"}), repeat)
        t_py = timed(lambda: python_first(beliefs, "cup"), max(1, repeat * 10 // n))
        t_pl = janus.query_once(Q_IN_PROLOG, {"T": "cup", "N": 20_000})["Us"]
        base = base or t_kb
        in_prolog[str(n)], through_janus[str(n)] = round(t_pl, 2), round(t_kb * 1e6, 2)
        print(f"{n:>9} {t_pl:>10.2f} {t_kb * 1e6:>9.2f} {t_py * 1e6:>10.2f} {t_py / t_kb:>13.2f} {t_kb / base:>8.2f}")

    total = sizes[-1]
    print(f"\nall solutions of some(entity, [type(glass)]) among {total} objects, by matches")
    print(f"{'matches':>9} {'ms':>9} {'us/match':>9} {'vs first row':>13}")
    first_per_match = None
    for m in (10, 1_000, 10_000):
        if m > total:
            continue
        load(make_beliefs(total, m, "glass"))
        found = janus.query_once(Q_ALL, {"T": "glass"})["N"]
        assert found == m, (found, m)
        t = timed(lambda: janus.query_once(Q_ALL, {"T": "glass"}), max(1, 2000 // m))
        per = t / m
        first_per_match = first_per_match or per
        print(f"{m:>9} {t * 1e3:>9.3f} {per * 1e6:>9.3f} {per / first_per_match:>13.2f}")
    merged = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    merged.update({"designator_first_solution_us": in_prolog, "designator_first_solution_janus_us": through_janus})
    RESULTS.write_text(json.dumps(merged, indent=2, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
