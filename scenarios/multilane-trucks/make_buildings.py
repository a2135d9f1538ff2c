"""Writes arterial.poly.xml: a row of buildings on each side of the arterial, with gaps (side
streets, car parks) so the LiDAR odometry has structure along the road. Seeded, deterministic."""
import random
import sys


def row(rng, x0, x1, y_near, side, prefix):
    """Buildings from x0 to x1; the facade at |y| = y_near, depth into the block along `side`."""
    polys, x, i = [], x0, 0
    while x < x1:
        length = rng.uniform(15.0, 45.0)
        depth = rng.uniform(12.0, 25.0)
        height = rng.uniform(7.0, 24.0)
        xa, xb = x, min(x + length, x1)
        setback = rng.uniform(0.0, 4.0)
        ya, yb = side * (y_near + setback), side * (y_near + setback + depth)
        shape = f"{xa:.2f},{ya:.2f} {xb:.2f},{ya:.2f} {xb:.2f},{yb:.2f} {xa:.2f},{yb:.2f}"
        polys.append((f"{prefix}_{i}", shape, height))
        x = xb + rng.uniform(5.0, 20.0)
        i += 1
    return polys


def main(out, seed):
    rng = random.Random(seed)
    # Lanes reach |y| = 9.6 (3 x 3.2 m each way); 8 m of verge and pavement beyond.
    polys = row(rng, -520.0, 520.0, 17.5, +1, "north") + row(rng, -520.0, 520.0, 17.5, -1, "south")
    lines = ["<additional>"]
    for pid, shape, height in polys:
        lines.append(f'  <poly id="{pid}" type="building" color="0.6,0.5,0.4" fill="1" layer="1" '
                     f'shape="{shape}">')
        lines.append(f'    <param key="height" value="{height:.1f}"/>')
        lines.append("  </poly>")
    lines.append("</additional>")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
