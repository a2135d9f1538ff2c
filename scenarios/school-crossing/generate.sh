#!/bin/sh
# school-crossing: regenerates the SUMO network (SUMO 1.15, Debian). A four-way junction at the
# origin, arms 200 m long, two lanes each way plus a 1.5 m bike lane and a 2 m sidewalk on each
# side (--sidewalks.guess), zebra crossings on all four arms (--crossings.guess) and netconvert's
# default signal program (north-south green first for 37 + 5 s, with the east and west crossings).
# Lanes of an arm: 0 sidewalk (centre 8.9 m from the axis), 1 bike lane (7.15), 2 right car lane
# (4.8), 3 left car lane (1.6). The routes file is hand-written.
set -eu
cd "$(dirname "$0")"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
netconvert --node-files vru.nod.xml --edge-files vru.edg.xml -o vru.net.xml --no-turnarounds \
           --offset.disable-normalization --sidewalks.guess --crossings.guess
