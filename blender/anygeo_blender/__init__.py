"""anygeo in Blender: subdivide a mesh's selected faces with a rule file, or add a rule file's own
start shape, as a new object with the faces' rules and roots as attributes and a material per rule."""

bl_info = {
    "name": "anygeo",
    "description": "Facade ornament by recursive polygon subdivision, with anygeo rule files",
    "author": "anygeo",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > anygeo; Add > Mesh > anygeo; Edit Mode > Face",
    "category": "Add Mesh",
}

import bpy

from . import operators, panel, settings

_classes = (settings.ANYGEO_PG_settings, operators.ANYGEO_OT_subdivide, operators.ANYGEO_OT_add,
            operators.ANYGEO_OT_reload, panel.ANYGEO_PT_panel)


def register():
    for cls in _classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.anygeo = bpy.props.PointerProperty(type=settings.ANYGEO_PG_settings)
    bpy.types.VIEW3D_MT_mesh_add.append(panel.add_menu_entry)
    bpy.types.VIEW3D_MT_edit_mesh_faces.append(panel.face_menu_entry)
    bpy.app.handlers.load_post.append(settings.params_after_load)


def unregister():
    bpy.app.handlers.load_post.remove(settings.params_after_load)
    bpy.types.VIEW3D_MT_edit_mesh_faces.remove(panel.face_menu_entry)
    bpy.types.VIEW3D_MT_mesh_add.remove(panel.add_menu_entry)
    settings.forget_params()
    del bpy.types.Scene.anygeo
    for cls in reversed(_classes):
        bpy.utils.unregister_class(cls)
