#!/usr/bin/python3
"""Check that each PATH:WIDTHxHEIGHT is a whole, valid PNG of that size:
the signature, every chunk's CRC, IHDR first and IEND last, and the image
data inflating to exactly height rows of 1 + width * bytes-per-pixel bytes
(the filter byte and the pixels). One line per bad file, exit 1."""
import struct
import sys
import zlib

CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}


def check(path, want_w, want_h):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return "not a PNG signature"
    pos, chunks, idat = 8, [], b""
    while pos < len(data):
        if pos + 12 > len(data):
            return "truncated chunk at byte %d" % pos
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        if pos + 12 + n > len(data):
            return "truncated chunk at byte %d" % pos
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        if zlib.crc32(kind + body) != crc:
            return "bad CRC in chunk %r" % kind
        chunks.append(kind)
        if kind == b"IHDR":
            w, h, depth, color = struct.unpack(">IIBB", body[:10])
        if kind == b"IDAT":
            idat += body
        pos += 12 + n
    if not chunks or chunks[0] != b"IHDR" or chunks[-1] != b"IEND":
        return "chunks %r: IHDR first and IEND last expected" % chunks[:3]
    if (w, h) != (want_w, want_h):
        return "%dx%d, expected %dx%d" % (w, h, want_w, want_h)
    raw = zlib.decompress(idat)
    row = 1 + (w * CHANNELS[color] * depth + 7) // 8
    if len(raw) != h * row:
        return "image data %d bytes, expected %d" % (len(raw), h * row)
    return None


bad = 0
for arg in sys.argv[1:]:
    path, size = arg.rsplit(":", 1)
    w, h = (int(v) for v in size.split("x"))
    try:
        why = check(path, w, h)
    except (OSError, zlib.error, struct.error) as exc:
        why = str(exc)
    if why:
        print("%s: %s" % (path, why))
        bad = 1
sys.exit(bad)
