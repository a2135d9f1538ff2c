<routes>
  <!-- Sorted by departure (SUMO drops vehicles listed out of order). Pedestrian bodies 0.5 m deep,
       0.6 m wide, 1.75 m tall; walking 1.6 m/s at most. -->
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13.89" sigma="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="13.89" sigma="0" lcKeepRight="0" lcSpeedGain="0"/>
  <vType id="bus" vClass="bus" length="12.0" width="2.5" height="3.2" maxSpeed="12" sigma="0"/>
  <vType id="ped" vClass="pedestrian" length="0.5" width="0.6" height="1.75" maxSpeed="1.6" speedDev="0"/>
  <vType id="bike" vClass="bicycle" length="1.8" width="0.6" height="1.7" maxSpeed="5.0" speedDev="0" sigma="0"/>
  <route id="east_west" edges="EC CW"/>
  <route id="south_north" edges="SC CN"/>
  <route id="north_south" edges="NC CS"/>
  <!-- The bus stops in the right lane 22 m short of the junction for the whole run. -->
  <vehicle id="bus" type="bus" route="east_west" depart="0" departLane="2" departPos="150" departSpeed="0">
    <stop lane="EC_2" endPos="168" duration="200"/>
  </vehicle>
  <vehicle id="ego" type="ego_t" route="east_west" depart="0" departLane="3" departPos="90" departSpeed="10"/>
  <flow id="northbound" type="car" route="south_north" begin="0" end="40" period="4.0" departLane="2" departPos="60" departSpeed="12"/>
  <!-- Cyclists ride west in the bike lane, passing the stopped bus on its kerb side, hidden by it. -->
  <flow id="cyclists_west" type="bike" route="east_west" begin="0" end="24" period="4.0" departLane="1" departPos="110" departSpeed="4.5"/>
  <!-- Walk west on the north sidewalk behind the stopped bus, then cross the east arm in front of it. -->
  <personFlow id="behind_bus" type="ped" begin="0" end="12" period="2.5" departPos="150">
    <walk from="EC" to="CE" arrivalPos="20"/>
  </personFlow>
  <flow id="southbound" type="car" route="north_south" begin="1" end="40" period="5.0" departLane="3" departPos="60" departSpeed="12"/>
  <!-- Cross the east arm northwards, then walk east behind the bus. -->
  <personFlow id="toward_bus" type="ped" begin="1" end="30" period="4.0" departPos="30">
    <walk from="CE" to="EC" arrivalPos="120"/>
  </personFlow>
</routes>
