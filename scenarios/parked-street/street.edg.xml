<edges>
  <!-- Inner segments: lane 0 is the kerbside parking lane (taxi class only, so through
       traffic never enters it), lane 1 the driving lane. End edges: driving lane only. -->
  <edge id="W_N0" from="W" to="N0" speed="11.11" width="3.5" numLanes="1"/>
  <edge id="N0_W" from="N0" to="W" speed="11.11" width="3.5" numLanes="1"/>
  <edge id="N0_N1" from="N0" to="N1" speed="11.11" width="3.5" numLanes="2">
    <lane index="0" allow="taxi" width="2.5"/>
  </edge>
  <edge id="N1_N0" from="N1" to="N0" speed="11.11" width="3.5" numLanes="2">
    <lane index="0" allow="taxi" width="2.5"/>
  </edge>
  <edge id="N1_N2" from="N1" to="N2" speed="11.11" width="3.5" numLanes="2">
    <lane index="0" allow="taxi" width="2.5"/>
  </edge>
  <edge id="N2_N1" from="N2" to="N1" speed="11.11" width="3.5" numLanes="2">
    <lane index="0" allow="taxi" width="2.5"/>
  </edge>
  <edge id="N2_N3" from="N2" to="N3" speed="11.11" width="3.5" numLanes="2">
    <lane index="0" allow="taxi" width="2.5"/>
  </edge>
  <edge id="N3_N2" from="N3" to="N2" speed="11.11" width="3.5" numLanes="2">
    <lane index="0" allow="taxi" width="2.5"/>
  </edge>
  <edge id="N3_N4" from="N3" to="N4" speed="11.11" width="3.5" numLanes="2">
    <lane index="0" allow="taxi" width="2.5"/>
  </edge>
  <edge id="N4_N3" from="N4" to="N3" speed="11.11" width="3.5" numLanes="2">
    <lane index="0" allow="taxi" width="2.5"/>
  </edge>
  <edge id="N4_E" from="N4" to="E" speed="11.11" width="3.5" numLanes="1"/>
  <edge id="E_N4" from="E" to="N4" speed="11.11" width="3.5" numLanes="1"/>
</edges>
