#!/usr/bin/python3
"""Students whose programs go wrong before there is anything to grade (tests/grade/run_and_batch.py).

    misbehaving.py MODE_FOLDER EXPORT_DIR OUT_DIR

The mode is the name of the submission folder: crash (SIGSEGV), hang (sleeps), garbage (image.png is not a
PNG), huge (a PNG header claiming 31623 x 31623, about 10^9 pixels, and nothing after it), nothing (exits 0,
writes nothing), good (runs the correct student $GRADE_GOOD_STUDENT).
"""
import os
import signal
import struct
import sys
import time
import zlib


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def main():
    mode, scene, out = os.path.basename(os.path.normpath(sys.argv[1])), sys.argv[2], sys.argv[3]
    if mode == "crash":
        os.kill(os.getpid(), signal.SIGSEGV)
    elif mode == "hang":
        time.sleep(3600)
    elif mode == "garbage":
        with open(os.path.join(out, "image.png"), "wb") as f:
            f.write(os.urandom(4096))
    elif mode == "huge":
        header = struct.pack(">IIBBBBB", 31623, 31623, 8, 2, 0, 0, 0)
        with open(os.path.join(out, "image.png"), "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header))
    elif mode == "good":
        exe = os.environ["GRADE_GOOD_STUDENT"]
        os.execv(exe, [exe, "raster", scene, out])
    return 0


if __name__ == "__main__":
    sys.exit(main())
