"""Independent PNG codec and mesh writers for the render/montage CLI tests.

Standard library only (zlib, struct): it shares no code with foldkit.
  decode PATH            -> prints "W H CHANNELS" and checks CRCs
  pixel PATH X Y         -> prints "R G B"
  coverage PATH R G B    -> fraction of pixels that differ from (R, G, B)
  write PATH W H FILTER  -> writes a test RGB image with one filter type (0-4)
                            on every row, or "rgba" for an RGBA image
  sphere PATH LEVELS     -> writes an icosphere of radius 20 mm as legacy VTK
                            with point scalar "height" = z / 20
"""
import math
import struct
import sys
import zlib


def decode(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "bad signature"
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        assert zlib.crc32(kind + body) & 0xFFFFFFFF == crc, "CRC of %r" % kind
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = ihdr
    assert depth == 8 and interlace == 0 and ctype in (2, 6), ihdr
    ch = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = w * ch
    assert len(raw) == h * (stride + 1), "IDAT size"
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b = prev[i]
            c = prev[i - ch] if i >= ch else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
            else:
                assert f == 0, "filter %d" % f
        rows.append(line)
        prev = line
    return w, h, ch, rows


def test_image(w, h, ch):
    return [bytearray((x * 7 + y * 3 + k * 50 + (x * y) % 11) & 255
                      for x in range(w) for k in range(ch)) for y in range(h)]


def encode(path, rows, w, h, ch, filt):
    raw = bytearray()
    prev = bytearray(w * ch)
    for line in rows:
        out = bytearray(len(line))
        for i in range(len(line)):
            a = line[i - ch] if i >= ch else 0
            b = prev[i]
            c = prev[i - ch] if i >= ch else 0
            if filt == 0:
                pr = 0
            elif filt == 1:
                pr = a
            elif filt == 2:
                pr = b
            elif filt == 3:
                pr = (a + b) // 2
            else:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            out[i] = (line[i] - pr) & 255
        raw += bytes([filt]) + out
        prev = line

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(
            ">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(
        ">IIBBBBB", w, h, 8, 2 if ch == 3 else 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(raw))) + chunk(b"IEND", b"")
    open(path, "wb").write(png)


def sphere(path, levels):
    t = (1 + 5 ** 0.5) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    V = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in V]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9),
         (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2),
         (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid, NF = {}, []

        def m(a, b):
            k = (min(a, b), max(a, b))
            if k not in mid:
                p = [(V[a][i] + V[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in p))
                V.append(tuple(x / n for x in p))
                mid[k] = len(V) - 1
            return mid[k]
        for a, b, c in F:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            NF += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        F = NF
    with open(path, "w") as o:
        o.write("# vtk DataFile Version 4.2\nsphere\nASCII\nDATASET POLYDATA\n")
        o.write("POINTS %d double\n" % len(V))
        for v in V:
            o.write("%.12g %.12g %.12g\n" % tuple(20 * c for c in v))
        o.write("POLYGONS %d %d\n" % (len(F), 4 * len(F)))
        for f in F:
            o.write("3 %d %d %d\n" % f)
        o.write("POINT_DATA %d\nSCALARS height double 1\nLOOKUP_TABLE default\n" % len(V))
        for v in V:
            o.write("%.12g\n" % v[2])


cmd = sys.argv[1]
if cmd == "decode":
    w, h, ch, _ = decode(sys.argv[2])
    print(w, h, ch)
elif cmd == "pixel":
    w, h, ch, rows = decode(sys.argv[2])
    x, y = int(sys.argv[3]), int(sys.argv[4])
    print(*rows[y][x * ch:x * ch + 3])
elif cmd == "coverage":
    w, h, ch, rows = decode(sys.argv[2])
    bg = tuple(int(v) for v in sys.argv[3:6])
    n = sum(1 for r in rows for x in range(w) if tuple(r[x * ch:x * ch + 3]) != bg)
    print("%.6f" % (n / (w * h)))
elif cmd == "write":
    w, h = int(sys.argv[3]), int(sys.argv[4])
    if sys.argv[5] == "rgba":
        encode(sys.argv[2], test_image(w, h, 4), w, h, 4, 4)
    else:
        encode(sys.argv[2], test_image(w, h, 3), w, h, 3, int(sys.argv[5]))
elif cmd == "sphere":
    sphere(sys.argv[2], int(sys.argv[3]))
else:
    sys.exit("unknown command " + cmd)
