"""The Whipple bicycle model (docs/python.md): the C++ library's bindings, whipple._whipple,
whose names are all here; `python3 -m whipple ARGS` runs the whipple command.

Installed from a wheel, the package holds whipple's data (share/whipple: the measured
bicycles, the reference values, the animation viewer; in the build tree, share links to the
build's); found through importlib.resources, it is what WHIPPLE_SHARE_DIR names unless that is
set already (docs/python.md, "With pip")."""

import importlib.resources as _resources
import os as _os

_share = _resources.files(__name__) / "share" / "whipple"
if _share.is_dir() and not _os.environ.get("WHIPPLE_SHARE_DIR"):
    _os.environ["WHIPPLE_SHARE_DIR"] = str(_share)

from whipple._whipple import *  # noqa: E402,F401,F403 (the module's functions and classes)
from whipple._whipple import __doc__, __version__  # noqa: E402,F401


def _picklable(name):
    """The function `name` of whipple._whipple as a Python function of this module, so that it
    pickles by its name (multiprocessing's Pool.map sends its function so); a pybind11
    function itself does not pickle."""
    import functools

    function = getattr(_whipple, name)

    @functools.wraps(function)
    def call(*args, **kwargs):
        return function(*args, **kwargs)

    call.__module__ = __name__
    call.__qualname__ = name
    return call


from whipple import _whipple  # noqa: E402

for _name in dir(_whipple):
    if type(getattr(_whipple, _name)).__name__ == "builtin_function_or_method":
        globals()[_name] = _picklable(_name)
del _name
