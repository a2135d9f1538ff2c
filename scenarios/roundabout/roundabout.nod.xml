<nodes>
  <node id="rE" x="22.000" y="0.000" type="priority"/>
  <node id="E" x="230.000" y="0.000"/>
  <node id="rN" x="0.000" y="22.000" type="priority"/>
  <node id="N" x="0.000" y="230.000"/>
  <node id="rW" x="-22.000" y="0.000" type="priority"/>
  <node id="W" x="-230.000" y="0.000"/>
  <node id="rS" x="-0.000" y="-22.000" type="priority"/>
  <node id="S" x="-0.000" y="-230.000"/>
</nodes>
