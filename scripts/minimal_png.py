"""An 8-bit RGB PNG writer in the standard library alone (zlib, struct), for the scripts that
generate the example scenes' textures (data/scenes/*/make_*.py)."""
import struct
import zlib


def png(path, width, height, pixel):
    """Writes path: width x height, pixel(x, y) -> (r, g, b) codes 0-255, rows from the top."""
    raw = b"".join(b"\x00" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
