<routes>
  <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13" sigma="0"/>
  <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="12" sigma="0"/>
  <vType id="bus" vClass="bus" length="12.0" width="2.55" height="3.2" maxSpeed="11" sigma="0"/>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="12" sigma="0"/>
  <routeDistribution id="from_E">
    <route id="E_1" edges="E_in rE_rN N_out" probability="0.35"/>
    <route id="E_2" edges="E_in rE_rN rN_rW W_out" probability="0.4"/>
    <route id="E_3" edges="E_in rE_rN rN_rW rW_rS S_out" probability="0.25"/>
  </routeDistribution>
  <routeDistribution id="from_N">
    <route id="N_1" edges="N_in rN_rW W_out" probability="0.35"/>
    <route id="N_2" edges="N_in rN_rW rW_rS S_out" probability="0.4"/>
    <route id="N_3" edges="N_in rN_rW rW_rS rS_rE E_out" probability="0.25"/>
  </routeDistribution>
  <routeDistribution id="from_W">
    <route id="W_1" edges="W_in rW_rS S_out" probability="0.35"/>
    <route id="W_2" edges="W_in rW_rS rS_rE E_out" probability="0.4"/>
    <route id="W_3" edges="W_in rW_rS rS_rE rE_rN N_out" probability="0.25"/>
  </routeDistribution>
  <routeDistribution id="from_S">
    <route id="S_1" edges="S_in rS_rE E_out" probability="0.35"/>
    <route id="S_2" edges="S_in rS_rE rE_rN N_out" probability="0.4"/>
    <route id="S_3" edges="S_in rS_rE rE_rN rN_rW W_out" probability="0.25"/>
  </routeDistribution>
  <vehicle id="ego" type="ego_t" depart="0" departPos="65" departSpeed="10"><route edges="S_in rS_rE rE_rN rN_rW W_out"/></vehicle>
  <vehicle id="lead" type="car" depart="0" departPos="100" departSpeed="10"><route edges="S_in rS_rE rE_rN N_out"/></vehicle>
  <vehicle id="e_0" type="car" depart="0" departPos="150" departSpeed="11"><route edges="E_in rE_rN N_out"/></vehicle>
  <vehicle id="e_1" type="van" depart="0" departPos="100" departSpeed="11"><route edges="E_in rE_rN rN_rW W_out"/></vehicle>
  <vehicle id="n_0" type="bus" depart="0" departPos="160" departSpeed="9"><route edges="N_in rN_rW rW_rS S_out"/></vehicle>
  <vehicle id="n_1" type="car" depart="0" departPos="110" departSpeed="11"><route edges="N_in rN_rW rW_rS rS_rE E_out"/></vehicle>
  <vehicle id="w_0" type="car" depart="0" departPos="170" departSpeed="11"><route edges="W_in rW_rS S_out"/></vehicle>
  <vehicle id="w_1" type="car" depart="0" departPos="120" departSpeed="11"><route edges="W_in rW_rS rS_rE E_out"/></vehicle>
  <vehicle id="w_2" type="van" depart="0" departPos="60" departSpeed="11"><route edges="W_in rW_rS rS_rE rE_rN N_out"/></vehicle>
  <vehicle id="ring_0" type="car" depart="0" departPos="5" departSpeed="7"><route edges="rE_rN rN_rW rW_rS S_out"/></vehicle>
  <vehicle id="ring_1" type="car" depart="0" departPos="5" departSpeed="7"><route edges="rW_rS rS_rE E_out"/></vehicle>
  <vehicle id="ring_2" type="van" depart="0" departPos="5" departSpeed="7"><route edges="rN_rW rW_rS S_out"/></vehicle>
  <flow id="f_W_car" type="car" route="from_W" begin="0.5" end="40" period="5.0" departPos="0" departSpeed="max"/>
  <flow id="f_E_car" type="car" route="from_E" begin="1" end="40" period="5.5" departPos="0" departSpeed="max"/>
  <flow id="f_N_car" type="car" route="from_N" begin="2" end="40" period="6.0" departPos="0" departSpeed="max"/>
  <flow id="f_E_van" type="van" route="from_E" begin="4" end="40" period="17.0" departPos="0" departSpeed="max"/>
  <flow id="f_S_car" type="car" route="from_S" begin="9" end="40" period="8.0" departPos="0" departSpeed="max"/>
  <flow id="f_N_bus" type="bus" route="from_N" begin="12" end="40" period="30.0" departPos="0" departSpeed="max"/>
</routes>
