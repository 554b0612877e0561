"""Reading network descriptions: a strict, located YAML loader and the validator.

:func:`load_document` is the entry point; :func:`load_located` is the YAML
layer underneath (duplicate keys rejected, line of every key recorded).
"""

from .document import MAPPING_FILE, Document, load_document, network_ends
from .strict_yaml import format_path, load_located, parse_path

__all__ = ["Document", "load_document", "network_ends", "MAPPING_FILE", "load_located",
           "format_path", "parse_path"]
