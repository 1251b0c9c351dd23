#!/usr/bin/env python3
"""Branch coverage per folder with a template's instantiations taken together, for scripts/coverage.

gcov lists a template's line once with the branches of all its instantiations one after another
(gcovr counts that list), then each instantiation's again in a section of its own. A store loop
of the VM instantiated for 40 instructions and 6 plane counts is one line of 940 branches, and the
instantiations no rule of the suite makes count as hundreds of branches never taken although the
line's loop runs in all the others. Here a line's branches are its instantiations' unified, as
llvm-cov's --unify-instantiations does: the k-th outcome of the line counts as taken if any
instantiation took its k-th. A line of no instantiations keeps gcov's list (a header's, summed over
the translation units that include it, as gcovr does). Branches the compiler adds for exceptions
and those on a line of only braces are left out, as gcovr's --exclude-throw-branches
--exclude-unreachable-branches leave them.

Lines are gcovr's (its summary.json, which also names the files counted); the branches here.

    coverage_branches.py ROOT BUILD SUMMARY_JSON OUT_JSON FOLDER...
"""
import collections
import concurrent.futures
import json
import os
import re
import subprocess
import sys

SOURCE_LINE = re.compile(r"^\s*([^:]+):\s*(\d+):(.*)$")
BRANCH_LINE = re.compile(r"^branch\s+(\d+)\s+(?:taken (\d+)|never executed)(?: \((\w+)\))?")
SEPARATOR = "------------------"


def only_braces(code):
    code = re.sub(r"//.*$", "", code)
    code = re.sub(r"/\*.*?\*/", "", code)
    return code.replace(" ", "").strip() in ("", "{", "}", "{}")


def gcov_text(gcda):
    done = subprocess.run(["gcov", "--stdout", "--branch-counts", "--branch-probabilities", gcda],
                          capture_output=True, text=True, cwd=os.path.dirname(gcda))
    return done.stdout


class Lines:
    """Per source file and line: the line's code, gcov's whole list of branches (index ->
    [count, throw]), and each instantiation's (name -> index -> [count, throw])."""

    def __init__(self):
        self.code = {}
        self.whole = collections.defaultdict(dict)
        self.instances = collections.defaultdict(lambda: collections.defaultdict(dict))

    def add(self, branches, index, count, throw):
        entry = branches.setdefault(index, [0, False])
        entry[0] += count
        entry[1] = entry[1] or throw


def read(text, root, counted, lines):
    source = None
    instance = None  # the instantiation whose section is being read, or None for the whole list
    after_separator = False
    line = None
    for raw in text.splitlines():
        if raw == SEPARATOR:
            after_separator = True
            instance = None
            continue
        if after_separator and raw.endswith(":") and not SOURCE_LINE.match(raw):
            instance = raw[:-1]
            after_separator = False
            continue
        after_separator = False
        branch = BRANCH_LINE.match(raw)
        if branch:
            if source is None or line is None:
                continue
            index, count, note = int(branch.group(1)), int(branch.group(2) or 0), branch.group(3)
            key = (source, line)
            target = lines.whole[key] if instance is None else lines.instances[key][instance]
            lines.add(target, index, count, note == "throw")
            continue
        match = SOURCE_LINE.match(raw)
        if not match:
            continue  # function, call and block summaries
        number, code = int(match.group(2)), match.group(3)
        if number == 0:
            if code.startswith("Source:"):
                path = os.path.relpath(os.path.realpath(os.path.join(root, code[len("Source:"):])), root)
                source = path if path in counted else None
                instance = None
            line = None
            continue
        line = number if source is not None else None
        if line is not None:
            lines.code[(source, line)] = code


def unified(lines, key):
    """(covered, total) of one line's branches."""
    if only_braces(lines.code.get(key, "")):
        return 0, 0
    instances = lines.instances.get(key)
    if instances and any(instances.values()):
        outcomes = collections.defaultdict(lambda: [False, False])  # index -> [taken, throw]
        for branches in instances.values():
            for index, (count, throw) in branches.items():
                outcomes[index][0] = outcomes[index][0] or count > 0
                outcomes[index][1] = outcomes[index][1] or throw
        counted = [taken for taken, throw in outcomes.values() if not throw]
    else:
        counted = [count > 0 for count, throw in lines.whole.get(key, {}).values() if not throw]
    return sum(counted), len(counted)


def main():
    root, build, summary_path, out_path, *folders = sys.argv[1:]
    root = os.path.realpath(root)
    summary = json.load(open(summary_path))
    counted = {entry["filename"]: entry for entry in summary["files"]}
    gcdas = [os.path.realpath(os.path.join(folder, name))
             for folder, _, names in os.walk(build) for name in names if name.endswith(".gcda")]
    lines = Lines()
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count()) as pool:
        for text in pool.map(gcov_text, gcdas):
            read(text, root, counted, lines)

    per_file = collections.defaultdict(lambda: {"branch_covered": 0, "branch_total": 0, "lines_not_taken": []})
    for key in sorted(set(lines.whole) | set(lines.instances)):
        covered, total = unified(lines, key)
        entry = per_file[key[0]]
        entry["branch_covered"] += covered
        entry["branch_total"] += total
        if covered < total:
            entry["lines_not_taken"].append([key[1], total - covered])
    json.dump({"files": per_file}, open(out_path, "w"), indent=1, sort_keys=True)

    sums = {f: [0, 0, 0, 0] for f in folders}
    for name, entry in counted.items():
        counts = sums[name.split("/")[0]]
        counts[0] += entry["line_covered"]
        counts[1] += entry["line_total"]
        counts[2] += per_file[name]["branch_covered"] if name in per_file else 0
        counts[3] += per_file[name]["branch_total"] if name in per_file else 0
    sums["total"] = [sum(c[i] for c in sums.values()) for i in range(4)]

    def share(covered, total):
        return f"{100 * covered / total:5.1f}% {covered:>6} of {total:<6}" if total else f"{'-':>6} {'':>6}    {'':<6}"

    print(f"\n{'folder':<10} {'lines':<23}  branches")
    for name, (lc, lt, bc, bt) in sums.items():
        print(f"{name + ('' if name == 'total' else '/'):<10} {share(lc, lt)}  {share(bc, bt)}".rstrip())


if __name__ == "__main__":
    main()
