#!/usr/bin/env python3
"""Line and branch coverage per folder, from llvm-cov's export, for scripts/coverage.

llvm-cov counts a template as its best-covered instantiation, and a branch as its two outcomes,
each taken or not. A file's lines and branches go to its top folder.

    coverage_summary.py EXPORT_JSON ROOT FOLDER...
"""
import json
import os
import sys


def main():
    export_path, root, *folders = sys.argv[1:]
    root = os.path.realpath(root)
    sums = {folder: [0, 0, 0, 0] for folder in folders}
    for data in json.load(open(export_path))["data"]:
        for entry in data["files"]:
            name = os.path.relpath(os.path.realpath(entry["filename"]), root)
            counts = sums.get(name.split("/")[0])
            if counts is None:
                continue
            lines, branches = entry["summary"]["lines"], entry["summary"]["branches"]
            counts[0] += lines["covered"]
            counts[1] += lines["count"]
            counts[2] += branches["covered"]
            counts[3] += branches["count"]
    sums["total"] = [sum(counts[i] for counts in sums.values()) for i in range(4)]

    def share(covered, total):
        return f"{100 * covered / total:5.1f}% {covered:>6} of {total:<6}" if total else f"{'-':>6} {'':>6}    {'':<6}"

    print(f"\n{'folder':<10} {'lines':<23}  branches")
    for name, (lc, lt, bc, bt) in sums.items():
        print(f"{name + ('' if name == 'total' else '/'):<10} {share(lc, lt)}  {share(bc, bt)}".rstrip())


if __name__ == "__main__":
    main()
