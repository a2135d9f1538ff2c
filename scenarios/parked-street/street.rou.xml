<routes>
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="11.1" sigma="0" lcKeepRight="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.4" maxSpeed="10" sigma="0" lcKeepRight="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="11.1" sigma="0" lcKeepRight="0"/>
  <vType id="parker" vClass="taxi" length="4.4" width="1.8" height="1.5" maxSpeed="11.1" sigma="0" accel="2.0"/>
  <vehicle id="ego" type="ego_t" depart="0" departLane="0" departPos="5" departSpeed="8"><route edges="W_N0 N0_N1 N1_N2 N2_N3 N3_N4 N4_E"/></vehicle>
  <vehicle id="lead_van" type="van" depart="0" departLane="1" departPos="20" departSpeed="9"><route edges="N0_N1 N1_N2 N2_N3 N3_N4 N4_E"/></vehicle>
  <vehicle id="pull_s1" type="parker" depart="0" departLane="0" departPos="80.0" departSpeed="0"><route edges="N0_N1 N1_N2 N2_N3 N3_N4 N4_E"/><stop lane="N0_N1_0" endPos="80.0" until="7.5"/></vehicle>
  <vehicle id="pull_s2" type="parker" depart="0" departLane="0" departPos="84.0" departSpeed="0"><route edges="N1_N2 N2_N3 N3_N4 N4_E"/><stop lane="N1_N2_0" endPos="84.0" until="18.0"/></vehicle>
  <vehicle id="pull_s3" type="parker" depart="0" departLane="0" departPos="82.0" departSpeed="0"><route edges="N2_N3 N3_N4 N4_E"/><stop lane="N2_N3_0" endPos="82.0" until="28.0"/></vehicle>
  <vehicle id="pull_n1" type="parker" depart="0" departLane="0" departPos="78.0" departSpeed="0"><route edges="N2_N1 N1_N0 N0_W"/><stop lane="N2_N1_0" endPos="78.0" until="9.0"/></vehicle>
  <vehicle id="pull_n2" type="parker" depart="0" departLane="0" departPos="72.0" departSpeed="0"><route edges="N3_N2 N2_N1 N1_N0 N0_W"/><stop lane="N3_N2_0" endPos="72.0" until="19.0"/></vehicle>
  <vehicle id="pull_n3" type="parker" depart="0" departLane="0" departPos="62.0" departSpeed="0"><route edges="N4_N3 N3_N2 N2_N1 N1_N0 N0_W"/><stop lane="N4_N3_0" endPos="62.0" until="27.0"/></vehicle>
  <vehicle id="oncoming_0" type="car" depart="0" departLane="1" departPos="40" departSpeed="9"><route edges="N4_N3 N3_N2 N2_N1 N1_N0 N0_W"/></vehicle>
  <vehicle id="oncoming_1" type="van" depart="0" departLane="1" departPos="60" departSpeed="9"><route edges="N3_N2 N2_N1 N1_N0 N0_W"/></vehicle>
  <vehicle id="oncoming_2" type="car" depart="0" departLane="1" departPos="20" departSpeed="9"><route edges="N3_N2 N2_N1 N1_N0 N0_W"/></vehicle>
  <vehicle id="oncoming_3" type="car" depart="0" departLane="1" departPos="50" departSpeed="9"><route edges="N2_N1 N1_N0 N0_W"/></vehicle>
  <vehicle id="oncoming_4" type="car" depart="0" departLane="1" departPos="70" departSpeed="9"><route edges="N1_N0 N0_W"/></vehicle>
  <flow id="oncoming_car" type="car" begin="2" end="35" period="6" departLane="0" departPos="0" departSpeed="max"><route edges="E_N4 N4_N3 N3_N2 N2_N1 N1_N0 N0_W"/></flow>
  <flow id="oncoming_van" type="van" begin="5" end="35" period="13" departLane="0" departPos="0" departSpeed="max"><route edges="E_N4 N4_N3 N3_N2 N2_N1 N1_N0 N0_W"/></flow>
</routes>
