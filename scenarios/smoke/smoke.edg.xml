<edges>
  <edge id="WE" from="W" to="E" numLanes="2" speed="13.89"/>
  <edge id="EW" from="E" to="W" numLanes="2" speed="13.89"/>
</edges>
