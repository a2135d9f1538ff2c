<nodes>
  <node id="W" x="-400" y="0"/>
  <node id="E" x="400" y="0"/>
</nodes>
