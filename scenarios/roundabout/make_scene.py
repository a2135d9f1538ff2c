"""Writes roundabout.rou.xml (the ego entering from the south and leaving west after 3/4 of the
ring, traffic from every arm to every other exit) and roundabout.poly.xml (a built-up central
island and buildings lining the arms). Seeded, deterministic."""
import math
import random
import sys

ORDER = ["E", "N", "W", "S"]  # anticlockwise
RING = {n: f"r{n}_r{ORDER[(i + 1) % 4]}" for i, n in enumerate(ORDER)}


def ring_route(start, quarters):
    """Edges from arm `start` going `quarters` quarter turns round the ring, then out."""
    i = ORDER.index(start)
    edges = [f"{start}_in"] + [RING[ORDER[(i + k) % 4]] for k in range(quarters)]
    return edges + [f"{ORDER[(i + quarters) % 4]}_out"]


VTYPES = """\
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13" sigma="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="12" sigma="0"/>
  <vType id="bus" vClass="bus" length="12.0" width="2.55" height="3.2" maxSpeed="11" sigma="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="12" sigma="0"/>"""


def write_routes(path):
    lines = ["<routes>", VTYPES]
    for arm in ORDER:  # every arm: 1/4, 1/2, 3/4 round with weights 0.35 / 0.4 / 0.25
        lines.append(f'  <routeDistribution id="from_{arm}">')
        for q, p in ((1, 0.35), (2, 0.4), (3, 0.25)):
            lines.append(f'    <route id="{arm}_{q}" edges="{" ".join(ring_route(arm, q))}" probability="{p}"/>')
        lines.append("  </routeDistribution>")
    ego = " ".join(ring_route("S", 3))
    lines.append(f'  <vehicle id="ego" type="ego_t" depart="0" departPos="65" departSpeed="10"><route edges="{ego}"/></vehicle>')
    # At t = 0: a car ahead of the ego, traffic on the other arms and on the ring itself.
    start = [("lead", "car", "S", 2, 100, 10), ("e_0", "car", "E", 1, 150, 11), ("e_1", "van", "E", 2, 100, 11),
             ("n_0", "bus", "N", 2, 160, 9), ("n_1", "car", "N", 3, 110, 11), ("w_0", "car", "W", 1, 170, 11),
             ("w_1", "car", "W", 2, 120, 11), ("w_2", "van", "W", 3, 60, 11)]
    for vid, vt, arm, q, pos, speed in start:
        lines.append(f'  <vehicle id="{vid}" type="{vt}" depart="0" departPos="{pos}" departSpeed="{speed}">'
                     f'<route edges="{" ".join(ring_route(arm, q))}"/></vehicle>')
    for vid, vt, arm, q in [("ring_0", "car", "E", 3), ("ring_1", "car", "W", 2), ("ring_2", "van", "N", 2)]:
        edges = ring_route(arm, q)[1:]  # already on the ring
        lines.append(f'  <vehicle id="{vid}" type="{vt}" depart="0" departPos="5" departSpeed="7">'
                     f'<route edges="{" ".join(edges)}"/></vehicle>')
    flows = [("E", "car", 1, 5.5), ("N", "car", 2, 6.0), ("W", "car", 0.5, 5.0), ("S", "car", 9, 8.0),
             ("E", "van", 4, 17.0), ("N", "bus", 12, 30.0)]
    for arm, vt, begin, period in sorted(flows, key=lambda f: f[2]):
        lines.append(f'  <flow id="f_{arm}_{vt}" type="{vt}" route="from_{arm}" begin="{begin}" end="40" '
                     f'period="{period}" departPos="0" departSpeed="max"/>')
    lines.append("</routes>")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def rect(x0, y0, x1, y1):
    return f"{x0:.2f},{y0:.2f} {x1:.2f},{y0:.2f} {x1:.2f},{y1:.2f} {x0:.2f},{y1:.2f}"


def write_buildings(path, rng):
    polys = []
    # Central island: a 24-sided block of radius 11 m (the ring's inner edge is at 22 m; a larger one
    # hides half the ring for seconds at a time).
    island = " ".join(f"{11 * math.cos(2 * math.pi * k / 24):.3f},{11 * math.sin(2 * math.pi * k / 24):.3f}"
                      for k in range(24))
    polys.append(("island", island, 9.0))
    for sx in (1, -1):
        for sy in (1, -1):
            q = f"{'n' if sy > 0 else 's'}{'e' if sx > 0 else 'w'}"
            # Corner block facing the ring: hides one arm from the next.
            polys.append((f"{q}_corner", rect(sx * 14, sy * 34, sx * 36, sy * 52), rng.uniform(10, 20)))
            polys.append((f"{q}_corner2", rect(sx * 34, sy * 14, sx * 52, sy * 32), rng.uniform(10, 20)))
            for axis in ("x", "y"):  # rows along both arms of this quadrant
                s, i = 60.0, 0
                while s < 240.0:
                    l, d = rng.uniform(14, 34), rng.uniform(10, 20)
                    near = 12.0 + rng.uniform(0, 4)
                    a, b = s, min(s + l, 250.0)
                    if axis == "x":  # along the E/W arm, facade at |y| = near
                        shape = rect(sx * a, sy * near, sx * b, sy * (near + d))
                    else:
                        shape = rect(sx * near, sy * a, sx * (near + d), sy * b)
                    polys.append((f"{q}_{axis}{i}", shape, rng.uniform(6, 22)))
                    s, i = b + rng.uniform(4, 14), i + 1
    lines = ["<additional>"]
    for pid, shape, h in polys:
        lines.append(f'  <poly id="{pid}" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="{shape}">')
        lines.append(f'    <param key="height" value="{h:.1f}"/>')
        lines.append("  </poly>")
    lines.append("</additional>")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main(seed):
    rng = random.Random(seed)
    write_routes("roundabout.rou.xml")
    write_buildings("roundabout.poly.xml", rng)


if __name__ == "__main__":
    main(int(sys.argv[1]))
