"""The 3D view's sidebar tab "anygeo", the Add > Mesh entry and the edit mode's Face menu entry."""

import bpy

from . import operators, settings


class ANYGEO_PT_panel(bpy.types.Panel):
    bl_label = "anygeo"
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "anygeo"

    def draw(self, context):
        layout = self.layout
        options = context.scene.anygeo
        row = layout.row(align=True)
        row.prop(options, "filepath", text="")
        row.operator(operators.ANYGEO_OT_reload.bl_idname, text="", icon='FILE_REFRESH')
        # A facade sets each panel's generation and place itself: it is added, never a subdivision.
        facade = settings.is_facade(context.scene)
        if not facade:
            layout.prop(options, "generations")
        keys = settings.param_keys()
        if keys:
            box = layout.box()
            for key in keys:
                box.prop(context.scene.anygeo_params, key)
        elif options.filepath and not facade:
            layout.label(text="Reload to read the file's parameters", icon='INFO')
        if not facade:
            layout.prop(options, "frame", expand=True)
        row = layout.row(align=True)
        row.prop(options, "thickness")
        row.prop(options, "frame_width")
        layout.prop(options, "seed")
        layout.prop(options, "max_faces")
        if not facade:
            layout.operator(operators.ANYGEO_OT_subdivide.bl_idname, icon='MOD_SUBSURF')
        layout.operator(operators.ANYGEO_OT_add.bl_idname, text="Add facade" if facade else "Add start shape",
                        icon='ADD')


def add_menu_entry(self, context):
    self.layout.operator(operators.ANYGEO_OT_add.bl_idname, icon='MOD_SUBSURF')


def face_menu_entry(self, context):
    self.layout.operator(operators.ANYGEO_OT_subdivide.bl_idname, icon='MOD_SUBSURF')
