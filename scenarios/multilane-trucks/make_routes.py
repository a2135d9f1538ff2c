"""Writes arterial.rou.xml: trucks in the middle lane, cars beside them in the far lane, the ego
overtaking in the left lane, oncoming traffic. Fixed positions and speeds; sigma 0."""
import sys

# Lane-keeping vTypes (lcSpeedGain/lcKeepRight 0): the middle lane stays full of trucks and the
# far-lane cars stay beside them. The ego keeps lcSpeedGain so it pulls out past the first truck.
VTYPES = """\
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13.5" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="car_fast" vClass="passenger" length="4.6" width="1.85" height="1.45" maxSpeed="16.6" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="car_slow" vClass="passenger" length="4.3" width="1.75" height="1.5" maxSpeed="9.5" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="11" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="truck" vClass="truck" length="12.0" width="2.55" height="3.8" maxSpeed="7.5" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="box_truck" vClass="truck" length="8.5" width="2.5" height="3.4" maxSpeed="7.5" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="16.5" sigma="0" lcKeepRight="0"/>
"""

# (id, type, route, lane, departPos [m from the edge start], departSpeed [m/s]) at t = 0.
EAST = [
    # Trucks at 7-7.5 m/s, far-lane cars at 11-13.5 m/s passing them, the ego at 16.5 m/s. Seen
    # from the ego, a truck a metres ahead hides the far lane from about 1.4 a to 3.3 (a + L): the
    # faster the ego sweeps past, the shorter each car stays in that shadow.
    ("ego", "ego_t", "east", 1, 10, 12),
    ("truck_0", "truck", "east", 1, 40, 7),
    ("far_0", "car", "east", 0, 30, 13),
    ("far_1", "car", "east", 0, 60, 12.5),
    ("truck_1", "box_truck", "east", 1, 95, 7.5),
    ("far_2", "van", "east", 0, 85, 11),
    ("truck_2", "box_truck", "east", 1, 150, 7),
    ("far_3", "car", "east", 0, 120, 13.5),
    ("far_4", "car", "east", 0, 165, 13),
    ("left_0", "car_fast", "east", 2, 130, 16),
    ("truck_3", "truck", "east", 1, 215, 7.5),
    ("far_5", "car", "east", 0, 200, 13),
    ("truck_4", "box_truck", "east", 1, 280, 7),
    ("far_6", "car", "east", 0, 250, 12.5),
    ("far_7", "van", "east", 0, 300, 11),
    ("truck_5", "box_truck", "east", 1, 345, 7.5),
    ("far_8", "car", "east", 0, 330, 13),
]
# Oncoming (edge EW starts at x = +400). Trucks in the middle lane at 7.5 m/s, each with a car in
# the far lane at 9.5 m/s placed so that it trails the truck by ~5 m when the pair meets the ego
# (which drives x ~ -390 + 16 t): the truck then hides it for a short while at 24 m/s closing speed.
def oncoming_pairs():
    out = []
    for k, (truck_pos, vt) in enumerate([(330, "truck"), (250, "box_truck"), (160, "truck"), (70, "box_truck")]):
        meet_s = (790.0 - truck_pos) / (16.0 + 7.5)
        trail_m = 5.0 + (9.5 - 7.5) * meet_s
        out.append((f"on_truck_{k}", vt, "west", 1, truck_pos, 7.5))
        out.append((f"on_pair_{k}", "car_slow", "west", 0, round(truck_pos - trail_m, 1), 9.5))
    return out


WEST = oncoming_pairs() + [
    ("on_0", "car", "west", 2, 360, 12), ("on_1", "car_fast", "west", 2, 290, 15),
    ("on_2", "car", "west", 0, 350, 12), ("on_3", "car_fast", "west", 2, 200, 15),
    ("on_4", "van", "west", 0, 120, 11), ("on_5", "car_fast", "west", 2, 100, 15),
]
# Later oncoming vehicles enter at x = +400 and meet the ego in the second half of the run.
FLOWS = [
    ("on_car_l0", "car", "west", 0, 5, 40, 6.0),
    ("on_truck_l1", "box_truck", "west", 1, 4, 40, 6.0),
    ("on_car_l2", "car_fast", "west", 2, 1, 40, 7.0),
]


def main(out):
    lines = ["<routes>", VTYPES.rstrip("\n"),
             '  <route id="east" edges="WE"/>', '  <route id="west" edges="EW"/>']
    for vid, vt, route, lane, pos, speed in EAST + WEST:
        lines.append(f'  <vehicle id="{vid}" type="{vt}" route="{route}" depart="0" '
                     f'departLane="{lane}" departPos="{pos}" departSpeed="{speed}"/>')
    for fid, vt, route, lane, begin, end, period in sorted(FLOWS, key=lambda f: f[4]):  # SUMO wants files sorted by departure
        lines.append(f'  <flow id="{fid}" type="{vt}" route="{route}" begin="{begin}" end="{end}" '
                     f'period="{period}" departLane="{lane}" departPos="0" departSpeed="max"/>')
    lines.append("</routes>")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
