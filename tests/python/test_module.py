"""The Python module against the command line: the same meshes, counts, statistics and diagnostics.

Run by ctest with PYTHONPATH=build/python and ANYGEO_RUN naming anygeo-run; by hand:
    PYTHONPATH=build/python ANYGEO_RUN=build/anygeo-run /usr/bin/python3 -m unittest discover -s tests/python
"""

import json
import os
import pathlib
import re
import signal
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np

import anygeo

ROOT = pathlib.Path(__file__).resolve().parents[2]
ANYGEO_RUN = os.path.abspath(os.environ.get("ANYGEO_RUN", ROOT / "build" / "anygeo-run"))
SUB43 = str(ROOT / "rules" / "q12_t9_p2_o10.rules")


def cli(*args, check=True):
    return subprocess.run([ANYGEO_RUN, *map(str, args)], capture_output=True, text=True, check=check, cwd=ROOT)


def read_obj(path):
    """Positions (float32, parsed as the shortest round-trip text they are), faces' sizes and 0-based corners."""
    positions, sizes, corners = [], [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                positions.append([float(x) for x in line.split()[1:]])
            elif line.startswith("f "):
                indices = [int(i) - 1 for i in line.split()[1:]]
                sizes.append(len(indices))
                corners.extend(indices)
    return np.array(positions, dtype=np.float32).reshape(-1, 3), np.array(sizes), np.array(corners)


def write_obj(path, positions, sizes, corners):
    with open(path, "w") as f:
        for p in positions:
            f.write("v %r %r %r\n" % tuple(float(c) for c in p))
        at = 0
        for s in sizes:
            f.write("f " + " ".join(str(corners[at + k] + 1) for k in range(s)) + "\n")
            at += s


def read_ply_faces(path):
    """Each face's rule and root from a PLY the command line wrote (binary, as io/ply_sink.cpp lays it out)."""
    data = pathlib.Path(path).read_bytes()
    head_end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:head_end].decode()
    vertices = int(re.search(r"element vertex (\d+)", header).group(1))
    faces = int(re.search(r"element face (\d+)", header).group(1))
    rule_type = re.search(r"property (\w+) rule", header).group(1)
    rule_dtype = {"uchar": np.uint8, "ushort": np.uint16, "uint": np.uint32}[rule_type]
    at = head_end + vertices * 12
    rules, roots = [], []
    for _ in range(faces):
        n = data[at]
        at += 1 + 4 * n
        rules.append(int(np.frombuffer(data, rule_dtype, 1, at)[0]))
        at += np.dtype(rule_dtype).itemsize
        roots.append(int(np.frombuffer(data, np.uint32, 1, at)[0]))
        at += 4
    start = np.iinfo(rule_dtype).max
    return np.array([anygeo.START_SHAPE if r == start else r for r in rules]), np.array(roots)


class WithScratchFolder(unittest.TestCase):
    """A folder of the class's own for the files its tests write."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def path(self, name):
        return os.path.join(self.dir.name, name)


class Meshes(WithScratchFolder):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.program = anygeo.compile(SUB43)

    def test_subdivision_43_generation_7_has_the_arrays_of_the_command_lines_obj(self):
        mesh = self.program.run(7)
        cli(SUB43, "-g", 7, "-o", self.path("g7.obj"))
        positions, sizes, corners = read_obj(self.path("g7.obj"))
        self.assertEqual(len(mesh), 190696)
        self.assertEqual(mesh.positions.dtype, np.float32)
        np.testing.assert_array_equal(mesh.positions, positions)
        np.testing.assert_array_equal(mesh.face_sizes, sizes)
        np.testing.assert_array_equal(mesh.face_corners, corners)
        np.testing.assert_array_equal(mesh.face_starts, np.concatenate([[0], np.cumsum(sizes)[:-1]]))

    def test_rules_and_roots_are_those_of_the_command_lines_ply(self):
        mesh = self.program.run(5, weld="global")
        cli(SUB43, "-g", 5, "--weld", "global", "-o", self.path("g5.ply"))
        rules, roots = read_ply_faces(self.path("g5.ply"))
        np.testing.assert_array_equal(mesh.rule, rules)
        np.testing.assert_array_equal(mesh.root, roots)
        self.assertEqual({mesh.rule_names[r] for r in mesh.rule}, {"T9", "Q12", "P2", "O10"})

    def test_a_program_without_materials_names_none_and_its_faces_have_none(self):
        mesh = self.program.run(3)
        self.assertEqual(self.program.materials, [])
        self.assertEqual(mesh.material.dtype, np.uint32)
        np.testing.assert_array_equal(mesh.material, np.zeros(len(mesh), np.uint32))

    def test_each_face_says_the_generation_it_was_made_in(self):
        framed = anygeo.compile(str(ROOT / "examples" / "choices" / "framed_centre.rules"))
        mesh = framed.run(8)
        self.assertEqual(mesh.generation_made.dtype, np.uint8)
        # The glass was made in generation 1 and kept; the border is made anew each generation.
        glass = mesh.materials.index("glass")
        np.testing.assert_array_equal(mesh.generation_made, np.where(mesh.material == glass, 1, 8))
        chunks = list(framed.stream(8, chunk_faces=50))
        self.assertGreater(len(chunks), 1)
        np.testing.assert_array_equal(np.concatenate([c.generation_made for c in chunks]), mesh.generation_made)
        np.testing.assert_array_equal(self.program.run(3).generation_made, np.full(172, 3, np.uint8))

    def test_global_welding_writes_every_shared_corner_once(self):
        unit, welded = self.program.run(8), self.program.run(8, weld="global")
        self.assertEqual(len(np.unique(welded.positions, axis=0)), len(welded.positions))
        self.assertLess(len(welded.positions), len(unit.positions))
        np.testing.assert_array_equal(welded.positions[welded.face_corners], unit.positions[unit.face_corners])

    def test_without_welding_every_corner_is_a_vertex_and_saves_as_the_command_line_writes(self):
        unit, none = self.program.run(6), self.program.run(6, weld="none")
        self.assertEqual(len(none.positions), len(none.face_corners))
        np.testing.assert_array_equal(none.face_corners, np.arange(len(none.face_corners)))
        np.testing.assert_array_equal(none.positions, unit.positions[unit.face_corners])
        none.save(self.path("none.ply"))
        cli(SUB43, "-g", 6, "--weld", "none", "-o", self.path("cli.ply"))
        with open(self.path("none.ply"), "rb") as a, open(self.path("cli.ply"), "rb") as b:
            self.assertEqual(a.read(), b.read())
        with self.assertRaisesRegex(ValueError, "expected 'unit', 'global' or 'none'"):
            self.program.run(2, weld="never")

    def test_the_result_is_the_same_for_every_thread_count(self):
        one, two = self.program.run(6, threads=1), self.program.run(6, threads=2)
        np.testing.assert_array_equal(one.positions, two.positions)
        np.testing.assert_array_equal(one.face_corners, two.face_corners)

    def test_a_stream_is_the_run_in_chunks(self):
        mesh = self.program.run(8)
        chunks = list(self.program.stream(8, chunk_faces=100_000))
        self.assertGreater(len(chunks), 3)
        self.assertTrue(all(len(c) >= 100_000 for c in chunks[:-1]))
        for name in ("positions", "face_sizes", "face_corners", "rule", "root"):
            np.testing.assert_array_equal(np.concatenate([getattr(c, name) for c in chunks]), getattr(mesh, name), name)

    def test_closing_a_stream_early_cancels_its_run(self):
        stream = self.program.stream(11, chunk_faces=10_000)
        first = next(stream)
        began = time.monotonic()
        stream.close()
        self.assertLess(time.monotonic() - began, 5.0)
        self.assertEqual(first.face_sizes.size, len(first))

    def test_a_start_mesh_given_as_arrays_is_the_command_lines_start(self):
        # A cube, the corners of each face counter-clockwise seen from outside.
        positions = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
                             dtype=np.float32)
        quads = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
        sizes = np.full(len(quads), 4)
        corners = np.array(quads).ravel()
        write_obj(self.path("cube.obj"), positions, sizes, corners)
        mesh = self.program.run(3, start=(positions, sizes, corners))
        cli(SUB43, "-g", 3, "--start", self.path("cube.obj"), "-o", self.path("cube-g3.obj"))
        p, s, c = read_obj(self.path("cube-g3.obj"))
        np.testing.assert_array_equal(mesh.positions, p)
        np.testing.assert_array_equal(mesh.face_corners, c)
        self.assertEqual(sorted(set(mesh.root.tolist())), list(range(6)))
        # A mesh is a start too: its faces' sizes, not their frames, set the counts.
        self.assertEqual(len(self.program.run(1, start=mesh)),
                         len(self.program.run(4, start=(positions, sizes, corners))))

    def test_a_start_mesh_out_of_shape_is_a_value_error_naming_the_face(self):
        positions = np.zeros((4, 3))
        with self.assertRaisesRegex(ValueError, "face 1 refers to vertex 7, but there are 4"):
            self.program.run(1, start=(positions, [3, 3], [0, 1, 2, 0, 1, 7]))
        with self.assertRaisesRegex(ValueError, "face 0 has 2 corners"):
            self.program.run(1, start=(positions, [2], [0, 1]))

    def test_start_arrays_of_the_wrong_shape_and_unknown_choices_are_value_errors_saying_what_is_expected(self):
        positions = np.zeros((4, 3))
        for start, message in [((np.zeros((4, 2)), [3], [0, 1, 2]), "positions must be an array of V x 3"),
                               ((positions, [[3]], [0, 1, 2]), "face_sizes must be a one-dimensional array"),
                               ((positions, [3], [[0, 1, 2]]), "face_corners must be a one-dimensional array"),
                               ((positions, [3, 3], [0, 1, 2, 3]),
                                "face 1 needs corners 3 to 5, but face_corners has 4"),
                               ((positions, [3], [0, 1, 2, 3]), "the faces use 3 corners, but face_corners has 4")]:
            with self.assertRaisesRegex(ValueError, message):
                self.program.run(1, start=start)
        with self.assertRaisesRegex(ValueError, "frame 'sideways': expected 'face', 'world' or 'direction'"):
            self.program.run(1, frame="sideways")
        with self.assertRaisesRegex(ValueError, "unmatched 'maybe': expected 'keep' or 'drop'"):
            self.program.run(1, unmatched="maybe")

    def test_a_start_in_a_direction_frame_is_the_command_lines_frame_direction(self):
        positions = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float32)
        sizes, corners = np.array([4]), np.array([0, 1, 2, 3])
        write_obj(self.path("quad.obj"), positions, sizes, corners)
        mesh = self.program.run(2, start=(positions, sizes, corners), frame="direction", direction=(0, -1, 0))
        cli(SUB43, "-g", 2, "--start", self.path("quad.obj"), "--frame", "0,-1,0", "-o", self.path("quad-g2.obj"))
        p, s, c = read_obj(self.path("quad-g2.obj"))
        np.testing.assert_array_equal(mesh.positions, p)
        np.testing.assert_array_equal(mesh.face_corners, c)

    def test_a_run_past_the_face_limit_is_refused_before_any_work(self):
        with self.assertRaises(anygeo.FaceLimitError) as caught:
            self.program.run(12, max_faces=1_000_000)
        self.assertIn("more than the limit of 1,000,000", str(caught.exception))

    def test_save_writes_the_command_lines_file_byte_for_byte(self):
        for extension in ("obj", "ply", "dxf"):
            with self.subTest(extension):
                summary = self.program.run(4).save(self.path("api." + extension))
                cli(SUB43, "-g", 4, "-o", self.path("cli." + extension))
                self.assertIn("wrote", summary)
                self.assertEqual(pathlib.Path(self.path("api." + extension)).read_bytes(),
                                 pathlib.Path(self.path("cli." + extension)).read_bytes())

    def test_solids_save_as_the_command_lines_stl_and_3mf_byte_for_byte(self):
        mesh = self.program.run(4)
        for extension, options in (("stl", ["--solid", "0.05"]), ("3mf", ["--solid", "0.05", "--frame-width", "0.01"])):
            with self.subTest(extension):
                frame = 0.01 if extension == "3mf" else None
                summary = mesh.save(self.path("api." + extension), thickness=0.05, frame=frame)
                cli(SUB43, "-g", 4, *options, "-o", self.path("cli." + extension))
                self.assertIn("shells", summary)
                self.assertEqual(pathlib.Path(self.path("api." + extension)).read_bytes(),
                                 pathlib.Path(self.path("cli." + extension)).read_bytes())
        with self.assertRaisesRegex(ValueError, "the thickness must be a number more than 0, got -1"):
            mesh.save(self.path("bad.stl"), thickness=-1)
        self.assertFalse(os.path.exists(self.path("bad.stl")))

    def test_cut_sheets_save_as_the_command_lines_svg_and_dxf_byte_for_byte(self):
        mesh = self.program.run(4)
        for extension in ("svg", "dxf"):
            with self.subTest(extension):
                summary = mesh.cut_sheet(self.path("api." + extension), frame=0.5, scale=93.5, sheet_size=(300, 200))
                cli(SUB43, "-g", 4, "--frame-width", 0.5, "--scale", 93.5, "--sheet-size", "300x200",
                    "--cut-sheet", self.path("cli." + extension))
                self.assertIn("1 panel on 1 sheet of 300 x 200 mm", summary)
                self.assertEqual(pathlib.Path(self.path("api." + extension)).read_bytes(),
                                 pathlib.Path(self.path("cli." + extension)).read_bytes())
        with self.assertRaisesRegex(ValueError, "a sheet must be more than 20 mm each way"):
            mesh.cut_sheet(self.path("bad.svg"), sheet_size=(10, 10))
        self.assertFalse(os.path.exists(self.path("bad.svg")))

    def test_mesh_solid_gives_the_shells_the_stl_holds(self):
        mesh = self.program.run(4)
        solid = mesh.solid(0.05)
        mesh.save(self.path("g4.stl"), thickness=0.05)
        stl = pathlib.Path(self.path("g4.stl")).read_bytes()
        count = int(np.frombuffer(stl[80:84], dtype="<u4")[0])
        self.assertEqual(len(solid.triangles), count)
        self.assertEqual(solid.shells + solid.degenerate, len(mesh))
        # The STL's facets in order are the shells' triangles, corner for corner.
        facets = np.frombuffer(stl[84:], dtype=np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)),
                                                         ("attribute", "<u2")]))
        np.testing.assert_array_equal(facets["corners"], solid.positions[solid.triangles])
        # Closed and outward: every directed edge is met by its reverse, and the volume is positive.
        edges = np.concatenate([solid.triangles[:, [0, 1]], solid.triangles[:, [1, 2]], solid.triangles[:, [2, 0]]])
        forward = {tuple(e) for e in edges.tolist()}
        self.assertTrue(all((b, a) in forward for a, b in forward))
        self.assertGreater(solid.volume, 0)
        framed = mesh.solid(0.05, frame=0.005)
        self.assertLess(framed.volume, solid.volume)
        self.assertGreater(len(framed.triangles), len(solid.triangles))
        self.assertEqual(mesh.solid(0.05, scale=0.001).narrow, solid.shells)
        with self.assertRaisesRegex(ValueError, "not both"):
            mesh.solid(0.05, base=-1)

    def test_a_notebook_shows_the_mesh_as_a_png(self):
        png = self.program.run(3)._repr_png_()
        self.assertEqual(png[:8], b"\x89PNG\r\n\x1a\n")
        self.assertGreater(len(png), 1000)


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.program = anygeo.compile(SUB43)

    def test_counts_are_the_command_lines_exactly_even_past_2_to_the_64(self):
        counts = self.program.count(9)
        text = cli(SUB43, "--count", "-g", 9).stdout
        for g, line in enumerate(text.splitlines()):
            total = int(re.search(r"generation \d+: ([\d,]+) face", line).group(1).replace(",", ""))
            self.assertEqual(sum(counts[g].values()), total, line)
        self.assertEqual(counts[9], {3: 3605400, 4: 2068344, 5: 241632, 8: 383272})
        self.assertTrue(counts.exact)
        far = self.program.count(30)[-1]
        self.assertGreater(sum(far.values()), 2**64)
        self.assertIsInstance(far[3], int)

    def test_counts_that_guards_decide_are_upper_bounds_and_say_so(self):
        path = ROOT / "examples" / "choices" / "weathered.rules"
        counts = anygeo.compile(str(path)).count(5)
        self.assertFalse(counts.exact)
        bound = sum(counts[5].values())
        self.assertIn(f"at most {bound:,} faces", cli(path, "--count", "-g", 5).stdout)
        mesh = anygeo.compile(str(path)).run(5)
        self.assertGreaterEqual(bound, len(mesh))
        # The arrays are cut to the faces made, the materials too.
        self.assertEqual(len(mesh.material), len(mesh))
        self.assertEqual(set(mesh.material.tolist()) - set(range(len(mesh.materials))), set())

    def test_counts_that_chance_decides_have_the_mean_that_count_prints(self):
        path = ROOT / "examples" / "choices" / "weathered.rules"
        counts = anygeo.compile(str(path)).count(6)
        self.assertEqual(len(counts.expected), 7)
        self.assertEqual(counts.expected[0], {4: 1.0})  # the start, exactly
        mean = counts.expected[6][4]
        self.assertLess(mean, sum(counts[6].values()))
        line = cli(path, "--count", "-g", 6).stdout.splitlines()[6]
        self.assertIn(f"about {round(mean, -1):,.0f} faces", line)
        # A guard on the face itself leaves no mean.
        adaptive = anygeo.compile(str(ROOT / "examples" / "choices" / "adaptive.rules")).count(6)
        self.assertFalse(adaptive.exact)
        self.assertIsNone(adaptive.expected)
        # Where nothing is left to chance, the mean is the count.
        exact = self.program.count(3)
        self.assertEqual(exact.expected[3], {size: float(n) for size, n in exact[3].items()})

    def test_statistics_are_those_of_stats_format_json(self):
        ours = self.program.stats(6)
        theirs = json.loads(cli(SUB43, "-g", 6, "--stats", "--format", "json").stdout)["generations"]
        for a, b in zip(ours, theirs):
            for key in ("g", "faces", "corners", "all_nodes", "non_finite"):
                self.assertEqual(a[key], b[key], key)
            self.assertEqual({str(k): v for k, v in a["faces_by_size"].items()}, b["faces_by_size"])
            for key in ("area", "perimeter", "jaggedness"):
                for end in ("min", "max"):
                    self.assertEqual(np.float32(a[key][end]), np.float32(b[key][end]), (key, end))
        self.assertEqual(ours[6]["all_nodes"], 78569)

    def test_check_verifies_the_files_expectations(self):
        report = self.program.check()
        self.assertTrue(report)
        self.assertEqual(report.failed, 0)
        self.assertEqual(report.passed, len(report.results))
        self.assertEqual(report.text, cli(SUB43, "--check").stdout)

    def test_params_carry_values_defaults_and_ranges(self):
        program = anygeo.compile("param w1 = 0.66 in 0.5 .. 0.75\nparam bay = 3\n"
                                 "rule T <A B C> { node m = edge(A, B, w1) + bay face A m C }\n",
                                 defines={"w1": 0.6})
        w1, bay = program.params
        self.assertEqual((w1.name, w1.min, w1.max, w1.range_declared), ("w1", 0.5, 0.75, True))
        self.assertAlmostEqual(w1.value, 0.6, places=6)
        self.assertAlmostEqual(w1.default, 0.66, places=6)
        self.assertEqual((bay.min, bay.max, bay.range_declared, bay.line), (0.0, 6.0, False, 2))

    def test_disassembly_is_what_dump_prints(self):
        dump = cli(SUB43, "--dump").stdout  # then generation 0's summary line
        self.assertEqual(dump[: len(self.program.disassemble())], self.program.disassemble())


class Diagnostics(unittest.TestCase):
    def test_every_golden_diagnostic_is_the_command_lines_text_and_its_data(self):
        folder = ROOT / "tests" / "diagnostics"
        checked = 0
        for rules in sorted(folder.glob("*.rules")):
            result = subprocess.run([ANYGEO_RUN, rules.name, "-g", "1"], capture_output=True, text=True, cwd=folder)
            if result.returncode == 0 or "error" not in result.stderr:
                continue
            with self.subTest(rules.name):
                cwd = os.getcwd()
                os.chdir(folder)
                try:
                    with self.assertRaises(anygeo.CompileError) as caught:
                        anygeo.compile_file(rules.name)
                finally:
                    os.chdir(cwd)
                error = caught.exception
                self.assertEqual(error.text, result.stderr)
                first = error.diagnostics[0]
                if first.line:
                    self.assertIn(f"{first.file}:{first.line}:{first.column}: {first.severity}: {first.message}",
                                  result.stderr)
                checked += 1
        self.assertGreater(checked, 30)

    def test_an_error_in_an_imported_file_carries_its_import_chain(self):
        with tempfile.TemporaryDirectory() as d:
            pathlib.Path(d, "lib.rules").write_text("rule T <A B C> { face A B D }\n")
            pathlib.Path(d, "main.rules").write_text('import T from "lib.rules"\n')
            with self.assertRaises(anygeo.CompileError) as caught:
                anygeo.compile(os.path.join(d, "main.rules"))
            error = caught.exception.diagnostics[0]
            self.assertTrue(error.file.endswith("lib.rules"))
            self.assertEqual((error.line, error.column, error.end_column), (1, 27, 28))
            self.assertEqual(error.imported_from[0][1:], (1, 1))

    def test_text_and_paths_are_told_apart(self):
        self.assertEqual(anygeo.compile("rule T <A B C> { face A B C }").rule_names, ["T"])
        with self.assertRaises(FileNotFoundError):
            anygeo.compile("no/such.rules")
        self.assertIsInstance(anygeo.compile(str(ROOT / "examples" / "crown-hall" / "prototype-1.facade")),
                              anygeo.Facade)


class Facades(WithScratchFolder):
    FACADE = ROOT / "examples" / "crown-hall" / "prototype-1.facade"

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.facade = anygeo.compile(cls.FACADE)

    def test_a_facade_runs_into_the_arrays_of_the_command_lines_obj(self):
        mesh = self.facade.run()
        cli(self.FACADE, "-o", self.path("facade.obj"))
        positions, sizes, corners = read_obj(self.path("facade.obj"))
        self.assertEqual(len(mesh), 25520)
        np.testing.assert_array_equal(mesh.positions, positions)
        np.testing.assert_array_equal(mesh.face_sizes, sizes)
        np.testing.assert_array_equal(mesh.face_corners, corners)
        self.assertEqual(mesh.generation, 5)
        self.assertEqual(mesh.rule_names, self.facade.rule_names)

    def test_each_face_of_a_facade_names_its_panel_as_its_root(self):
        mesh = self.facade.run()
        panels = self.facade.panels
        self.assertEqual(len(panels), 44)
        self.assertEqual([p.generation for p in panels[:2]], [4, 5])
        self.assertTrue(all(p.exact for p in panels))
        np.testing.assert_array_equal(np.bincount(mesh.root, minlength=len(panels)), [p.faces for p in panels])

    def test_a_facade_saves_the_command_lines_file_byte_for_byte(self):
        for extension in ("obj", "ply", "dxf"):
            with self.subTest(extension):
                self.facade.run().save(self.path("api." + extension))
                cli(self.FACADE, "-o", self.path("cli." + extension))
                self.assertEqual(pathlib.Path(self.path("api." + extension)).read_bytes(),
                                 pathlib.Path(self.path("cli." + extension)).read_bytes())

    def test_a_facade_streams_the_mesh_of_its_run(self):
        mesh = self.facade.run()
        chunks = list(self.facade.stream(chunk_faces=5000))
        self.assertGreater(len(chunks), 3)
        for name in ("positions", "face_sizes", "face_corners", "rule", "root"):
            np.testing.assert_array_equal(np.concatenate([getattr(c, name) for c in chunks]), getattr(mesh, name), name)

    def test_a_facade_past_the_face_limit_is_refused_before_any_work(self):
        with self.assertRaisesRegex(anygeo.FaceLimitError, "the facade has 25,520 faces, more than the limit of 1,000"):
            self.facade.run(max_faces=1000)

    def test_a_facade_of_chance_draws_from_its_seed_as_the_command_line_does(self):
        chance = self.path("weathered.facade")
        with open(chance, "w") as f:
            f.write(f'columns 3 of 1\nrows 1 of 1\npanel all use "{ROOT / "examples" / "choices" / "weathered.rules"}" '
                    'generation 5\n')
        facade = anygeo.compile(chance)
        self.assertFalse(any(p.exact for p in facade.panels))
        for seed in (0, 7):
            with self.subTest(seed):
                facade.run(seed=seed).save(self.path(f"api{seed}.ply"))
                cli(chance, "--seed", seed, "-o", self.path(f"cli{seed}.ply"))
                self.assertEqual(pathlib.Path(self.path(f"api{seed}.ply")).read_bytes(),
                                 pathlib.Path(self.path(f"cli{seed}.ply")).read_bytes())
        self.assertNotEqual(pathlib.Path(self.path("api0.ply")).read_bytes(),
                            pathlib.Path(self.path("api7.ply")).read_bytes())


class Interruption(unittest.TestCase):
    def test_ctrl_c_stops_a_long_run_within_moments(self):
        program = anygeo.compile(SUB43)
        timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
        began = time.monotonic()
        timer.start()
        with self.assertRaises(KeyboardInterrupt):
            program.stats(13)  # about 60 seconds here, were it not stopped
        self.assertLess(time.monotonic() - began, 5.0)


class Package(unittest.TestCase):
    def test_the_type_stub_names_everything_the_native_module_has(self):
        import ast
        stub = ast.parse((ROOT / "python" / "anygeo" / "_native.pyi").read_text())
        stubbed = {n.name for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef)) and n.name[0] != "_"}
        native = {n for n in dir(anygeo._native) if not n.startswith("_")}
        self.assertEqual(stubbed, native)

    def test_every_public_name_has_a_docstring(self):
        for name in anygeo.__all__:
            with self.subTest(name):
                self.assertTrue(getattr(anygeo, name).__doc__, name)
        for method in ("run", "stream", "count", "stats", "check", "disassemble"):
            self.assertTrue(getattr(anygeo.Program, method).__doc__, method)
        for method in ("run", "stream"):
            self.assertTrue(getattr(anygeo.Facade, method).__doc__, method)


if __name__ == "__main__":
    unittest.main()
