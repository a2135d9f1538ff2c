<routes>
  <!-- Sorted by departure (SUMO drops vehicles listed out of order). The truck turns right across
       the bike lane and waits in the junction for the cyclists riding straight on its right. -->
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13.89" sigma="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="9.0" sigma="0" lcKeepRight="0" lcSpeedGain="0"/>
  <vType id="truck" vClass="truck" length="10.0" width="2.5" height="3.4" maxSpeed="9.0" sigma="0"/>
  <vType id="bike" vClass="bicycle" length="1.8" width="0.6" height="1.7" maxSpeed="5.0" speedDev="0" sigma="0"/>
  <vType id="ped" vClass="pedestrian" length="0.5" width="0.6" height="1.75" maxSpeed="1.5" speedDev="0"/>
  <route id="south_north" edges="SC CN"/>
  <route id="south_east" edges="SC CE"/>
  <route id="north_south" edges="NC CS"/>
  <vehicle id="ego" type="ego_t" route="south_north" depart="0" departLane="3" departPos="70" departSpeed="9"/>
  <vehicle id="truck" type="truck" route="south_east" depart="0" departLane="2" departPos="95" departSpeed="9"/>
  <flow id="southbound" type="car" route="north_south" begin="0" end="30" period="4.0" departLane="3" departPos="80" departSpeed="12"/>
  <flow id="bike" type="bike" route="south_north" begin="0" end="20" period="3.5" departLane="1" departPos="120" departSpeed="5"/>
  <personFlow id="east_walk" type="ped" begin="0" end="25" period="4.0" departPos="150">
    <walk from="SC" to="CN" arrivalPos="40"/>
  </personFlow>
</routes>
