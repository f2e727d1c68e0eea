#!/usr/bin/python3
"""Checks that a rendered figure is there and is not blank.

usage: /usr/bin/python3 tests/paraview/check_png.py PNG --size WxH --min-coloured SHARE
                        [--background R,G,B]

Passes (exit 0) when the PNG has exactly the given size and at least SHARE of its pixels are
coloured: away from the background by more than 24 levels on some channel, and saturated (the
channels span more than 60 levels), which leaves out the grey walls, the black labels and
anti-aliased edges. Prints the measured shares either way; exit 1 with the reason otherwise.
"""
import argparse
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

BACKGROUND_TOLERANCE = 24  # levels of 255: the colour maps' darkest and palest ends are further off
SATURATION_MIN = 60        # levels: the wall grey (158,158,158) and black text span 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("png")
    ap.add_argument("--size", required=True, help="WxH in pixels")
    ap.add_argument("--min-coloured", type=float, required=True, help="share of pixels, 0..1")
    ap.add_argument("--background", default="255,255,255")
    args = ap.parse_args()
    want_w, want_h = (int(v) for v in args.size.lower().split("x"))
    background = numpy.array([int(v) for v in args.background.split(",")], dtype=int)

    if not os.path.isfile(args.png) or os.path.getsize(args.png) == 0:
        sys.exit(f"check_png: {args.png}: missing or empty")
    reader = vtkPNGReader()
    if not reader.CanReadFile(args.png):
        sys.exit(f"check_png: {args.png}: not a PNG")
    reader.SetFileName(args.png)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    if (w, h) != (want_w, want_h):
        sys.exit(f"check_png: {args.png}: {w}x{h} pixels, expected {want_w}x{want_h}")
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(int)[:, :3]

    off_background = numpy.abs(pixels - background).max(axis=1) > BACKGROUND_TOLERANCE
    saturated = (pixels.max(axis=1) - pixels.min(axis=1)) > SATURATION_MIN
    drawn = off_background.mean()
    coloured = (off_background & saturated).mean()
    print(f"check_png: {args.png}: {w}x{h}, {100 * drawn:.2f}% of pixels off the background, "
          f"{100 * coloured:.2f}% coloured (need {100 * args.min_coloured:.2f}%)")
    if coloured < args.min_coloured:
        sys.exit(f"check_png: {args.png}: blank: only {100 * coloured:.2f}% of pixels coloured")


if __name__ == "__main__":
    main()
