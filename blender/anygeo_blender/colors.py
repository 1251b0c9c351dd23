"""A material per rule, coloured as `anygeo-run --color-by rule` colours its pictures."""

import bpy

# io/colors.cpp's categories (Tableau's ten, sRGB): rule r takes the r % 9th, start faces the tenth.
_CATEGORIES = [(0.306, 0.475, 0.655), (0.949, 0.557, 0.169), (0.882, 0.341, 0.349), (0.463, 0.718, 0.698),
               (0.349, 0.631, 0.310), (0.929, 0.788, 0.282), (0.690, 0.478, 0.631), (1.000, 0.616, 0.655),
               (0.612, 0.459, 0.373), (0.729, 0.690, 0.675)]
START_NAME = "start shape"


def _linear(c):
    # Blender's colours are scene-linear; the table is what the pictures show.
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def material(rule_name, index):
    """The material of rule `index` (None: start faces), named `anygeo <rule>`; an existing one of
    that name is reused, so the user's edits to it survive the next run."""
    name = f"anygeo {rule_name}"
    found = bpy.data.materials.get(name)
    if found is not None:
        return found
    srgb = _CATEGORIES[9] if index is None else _CATEGORIES[index % 9]
    rgba = (*(_linear(c) for c in srgb), 1.0)
    made = bpy.data.materials.new(name)
    made.diffuse_color = rgba
    made.use_nodes = True
    shader = made.node_tree.nodes.get("Principled BSDF")
    if shader is not None:
        shader.inputs["Base Color"].default_value = rgba
    return made
