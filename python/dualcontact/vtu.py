"""The named data arrays of a .vtu file as lists of numbers: ASCII, or
binary as deal.II writes it (base64 of a zlib-compressed block list whose
header gives the block count and the compressed sizes)."""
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


def arrays(path):
    text = open(path).read()
    found = {}
    for match in re.finditer(r"<DataArray([^>]*)>(.*?)</DataArray>", text, re.S):
        attributes, body = match.group(1), match.group(2).strip()
        name = re.search(r'Name="([^"]*)"', attributes)
        kind = re.search(r'type="([^"]*)"', attributes)
        fmt = FORMATS.get(kind.group(1) if kind else "Float64", "d")
        values = _binary(body, fmt) if 'format="binary"' in attributes else [float(v) for v in body.split()]
        found[name.group(1) if name else ""] = values
    return found
