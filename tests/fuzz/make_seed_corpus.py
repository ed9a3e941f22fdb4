#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora into tests/fuzz/corpus/<harness>/: a few small valid inputs per
reader (libFuzzer mutates from them). Deterministic; run from anywhere:

    /usr/bin/python3 tests/fuzz/make_seed_corpus.py
"""
import json
import shutil
import struct
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
OUT = HERE / "corpus"

# A 6 x 4 floor patch 0.5 m below the sensor, 1-2 m ahead: enough points to classify.
POINTS = [(1.0 + 0.2 * i, -0.3 + 0.2 * j, -0.5) for i in range(6) for j in range(4)]


def pcd_ascii():
    header = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
              f"WIDTH {len(POINTS)}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {len(POINTS)}\nDATA ascii\n")
    return (header + "".join(f"{x:g} {y:g} {z:g}\n" for x, y, z in POINTS)).encode()


def pcd_binary(organised=False):
    w, h = (6, 4) if organised else (len(POINTS), 1)
    header = ("VERSION 0.7\nFIELDS x y z _ label\nSIZE 4 4 4 1 4\nTYPE F F F U U\nCOUNT 1 1 1 4 1\n"
              f"WIDTH {w}\nHEIGHT {h}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {len(POINTS)}\nDATA binary\n")
    body = b"".join(struct.pack("<fff4xI", x, y, z, 1) for x, y, z in POINTS)
    return header.encode() + body


def ply():
    header = f"ply\nformat binary_little_endian 1.0\nelement vertex {len(POINTS)}\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
    return header.encode() + b"".join(struct.pack("<fff", *p) for p in POINTS)


def ply_ascii():
    header = f"ply\nformat ascii 1.0\nelement vertex {len(POINTS)}\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
    return (header + "".join(f"{x:g} {y:g} {z:g}\n" for x, y, z in POINTS)).encode()


def kitti_bin():
    return b"".join(struct.pack("<ffff", x, y, z, 0.5) for x, y, z in POINTS)


def npy(dtype="<f4", columns=3):
    header = "{'descr': '%s', 'fortran_order': False, 'shape': (%d, %d), }" % (dtype, len(POINTS), columns)
    header += " " * (64 - (10 + len(header) + 1) % 64) + "\n"
    fmt = "<" + ("f" if dtype == "<f4" else "d") * columns
    rows = b"".join(struct.pack(fmt, *(list(p) + [1.0] * (columns - 3))) for p in POINTS)
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + rows


def las(minor=2, fmt=1, offset=(0.0, 0.0, 0.0), evlr=False):
    """A LAS 1.minor file of POINTS in point format fmt (0-3, 6, 7) at mm scale, with a WKT VLR and,
    for 1.4, an EVLR after the points."""
    ext = fmt >= 6
    header_size = {2: 227, 3: 235, 4: 375}[minor]
    record_length = {0: 20, 1: 28, 2: 26, 3: 34, 6: 30, 7: 36}[fmt]
    wkt = b'PROJCS["WGS 84 / UTM zone 32N",AUTHORITY["EPSG","32632"]]\0'
    vlrs = struct.pack("<H16sHH32s", 0, b"LASF_Projection", 2112, len(wkt), b"OGC WKT") + wkt
    body = b""
    for x, y, z in POINTS:
        xyz = [round((v - o) / 0.001) for v, o in zip((x + offset[0], y + offset[1], z + offset[2]), offset)]
        if ext:  # return 1 of 1, class 2 at byte 16, 16-bit scan angle
            rec = struct.pack("<iiiHBBBBhH", *xyz, 100, 0x11, 0, 2, 0, 0, 1) + struct.pack("<d", 1.0)
        else:  # return 1 of 1, class 2 in the low bits of byte 15
            rec = struct.pack("<iiiHBBbBH", *xyz, 100, 0x09, 2, 0, 0, 1)
            rec += struct.pack("<d", 1.0) if fmt in (1, 3) else b""
        rec += struct.pack("<HHH", 1000, 2000, 3000) if fmt in (2, 3, 7) else b""
        body += rec
    offset_to_points = header_size + len(vlrs)
    n = len(POINTS)
    legacy = 0 if (minor >= 4 and ext) else n
    bounds = []
    for a in range(3):
        vals = [p[a] + offset[a] for p in POINTS]
        bounds += [max(vals), min(vals)]
    header = struct.pack("<4sHHIHH8sBB32s32sHHHIIBHI5I", b"LASF", 0, 0, 0, 0, 0, bytes(8), 1, minor,
                         b"pcl_terrain seed", b"make_seed_corpus.py", 359, 2026, header_size,
                         offset_to_points, 1, fmt, record_length, legacy, legacy, 0, 0, 0, 0)
    header += struct.pack("<3d3d6d", 0.001, 0.001, 0.001, *offset, *bounds)
    tail = b""
    if minor >= 3:
        header += struct.pack("<Q", 0)
    if minor >= 4:
        tail = struct.pack("<H16sHQ32s", 0, b"pcl_terrain", 1, 5, b"seed EVLR") + b"hello" if evlr else b""
        header += struct.pack("<QIQ15Q", offset_to_points + len(body) if evlr else 0, 1 if evlr else 0, n, n,
                              *([0] * 14))
    assert len(header) == header_size
    return header + vlrs + body + tail


def png(width=16, height=12, colour=2, depth=8, interlace=0):
    """A gray (0), RGB (2) or palette (3) PNG of a gradient, every chunk with its CRC."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    channels = {0: 1, 2: 3, 3: 1}[colour]
    rows = b"".join(b"\0" + bytes((x * 13 + y * 7 + c * 50) % 256 for x in range(width) for c in range(channels))
                    for y in range(height))
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, interlace)
    extra = chunk(b"PLTE", bytes(range(0, 256)) * 3) if colour == 3 else b""
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra + chunk(b"IDAT", zlib.compress(rows)) +
            chunk(b"IEND", b""))


def crashing_pngs():
    """Issue 30's four PNGs that pass png_check and fail inside libpng (each crashed texton through
    VTK's reader): as tests/support/hand_made_images.cpp makes them, kept as regression inputs."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    ihdr = chunk(b"IHDR", struct.pack(">IIBBBBB", 16, 16, 8, 0, 0, 0, 0))

    def gray(idat, extra=b""):
        return b"\x89PNG\r\n\x1a\n" + ihdr + extra + chunk(b"IDAT", idat) + chunk(b"IEND", b"")

    def rows(filter_byte=0):
        return b"".join(bytes([filter_byte]) + bytes(x + 16 * y for x in range(16)) for y in range(16))
    adler = bytearray(zlib.compress(rows()))
    adler[-1] ^= 0x5A
    return {"crash_adler32.png": gray(bytes(adler)),
            "crash_critical_chunk.png": gray(zlib.compress(rows()), chunk(b"CRIT", b"abc")),
            "crash_second_ihdr.png": gray(zlib.compress(rows()), ihdr),
            "crash_filter5.png": gray(zlib.compress(rows(5)))}


def jpeg_header(width=16, height=16):
    """A baseline JPEG's markers up to its scan (quantisation and Huffman tables left to the mutator)."""
    sof = struct.pack(">BBHBHHB", 0xFF, 0xC0, 17, 8, height, width, 3) + bytes([1, 0x11, 0, 2, 0x11, 0, 3, 0x11, 0])
    dqt = bytes([0xFF, 0xDB, 0, 67, 0]) + bytes([1] * 64)
    return b"\xff\xd8" + dqt + sof + bytes([0xFF, 0xDA, 0, 12, 3, 1, 0, 2, 0, 3, 0, 0, 63, 0]) + bytes(64) + b"\xff\xd9"


def npy_grid(rows, cols, dtype="<f4", nan_at=None):
    """A 2-D DEM grid as .npy: a gentle slope with a bump, NaN (nodata) at nan_at."""
    header = "{'descr': '%s', 'fortran_order': False, 'shape': (%d, %d), }" % (dtype, rows, cols)
    header += " " * (64 - (10 + len(header) + 1) % 64) + "\n"
    fmt = "<" + ("f" if dtype == "<f4" else "d") * cols
    body = b""
    for j in range(rows):
        row = [0.05 * i + 0.02 * j + (0.3 if (i, j) == (cols // 2, rows // 2) else 0.0) for i in range(cols)]
        if nan_at is not None and nan_at[0] == j:
            row[nan_at[1]] = float("nan")
        body += struct.pack(fmt, *row)
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + body


def geotiff(cols=6, rows=5, sample="float32", deflate=False, nodata="-9999", big_endian=False):
    """A hand-made single-strip GeoTIFF (no GDAL needed): float32 or int16 heights, north-up at
    0.5 m pixels (ModelPixelScale + ModelTiepoint), a GeoKeyDirectory (UTM 32N) and GDAL_NODATA,
    uncompressed or Adobe deflate; one pixel is the nodata value."""
    e = ">" if big_endian else "<"
    fmt, bits, sample_format, nodata_value = {"float32": ("f", 32, 3, -9999.0), "int16": ("h", 16, 2, -9999)}[sample]
    values = []
    for j in range(rows):
        for i in range(cols):
            v = 100.0 + 0.1 * i - 0.05 * j
            values.append(int(v * 10) if sample == "int16" else v)
    values[cols + 1] = nodata_value
    pixels = struct.pack(e + fmt * len(values), *values)
    if deflate:
        pixels = zlib.compress(pixels)
    geokeys = [1, 1, 0, 3, 1024, 0, 1, 1, 1025, 0, 1, 1, 3072, 0, 1, 32632]
    nodata_text = nodata.encode() + b"\0"
    # (tag, type, values): SHORT 3, LONG 4, ASCII 2, DOUBLE 12
    entries = [(256, 3, [cols]), (257, 3, [rows]), (258, 3, [bits]), (259, 3, [8 if deflate else 1]),
               (262, 3, [1]), (273, 4, [0]), (277, 3, [1]), (278, 3, [rows]), (279, 4, [len(pixels)]),
               (284, 3, [1]), (339, 3, [sample_format]), (33550, 12, [0.5, 0.5, 0.0]),
               (33922, 12, [0.0, 0.0, 0.0, 500000.0, 5400000.0, 0.0]), (34735, 3, geokeys),
               (42113, 2, nodata_text)]
    size = {2: 1, 3: 2, 4: 4, 12: 8}
    code = {3: "H", 4: "I", 12: "d"}
    ifd_size = 2 + 12 * len(entries) + 4
    extra_at = 8 + ifd_size
    extra = b""
    blobs = []
    for tag, kind, vals in entries:
        raw = bytes(vals) if kind == 2 else struct.pack(e + code[kind] * len(vals), *vals)
        blobs.append(raw)
        if len(raw) > 4:
            extra += raw + (b"\0" if len(raw) % 2 else b"")
    pixels_at = extra_at + len(extra)
    ifd = struct.pack(e + "H", len(entries))
    offset = extra_at
    for (tag, kind, vals), raw in zip(entries, blobs):
        if tag == 273:
            raw = struct.pack(e + "I", pixels_at)
        count = len(vals)
        if len(raw) > 4:
            ifd += struct.pack(e + "HHII", tag, kind, count, offset)
            offset += len(raw) + (len(raw) % 2)
        else:
            ifd += struct.pack(e + "HHI", tag, kind, count) + raw.ljust(4, b"\0")
    ifd += struct.pack(e + "I", 0)
    magic = b"MM\0*" if big_endian else b"II*\0"
    return magic + struct.pack(e + "I", 8) + ifd + extra + pixels


def write(harness, name, data):
    d = OUT / harness
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def main():
    # Nothing is deleted: the corpora also hold the fuzz findings (the bytes libFuzzer wrote, kept
    # as regression inputs of tests/tools/hostile_corpus.cpp), which no function here makes.
    write("fuzz_pcd", "ascii.pcd", pcd_ascii())
    write("fuzz_pcd", "binary_padding.pcd", pcd_binary())
    write("fuzz_pcd", "binary_organised.pcd", pcd_binary(organised=True))
    write("fuzz_ply", "binary.ply", ply())
    write("fuzz_ply", "ascii.ply", ply_ascii())
    write("fuzz_bin", "kitti.bin", kitti_bin())
    write("fuzz_npy", "f4.npy", npy())
    write("fuzz_npy", "f8x4.npy", npy("<f8", 4))
    write("fuzz_las", "las12_format1.las", las())
    write("fuzz_las", "las13_format3_utm.las", las(3, 3, offset=(500000.0, 5400000.0, 100.0)))
    write("fuzz_las", "las14_format7_evlr.las", las(4, 7, evlr=True))
    write("fuzz_las", "las14_format0.las", las(4, 0))
    data = ROOT / "pcl_terrain" / "driving" / "data"
    write("fuzz_rules", "seed_example.json", (data / "rules_seed_example.json").read_text())
    write("fuzz_detectors", "detectors.json", (data / "detectors.json").read_text())
    write("fuzz_side_files", "attitude.jsonl", '{"file": "frame_00.pcd", "roll_deg": 1.5, "pitch_deg": -4.0}\n'
          '# a comment\n{"file": "frame_01.pcd", "roll_deg": 0, "pitch_deg": 2}\n')
    write("fuzz_side_files", "train.jsonl", '{"file": "f.pcd", "action": "go left", "conditions": ["obstacle_front", "pitch_deg > 10"]}\n')
    write("fuzz_side_files", "odometry.jsonl", '{"file": "f.pcd", "dx": 0.1, "dy": 0.0, "dyaw_deg": 1.0}\n')
    manifest = (ROOT / "samples" / "sim" / "manifest.jsonl").read_text().splitlines()[:2]
    write("fuzz_manifest", "manifest.jsonl", "\n".join(manifest) + "\n")
    record = {"schema": "classify/1", "file": "a.pcd", "status": "ok", "class": "floor", "passable": True,
              "points": 100, "time_ms": 0.5}
    write("fuzz_classify_record", "ok.json", json.dumps(record))
    write("fuzz_classify_record", "error.json", json.dumps({"schema": "classify/1", "file": "b.pcd", "status": "error",
                                                            "error": "file not found"}))
    write("fuzz_dataset_spec", "smoke.json", (ROOT / "samples" / "datasets" / "smoke.json").read_text())
    write("fuzz_image", "rgb.png", png())
    write("fuzz_image", "gray_adam7.png", png(colour=0, interlace=1))
    write("fuzz_image", "palette.png", png(colour=3))
    write("fuzz_image", "baseline.jpg", jpeg_header())
    for name, data in crashing_pngs().items():
        write("fuzz_image", name, data)
    write("fuzz_texton_model", "model.json", json.dumps({"format": "pcl_terrain_texton_model", "version": 2,
                                                         "classes": ["a", "b"], "params": {}}))
    write("fuzz_texton_model", "textonboost.json", json.dumps({"format": "pcl_terrain_textonboost_model",
                                                               "version": 1, "classes": ["a", "b"]}))
    write("fuzz_dem", "slope_f4.npy", npy_grid(5, 6))
    write("fuzz_dem", "nodata_f8.npy", npy_grid(4, 3, "<f8", nan_at=(1, 1)))
    write("fuzz_dem", "float32.tif", geotiff())
    write("fuzz_dem", "int16_deflate.tif", geotiff(4, 4, "int16", deflate=True))
    write("fuzz_dem", "float32_big_endian.tif", geotiff(3, 3, big_endian=True))
    write("fuzz_poses", "kitti.txt", "".join(
        f"1 0 0 {0.5 * k:g} 0 1 0 0 0 0 1 {0.01 * k:g}\n" for k in range(3)))
    write("fuzz_poses", "kitti_rotated.txt", "0.866025 -0.5 0 1.5 0.5 0.866025 0 -2 0 0 1 0.25\n"
          "1.000000e+00 0.000000e+00 0.000000e+00 0 0 1 0 0 0 0 1 0\n")
    write("fuzz_poses", "tum.txt", "# timestamp tx ty tz qx qy qz qw\n"
          "1305031102.175304 1.3405 0.6266 1.6575 0.6574 0.6126 -0.2949 -0.3248\n"
          "1305031102.211214 1.3303 0.6256 1.6464 0.6579 0.6161 -0.2932 -0.3189  # trailing\n")
    write("fuzz_poses", "calib_4x4.txt", "0 -1 0 0.1\n0 0 -1 -0.05\n1 0 0 -0.3\n0 0 0 1\n")
    write("fuzz_poses", "kitti_calib.txt", "P0: 718.856 0 607.1928 0 0 718.856 185.2157 0 0 0 1 0\n"
          "Tr: 4.276802385584e-04 -9.999672484946e-01 -8.084491683471e-03 -1.198459927713e-02 "
          "-7.210626507497e-03 8.081198471645e-03 -9.999413164504e-01 -5.403984729748e-02 "
          "9.999738645903e-01 4.859485810390e-04 -7.206933692422e-03 -2.921968648686e-01\n")
    print(f"seed corpora written to {OUT}")


if __name__ == "__main__":
    main()
