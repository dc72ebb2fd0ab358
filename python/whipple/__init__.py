"""The Whipple bicycle model (docs/python.md): the C++ library's bindings, whipple._whipple,
whose names are all here; `python3 -m whipple ARGS` runs the whipple command."""

from whipple._whipple import *  # noqa: F401,F403 (the module's functions and classes)
from whipple._whipple import __doc__, __version__  # noqa: F401
