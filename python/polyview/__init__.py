"""polyview for Python: scripted sweeps and figure studies without a process per frame.

    import polyview
    with polyview.Renderer() as r:
        rgba = r.render("scenes/singh_two_cameras.json", overrides={"/output/width": 320})

Renderer keeps one GL context, its shaders and the last scene's meshes warm; render() returns
the frame as the CLI's float EXR holds it (linear premultiplied RGBA, float32, (h, w, 4)).
Module functions: read_image, write_image, compare, validate, contact_sheet. Errors: InputError (bad input,
with file, place and message) and RuntimeFailure (the rest). See docs/PYTHON.md.
"""

from .errors import InputError, PolyviewError, RuntimeFailure
from ._polyview import Renderer, __version__, compare, contact_sheet, read_image, validate, write_image

__all__ = ["Renderer", "compare", "contact_sheet", "read_image", "write_image", "validate", "InputError", "RuntimeFailure",
           "PolyviewError", "__version__"]
