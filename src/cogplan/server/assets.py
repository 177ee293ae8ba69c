"""py_trees' JavaScript viewer (the py-trees-js package), read out of its Qt resource module without PyQt5."""

from __future__ import annotations

import ast
import functools
import importlib.util
import struct
import zlib
from pathlib import Path

from cogplan.errors import BackendUnavailable

# py-trees-js ships its JavaScript and CSS only inside resources.py, compiled by Qt's rcc.
_RESOURCE_MODULE = "resources.py"
_LITERALS = ("qt_resource_data", "qt_resource_name", "qt_resource_struct_v2")
_MEDIA_TYPES = {".js": "text/javascript", ".css": "text/css", ".html": "text/html", ".png": "image/png",
                ".svg": "image/svg+xml"}

# rcc's tree (format 2): one 22-byte entry a node; these are its flags.
_ENTRY_SIZE = 22
_COMPRESSED_ZLIB = 0x01
_DIRECTORY = 0x02
_COMPRESSED_ZSTD = 0x04


class ViewerUnavailable(BackendUnavailable):
    """py-trees-js, which draws the live page's tree, is not installed or its files cannot be read."""

    kind = "viewer_unavailable"


def viewer_asset(path: str) -> tuple[bytes, str] | None:
    """A viewer file and its media type, by the path the page names it ("js/py_trees-0.6.js"),
    with or without the leading "js/"; None for a file py-trees-js does not have."""
    files = _viewer_files()
    path = path.lstrip("/")
    content = files.get(path, files.get("js/" + path))
    if content is None:
        return None
    return content, _MEDIA_TYPES.get(Path(path).suffix, "application/octet-stream")


def viewer_asset_names() -> list[str]:
    """Every file of the viewer, sorted: "js/py_trees-0.6.js", "js/jointjs/joint-3.0.4.min.js", …"""
    return sorted(_viewer_files())


@functools.cache
def _viewer_files() -> dict[str, bytes]:
    resources = _resource_module()
    try:
        literals = _read_literals(resources.read_text(encoding="utf-8"))
        return _unpack_rcc(*(literals[name] for name in _LITERALS))
    except (OSError, SyntaxError, ValueError, KeyError, struct.error, zlib.error) as error:
        raise ViewerUnavailable(f"the py-trees-js viewer in {resources} cannot be read ({error}); "
                                "reinstall it with `pip install --force-reinstall py-trees-js`") from None


def _resource_module() -> Path:
    """resources.py of py-trees-js, found without importing the package (its __init__ needs PyQt5)."""
    spec = importlib.util.find_spec("py_trees_js")
    for folder in (spec.submodule_search_locations or []) if spec else []:
        path = Path(folder) / _RESOURCE_MODULE
        if path.is_file():
            return path
    raise ViewerUnavailable("py-trees-js, which draws the live tree, is not installed: `pip install py-trees-js`")


def _read_literals(source: str) -> dict[str, bytes]:
    """The module's top-level byte-string assignments named in _LITERALS, evaluated as literals only."""
    found = {}
    for node in ast.parse(source).body:
        if (isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name)
                and node.targets[0].id in _LITERALS):
            value = ast.literal_eval(node.value)
            if not isinstance(value, bytes):
                raise ValueError(f"{node.targets[0].id} is not a byte string")
            found[node.targets[0].id] = value
    missing = [name for name in _LITERALS if name not in found]
    if missing:
        raise ValueError(f"no {', '.join(missing)}")
    return found


def _unpack_rcc(data: bytes, names: bytes, tree: bytes) -> dict[str, bytes]:
    """Walk rcc's tree from the root entry: directories name a run of child entries, files an offset in `data`."""
    def name_at(offset: int) -> str:
        (length,) = struct.unpack_from(">H", names, offset)
        return names[offset + 6:offset + 6 + 2 * length].decode("utf-16-be")  # after the length and a hash

    files: dict[str, bytes] = {}

    def walk(index: int, prefix: str) -> None:
        base = index * _ENTRY_SIZE
        name_offset, flags = struct.unpack_from(">IH", tree, base)
        path = prefix + name_at(name_offset) if index else ""
        if flags & _DIRECTORY:
            count, first = struct.unpack_from(">II", tree, base + 6)
            for child in range(first, first + count):
                walk(child, path + "/" if path else "")
            return
        (data_offset,) = struct.unpack_from(">I", tree, base + 10)  # after the country and language codes
        (size,) = struct.unpack_from(">I", data, data_offset)
        blob = data[data_offset + 4:data_offset + 4 + size]
        if flags & _COMPRESSED_ZSTD:
            raise ValueError(f"{path} is zstd-compressed, which this reader does not unpack")
        files[path] = zlib.decompress(blob[4:]) if flags & _COMPRESSED_ZLIB else blob  # 4 bytes: unpacked size

    walk(0, "")
    return files
