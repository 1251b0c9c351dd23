#!/usr/bin/python3
"""Exits 0 where two --stats --format json documents hold the same figures, the times and memory
left out (they are the machines'), else prints both and exits 1.

    same_statistics.py A.json B.json
"""
import json
import sys

MACHINES = ("cpu_ms", "seconds", "peak_memory_mb")


def figures(value):
    if isinstance(value, dict):
        return {k: figures(v) for k, v in value.items() if k not in MACHINES}
    if isinstance(value, list):
        return [figures(v) for v in value]
    return value


a, b = (figures(json.load(open(path))) for path in sys.argv[1:3])
if a != b:
    print(json.dumps(a)[:2000])
    print(json.dumps(b)[:2000])
    sys.exit(1)
