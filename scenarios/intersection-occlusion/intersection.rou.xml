<routes>
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13.89" sigma="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="13.89" sigma="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="13.89" sigma="0"/>
  <vType id="truck" vClass="truck" length="9.0" width="2.5" height="3.4" maxSpeed="12" sigma="0"/>
  <route id="south_north" edges="SC CN"/>
  <route id="south_east" edges="SC CE"/>
  <route id="east_west" edges="EC CW"/>
  <route id="west_east" edges="WC CE"/>
  <route id="north_south" edges="NC CS"/>
  <route id="north_east" edges="NC CE"/>
  <!-- Cross traffic during the ego's red: passes behind the bus parked at the south-east corner. -->
  <vehicle id="queue_car" type="car" route="south_north" depart="0" departLane="0" departPos="130" departSpeed="10"/>
  <vehicle id="ego" type="ego_t" route="south_east" depart="0" departLane="0" departPos="100" departSpeed="10"/>
  <flow id="westbound" type="car" route="east_west" begin="0" end="24" period="3.0" departLane="0" departPos="40" departSpeed="12"/>
  <flow id="eastbound" type="car" route="west_east" begin="0" end="24" period="4.0" departLane="0" departPos="60" departSpeed="12"/>
  <flow id="westbound_fast" type="car" route="east_west" begin="1.5" end="24" period="6.0" departLane="1" departPos="20" departSpeed="13"/>
  <vehicle id="follower" type="van" route="south_north" depart="4" departLane="1" departPos="60" departSpeed="10"/>
  <vehicle id="cross_truck" type="truck" route="west_east" depart="6" departLane="1" departPos="80" departSpeed="11"/>
  <flow id="southbound" type="car" route="north_south" begin="25" end="40" period="5.0" departLane="1" departPos="80" departSpeed="12"/>
  <vehicle id="north_turner" type="car" route="north_east" depart="26" departLane="0" departPos="120" departSpeed="10"/>
</routes>
