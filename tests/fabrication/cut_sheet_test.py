#!/usr/bin/env python3
"""Cut sheets as the laser's and the CAD user's tools read them: ezdxf reads the DXF (closed
polylines only on the cut layer, one per outline, hole and opening, no line cut twice, labels on
the engrave layer, in millimetres), and headless Chromium draws the SVG with the same counts, on
Subdivision 43's generation 4, a design whose faces drop, and Crown Hall's prototype 1.
Arguments: the anygeo-run executable."""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

import ezdxf
from ezdxf import recover

import anygeo_run
from anygeo_run import ROOT, run

SUBDIVISION_43 = os.path.join(ROOT, "rules", "q12_t9_p2_o10.rules")
WEATHERED = os.path.join(ROOT, "examples", "choices", "weathered.rules")
PROTOTYPE_1 = os.path.join(ROOT, "examples", "crown-hall", "prototype-1.facade")
BROWSER = os.path.join(ROOT, "tests", "fabrication", "cut_sheet_in_browser.mjs")
# Each about 100 mm across (Subdivision 43 is 1.07 units; Crown Hall's bays 3 m, at 1:50).
CASES = {
    "s43": [SUBDIVISION_43, "-g", "4", "--scale", "93.5", "--frame-width", "0.5"],
    "weathered": [WEATHERED, "-g", "4", "--scale", "93.5"],
    "crown": [PROTOTYPE_1, "--scale", "20", "--frame-width", "0.6", "--sheet-size", "300x200"],
}


def sheet_summary(output):
    """'wrote x.dxf: 44 panels on 7 sheets of 300 x 200 mm, cut paths: 44 outlines, 0 holes, 1672 openings'"""
    m = re.search(r"(\d+) panels? on (\d+) sheets? of .* mm, cut paths: (\d+) outlines, (\d+) holes, (\d+) openings",
                  output)
    panels, sheets, outlines, holes, openings = map(int, m.groups())
    return {"panels": panels, "sheets": sheets, "outlines": outlines, "holes": holes, "openings": openings}


class CutSheets(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.summaries = {}
        for name, arguments in CASES.items():
            for ext in ("dxf", "svg"):
                output = run(*arguments, "--cut-sheet", cls.path(f"{name}.{ext}"))
                cls.summaries[name, ext] = sheet_summary(output)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    @classmethod
    def path(cls, name):
        return os.path.join(cls.folder.name, name)

    def test_ezdxf_reads_closed_polylines_only_on_the_cut_layer_one_per_outline_hole_and_opening(self):
        for name in CASES:
            with self.subTest(name):
                doc, auditor = recover.readfile(self.path(f"{name}.dxf"))
                self.assertFalse(auditor.has_errors, [str(e.message) for e in auditor.errors])
                self.assertEqual(doc.header.get("$INSUNITS"), 4)  # millimetres
                msp = doc.modelspace()
                cut = [e for e in msp if e.dxf.layer == "CUT"]
                self.assertTrue(all(e.dxftype() == "LWPOLYLINE" and e.closed for e in cut))
                s = self.summaries[name, "dxf"]
                self.assertEqual(len(cut), s["outlines"] + s["holes"] + s["openings"])
                labels = [e for e in msp if e.dxf.layer == "ENGRAVE"]
                self.assertTrue(all(e.dxftype() == "TEXT" for e in labels))
                self.assertEqual(len(labels), s["panels"])
                sheets = [e for e in msp if e.dxf.layer == "SHEETS"]
                self.assertEqual(len(sheets), s["sheets"])
                self.assertEqual({e.dxf.layer for e in msp}, {"CUT", "ENGRAVE", "SHEETS"})

    def test_no_line_is_cut_twice_and_every_cut_lies_on_a_sheet(self):
        for name in CASES:
            with self.subTest(name):
                msp = ezdxf.readfile(self.path(f"{name}.dxf")).modelspace()
                boxes = []
                for sheet in (e for e in msp if e.dxf.layer == "SHEETS"):
                    xs, ys = zip(*[(p[0], p[1]) for p in sheet.get_points()])
                    boxes.append((min(xs), min(ys), max(xs), max(ys)))
                segments = set()
                for polyline in (e for e in msp if e.dxf.layer == "CUT"):
                    points = [(round(p[0], 4), round(p[1], 4)) for p in polyline.get_points()]
                    x0, y0, x1, y1 = min(p[0] for p in points), min(p[1] for p in points), max(
                        p[0] for p in points), max(p[1] for p in points)
                    self.assertTrue(any(b[0] <= x0 and b[1] <= y0 and x1 <= b[2] and y1 <= b[3] for b in boxes))
                    for a, b in zip(points, points[1:] + points[:1]):
                        segment = (min(a, b), max(a, b))
                        self.assertNotIn(segment, segments, f"{name}: {segment} is cut twice")
                        segments.add(segment)

    def test_faces_that_drop_are_holes_and_framed_faces_are_the_screens_openings(self):
        self.assertGreater(self.summaries["weathered", "dxf"]["holes"], 0)
        # The 3MF screen over a base frames the same faces in plan: its shells less those left whole.
        screen = run(*CASES["s43"], "--base", "-2", "-o", self.path("s43.3mf"))
        shells = int(re.search(r"(\d+) shells", screen).group(1))
        whole = re.search(r"(\d+) of \d+ shells were written whole", screen)
        self.assertEqual(self.summaries["s43", "dxf"]["openings"], shells - (int(whole.group(1)) if whole else 0))
        self.assertEqual(self.summaries["crown", "dxf"]["panels"], 44)
        self.assertEqual(self.summaries["crown", "dxf"]["outlines"], 44)

    def test_chromium_draws_the_svg_with_the_same_paths_each_closed_and_on_its_sheet(self):
        for name in CASES:
            with self.subTest(name):
                done = subprocess.run(["node", BROWSER, self.path(f"{name}.svg")], capture_output=True, text=True,
                                      timeout=120)
                self.assertEqual(done.returncode, 0, done.stderr)
                found = json.loads(done.stdout)
                s = self.summaries[name, "svg"]
                cuts = s["outlines"] + s["holes"] + s["openings"]
                self.assertEqual(found["root"], "svg")
                self.assertEqual(found["errors"], [])
                self.assertEqual(found["sheets"], s["sheets"])
                self.assertEqual(found["cuts"], cuts)
                self.assertEqual(found["closed"], cuts)
                self.assertEqual(found["drawn"], cuts)
                self.assertEqual(found["within"], cuts)
                self.assertEqual(found["labels"], s["panels"])
                self.assertEqual(found["labels_within"], s["panels"])
                self.assertEqual(s, self.summaries[name, "dxf"])


if __name__ == "__main__":
    anygeo_run.EXECUTABLE = sys.argv.pop(1)
    unittest.main()
