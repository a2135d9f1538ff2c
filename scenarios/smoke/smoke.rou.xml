<routes>
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="14" sigma="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="11" sigma="0"/>
  <vType id="truck" vClass="truck" length="10.0" width="2.5" height="3.4" maxSpeed="9" sigma="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="12" sigma="0"/>
  <route id="east" edges="WE"/>
  <route id="west" edges="EW"/>
  <vehicle id="lead" type="car" route="east" depart="0" departLane="0" departPos="150" departSpeed="9"/>
  <vehicle id="truck" type="truck" route="east" depart="0" departLane="0" departPos="115" departSpeed="9"/>
  <vehicle id="ego" type="ego_t" route="east" depart="0" departLane="0" departPos="95" departSpeed="9"/>
  <vehicle id="overtaker" type="car" route="east" depart="0" departLane="1" departPos="60" departSpeed="13"/>
  <vehicle id="oncoming_0" type="car" route="west" depart="0" departLane="0" departPos="80" departSpeed="12"/>
  <vehicle id="oncoming_1" type="van" route="west" depart="3" departLane="1" departPos="20" departSpeed="12"/>
</routes>
