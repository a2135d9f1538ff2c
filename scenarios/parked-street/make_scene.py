"""Writes street.rou.xml (ego, lead van, cars pulling out of the parking lanes, oncoming traffic),
street.poly.xml (terraced buildings both sides) and the scene.obstacles / scene.parked blocks of
scenario.yaml (between the '# BEGIN generated' / '# END generated' markers). Seeded, deterministic."""
import random
import re
import sys

# Parking lanes (net: lane 0 of the inner segments, centre |y| = 4.75): (lane, x at lane start,
# direction +1 east / -1 west). A lane position p lies at x = x0 + dir * p.
PARKING = {
    "N0_N1_0": (-196.0, +1), "N1_N2_0": (-100.0, +1), "N2_N3_0": (0.0, +1), "N3_N4_0": (100.0, +1),
    "N1_N0_0": (-100.0, -1), "N2_N1_0": (0.0, -1), "N3_N2_0": (100.0, -1), "N4_N3_0": (196.0, -1),
}
LANE_LEN = {"N0_N1_0": 96.0, "N3_N4_0": 96.0, "N1_N0_0": 96.0, "N4_N3_0": 96.0}
EAST_ROUTE = "W_N0 N0_N1 N1_N2 N2_N3 N3_N4 N4_E"
WEST_ROUTE = "E_N4 N4_N3 N3_N2 N2_N1 N1_N0 N0_W"
# Cars parked in the SUMO net that pull out: (id, lane, front-bumper lane position, leave time).
# The kerbside ones leave just after the lead van has passed, a few seconds ahead of the ego.
PULLERS = [
    ("pull_s1", "N0_N1_0", 80.0, 7.5), ("pull_s2", "N1_N2_0", 84.0, 18.0),
    ("pull_s3", "N2_N3_0", 82.0, 28.0), ("pull_n1", "N2_N1_0", 78.0, 9.0),
    ("pull_n2", "N3_N2_0", 72.0, 19.0), ("pull_n3", "N4_N3_0", 62.0, 27.0),
]
CLEAR_AHEAD_M = 16.0  # free kerb ahead of a puller: it drives forward while changing lanes

VTYPES = """\
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="11.1" sigma="0" lcKeepRight="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.4" maxSpeed="10" sigma="0" lcKeepRight="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="11.1" sigma="0" lcKeepRight="0"/>
  <vType id="parker" vClass="taxi" length="4.4" width="1.8" height="1.5" maxSpeed="11.1" sigma="0" accel="2.0"/>"""


def route_from(lane):
    edge = lane.rsplit("_", 1)[0]
    route = EAST_ROUTE if PARKING[lane][1] > 0 else WEST_ROUTE
    edges = route.split()
    return " ".join(edges[edges.index(edge):])


def write_routes(path):
    veh = [  # (depart, xml)
        (0.0, '  <vehicle id="ego" type="ego_t" depart="0" departLane="0" departPos="5" departSpeed="8">'
              f'<route edges="{EAST_ROUTE}"/></vehicle>'),
        (0.0, '  <vehicle id="lead_van" type="van" depart="0" departLane="1" departPos="20" departSpeed="9">'
              f'<route edges="{EAST_ROUTE.split(" ", 1)[1]}"/></vehicle>'),
    ]
    for vid, lane, pos, until in PULLERS:
        veh.append((0.0, f'  <vehicle id="{vid}" type="parker" depart="0" departLane="0" departPos="{pos}" '
                         f'departSpeed="0"><route edges="{route_from(lane)}"/>'
                         f'<stop lane="{lane}" endPos="{pos}" until="{until}"/></vehicle>'))
    # Oncoming traffic already on the street at t = 0 (edge, lane, position, type).
    for k, (edge, lane, pos, vt) in enumerate([("N4_N3", 1, 40, "car"), ("N3_N2", 1, 60, "van"),
                                                ("N3_N2", 1, 20, "car"), ("N2_N1", 1, 50, "car"),
                                                ("N1_N0", 1, 70, "car")]):
        edges = WEST_ROUTE.split()
        veh.append((0.0, f'  <vehicle id="oncoming_{k}" type="{vt}" depart="0" departLane="{lane}" '
                         f'departPos="{pos}" departSpeed="9"><route edges="{" ".join(edges[edges.index(edge):])}"/></vehicle>'))
    flows = [
        '  <flow id="oncoming_car" type="car" begin="2" end="35" period="6" departLane="0" departPos="0" '
        f'departSpeed="max"><route edges="{WEST_ROUTE}"/></flow>',
        '  <flow id="oncoming_van" type="van" begin="5" end="35" period="13" departLane="0" departPos="0" '
        f'departSpeed="max"><route edges="{WEST_ROUTE}"/></flow>',
    ]
    lines = ["<routes>", VTYPES] + [x for _, x in sorted(veh, key=lambda v: v[0])] + flows + ["</routes>"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def parked_cars(rng):
    """Static parked vehicles along every parking lane, leaving the pullers' spaces free."""
    blocked = {}  # lane -> [(lo, hi)] lane-position intervals kept free
    for _, lane, pos, _ in PULLERS:
        blocked.setdefault(lane, []).append((pos - 5.5, pos + CLEAR_AHEAD_M))
    out = []
    for lane, (x0, direction) in PARKING.items():
        length = LANE_LEN.get(lane, 100.0)
        s = rng.uniform(3.0, 6.0)  # kerb free near the junctions (crossings)
        while True:
            van = rng.random() < 0.18
            l = rng.uniform(5.0, 5.5) if van else rng.uniform(4.2, 4.8)
            if s + l > length - 3.0:
                break
            lo, hi = s, s + l
            free = all(hi < a or lo > b for a, b in blocked.get(lane, []))
            if free and rng.random() > 0.2:  # about one space in five empty
                w = rng.uniform(1.95, 2.05) if van else rng.uniform(1.75, 1.85)
                h = rng.uniform(2.1, 2.4) if van else rng.uniform(1.42, 1.6)
                xc = x0 + direction * 0.5 * (lo + hi)
                yc = (-4.75 if direction > 0 else 4.75) + rng.uniform(-0.25, 0.25)
                yaw = (0.0 if direction > 0 else 180.0) + rng.uniform(-2.0, 2.0)
                out.append(("van" if van else "car", xc, yc, l, w, h, yaw))
            s = hi + rng.uniform(0.9, 2.2)
    return out


def street_furniture(rng):
    """Lamp posts and bollards on both pavements (y = +-7.5): along-street structure that a
    row of flush facades lacks (LiDAR odometry slides along a featureless corridor)."""
    out = []
    for side in (+1, -1):
        x = -300.0 + rng.uniform(0.0, 10.0)
        while x < 300.0:
            out.append((x, side * 7.6, 0.3, 0.3, 6.0))  # lamp post
            if rng.random() < 0.5:
                out.append((x + rng.uniform(4.0, 8.0), side * 7.0, 0.6, 0.6, 1.1))  # bollard / bin
            x += rng.uniform(18.0, 30.0)
    return out


def write_generated(yaml_path, cars, furniture):
    lines = ["  # BEGIN generated (by make_scene.py; do not edit by hand)", "  obstacles:"]
    for x, y, l, w, h in furniture:
        lines.append(f"    - {{position: [{x:.2f}, {y:.2f}], size: [{l:.2f}, {w:.2f}, {h:.2f}]}}")
    lines.append("  parked:")
    for i, (cls, x, y, l, w, h, yaw) in enumerate(cars):
        lines.append(f"    - {{name: parked_{i}, class: {cls}, position: [{x:.2f}, {y:.2f}], "
                     f"size: [{l:.2f}, {w:.2f}, {h:.2f}], yaw_deg: {yaw:.1f}}}")
    lines.append("  # END generated")
    text = open(yaml_path).read()
    new, n = re.subn(r"  # BEGIN generated.*?  # END generated", "\n".join(lines), text, flags=re.S)
    if n != 1:
        sys.exit(f"{yaml_path}: needs exactly one '# BEGIN generated' ... '# END generated' block")
    with open(yaml_path, "w") as f:
        f.write(new)


def write_buildings(path, rng):
    """Terraced houses from |y| = 9.5 (kerb at 6.0, 3.5 m pavement) with staggered facades (0-3 m
    front gardens), side alleys now and then."""
    lines = ["<additional>"]
    for side, name in ((+1, "north"), (-1, "south")):
        x, i = -330.0, 0
        while x < 330.0:
            l = rng.uniform(8.0, 26.0)
            d = rng.uniform(10.0, 16.0)
            h = rng.uniform(7.0, 18.0)
            front = 9.5 + rng.choice([0.0, 0.0, 1.0, 2.0, 3.0])
            ya, yb = side * front, side * (front + d)
            lines.append(f'  <poly id="{name}_{i}" type="building" color="0.7,0.45,0.35" fill="1" layer="1" '
                         f'shape="{x:.2f},{ya:.2f} {x + l:.2f},{ya:.2f} {x + l:.2f},{yb:.2f} {x:.2f},{yb:.2f}">')
            lines.append(f'    <param key="height" value="{h:.1f}"/>')
            lines.append("  </poly>")
            x += l + (rng.uniform(4.0, 8.0) if rng.random() < 0.25 else rng.uniform(0.0, 0.6))
            i += 1
    lines.append("</additional>")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main(seed):
    rng = random.Random(seed)
    write_routes("street.rou.xml")
    write_buildings("street.poly.xml", rng)
    write_generated("scenario.yaml", parked_cars(rng), street_furniture(rng))


if __name__ == "__main__":
    main(int(sys.argv[1]))
