<routes>
  <!-- Sorted by departure (SUMO drops vehicles listed out of order). Children 0.35 x 0.45 x 1.3 m,
       adults 0.5 x 0.6 x 1.75 m. The crossings are green with the north-south traffic (0-37 s). -->
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13.89" sigma="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="13.89" sigma="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="13.89" sigma="0" lcKeepRight="0" lcSpeedGain="0"/>
  <vType id="child" vClass="pedestrian" length="0.35" width="0.45" height="1.3" maxSpeed="1.3" speedDev="0"/>
  <vType id="adult" vClass="pedestrian" length="0.5" width="0.6" height="1.75" maxSpeed="1.4" speedDev="0"/>
  <vType id="bike" vClass="bicycle" length="1.8" width="0.6" height="1.7" maxSpeed="5.0" speedDev="0" sigma="0"/>
  <route id="west_east" edges="WC CE"/>
  <route id="south_north" edges="SC CN"/>
  <route id="north_south" edges="NC CS"/>
  <vehicle id="queue_van" type="van" route="west_east" depart="0" departLane="2" departPos="160" departSpeed="8"/>
  <vehicle id="ego" type="ego_t" route="west_east" depart="0" departLane="3" departPos="110" departSpeed="10"/>
  <vehicle id="queue_car" type="car" route="west_east" depart="0" departLane="2" departPos="130" departSpeed="9"/>
  <flow id="northbound" type="car" route="south_north" begin="0" end="40" period="5.0" departLane="2" departPos="60" departSpeed="12"/>
  <!-- Older pupils cycle east in the bike lane ahead of the ego, beside the queue, and north across
       the junction in front of it. -->
  <flow id="cyclists_east" type="bike" route="west_east" begin="0" end="24" period="4.0" departLane="1" departPos="135" departSpeed="4.5"/>
  <flow id="cyclists_north" type="bike" route="south_north" begin="0" end="30" period="5.0" departLane="1" departPos="110" departSpeed="4.5"/>
  <personFlow id="north_arm" type="adult" begin="0" end="25" period="2.5" departPos="20">
    <walk from="CW" to="CN" arrivalPos="30"/>
  </personFlow>
  <!-- Children walk east on the south sidewalk behind the queue, then cross the west arm. -->
  <personFlow id="pupils_south" type="child" begin="0" end="20" period="1.2" departPos="168">
    <walk from="WC" to="CW" arrivalPos="15"/>
  </personFlow>
  <personFlow id="pupils_north" type="child" begin="0" end="20" period="1.5" departPos="10">
    <walk from="CW" to="WC" arrivalPos="160"/>
  </personFlow>
  <personFlow id="parents" type="adult" begin="0.5" end="20" period="3.0" departPos="163">
    <walk from="WC" to="CW" arrivalPos="25"/>
  </personFlow>
  <flow id="southbound" type="car" route="north_south" begin="2" end="40" period="5.0" departLane="3" departPos="60" departSpeed="12"/>
</routes>
