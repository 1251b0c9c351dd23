"""program.run(g) against `anygeo-run -g g -o out.ply` with the same welding, alternating in one run
so that both see the same machine; medians. The CLI's figure includes its process start and the
PLY written to the page cache; the module's includes the numpy arrays it hands over.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [generation] [repetitions]
"""

import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import anygeo

ROOT = pathlib.Path(__file__).resolve().parents[1]
SUB43 = str(ROOT / "rules" / "q12_t9_p2_o10.rules")
ANYGEO_RUN = os.environ.get("ANYGEO_RUN", str(ROOT / "build" / "anygeo-run"))


def main():
    generation = int(sys.argv[1]) if len(sys.argv) > 1 else 9
    repetitions = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    program = anygeo.compile(SUB43)
    module, cli = [], []
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "out.ply")
        for _ in range(repetitions):
            began = time.perf_counter()
            mesh = program.run(generation)
            module.append(time.perf_counter() - began)
            faces = len(mesh)
            del mesh
            began = time.perf_counter()
            subprocess.run([ANYGEO_RUN, SUB43, "-g", str(generation), "-o", out], check=True, capture_output=True)
            cli.append(time.perf_counter() - began)
            os.remove(out)
    a, b = statistics.median(module), statistics.median(cli)
    print(f"Subdivision 43 generation {generation}, {faces:,} faces, medians of {repetitions}:")
    print(f"  program.run({generation})              {a * 1e3:8.1f} ms")
    print(f"  anygeo-run -g {generation} -o out.ply      {b * 1e3:8.1f} ms")
    print(f"  ratio module / command line       {a / b:8.2f}")


if __name__ == "__main__":
    main()
