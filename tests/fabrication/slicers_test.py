#!/usr/bin/env python3
"""Solids as the fabricators' own tools read them: PrusaSlicer (`--info` and `--export-gcode`),
the Manifold library (manifold-3d, WebAssembly, in node), admesh and assimp, on Subdivision 43's
generation 4 and Crown Hall's prototype 1, as solids and as frames.
Arguments: the anygeo-run executable."""
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest
import zipfile

import anygeo_run
from anygeo_run import ROOT, run

SUBDIVISION_43 = os.path.join(ROOT, "rules", "q12_t9_p2_o10.rules")
PROTOTYPE_1 = os.path.join(ROOT, "examples", "crown-hall", "prototype-1.facade")
# One bay of prototype 1's lower band (metres): what a fabricator prints of it to try a panel.
ONE_PANEL = """columns 1 of 3.048
rows (2.438)
panel all use "{rules}" generation 4
"""
# Subdivision 43 is 1.07 units across, a Crown Hall bay 3.048 m: each scaled to about 100 mm.
SCALE_43, SCALE_BAY = "93.5", "32.8"
# Coarse layers: the slices are what is checked, not their finish.
COARSE = ["--layer-height", "0.3", "--first-layer-height", "0.3"]


def volume_written(output):
    """The volume anygeo's summary reports: 'wrote x.3mf: 1028 shells, 11152 triangles, 621.809 mm^3'."""
    return float(re.search(r"triangles, ([0-9.e+-]+) mm\^3", output).group(1))


def prusa_info(path):
    done = subprocess.run(["prusa-slicer", "--info", path], capture_output=True, text=True, timeout=300)
    return done.stdout + done.stderr


def slice_file(path, *options):
    gcode = path + ".gcode"
    done = subprocess.run(["prusa-slicer", "--export-gcode", path, *COARSE, *options, "--output", gcode],
                          capture_output=True, text=True, timeout=600)
    return done.returncode, done.stdout + done.stderr, os.path.exists(gcode) and os.path.getsize(gcode)


class Fabrication(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.dir = cls.folder.name
        panel = os.path.join(cls.dir, "panel.facade")
        with open(panel, "w") as f:
            f.write(ONE_PANEL.format(rules=os.path.join(ROOT, "rules", "t2.rules")))
        cls.panel = panel

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def test_prusaslicer_reads_every_solid_and_frame_as_manifold_with_our_volume(self):
        cases = {
            "s43.3mf": [SUBDIVISION_43, "-g", "4", "--scale", SCALE_43, "--solid", "1"],
            "s43-frames.3mf": [SUBDIVISION_43, "-g", "4", "--scale", SCALE_43, "--solid", "1", "--frame-width", "0.5"],
            "crown.3mf": [PROTOTYPE_1, "--scale", "1000", "--solid", "20"],
            "crown-frames.3mf": [PROTOTYPE_1, "--scale", "1000", "--solid", "20", "--frame-width", "8"],
        }
        for name, arguments in cases.items():
            output = run(*arguments, "-o", self.path(name))
            info = prusa_info(self.path(name))
            objects = re.findall(r"manifold = (\w+)", info)
            self.assertTrue(objects, info)
            self.assertEqual(set(objects), {"yes"}, name)
            volumes = [float(v) for v in re.findall(r"volume = ([0-9.]+)", info)]
            self.assertAlmostEqual(sum(volumes) / volume_written(output), 1, places=5, msg=name)
        # A facade is a build item per panel: prototype 1 has 44.
        with zipfile.ZipFile(self.path("crown.3mf")) as package:
            self.assertEqual(package.read("3D/3dmodel.model").count(b"<item objectid="), 44)

    def test_prusaslicer_slices_relief_plates_and_frames_at_100_mm(self):
        cases = {
            "plate43.3mf": ([SUBDIVISION_43, "-g", "4", "--scale", SCALE_43, "--base", "-2"], []),
            "frames43.3mf": ([SUBDIVISION_43, "-g", "4", "--scale", SCALE_43, "--base", "-2", "--frame-width", "0.8"],
                             ["--perimeters", "1", "--fill-density", "0"]),
            "panel.3mf": ([self.panel, "--scale", SCALE_BAY, "--base", "-2"], []),
            "panel-frames.3mf": ([self.panel, "--scale", SCALE_BAY, "--base", "-2", "--frame-width", "1"], []),
            # Shells behind their faces lean every way: they print on supports.
            "shells43.3mf": ([SUBDIVISION_43, "-g", "4", "--scale", SCALE_43, "--solid", "1"], ["--support-material"]),
        }
        for name, (arguments, _) in cases.items():
            run(*arguments, "-o", self.path(name))
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            sliced = {name: pool.submit(slice_file, self.path(name), *options)
                      for name, (_, options) in cases.items()}
            for name, future in sliced.items():
                code, output, size = future.result()
                self.assertEqual(code, 0, f"{name}: {output[-2000:]}")
                self.assertGreater(size, 10000, name)
                self.assertNotIn("rror", output.replace("[error]", ""), name)

    def test_manifold_accepts_every_shell_and_its_volume_is_ours(self):
        for name, arguments in {
            "m43.3mf": [SUBDIVISION_43, "-g", "4", "--solid", "0.02"],
            "m43-frames.3mf": [SUBDIVISION_43, "-g", "4", "--scale", SCALE_43, "--solid", "1", "--frame-width", "0.3"],
            "m43-plate.3mf": [SUBDIVISION_43, "-g", "5", "--base", "-0.1"],
            "mcrown-frames.3mf": [PROTOTYPE_1, "--scale", "1000", "--solid", "20", "--frame-width", "8"],
        }.items():
            output = run(*arguments, "-o", self.path(name))
            with zipfile.ZipFile(self.path(name)) as package:
                self.assertIsNone(package.testzip())
                model = self.path(name + ".model")
                with open(model, "wb") as f:
                    f.write(package.read("3D/3dmodel.model"))
            done = subprocess.run(["node", os.path.join(ROOT, "tools", "check_manifold.mjs"), model],
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, f"{name}: {done.stdout} {done.stderr}")
            report = json.loads(done.stdout)
            shells = int(re.search(r": (\d+) shells", output).group(1))
            self.assertEqual(report["shells"], shells, name)
            self.assertAlmostEqual(report["volume"] / volume_written(output), 1, places=5, msg=name)

    def test_admesh_finds_no_open_backwards_or_degenerate_facet_in_the_ascii_stl(self):
        for name, extra in {"a43.stl": [], "a43-frames.stl": ["--frame-width", "0.3"]}.items():
            run(SUBDIVISION_43, "-g", "4", "--scale", SCALE_43, "--solid", "1", "--ascii-stl", *extra,
                "-o", self.path(name))
            done = subprocess.run(["admesh", "-e", self.path(name)], capture_output=True, text=True)
            report = done.stdout
            for field in ["Total disconnected facets", "Backwards edges", "Degenerate facets", "Facets reversed"]:
                value = re.search(re.escape(field) + r"\s*:\s*(\d+)", report)
                self.assertIsNotNone(value, report)
                self.assertEqual(int(value.group(1)), 0, f"{name}: {field}\n{report}")

    def test_assimp_reads_the_binary_stl_with_every_triangle(self):
        output = run(SUBDIVISION_43, "-g", "5", "--solid", "0.02", "-o", self.path("b43.stl"))
        triangles = int(re.search(r"shells, (\d+) triangles", output).group(1))
        done = subprocess.run(["assimp", "info", self.path("b43.stl")], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(int(re.search(r"Faces:\s*(\d+)", done.stdout).group(1)), triangles, done.stdout)


if __name__ == "__main__":
    anygeo_run.EXECUTABLE = sys.argv.pop(1)
    unittest.main(verbosity=2)
