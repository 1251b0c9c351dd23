"""A run's mesh as a new Blender object: its faces, the face attributes anygeo_rule, anygeo_root and
anygeo_generation (the generation each face was made in), and a material per rule."""

import bpy
import numpy as np

from . import colors

# The module marks start faces that no rule replaced with the largest uint32; as a Blender int, -1.
_START = np.uint32(0xFFFFFFFF)


class Shells:
    """A mesh's faces as the closed shells anygeo-run's STL holds (Mesh.solid), in new_object's terms:
    each triangle a face, with the rule, root and generation of the face it is of."""

    def __init__(self, mesh, solid):
        self.positions = solid.positions
        self.face_sizes = np.full(len(solid.triangles), 3, dtype=np.uint8)
        self.face_corners = solid.triangles.ravel()
        self.face_starts = np.arange(len(solid.triangles), dtype=np.uint64) * 3
        self.rule = mesh.rule[solid.face]
        self.root = mesh.root[solid.face]
        self.generation_made = mesh.generation_made[solid.face]
        self.rule_names = mesh.rule_names
        self.generation = mesh.generation
        self.solid = solid

    def __len__(self):
        return len(self.face_sizes)


def _face_attribute(mesh, name, values):
    attribute = mesh.attributes.new(name=name, type='INT', domain='FACE')
    attribute.data.foreach_set("value", np.ascontiguousarray(values, dtype=np.int32))


def new_object(context, result, name, matrix_world, in_world):
    """Links a new object holding `result` (an anygeo.Mesh, in world coordinates if `in_world`, else
    in the object's own) to the active collection with `matrix_world`, selects it and makes it active."""
    positions = np.asarray(result.positions, dtype=np.float32)
    if in_world:
        inverse = np.linalg.inv(np.array(matrix_world, dtype=np.float64))
        if not np.array_equal(inverse, np.identity(4)):
            positions = (positions @ inverse[:3, :3].T + inverse[:3, 3]).astype(np.float32)
    sizes = np.asarray(result.face_sizes)
    rule = np.asarray(result.rule)

    mesh = bpy.data.meshes.new(name)
    # foreach_set on arrays of the property's own type copies them in one go.
    mesh.vertices.add(len(positions))
    mesh.vertices.foreach_set("co", np.ascontiguousarray(positions).ravel())
    mesh.loops.add(len(result.face_corners))
    mesh.loops.foreach_set("vertex_index", np.asarray(result.face_corners, dtype=np.int32))
    mesh.polygons.add(len(sizes))
    mesh.polygons.foreach_set("loop_start", np.asarray(result.face_starts, dtype=np.int32))
    # Blender 3.4 stores each face's size; later versions derive it from the next face's start.
    if not bpy.types.MeshPolygon.bl_rna.properties["loop_total"].is_readonly:
        mesh.polygons.foreach_set("loop_total", sizes.astype(np.int32))
    mesh.update(calc_edges=True)

    _face_attribute(mesh, "anygeo_rule", rule.view(np.int32))
    _face_attribute(mesh, "anygeo_root", np.asarray(result.root))
    _face_attribute(mesh, "anygeo_generation", np.asarray(result.generation_made))

    for index, rule_name in enumerate(result.rule_names):
        mesh.materials.append(colors.material(rule_name, index))
    slot = rule.astype(np.int32)
    unmatched = rule == _START
    if unmatched.any():
        mesh.materials.append(colors.material(colors.START_NAME, None))
        slot[unmatched] = len(result.rule_names)
    mesh.polygons.foreach_set("material_index", slot)

    obj = bpy.data.objects.new(name, mesh)
    obj.matrix_world = matrix_world
    context.collection.objects.link(obj)
    for other in context.selected_objects:
        other.select_set(False)
    obj.select_set(True)
    context.view_layer.objects.active = obj
    return obj
