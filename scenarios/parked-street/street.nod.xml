<nodes>
  <node id="W" x="-260" y="0"/>
  <node id="N0" x="-200" y="0"/>
  <node id="N1" x="-100" y="0"/>
  <node id="N2" x="0" y="0"/>
  <node id="N3" x="100" y="0"/>
  <node id="N4" x="200" y="0"/>
  <node id="E" x="260" y="0"/>
</nodes>
