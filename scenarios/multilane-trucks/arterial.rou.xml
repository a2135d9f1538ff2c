<routes>
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13.5" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="car_fast" vClass="passenger" length="4.6" width="1.85" height="1.45" maxSpeed="16.6" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="car_slow" vClass="passenger" length="4.3" width="1.75" height="1.5" maxSpeed="9.5" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="11" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="truck" vClass="truck" length="12.0" width="2.55" height="3.8" maxSpeed="7.5" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="box_truck" vClass="truck" length="8.5" width="2.5" height="3.4" maxSpeed="7.5" sigma="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="16.5" sigma="0" lcKeepRight="0"/>
  <route id="east" edges="WE"/>
  <route id="west" edges="EW"/>
  <vehicle id="ego" type="ego_t" route="east" depart="0" departLane="1" departPos="10" departSpeed="12"/>
  <vehicle id="truck_0" type="truck" route="east" depart="0" departLane="1" departPos="40" departSpeed="7"/>
  <vehicle id="far_0" type="car" route="east" depart="0" departLane="0" departPos="30" departSpeed="13"/>
  <vehicle id="far_1" type="car" route="east" depart="0" departLane="0" departPos="60" departSpeed="12.5"/>
  <vehicle id="truck_1" type="box_truck" route="east" depart="0" departLane="1" departPos="95" departSpeed="7.5"/>
  <vehicle id="far_2" type="van" route="east" depart="0" departLane="0" departPos="85" departSpeed="11"/>
  <vehicle id="truck_2" type="box_truck" route="east" depart="0" departLane="1" departPos="150" departSpeed="7"/>
  <vehicle id="far_3" type="car" route="east" depart="0" departLane="0" departPos="120" departSpeed="13.5"/>
  <vehicle id="far_4" type="car" route="east" depart="0" departLane="0" departPos="165" departSpeed="13"/>
  <vehicle id="left_0" type="car_fast" route="east" depart="0" departLane="2" departPos="130" departSpeed="16"/>
  <vehicle id="truck_3" type="truck" route="east" depart="0" departLane="1" departPos="215" departSpeed="7.5"/>
  <vehicle id="far_5" type="car" route="east" depart="0" departLane="0" departPos="200" departSpeed="13"/>
  <vehicle id="truck_4" type="box_truck" route="east" depart="0" departLane="1" departPos="280" departSpeed="7"/>
  <vehicle id="far_6" type="car" route="east" depart="0" departLane="0" departPos="250" departSpeed="12.5"/>
  <vehicle id="far_7" type="van" route="east" depart="0" departLane="0" departPos="300" departSpeed="11"/>
  <vehicle id="truck_5" type="box_truck" route="east" depart="0" departLane="1" departPos="345" departSpeed="7.5"/>
  <vehicle id="far_8" type="car" route="east" depart="0" departLane="0" departPos="330" departSpeed="13"/>
  <vehicle id="on_truck_0" type="truck" route="west" depart="0" departLane="1" departPos="330" departSpeed="7.5"/>
  <vehicle id="on_pair_0" type="car_slow" route="west" depart="0" departLane="0" departPos="285.9" departSpeed="9.5"/>
  <vehicle id="on_truck_1" type="box_truck" route="west" depart="0" departLane="1" departPos="250" departSpeed="7.5"/>
  <vehicle id="on_pair_1" type="car_slow" route="west" depart="0" departLane="0" departPos="199.0" departSpeed="9.5"/>
  <vehicle id="on_truck_2" type="truck" route="west" depart="0" departLane="1" departPos="160" departSpeed="7.5"/>
  <vehicle id="on_pair_2" type="car_slow" route="west" depart="0" departLane="0" departPos="101.4" departSpeed="9.5"/>
  <vehicle id="on_truck_3" type="box_truck" route="west" depart="0" departLane="1" departPos="70" departSpeed="7.5"/>
  <vehicle id="on_pair_3" type="car_slow" route="west" depart="0" departLane="0" departPos="3.7" departSpeed="9.5"/>
  <vehicle id="on_0" type="car" route="west" depart="0" departLane="2" departPos="360" departSpeed="12"/>
  <vehicle id="on_1" type="car_fast" route="west" depart="0" departLane="2" departPos="290" departSpeed="15"/>
  <vehicle id="on_2" type="car" route="west" depart="0" departLane="0" departPos="350" departSpeed="12"/>
  <vehicle id="on_3" type="car_fast" route="west" depart="0" departLane="2" departPos="200" departSpeed="15"/>
  <vehicle id="on_4" type="van" route="west" depart="0" departLane="0" departPos="120" departSpeed="11"/>
  <vehicle id="on_5" type="car_fast" route="west" depart="0" departLane="2" departPos="100" departSpeed="15"/>
  <flow id="on_car_l2" type="car_fast" route="west" begin="1" end="40" period="7.0" departLane="2" departPos="0" departSpeed="max"/>
  <flow id="on_truck_l1" type="box_truck" route="west" begin="4" end="40" period="6.0" departLane="1" departPos="0" departSpeed="max"/>
  <flow id="on_car_l0" type="car" route="west" begin="5" end="40" period="6.0" departLane="0" departPos="0" departSpeed="max"/>
</routes>
