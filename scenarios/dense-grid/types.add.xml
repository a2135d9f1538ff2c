<additional>
  <!-- The traffic mix the random trips draw from (SUMO draws the type of each vehicle from its seed). -->
  <vTypeDistribution id="mix">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13.89" probability="0.72"/>
    <vType id="car_long" vClass="passenger" length="4.9" width="1.9" height="1.6" maxSpeed="13.89" probability="0.12"/>
    <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="12.5" probability="0.10"/>
    <vType id="truck" vClass="truck" length="9.0" width="2.5" height="3.4" maxSpeed="11.1" probability="0.06"/>
  </vTypeDistribution>
</additional>
