#!/usr/bin/env python3
"""Compares two binary PPM images (reference first): they must be identical, since glBitmap
text has no rounding to differ in. Prints the pixel counts and the first differing pixel."""
import sys


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or fields[3] != b"255":
        sys.exit(f"{path}: not an 8-bit binary PPM")
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[pos + 1:pos + 1 + w * h * 3]


def main():
    rw, rh, ref = read_ppm(sys.argv[1])
    w, h, img = read_ppm(sys.argv[2])
    if (rw, rh) != (w, h):
        sys.exit(f"sizes differ: {w}x{h}, reference {rw}x{rh}")
    background = ref[0:3]
    drawn = sum(1 for i in range(0, len(ref), 3) if ref[i:i + 3] != background)
    diff = [i // 3 for i in range(0, len(ref), 3) if ref[i:i + 3] != img[i:i + 3]]
    print(f"{w}x{h}: {drawn} text pixels in the reference, {len(diff)} pixels differ")
    if drawn == 0:
        sys.exit("the reference shows no text")
    if diff:
        p = diff[0]
        x, y = p % w, p // w
        sys.exit(f"first difference at ({x}, {y}) from the top left: "
                 f"{tuple(img[p * 3:p * 3 + 3])}, reference {tuple(ref[p * 3:p * 3 + 3])}")


if __name__ == "__main__":
    main()
