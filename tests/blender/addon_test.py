"""The Blender add-on in Blender itself, each check against what anygeo-run makes of the same mesh.

ctest runs one check per Blender (blender/CMakeLists.txt), named as its function in CamelCase:
    blender -b --factory-startup --python-exit-code 1 --python tests/blender/addon_test.py -- \
        CHECK SOURCE_DIR ANYGEO_RUN ADDON_ZIP SCRATCH_DIR
It installs the add-on from its zip, as a user does (into BLENDER_USER_SCRIPTS, which ctest points
at a folder of the build), enables it and runs CHECK; a failed check exits 1.
"""

import os
import subprocess
import sys
import traceback
import types

import addon_utils
import bmesh
import bpy
import numpy as np

SUB43 = "rules/q12_t9_p2_o10.rules"


class Context:
    def __init__(self, source, anygeo_run, scratch):
        self.source, self.anygeo_run, self.scratch = source, anygeo_run, scratch

    def path(self, name):
        return os.path.join(self.scratch, name)

    def cli(self, *args, fails=False):
        """anygeo-run's stderr, run in the source folder as the README runs it."""
        done = subprocess.run([self.anygeo_run, *args], cwd=self.source, capture_output=True, text=True)
        assert (done.returncode != 0) == fails, f"anygeo-run {' '.join(args)}: {done.returncode}\n{done.stderr}"
        return done.stderr

    def cli_mesh(self, *args):
        out = self.path("cli.ply")
        self.cli(*args, "-o", out)
        return read_ply(out)


def read_ply(path):
    """anygeo-run's binary PLY (README, "Output for programs"): positions, faces, and the faces'
    rule (start faces as -1) and root."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    assert "format binary_little_endian 1.0" in header
    types = {"uchar": "u1", "ushort": "<u2", "uint": "<u4", "float": "<f4", "int": "<i4"}
    elements = []  # (name, count, [(property, dtype, list count dtype or None)])
    for line in header:
        words = line.split()
        if words[0] == "element":
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property" and words[1] == "list":
            elements[-1][2].append((words[4], np.dtype(types[words[3]]), np.dtype(types[words[2]])))
        elif words[0] == "property":
            elements[-1][2].append((words[2], np.dtype(types[words[1]]), None))
    (vname, vcount, vprops), (fname, fcount, fprops) = elements
    assert vname == "vertex" and fname == "face" and [p[0] for p in vprops] == ["x", "y", "z"]
    positions = np.frombuffer(data, dtype="<f4", count=3 * vcount, offset=end).reshape(-1, 3)
    at = end + 12 * vcount
    faces, columns = [], {p[0]: [] for p in fprops if p[2] is None}
    for _ in range(fcount):
        for name, dtype, count_type in fprops:
            if count_type is None:
                columns[name].append(np.frombuffer(data, dtype=dtype, count=1, offset=at)[0])
                at += dtype.itemsize
            else:
                n = int(np.frombuffer(data, dtype=count_type, count=1, offset=at)[0])
                at += count_type.itemsize
                faces.append(np.frombuffer(data, dtype=dtype, count=n, offset=at).astype(np.int64))
                at += n * dtype.itemsize
    assert at == len(data), "trailing bytes"
    rule_type = next(p[1] for p in fprops if p[0] == "rule")
    rule = np.array(columns["rule"], dtype=np.int64)
    rule[rule == np.iinfo(rule_type).max] = -1
    return {"positions": positions, "faces": faces, "rule": rule, "root": np.array(columns["root"], dtype=np.int64)}


def blender_mesh(obj):
    mesh = obj.data
    positions = np.empty(3 * len(mesh.vertices), dtype=np.float32)
    mesh.vertices.foreach_get("co", positions)
    corners = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", corners)
    starts = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_start", starts)
    sizes = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_total", sizes)
    attributes = {}
    for name in ("anygeo_rule", "anygeo_root", "anygeo_generation"):
        attribute = mesh.attributes[name]
        assert (attribute.domain, attribute.data_type) == ('FACE', 'INT'), name
        attributes[name] = np.empty(len(mesh.polygons), dtype=np.int32)
        attribute.data.foreach_get("value", attributes[name])
    material_index = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("material_index", material_index)
    return {"positions": positions.reshape(-1, 3), "faces": [corners[s:s + n] for s, n in zip(starts, sizes)],
            "rule": attributes["anygeo_rule"], "root": attributes["anygeo_root"],
            "generation": attributes["anygeo_generation"], "material_index": material_index,
            "materials": [m.name for m in mesh.materials]}


def assert_same_mesh(obj, cli, generation, rule_names):
    """The object holds anygeo-run's mesh exactly: the same float32 positions in the same order, the
    same faces, rules and roots; each face the generation it was made in; a material per rule."""
    got = blender_mesh(obj)
    assert len(got["faces"]) == len(cli["faces"]), f"{len(got['faces'])} faces, anygeo-run made {len(cli['faces'])}"
    assert np.array_equal(got["positions"], cli["positions"]), "positions differ"
    assert all(np.array_equal(a, b) for a, b in zip(got["faces"], cli["faces"])), "faces differ"
    assert np.array_equal(got["rule"], cli["rule"]), "rules differ"
    assert np.array_equal(got["root"], cli["root"]), "roots differ"
    # Made in the run's last generation, but for a start face no rule took: carried from 0.
    assert np.array_equal(got["generation"], np.where(cli["rule"] == -1, 0, generation)), "generations differ"
    names = [f"anygeo {name}" for name in rule_names]
    assert got["materials"][:len(names)] == names, got["materials"]
    slots = np.where(got["rule"] < 0, len(names), got["rule"])
    assert np.array_equal(got["material_index"], slots), "a face's material is not its rule's"
    colours = {tuple(bpy.data.materials[name].diffuse_color) for name in names}
    assert len(colours) == len(names), "two rules share a colour"


def write_obj(obj, path, faces):
    """The object's faces `faces` (indices) as OBJ with only the vertices they use, in the mesh's order:
    the start shape the add-on makes of those faces selected. Positions as the shortest text of each
    float32 (Python's repr of the double holding it reads back to the same float32)."""
    mesh = obj.data
    polygons = [list(mesh.polygons[f].vertices) for f in faces]
    used = sorted({v for polygon in polygons for v in polygon})
    number = {v: i + 1 for i, v in enumerate(used)}
    with open(path, "w") as f:
        for v in used:
            f.write("v {!r} {!r} {!r}\n".format(*mesh.vertices[v].co))
        for polygon in polygons:
            f.write("f " + " ".join(str(number[v]) for v in polygon) + "\n")


class Layout:
    """Stands in for a panel's layout without a window: records what is drawn, and checks that every
    property and operator drawn exists."""

    def __init__(self, drawn):
        self.drawn = drawn

    def row(self, **_):
        return self

    box = column = row

    def prop(self, data, key, **_):
        assert key in data.bl_rna.properties, key
        self.drawn.append(("prop", key))

    def operator(self, idname, **_):
        category, name = idname.split(".")
        assert hasattr(getattr(bpy.ops, category), name), idname
        self.drawn.append(("operator", idname))

    def label(self, **_):
        self.drawn.append(("label", None))


def draw_panel():
    """What the sidebar panel draws now."""
    drawn = []
    panel = types.SimpleNamespace(layout=Layout(drawn))
    bpy.types.ANYGEO_PT_panel.draw(panel, bpy.context)
    return drawn


def settings(ctx, rule_file, generations, frame='FACE'):
    options = bpy.context.scene.anygeo
    options.filepath = os.path.join(ctx.source, rule_file)
    options.generations = generations
    options.frame = frame


def monkey():
    bpy.ops.mesh.primitive_monkey_add()
    obj = bpy.context.active_object
    faces = {3: 0, 4: 0}
    for polygon in obj.data.polygons:
        faces[polygon.loop_total] += 1
    assert faces[3] and faces[4], faces  # triangles and quads: T9 and Q12 both run
    return obj


def anygeo():
    """The module as the add-on loads it."""
    return sys.modules["anygeo_blender"].module.load()


def rule_names(ctx, rule_file):
    return anygeo().compile(os.path.join(ctx.source, rule_file)).rule_names


# The checks, by the name ctest gives.

def subdivides_the_whole_monkey_as_anygeo_run_start_does(ctx):
    head = monkey()
    write_obj(head, ctx.path("monkey.obj"), range(len(head.data.polygons)))
    settings(ctx, SUB43, 2)
    assert bpy.ops.mesh.anygeo_subdivide() == {'FINISHED'}
    result = bpy.context.active_object
    assert result is not head and result.name == "Suzanne anygeo"
    cli = ctx.cli_mesh(SUB43, "-g", "2", "--start", ctx.path("monkey.obj"))
    assert_same_mesh(result, cli, 2, rule_names(ctx, SUB43))
    # Blender has no undo without a window; what gives the operators undo is their options.
    for operator in (bpy.types.MESH_OT_anygeo_subdivide, bpy.types.MESH_OT_anygeo_add):
        assert {'REGISTER', 'UNDO'} <= operator.bl_options, operator.bl_options


def subdivides_a_moved_turned_and_scaled_object_in_world_coordinates(ctx):
    head = monkey()
    head.location, head.rotation_euler, head.scale = (3, -1, 2), (0.3, 0.2, 1.1), (2, 1, 0.5)
    bpy.context.view_layer.update()
    matrix = np.array(head.matrix_world, dtype=np.float64)
    local = np.array([v.co for v in head.data.vertices], dtype=np.float64)
    world = (local @ matrix[:3, :3].T + matrix[:3, 3]).astype(np.float32)
    with open(ctx.path("world.obj"), "w") as f:
        f.writelines("v {!r} {!r} {!r}\n".format(*map(float, v)) for v in world)
        f.writelines("f " + " ".join(str(v + 1) for v in p.vertices) + "\n" for p in head.data.polygons)
    settings(ctx, SUB43, 2)
    assert bpy.ops.mesh.anygeo_subdivide() == {'FINISHED'}
    result = bpy.context.active_object
    assert np.allclose(np.array(result.matrix_world), matrix), "the result is not where the object is"
    # The result lies where the CLI puts the faces in world coordinates, as the object's own
    # coordinates of the same points (so not bit for bit: one transform there and back).
    cli = ctx.cli_mesh(SUB43, "-g", "2", "--start", ctx.path("world.obj"))
    got = blender_mesh(result)
    placed = got["positions"].astype(np.float64) @ matrix[:3, :3].T + matrix[:3, 3]
    assert np.allclose(placed, cli["positions"], rtol=0, atol=1e-5), np.abs(placed - cli["positions"]).max()
    assert all(np.array_equal(a, b) for a, b in zip(got["faces"], cli["faces"])), "faces differ"
    assert np.array_equal(got["rule"], cli["rule"]) and np.array_equal(got["root"], cli["root"])


def subdivides_the_faces_selected_in_edit_mode_with_the_panels_parameter_and_frame(ctx):
    head = monkey()
    chosen = list(range(0, len(head.data.polygons), 3))
    write_obj(head, ctx.path("chosen.obj"), chosen)
    bpy.context.tool_settings.mesh_select_mode = (False, False, True)
    bpy.ops.object.mode_set(mode='EDIT')
    bpy.ops.mesh.select_all(action='DESELECT')
    edited = bmesh.from_edit_mesh(head.data)
    edited.faces.ensure_lookup_table()
    for f in chosen:
        edited.faces[f].select_set(True)
    bmesh.update_edit_mesh(head.data)
    settings(ctx, SUB43, 2, frame='WORLD')
    bpy.context.scene.anygeo_params.p_w1 = 0.5
    assert bpy.ops.mesh.anygeo_subdivide() == {'FINISHED'}
    cli = ctx.cli_mesh(SUB43, "-g", "2", "--start", ctx.path("chosen.obj"), "--frame", "world", "-D", "w1=0.5")
    assert_same_mesh(bpy.context.active_object, cli, 2, rule_names(ctx, SUB43))


def adds_the_rule_files_own_start_shape_from_add_mesh(ctx):
    entries = bpy.types.VIEW3D_MT_mesh_add._dyn_ui_initialize()
    assert any(getattr(e, "__module__", "").startswith("anygeo_blender") for e in entries), entries
    bpy.context.scene.cursor.location = (1, 2, 3)
    settings(ctx, SUB43, 3)
    assert bpy.ops.mesh.anygeo_add() == {'FINISHED'}
    added = bpy.context.active_object
    assert tuple(added.location) == (1, 2, 3)
    assert_same_mesh(added, ctx.cli_mesh(SUB43, "-g", "3"), 3, rule_names(ctx, SUB43))


def adds_solids_of_the_panels_thickness_and_frame_as_anygeo_run_writes_their_stl(ctx):
    settings(ctx, SUB43, 3)
    options = bpy.context.scene.anygeo
    options.thickness, options.frame_width = 0.05, 0.01
    assert ("prop", "thickness") in draw_panel() and ("prop", "frame_width") in draw_panel()
    assert bpy.ops.mesh.anygeo_add() == {'FINISHED'}
    solid = bpy.context.active_object
    stl = ctx.path("g3.stl")
    subprocess.run([ctx.anygeo_run, SUB43, "-g", "3", "--solid", "0.05", "--frame-width", "0.01", "-o", stl],
                   check=True, capture_output=True, cwd=ctx.source)
    with open(stl, "rb") as f:
        data = f.read()
    count = int(np.frombuffer(data[80:84], dtype="<u4")[0])
    facets = np.frombuffer(data[84:], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
    mesh = solid.data
    assert len(mesh.polygons) == count, (len(mesh.polygons), count)
    corners = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", corners)
    positions = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", positions)
    np.testing.assert_array_equal(positions.reshape(-1, 3)[corners].reshape(-1, 3, 3), facets["v"])
    # Every shell closed: each edge between exactly two faces.
    bm = bmesh.new()
    bm.from_mesh(mesh)
    assert all(edge.is_manifold for edge in bm.edges)
    bm.free()
    options.thickness, options.frame_width = 0, 0


def adds_a_facades_panels_as_anygeo_run_writes_them(ctx):
    facade = "examples/crown-hall/prototype-1.facade"
    bpy.context.scene.cursor.location = (0, 0, 0)
    settings(ctx, facade, 3)  # the panel's generation is the facade's panels' own
    assert bpy.ops.mesh.anygeo_add() == {'FINISHED'}
    got = blender_mesh(bpy.context.active_object)
    cli = ctx.cli_mesh(facade)
    assert len(got["faces"]) == len(cli["faces"]) == 25520, \
        f"{len(got['faces'])} faces, anygeo-run made {len(cli['faces'])}"
    assert np.array_equal(got["positions"], cli["positions"]), "positions differ"
    assert all(np.array_equal(a, b) for a, b in zip(got["faces"], cli["faces"])), "faces differ"
    assert np.array_equal(got["rule"], cli["rule"]), "rules differ"
    assert np.array_equal(got["root"], cli["root"]), "roots differ: each face's is its panel's"
    # Panels of generation 4 and 5 alternate bay by bay.
    assert set(np.unique(got["generation"])) == {4, 5}, np.unique(got["generation"])
    drawn = draw_panel()
    assert ("prop", "generations") not in drawn and ("prop", "frame") not in drawn, drawn
    assert ("operator", "mesh.anygeo_subdivide") not in drawn, drawn
    monkey()
    try:
        bpy.ops.mesh.anygeo_subdivide()
    except RuntimeError as error:
        assert "is a facade, which lays out its own panels" in str(error), str(error)
    else:
        raise AssertionError("a facade subdivided a mesh")


def has_a_property_per_parameter_with_its_range_whose_changes_run_as_defines(ctx):
    # A declared range, a default one, and a parameter computed from another; Q12 alone, so the
    # monkey's triangles stay start faces.
    ranged = ctx.path("ranged.rules")
    with open(ranged, "w") as f:
        f.write("param w1 = 0.6 in 0.25 .. 0.75\nparam w2 = w1 / 2\n"
                f'import Q12 from "{ctx.source}/rules/lib/q12.rules" (w1 = w1, w2 = w2)\n')
    head = monkey()
    write_obj(head, ctx.path("monkey.obj"), range(len(head.data.polygons)))
    settings(ctx, ranged, 1)
    values = bpy.context.scene.anygeo_params
    properties = values.bl_rna.properties
    params = anygeo().compile_file(ranged).params
    assert [p.name for p in params] == ["w1", "w2"]
    for param in params:
        prop = properties["p_" + param.name]
        assert getattr(values, "p_" + param.name) == prop.default == np.float32(param.value), param.name
        assert (prop.hard_min, prop.hard_max) == (np.float32(param.min), np.float32(param.max)), param.name
    assert (properties["p_w1"].hard_min, properties["p_w1"].hard_max) == (0.25, 0.75)
    values.p_w1 = 0.9
    assert values.p_w1 == 0.75, "a slider goes past its range"
    drawn = draw_panel()
    for item in (("prop", "filepath"), ("prop", "generations"), ("prop", "p_w1"), ("prop", "p_w2"),
                 ("prop", "frame"), ("operator", "anygeo.reload"), ("operator", "mesh.anygeo_subdivide"),
                 ("operator", "mesh.anygeo_add")):
        assert item in drawn, (item, drawn)

    # Only the moved parameter is passed, so that w2 follows it as with -D, and its slider shows it.
    values.p_w1 = 0.5
    assert values.p_w2 == np.float32(0.25), values.p_w2
    assert bpy.ops.mesh.anygeo_subdivide() == {'FINISHED'}
    cli = ctx.cli_mesh(ranged, "-g", "1", "--start", ctx.path("monkey.obj"), "-D", "w1=0.5")
    assert (cli["rule"] == -1).any() and (cli["rule"] == 0).any()
    assert_same_mesh(bpy.context.active_object, cli, 1, ["Q12"])
    assert bpy.context.active_object.data.materials[1].name == "anygeo start shape"

    # A reload keeps the moved value, and w2 still follows it.
    assert bpy.ops.anygeo.reload() == {'FINISHED'}
    values = bpy.context.scene.anygeo_params
    assert (values.p_w1, values.p_w2) == (0.5, np.float32(0.25))
    # A computed parameter set by hand stays where it was put; set back to the file's value, it follows again.
    values.p_w2 = 0.1
    values.p_w1 = 0.4
    assert (values.p_w1, values.p_w2) == (np.float32(0.4), np.float32(0.1))
    program = sys.modules["anygeo_blender"].settings.compile_program(bpy.context.scene)
    assert [p.value for p in program.params] == [np.float32(0.4), np.float32(0.1)]
    values.p_w2 = values.bl_rna.properties["p_w2"].default
    assert values.p_w2 == np.float32(0.2), "w2 set to the file's value follows w1 again"
    # Another file brings its own.
    settings(ctx, SUB43, 1)
    assert bpy.context.scene.anygeo_params.p_w1 == np.float32(0.66)


def draws_its_chances_from_the_panels_seed_as_anygeo_run_does(ctx):
    # A cell splits by chance, or is carried as it is.
    chance = ctx.path("chance.rules")
    with open(chance, "w") as f:
        f.write("rule Cell <A B C D> when random < 0.6 {\n"
                "  node ab = mid(A, B)  node bc = mid(B, C)  node cd = mid(C, D)  node da = mid(D, A)\n"
                "  node m = centroid(A, B, C, D)\n"
                "  face A ab m da  face ab B bc m  face m bc C cd  face da m cd D\n}\n")
    settings(ctx, chance, 4)
    assert ("prop", "seed") in draw_panel(), draw_panel()
    meshes = {}
    for seed in (0, 7):
        bpy.context.scene.anygeo.seed = seed
        assert bpy.ops.mesh.anygeo_add() == {'FINISHED'}
        got = blender_mesh(bpy.context.active_object)
        cli = ctx.cli_mesh(chance, "-g", "4", "--seed", str(seed))
        assert np.array_equal(got["positions"], cli["positions"]), f"seed {seed}: positions differ"
        assert all(np.array_equal(a, b) for a, b in zip(got["faces"], cli["faces"])), f"seed {seed}: faces differ"
        assert np.array_equal(got["rule"], cli["rule"]), f"seed {seed}: rules differ"
        meshes[seed] = got
    assert len(meshes[0]["faces"]) != len(meshes[7]["faces"]) or not np.array_equal(
        meshes[0]["positions"], meshes[7]["positions"]), "another seed made the same choices"


def reports_a_rule_files_error_with_the_clis_text_and_a_run_past_the_face_limit(ctx):
    bad = ctx.path("bad.rules")
    with open(bad, "w") as f:
        f.write("param w = 0.5\nrule Q { node A = lerp(P0, P1, w) face (P0 A P3) }\n")
    expected = ctx.cli(bad, "-g", "1", fails=True).strip()
    monkey()
    settings(ctx, bad, 1)
    for operator in (bpy.ops.mesh.anygeo_subdivide, bpy.ops.mesh.anygeo_add, bpy.ops.anygeo.reload):
        objects = len(bpy.data.objects)
        try:
            operator()
        except RuntimeError as error:
            report = str(error).strip()
        else:
            raise AssertionError(f"{operator.idname()} did not fail")
        assert report == "Error: " + expected, \
            f"{operator.idname()} reported:\n{report}\nanygeo-run printed:\n{expected}"
        assert len(bpy.data.objects) == objects, "a failed run added an object"

    # A run past the panel's face limit is refused before any work, also as a report.
    settings(ctx, SUB43, 7)
    bpy.context.scene.anygeo.max_faces = 1000
    try:
        bpy.ops.mesh.anygeo_add()
    except RuntimeError as error:
        assert str(error).strip() == "Error: generation 7 has 190,696 faces, more than the limit of 1,000", str(error)
    else:
        raise AssertionError("a run past the face limit went ahead")


CHECKS = {"".join(word.capitalize() for word in f.__name__.split("_")): f
          for f in (subdivides_the_whole_monkey_as_anygeo_run_start_does,
                    subdivides_a_moved_turned_and_scaled_object_in_world_coordinates,
                    subdivides_the_faces_selected_in_edit_mode_with_the_panels_parameter_and_frame,
                    adds_the_rule_files_own_start_shape_from_add_mesh,
                    adds_solids_of_the_panels_thickness_and_frame_as_anygeo_run_writes_their_stl,
                    adds_a_facades_panels_as_anygeo_run_writes_them,
                    has_a_property_per_parameter_with_its_range_whose_changes_run_as_defines,
                    draws_its_chances_from_the_panels_seed_as_anygeo_run_does,
                    reports_a_rule_files_error_with_the_clis_text_and_a_run_past_the_face_limit)}


def main():
    check, source, anygeo_run, addon_zip, scratch = sys.argv[sys.argv.index("--") + 1:]
    try:
        os.makedirs(scratch, exist_ok=True)
        assert bpy.ops.preferences.addon_install(filepath=addon_zip, overwrite=True) == {'FINISHED'}
        module = addon_utils.enable("anygeo_blender", default_set=True, handle_error=None)
        assert module is not None, "the add-on does not enable"
        assert os.path.dirname(module.__file__).startswith(os.environ["BLENDER_USER_SCRIPTS"]), module.__file__
        for obj in list(bpy.data.objects):  # the factory scene's cube, camera and light
            if obj.type == 'MESH':
                bpy.data.objects.remove(obj)
        CHECKS[check](Context(source, anygeo_run, scratch))
    except Exception:
        traceback.print_exc()
        sys.exit(1)
    print(f"{check}: passed")


main()
