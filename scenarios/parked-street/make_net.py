"""Writes street.edg.xml and street.con.xml: a 520 m street (x from -260 to 260), one driving lane
each way plus a kerbside parking lane on the four inner 100 m segments."""

NODES = ["W", "N0", "N1", "N2", "N3", "N4", "E"]  # street.nod.xml, west to east


def two_lane(i):
    """Edge between NODES[i] and NODES[i+1] has the parking lane (inner segments only)."""
    return 1 <= i <= len(NODES) - 3


def main():
    edges = ["<edges>",
             "  <!-- Inner segments: lane 0 is the kerbside parking lane (taxi class only, so through",
             "       traffic never enters it), lane 1 the driving lane. End edges: driving lane only. -->"]
    for i in range(len(NODES) - 1):
        a, b = NODES[i], NODES[i + 1]
        for f, t in ((a, b), (b, a)):
            attrs = f'id="{f}_{t}" from="{f}" to="{t}" speed="11.11" width="3.5"'
            if two_lane(i):
                edges += [f'  <edge {attrs} numLanes="2">', '    <lane index="0" allow="taxi" width="2.5"/>',
                          "  </edge>"]
            else:
                edges.append(f'  <edge {attrs} numLanes="1"/>')
    edges.append("</edges>")
    cons = ["<connections>",
            "  <!-- Only the driving lanes connect: every parking lane ends at the next junction, so a",
            "       car pulling out has to change into the driving lane at once (smoothly, over",
            "       lanechange.duration), and nothing ever drives along the parked row. -->"]
    for i in range(1, len(NODES) - 1):  # junction NODES[i] between edge i-1 and edge i
        a, j, b = NODES[i - 1], NODES[i], NODES[i + 1]
        east_from, east_to = int(two_lane(i - 1)), int(two_lane(i))
        cons.append(f'  <connection from="{a}_{j}" to="{j}_{b}" fromLane="{east_from}" toLane="{east_to}"/>')
        cons.append(f'  <connection from="{b}_{j}" to="{j}_{a}" fromLane="{east_to}" toLane="{east_from}"/>')
    cons.append("</connections>")
    with open("street.edg.xml", "w") as f:
        f.write("\n".join(edges) + "\n")
    with open("street.con.xml", "w") as f:
        f.write("\n".join(cons) + "\n")


if __name__ == "__main__":
    main()
