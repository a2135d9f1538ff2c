<edges>
  <edge id="WE" from="W" to="E" numLanes="3" speed="16.67"/>
  <edge id="EW" from="E" to="W" numLanes="3" speed="16.67"/>
</edges>
