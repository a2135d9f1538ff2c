#!/bin/sh
# roundabout: regenerates the SUMO files of this scenario (SUMO 1.15, Debian). A one-lane
# roundabout (lane centre radius 24 m) with four two-way arms to +-230 m, from plain nodes/edges
# with an explicit <roundabout> (netconvert gives the ring right of way).
set -eu
cd "$(dirname "$0")"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
/usr/bin/python3 make_net.py
netconvert --node-files roundabout.nod.xml --edge-files roundabout.edg.xml -o roundabout.net.xml \
           --no-turnarounds --offset.disable-normalization
/usr/bin/python3 make_scene.py 41
