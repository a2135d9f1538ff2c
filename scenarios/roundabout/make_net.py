"""Writes roundabout.nod.xml and roundabout.edg.xml: a one-lane roundabout (lane centre radius
22 m, circulating anticlockwise as right-hand traffic does) with four 208 m two-way arms."""
import math

R = 22.0      # ring node radius [m]
ARM = 230.0   # arm end distance from the centre [m]
ARMS = {"E": 0.0, "N": 90.0, "W": 180.0, "S": 270.0}  # arm direction [deg, ENU]
ORDER = ["E", "N", "W", "S"]  # anticlockwise


def arc(a0, a1, step_deg=5.0):
    """Shape points on the circle from angle a0 to a1 (anticlockwise, degrees), ends included."""
    if a1 <= a0:
        a1 += 360.0
    n = max(2, int(math.ceil((a1 - a0) / step_deg)))
    pts = []
    for k in range(n + 1):
        a = math.radians(a0 + (a1 - a0) * k / n)
        pts.append(f"{R * math.cos(a):.3f},{R * math.sin(a):.3f}")
    return " ".join(pts)


def main():
    nodes = ["<nodes>"]
    for name, deg in ARMS.items():
        c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
        nodes.append(f'  <node id="r{name}" x="{R * c:.3f}" y="{R * s:.3f}" type="priority"/>')
        nodes.append(f'  <node id="{name}" x="{ARM * c:.3f}" y="{ARM * s:.3f}"/>')
    nodes.append("</nodes>")
    edges = ["<edges>"]
    ring = []
    for i, name in enumerate(ORDER):
        nxt = ORDER[(i + 1) % 4]
        eid = f"r{name}_r{nxt}"
        ring.append(eid)
        edges.append(f'  <edge id="{eid}" from="r{name}" to="r{nxt}" numLanes="1" speed="8.33" width="4.0" '
                     f'shape="{arc(ARMS[name], ARMS[nxt])}"/>')
    for name in ORDER:
        edges.append(f'  <edge id="{name}_in" from="{name}" to="r{name}" numLanes="1" speed="13.89" width="3.5"/>')
        edges.append(f'  <edge id="{name}_out" from="r{name}" to="{name}" numLanes="1" speed="13.89" width="3.5"/>')
    edges.append(f'  <roundabout nodes="{" ".join("r" + n for n in ORDER)}" edges="{" ".join(ring)}"/>')
    edges.append("</edges>")
    with open("roundabout.nod.xml", "w") as f:
        f.write("\n".join(nodes) + "\n")
    with open("roundabout.edg.xml", "w") as f:
        f.write("\n".join(edges) + "\n")


if __name__ == "__main__":
    main()
