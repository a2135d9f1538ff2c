"""Writes the randomTrips weight files: every trip ends on an edge leaving the grid (so nothing
vanishes at a junction in view), the initial population starts anywhere inside it."""
import re
import sys

FRINGE = re.compile(r"^(left|right|top|bottom)\d+$")


def edges(net):
    for m in re.finditer(r'<edge id="([^":]+)" from="([^"]+)" to="([^"]+)"', open(net).read()):
        yield m.groups()


def write(path, ids):
    with open(path, "w") as f:
        f.write('<edgedata>\n  <interval begin="0" end="3600">\n')
        for e in ids:
            f.write(f'    <edge id="{e}" value="1"/>\n')
        f.write("  </interval>\n</edgedata>\n")


def main(net):
    all_edges = list(edges(net))
    leaving = [e for e, a, b in all_edges if FRINGE.match(b)]
    inside = [e for e, a, b in all_edges if not FRINGE.match(a) and not FRINGE.match(b)]
    write("init.dst.xml", leaving)
    write("init.src.xml", inside)
    write("stream.dst.xml", leaving)


if __name__ == "__main__":
    main(sys.argv[1])
