"""The start shape from a mesh object's selected faces, as the arrays `program.run(start=...)` takes."""

import numpy as np


def _array(collection, attribute, dtype, count):
    values = np.empty(count, dtype=dtype)
    collection.foreach_get(attribute, values)
    return values


def start_shape(obj):
    """(positions in world coordinates, face sizes, face corners) of the selected faces (all faces
    when none is selected), with only the vertices they use, in the mesh's order. World coordinates,
    so that the relief has the size the faces have on screen, whatever the object's scale."""
    if obj.mode == 'EDIT':
        obj.update_from_editmode()
    mesh = obj.data
    faces = len(mesh.polygons)
    selected = _array(mesh.polygons, "select", bool, faces)
    if not selected.any():
        selected[:] = True
    sizes = _array(mesh.polygons, "loop_total", np.int32, faces)
    corners = _array(mesh.loops, "vertex_index", np.int32, len(mesh.loops))
    # Blender keeps each face's loops together, in face order, so a mask per loop picks the faces'.
    corners = corners[np.repeat(selected, sizes)]
    used, corners = np.unique(corners, return_inverse=True)
    local = _array(mesh.vertices, "co", np.float32, 3 * len(mesh.vertices)).reshape(-1, 3)[used]
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    world = local @ matrix[:3, :3].T + matrix[:3, 3]
    return world.astype(np.float32), sizes[selected], corners.astype(np.uint32)
