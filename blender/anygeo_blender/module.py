"""The anygeo module the add-on runs: the package `anygeo/` that the build copies beside these files,
so that installing the add-on is one step and its module is the one built from the same sources."""

import importlib
import os
import sys

_folder = os.path.dirname(os.path.abspath(__file__))
_failure = None


def load():
    """Returns the module, or raises ImportError saying why this Blender cannot load it."""
    global _failure
    if "anygeo" in sys.modules:
        return sys.modules["anygeo"]
    if _failure:
        raise ImportError(_failure)
    # Only for the import: the add-on's own files would otherwise become top-level modules.
    sys.path.insert(0, _folder)
    try:
        return importlib.import_module("anygeo")
    except ImportError as error:
        if not os.path.isdir(os.path.join(_folder, "anygeo")):
            _failure = (f"the add-on in {_folder} has no anygeo/ beside it: install the zip that the "
                        f"build makes, build/blender/anygeo_blender.zip")
        else:
            _failure = (f"anygeo's module does not load in this Blender ({error}): it is built for "
                        f"Debian's Python 3.11 with numpy, and this Blender runs Python {sys.version.split()[0]}")
        raise ImportError(_failure) from None
    finally:
        sys.path.remove(_folder)
