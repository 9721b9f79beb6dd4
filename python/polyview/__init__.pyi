from ._polyview import Renderer as Renderer, __version__ as __version__, compare as compare
from ._polyview import contact_sheet as contact_sheet, read_image as read_image, validate as validate, write_image as write_image
from .errors import InputError as InputError, PolyviewError as PolyviewError, RuntimeFailure as RuntimeFailure
