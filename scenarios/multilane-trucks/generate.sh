#!/bin/sh
# multilane-trucks: regenerates the SUMO files of this scenario (SUMO 1.15, Debian).
# A straight 800 m arterial, three lanes each way (x from -400 to 400; right-hand traffic, so the
# eastbound lanes are at y = -8.0 (lane 0, far), -4.8 (lane 1, trucks), -1.6 (lane 2, ego)).
set -eu
cd "$(dirname "$0")"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
netconvert --node-files arterial.nod.xml --edge-files arterial.edg.xml -o arterial.net.xml \
           --no-turnarounds --offset.disable-normalization
/usr/bin/python3 make_routes.py arterial.rou.xml
/usr/bin/python3 make_buildings.py arterial.poly.xml 23
