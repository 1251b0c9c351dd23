"""The panel's settings, kept in the scene: the rule file, the generation, the frame, a face limit,
and one property per `param` of the file, made when the file is read (Blender's properties are
declared on a class, so each file gets a class of its own with its parameters' ranges)."""

import os

import bpy

from . import module

# Parameter names become attributes with this prefix, clear of Blender's own (`name`, `rna_type`).
_PREFIX = "p_"
_params_class = None


def rule_path(scene):
    if not scene.anygeo.filepath:
        raise FileNotFoundError("no rule file: choose one in the 3D view's sidebar, tab anygeo")
    path = bpy.path.abspath(scene.anygeo.filepath)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such file")
    return path


def compile_program(scene):
    """The rule file compiled with the panel's parameter values; raises what anygeo.compile_file raises."""
    anygeo = module.load()
    path = rule_path(scene)
    program = anygeo.compile_file(path)
    file_values = {p.name: p.value for p in program.params}
    # Only the parameters the user changed, so that those computed from them follow as with -D.
    defines = {name: value for name, value in param_values(scene).items()
               if name in file_values and value != file_values[name]}
    return anygeo.compile_file(path, defines) if defines else program


def param_values(scene):
    values = getattr(scene, "anygeo_params", None)
    if values is None or _params_class is None:
        return {}
    return {key[len(_PREFIX):]: getattr(values, key) for key in _params_class.__annotations__}


def param_keys():
    return list(_params_class.__annotations__) if _params_class else []


def _float_property(param):
    # The default is the file's value, so that Blender's "Reset to Default" goes back to it.
    return bpy.props.FloatProperty(name=param.name, default=param.value, min=param.min, max=param.max,
                                   precision=3, step=1,
                                   description=f"param {param.name} (the file's value: {param.default:g})")


def _kept_values(scene, path):
    """The values to keep from before a reload: those the user moved off the file's value, if the
    file is the same (all the stored ones after opening a .blend, whose file values are unknown)."""
    stored = scene.get("anygeo_params")
    if stored is None or scene.anygeo.params_file != path:
        return {}
    file_values = {key: _params_class.bl_rna.properties[key].default for key in param_keys()}
    return {key: stored[key] for key in stored.keys() if stored[key] != file_values.get(key)}


def read_params(scene):
    """Makes the properties of the rule file's parameters, keeping values the user set that are still
    in range. Raises what anygeo.compile_file raises, leaving the old properties."""
    global _params_class
    path = rule_path(scene)
    params = module.load().compile_file(path).params
    kept = _kept_values(scene, path)
    forget_params()
    annotations = {_PREFIX + p.name: _float_property(p) for p in params}
    _params_class = type("ANYGEO_PG_params", (bpy.types.PropertyGroup,), {"__annotations__": annotations})
    bpy.utils.register_class(_params_class)
    bpy.types.Scene.anygeo_params = bpy.props.PointerProperty(type=_params_class)
    values = scene.anygeo_params
    for p in params:
        value = kept.get(_PREFIX + p.name)
        setattr(values, _PREFIX + p.name, value if value is not None and p.min <= value <= p.max else p.value)
    scene.anygeo.params_file = path


def forget_params():
    global _params_class
    if _params_class is not None:
        del bpy.types.Scene.anygeo_params
        bpy.utils.unregister_class(_params_class)
        _params_class = None


def _refresh_params(scene):
    try:
        read_params(scene)
    except Exception:  # the operators report the error when they compile the file
        forget_params()


def _file_changed(self, context):
    _refresh_params(context.scene)


@bpy.app.handlers.persistent
def params_after_load(_):
    """An opened .blend's rule file gets its parameters' properties back (the values saved in the
    file are kept: they are stored under the same names)."""
    if bpy.context.scene.anygeo.filepath:
        _refresh_params(bpy.context.scene)


class ANYGEO_PG_settings(bpy.types.PropertyGroup):
    filepath: bpy.props.StringProperty(name="Rule file", subtype='FILE_PATH', update=_file_changed,
                                       description="the .rules file to run")
    generations: bpy.props.IntProperty(name="Generation", default=3, min=0, max=24, soft_max=8,
                                       description="how many times the rules are applied")
    frame: bpy.props.EnumProperty(
        name="Frame", default='FACE',
        items=[('FACE', "Face", "each selected face in its own frame, relief along its normal"),
               ('WORLD', "World", "world coordinates, relief along z for every face")])
    # The file the parameters' values belong to.
    params_file: bpy.props.StringProperty(options={'HIDDEN'})
    max_faces: bpy.props.IntProperty(name="Face limit", default=5_000_000, min=1,
                                     description="refuse runs that would make more faces, before any work")
