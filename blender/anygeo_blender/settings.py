"""The panel's settings, kept in the scene: the rule file, the generation, the frame, a face limit,
the seed `random` draws from, and one property per `param` of the file, made when the file is read
(Blender's properties are declared on a class, so each file gets a class of its own with its parameters' ranges).

A parameter the user sets is passed to the run as `-D` passes it; the others follow the file, so a
parameter computed from a set one (`param w2 = w1 / 2`) shows the value the run gives it. Setting a
parameter back to the file's value lets it follow again."""

import json
import os

import bpy

from . import module

# Parameter names become attributes with this prefix, clear of Blender's own (`name`, `rna_type`).
_PREFIX = "p_"
_params_class = None
# True while the add-on itself writes the parameters' properties, whose updates are then not the user's.
_writing = False


def rule_path(scene):
    if not scene.anygeo.filepath:
        raise FileNotFoundError("no rule file: choose one in the 3D view's sidebar, tab anygeo")
    path = bpy.path.abspath(scene.anygeo.filepath)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such file")
    return path


def is_facade(scene):
    """A .facade file lays out panels of rule files, each at its own generation: the panel's
    generation and frame do not apply to it."""
    return scene.anygeo.filepath.endswith(".facade")


def _set_by_user(scene):
    return set(json.loads(scene.anygeo.params_set or "[]"))


def _defines(scene):
    """The parameters the user set, by name: what the run passes as -D."""
    values = param_values(scene)
    return {name: values[name] for name in _set_by_user(scene) if name in values}


def compile_program(scene):
    """The rule file compiled with the panel's parameter values; raises what anygeo.compile_file raises."""
    return module.load().compile_file(rule_path(scene), _defines(scene))


def _write_params(scene, values_by_name):
    global _writing
    _writing = True
    try:
        for name, value in values_by_name.items():
            setattr(scene.anygeo_params, _PREFIX + name, value)
    finally:
        _writing = False


def _follow(scene):
    """Shows each parameter the user did not set at the value the run gives it."""
    program = compile_program(scene)
    chosen = _set_by_user(scene)
    _write_params(scene, {p.name: p.value for p in program.params if p.name not in chosen})


def _param_changed(scene, name):
    if _writing:
        return
    chosen = _set_by_user(scene)
    file_value = _params_class.bl_rna.properties[_PREFIX + name].default
    if getattr(scene.anygeo_params, _PREFIX + name) == file_value:
        chosen.discard(name)
    else:
        chosen.add(name)
    scene.anygeo.params_set = json.dumps(sorted(chosen))
    try:
        _follow(scene)
    except Exception:  # the operators report the error when they compile the file
        pass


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
                                   update=lambda self, context: _param_changed(context.scene, param.name),
                                   description=f"param {param.name} (the file's value: {param.default:g})")


def _kept_values(scene, path):
    """The values to keep from before a reload, by name: those the user set, if the file is the same
    (they are stored in the scene, so an opened .blend has them too)."""
    stored = scene.get("anygeo_params")
    if stored is None or scene.anygeo.params_file != path:
        return {}
    return {name: stored[_PREFIX + name] for name in _set_by_user(scene) if _PREFIX + name in stored.keys()}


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
    kept = {name: value for name, value in kept.items()
            if any(p.name == name and p.min <= value <= p.max for p in params)}
    scene.anygeo.params_set = json.dumps(sorted(kept))
    scene.anygeo.params_file = path
    _write_params(scene, {p.name: kept.get(p.name, p.value) for p in params})
    _follow(scene)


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
                                       description="the .rules file to run, or a .facade of panels")
    generations: bpy.props.IntProperty(name="Generation", default=3, min=0, max=24, soft_max=8,
                                       description="how many times the rules are applied")
    frame: bpy.props.EnumProperty(
        name="Frame", default='FACE',
        items=[('FACE', "Face", "each selected face in its own frame, relief along its normal"),
               ('WORLD', "World", "world coordinates, relief along z for every face")])
    # The file the parameters' values belong to, and those of them the user set (a JSON list).
    params_file: bpy.props.StringProperty(options={'HIDDEN'})
    params_set: bpy.props.StringProperty(options={'HIDDEN'})
    max_faces: bpy.props.IntProperty(name="Face limit", default=5_000_000, min=1,
                                     description="refuse runs that would make more faces, before any work")
    # Solids to print (anygeo-run's --solid and --frame-width): 0 leaves the faces surfaces.
    thickness: bpy.props.FloatProperty(name="Thickness", default=0, min=0, soft_max=1, precision=3,
                                       description="each face a closed shell this thick behind it, for printing "
                                                   "(0: faces of no thickness)")
    frame_width: bpy.props.FloatProperty(name="Frame", default=0, min=0, soft_max=1, precision=3,
                                         description="with a thickness: each face a frame this wide around an "
                                                     "opening (0: whole faces)")
    seed: bpy.props.IntProperty(name="Seed", default=0, min=0,
                                description="what `random` draws from (--seed): the same seed gives the same "
                                            "faces, another seed other choices")
