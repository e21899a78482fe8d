"""The named data arrays of a VTK XML file (.vtu, .vti) as lists of numbers:
ASCII; binary as deal.II writes it (base64 of a zlib-compressed block list
whose header gives the block count and the compressed sizes); or binary
uncompressed as the half-space's surface.vti is (one base64 stream of the
byte count, of the file's header_type, then the values)."""
import base64
import re
import struct
import zlib

FORMATS = {"Float64": "d", "Float32": "f", "Int64": "q", "Int32": "i", "UInt32": "I", "UInt8": "B"}


def _binary(body, fmt):
    def header(length):
        return base64.b64decode(body[:4 * ((length + 2) // 3)])[:length]
    blocks = struct.unpack("<I", header(4))[0]
    length = (3 + blocks) * 4
    sizes = struct.unpack(f"<{3 + blocks}I", header(length))[3:]
    data = base64.b64decode(body[4 * ((length + 2) // 3):])
    raw, at = b"", 0
    for size in sizes:
        raw += zlib.decompress(data[at:at + size])
        at += size
    return list(struct.unpack(f"<{len(raw) // struct.calcsize(fmt)}{fmt}", raw))


def _uncompressed(body, fmt, header_type):
    raw = base64.b64decode(body)
    width = 8 if header_type == "UInt64" else 4
    size = struct.unpack("<Q" if width == 8 else "<I", raw[:width])[0]
    data = raw[width:width + size]
    if len(data) != size:
        raise ValueError(f"a binary array holds {len(data)} bytes, its header says {size}")
    return list(struct.unpack(f"<{size // struct.calcsize(fmt)}{fmt}", data))


def arrays(path):
    text = open(path).read()
    root = re.search(r"<VTKFile([^>]*)>", text)
    compressed = root is not None and "compressor=" in root.group(1)
    header_type = re.search(r'header_type="([^"]*)"', root.group(1)) if root else None
    found = {}
    for match in re.finditer(r"<DataArray([^>]*)>(.*?)</DataArray>", text, re.S):
        attributes, body = match.group(1), match.group(2).strip()
        name = re.search(r'Name="([^"]*)"', attributes)
        kind = re.search(r'type="([^"]*)"', attributes)
        fmt = FORMATS.get(kind.group(1) if kind else "Float64", "d")
        if 'format="binary"' not in attributes:
            values = [float(v) for v in body.split()]
        elif compressed:
            values = _binary(body, fmt)
        else:
            values = _uncompressed(body, fmt, header_type.group(1) if header_type else "UInt32")
        found[name.group(1) if name else ""] = values
    return found
