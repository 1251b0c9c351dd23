"""The README's picture of the add-on: Blender's monkey, every face subdivided by Subdivision 43 to
generation 3 in its own frame, coloured by the materials the add-on makes per rule, rendered with
Workbench (which renders without a display). scripts/pictures runs it:
    blender -b --factory-startup --python-exit-code 1 --python blender/picture.py -- build/blender OUT.png
"""

import math
import os
import sys

import addon_utils
import bpy
from mathutils import Vector

addon_folder, out = sys.argv[sys.argv.index("--") + 1:]
sys.path.insert(0, os.path.abspath(addon_folder))
assert addon_utils.enable("anygeo_blender", default_set=True, handle_error=None) is not None

scene = bpy.context.scene
for obj in list(bpy.data.objects):
    if obj.type == 'MESH':
        bpy.data.objects.remove(obj)
bpy.ops.mesh.primitive_monkey_add(rotation=(0, 0, math.radians(20)))
head = bpy.context.active_object
scene.anygeo.filepath = os.path.abspath("rules/q12_t9_p2_o10.rules")
scene.anygeo.generations = 3
assert bpy.ops.mesh.anygeo_subdivide() == {'FINISHED'}
head.hide_render = True

camera = scene.camera
camera.location = (2.4, -6.4, 1.6)
camera.rotation_euler = (Vector((0, 0, 0.05)) - camera.location).to_track_quat('-Z', 'Y').to_euler()
camera.data.lens = 70
scene.render.engine = 'BLENDER_WORKBENCH'
shading = scene.display.shading
shading.light = 'STUDIO'
shading.color_type = 'MATERIAL'
shading.show_cavity = True
shading.show_object_outline = False
scene.render.film_transparent = False
scene.render.resolution_x, scene.render.resolution_y = 1000, 750
scene.render.image_settings.compression = 100
scene.world.color = (1, 1, 1)  # white, as the project's own pictures
scene.render.resolution_percentage = 100
scene.render.filepath = os.path.abspath(out)
bpy.ops.render.render(write_still=True)
