<connections>
  <!-- Only the driving lanes connect: every parking lane ends at the next junction, so a
       car pulling out has to change into the driving lane at once (smoothly, over
       lanechange.duration), and nothing ever drives along the parked row. -->
  <connection from="W_N0" to="N0_N1" fromLane="0" toLane="1"/>
  <connection from="N1_N0" to="N0_W" fromLane="1" toLane="0"/>
  <connection from="N0_N1" to="N1_N2" fromLane="1" toLane="1"/>
  <connection from="N2_N1" to="N1_N0" fromLane="1" toLane="1"/>
  <connection from="N1_N2" to="N2_N3" fromLane="1" toLane="1"/>
  <connection from="N3_N2" to="N2_N1" fromLane="1" toLane="1"/>
  <connection from="N2_N3" to="N3_N4" fromLane="1" toLane="1"/>
  <connection from="N4_N3" to="N3_N2" fromLane="1" toLane="1"/>
  <connection from="N3_N4" to="N4_E" fromLane="1" toLane="0"/>
  <connection from="E_N4" to="N4_N3" fromLane="0" toLane="1"/>
</connections>
