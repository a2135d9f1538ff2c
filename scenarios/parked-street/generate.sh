#!/bin/sh
# parked-street: regenerates the SUMO files of this scenario and the generated scene blocks of
# scenario.yaml (SUMO 1.15, Debian). A 520 m street (x from -260 to 260), one driving lane each way
# (centre |y| = 1.75) and a kerbside parking lane on the inner 400 m (centre |y| = 4.75).
set -eu
cd "$(dirname "$0")"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
/usr/bin/python3 make_net.py
netconvert --node-files street.nod.xml --edge-files street.edg.xml --connection-files street.con.xml \
           -o street.net.xml --no-turnarounds --offset.disable-normalization
/usr/bin/python3 make_scene.py 31
