"""The operators: subdivide the active mesh's selected faces, add the rule file's own start shape
(or the facade's panels) as a new object, and read the rule file's parameters again."""

import time

import bpy
from mathutils import Matrix

from . import result, selection, settings


def _refuse(operator, error):
    """A report, never a traceback: what the module raises (the file's errors with the CLI's
    file:line:col text, a face limit, a missing file) is the user's to read."""
    operator.report({'ERROR'}, str(error) or type(error).__name__)
    return {'CANCELLED'}


def _run(operator, context, start, frame, name, matrix_world):
    """Runs the panel's rule file from `start` (world coordinates; None: the file's own start shape),
    or its facade (each panel at its own generation), and adds the result as a new object."""
    scene = context.scene
    began = time.perf_counter()
    try:
        program = settings.compile_program(scene)
        if settings.is_facade(scene):
            if start is not None:
                raise ValueError(f"{scene.anygeo.filepath} is a facade, which lays out its own panels: add it "
                                 "(Add > Mesh > anygeo) rather than subdivide a mesh with it")
            mesh = program.run(max_faces=scene.anygeo.max_faces, seed=scene.anygeo.seed)
        else:
            mesh = program.run(scene.anygeo.generations, start=start, frame=frame,
                               max_faces=scene.anygeo.max_faces, seed=scene.anygeo.seed)
        if scene.anygeo.thickness > 0:
            mesh = result.Shells(mesh, mesh.solid(scene.anygeo.thickness, frame=scene.anygeo.frame_width or None))
    except Exception as error:
        return _refuse(operator, error)
    if context.mode != 'OBJECT':
        bpy.ops.object.mode_set(mode='OBJECT')
    obj = result.new_object(context, mesh, name, matrix_world, in_world=start is not None)
    operator.report({'INFO'}, f"{obj.name}: {len(mesh):,} faces of generation {mesh.generation} "
                              f"in {time.perf_counter() - began:.2f} s")
    return {'FINISHED'}


class ANYGEO_OT_subdivide(bpy.types.Operator):
    """Subdivide the selected faces (all when none is) with the rule file, into a new object"""
    bl_idname = "mesh.anygeo_subdivide"
    bl_label = "Subdivide with anygeo"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == 'MESH'

    def execute(self, context):
        source = context.active_object
        start = selection.start_shape(source)
        if len(start[1]) == 0:
            self.report({'ERROR'}, f"{source.name} has no faces")
            return {'CANCELLED'}
        return _run(self, context, start, context.scene.anygeo.frame.lower(), f"{source.name} anygeo",
                    source.matrix_world.copy())


class ANYGEO_OT_add(bpy.types.Operator):
    """Add the rule file's own start shape, subdivided, at the 3D cursor"""
    bl_idname = "mesh.anygeo_add"
    bl_label = "anygeo"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        name = bpy.path.display_name_from_filepath(context.scene.anygeo.filepath) or "anygeo"
        return _run(self, context, None, "face", name, Matrix.Translation(context.scene.cursor.location))


class ANYGEO_OT_reload(bpy.types.Operator):
    """Read the rule file again: its parameters, their ranges and its errors"""
    bl_idname = "anygeo.reload"
    bl_label = "Reload"

    def execute(self, context):
        try:
            settings.read_params(context.scene)
        except Exception as error:
            return _refuse(self, error)
        self.report({'INFO'}, f"{context.scene.anygeo.filepath}: {len(settings.param_keys())} parameters")
        return {'FINISHED'}
