<nodes>
  <node id="W" x="-200" y="0"/>
  <node id="E" x="200" y="0"/>
</nodes>
