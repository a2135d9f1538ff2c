#!/bin/sh
# dense-grid: regenerates the SUMO files of this scenario (SUMO 1.15, Debian). A 4 x 4 grid of
# signalised junctions 100 m apart (3 x 3 blocks, nodes at x, y = 100..400), two lanes each way,
# with 100 m stubs at the fringe where traffic enters and leaves. Actuated 30 s signal cycles: with
# the default static 90 s cycle the first red holds the whole grid (and the ego) for 45 s.
set -eu
cd "$(dirname "$0")"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
RT="/usr/bin/python3 $SUMO_HOME/tools/randomTrips.py"
netgenerate --grid --grid.number=4 --grid.length=100 --grid.attach-length=100 \
            --default.lanenumber=2 --default.speed=13.89 --default-junction-type traffic_light \
            --tls.default-type actuated --tls.cycle.time 30 \
            --no-turnarounds -o dense.net.xml
/usr/bin/python3 make_weights.py dense.net.xml
# 100 vehicles already inside the grid at t = 0 (random free positions), then a stream from the fringe.
$RT -n dense.net.xml -a types.add.xml -b 0 -e 1 -p 0.01 --seed 51 --prefix init \
    --weights-prefix init --min-distance 150 --validate \
    --trip-attributes 'type="mix" departLane="best" departPos="random_free" departSpeed="max"' \
    -o init.trips.xml -r init.rou.xml
$RT -n dense.net.xml -a types.add.xml -b 1 -e 40 -p 0.6 --seed 52 --prefix in \
    --weights-prefix stream --fringe-factor max --min-distance 200 --validate \
    --trip-attributes 'type="mix" departLane="best" departSpeed="max"' \
    -o stream.trips.xml -r stream.rou.xml
/usr/bin/python3 merge_routes.py types.add.xml dense.rou.xml init.rou.xml stream.rou.xml
rm -f init.trips.xml stream.trips.xml init.rou.xml stream.rou.xml init.rou.alt.xml stream.rou.alt.xml \
      init.src.xml init.dst.xml stream.dst.xml
