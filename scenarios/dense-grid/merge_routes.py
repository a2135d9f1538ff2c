"""Writes dense.rou.xml: the traffic mix, the ego (in from the west stub, left at the second
junction, right at the next, out east) and the two duarouter outputs, sorted by departure as SUMO
requires."""
import re
import sys

EGO = ('  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="12" sigma="0"/>\n'
       '  <vehicle id="ego" type="ego_t" depart="0.00" departLane="best" departPos="20" departSpeed="8">\n'
       '    <route edges="left1A1 A1B1 B1B2 B2C2 C2D2 D2right2"/>\n  </vehicle>\n')


def vehicles(path, at_start):
    """(depart, xml) of every vehicle; at_start: all depart at t = 0 (randomTrips spaces them by
    1/p, which would leave the ego alone for its first frames)."""
    text = open(path).read()
    for m in re.finditer(r"  <vehicle .*?</vehicle>\n", text, flags=re.S):
        xml = re.sub(r'depart="[^"]+"', 'depart="0.00"', m.group(0)) if at_start else m.group(0)
        yield float(re.search(r'depart="([^"]+)"', xml).group(1)), xml


def main(types, out, init_routes, stream_routes):
    mix = re.search(r"  <vTypeDistribution.*?</vTypeDistribution>\n", open(types).read(), flags=re.S).group(0)
    body = sorted(list(vehicles(init_routes, True)) + list(vehicles(stream_routes, False)),
                  key=lambda v: v[0])
    with open(out, "w") as f:
        f.write("<routes>\n" + mix + EGO + "".join(x for _, x in body) + "</routes>\n")


if __name__ == "__main__":
    main(*sys.argv[1:])
