#!/usr/bin/python3
"""scripts/accuracy/measure.py body_width: the x-extent of the largest set of fluid particles
connected through the kernel. A lattice disc of radius 10 dx with a pair of particles 5 dx beyond
its edge (outside the 3 dx support): the body is the disc alone (its extent 20 dx); the same pair
at 2 dx from the edge is connected and counts (extent 23 dx); wall particles never count.
Exact: the extents are lattice positions, compared to 1e-12 dx."""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts" / "accuracy"))
from measure import body_width  # noqa: E402

DX = 1.0
SUPPORT = 3.0 * DX  # 2h at h/dx = 1.5


class Frame:
    def __init__(self, x, kind):
        self.x, self.kind = x, kind

    def fluid(self):
        return self.kind == 0


g = np.arange(-10, 11) * DX
disc = np.array([(a, b, 0.0) for a in g for b in g if a * a + b * b <= 100.0 + 1e-9])
wall = np.array([(a, -12.0, 0.0) for a in np.arange(-30, 31) * DX])  # a far-reaching wall row


def frame_with_pair(gap):
    pair = np.array([(10.0 + gap, 0.0, 0.0), (10.0 + gap + DX, 0.0, 0.0)])
    x = np.vstack([disc, pair, wall])
    kind = np.r_[np.zeros(len(disc) + 2, int), np.ones(len(wall), int)]
    return Frame(x, kind)


checks = [("detached pair (5 dx out)", body_width(frame_with_pair(5.0), SUPPORT), 20.0),
          ("connected pair (2 dx out)", body_width(frame_with_pair(2.0), SUPPORT), 23.0)]
ok = True
for name, got, want in checks:
    good = abs(got - want) < 1e-12
    ok &= good
    print(f"body_width: {name}: {got:g} dx, expected {want:g} dx: {'ok' if good else 'FAIL'}")
sys.exit(0 if ok else 1)
