"""Box geometry in KITTI's rectified camera frame (x right, y down, z forward; a box is its bottom
centre, h w l and rotation_y about y): field of view, 3D IoU, points in a box, ray errors."""

import math

import numpy as np

# The KITTI colour camera sees about +-40 degrees (1242 px, f 721 px); the real detections and
# labels exist only there, so both sides are cut to it.
HALF_FOV_RAD = math.radians(40.0)


def in_fov(x, z):
    return (np.asarray(z) > 0.0) & (np.abs(np.arctan2(x, z)) <= HALF_FOV_RAD)


def bev_corners(x, z, l, w, ry):
    c, s = math.cos(ry), math.sin(ry)
    local = [(l / 2, w / 2), (l / 2, -w / 2), (-l / 2, -w / 2), (-l / 2, w / 2)]
    return [(x + c * a + s * b, z - s * a + c * b) for a, b in local]


def _clip(poly, a, b):
    """Sutherland-Hodgman: the part of convex `poly` left of the directed edge a -> b."""
    out = []
    side = lambda p: (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    for i, p in enumerate(poly):
        q = poly[(i + 1) % len(poly)]
        sp, sq = side(p), side(q)
        if sp >= 0:
            out.append(p)
        if sp * sq < 0:
            t = sp / (sp - sq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def _area(poly):
    return 0.5 * abs(sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(poly, poly[1:] + poly[:1])))


def iou3d(a, b):
    """a, b: (h, w, l, x, y, z, ry). Rotated BEV overlap times the vertical overlap."""
    pa, pb = bev_corners(a[3], a[5], a[2], a[1], a[6]), bev_corners(b[3], b[5], b[2], b[1], b[6])
    if _signed(pa) < 0:
        pa = pa[::-1]
    if _signed(pb) < 0:
        pb = pb[::-1]
    inter = pa
    for i in range(4):
        if not inter:
            break
        inter = _clip(inter, pb[i], pb[(i + 1) % 4])
    bev = _area(inter) if len(inter) >= 3 else 0.0
    dy = max(0.0, min(a[4], b[4]) - max(a[4] - a[0], b[4] - b[0]))
    vi = bev * dy
    va, vb = a[0] * a[1] * a[2], b[0] * b[1] * b[2]
    return vi / (va + vb - vi) if va + vb - vi > 0 else 0.0


def _signed(poly):
    return sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(poly, poly[1:] + poly[:1]))


def points_in_box(pts_rect, hwl, xyz, ry):
    """Count of points (n, 3, rectified camera frame) inside the box."""
    d = pts_rect - xyz
    near = np.abs(d[:, 0]) + np.abs(d[:, 2]) <= hwl[1] + hwl[2]  # cheap prefilter
    d = d[near]
    c, s = math.cos(ry), math.sin(ry)
    xo, zo = c * d[:, 0] - s * d[:, 2], s * d[:, 0] + c * d[:, 2]
    inside = (np.abs(xo) <= hwl[2] / 2) & (np.abs(zo) <= hwl[1] / 2) & (d[:, 1] <= 0) & (d[:, 1] >= -hwl[0])
    return int(inside.sum())


def ray_errors(gt_x, gt_z, det_x, det_z):
    """(along, across) the camera ray through the true centre, bird's-eye view."""
    r = math.hypot(gt_x, gt_z)
    ux, uz = gt_x / r, gt_z / r
    dx, dz = det_x - gt_x, det_z - gt_z
    return dx * ux + dz * uz, -dx * uz + dz * ux


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi
