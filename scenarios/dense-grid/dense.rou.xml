<routes>
  <vTypeDistribution id="mix">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" height="1.5" maxSpeed="13.89" probability="0.72"/>
    <vType id="car_long" vClass="passenger" length="4.9" width="1.9" height="1.6" maxSpeed="13.89" probability="0.12"/>
    <vType id="van" vClass="delivery" length="5.5" width="2.0" height="2.3" maxSpeed="12.5" probability="0.10"/>
    <vType id="truck" vClass="truck" length="9.0" width="2.5" height="3.4" maxSpeed="11.1" probability="0.06"/>
  </vTypeDistribution>
  <vType id="ego_t" vClass="passenger" length="4.6" width="1.8" height="1.5" maxSpeed="12" sigma="0"/>
  <vehicle id="ego" type="ego_t" depart="0.00" departLane="best" departPos="20" departSpeed="8">
    <route edges="left1A1 A1B1 B1B2 B2C2 C2D2 D2right2"/>
  </vehicle>
  <vehicle id="init0" type="van" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="init1" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
  <vehicle id="init2" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
  <vehicle id="init3" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
  <vehicle id="init4" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
  <vehicle id="init5" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
  <vehicle id="init6" type="car_long" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="init7" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
  <vehicle id="init8" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="init9" type="car_long" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
  <vehicle id="init10" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="init11" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
  <vehicle id="init12" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D0D1 D1D2 D2right2"/>
    </vehicle>
  <vehicle id="init13" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1A1 A1left1"/>
    </vehicle>
  <vehicle id="init14" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
  <vehicle id="init15" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2left2"/>
    </vehicle>
  <vehicle id="init16" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init17" type="van" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="init18" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
  <vehicle id="init19" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init20" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D2D1 D1D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init21" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
  <vehicle id="init22" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D0D1 D1D2 D2right2"/>
    </vehicle>
  <vehicle id="init23" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
  <vehicle id="init24" type="van" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0bottom2"/>
    </vehicle>
  <vehicle id="init25" type="car_long" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
  <vehicle id="init26" type="van" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3top2"/>
    </vehicle>
  <vehicle id="init27" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
  <vehicle id="init28" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
  <vehicle id="init29" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
  <vehicle id="init30" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="init31" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
  <vehicle id="init32" type="car_long" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
  <vehicle id="init33" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
  <vehicle id="init34" type="truck" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init35" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
  <vehicle id="init36" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init37" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
  <vehicle id="init38" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
  <vehicle id="init39" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init40" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3top1"/>
    </vehicle>
  <vehicle id="init41" type="truck" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="init42" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
  <vehicle id="init43" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3D2 D2D1 D1right1"/>
    </vehicle>
  <vehicle id="init44" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="init45" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
  <vehicle id="init46" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init47" type="car_long" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C2C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="init48" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
  <vehicle id="init49" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
  <vehicle id="init50" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
  <vehicle id="init51" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
  <vehicle id="init52" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
  <vehicle id="init53" type="van" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
  <vehicle id="init54" type="truck" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
  <vehicle id="init55" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
  <vehicle id="init56" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C0C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="init57" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
  <vehicle id="init58" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
  <vehicle id="init59" type="truck" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
  <vehicle id="init60" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init61" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
  <vehicle id="init62" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init63" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init64" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
  <vehicle id="init65" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1right1"/>
    </vehicle>
  <vehicle id="init66" type="van" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="init67" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init68" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="init69" type="truck" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2left2"/>
    </vehicle>
  <vehicle id="init70" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init71" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init72" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
  <vehicle id="init73" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D1D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init74" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="init75" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="init76" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3top1"/>
    </vehicle>
  <vehicle id="init77" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2left2"/>
    </vehicle>
  <vehicle id="init78" type="car_long" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
  <vehicle id="init79" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B0A0 A0A1 A1left1"/>
    </vehicle>
  <vehicle id="init80" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D0D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init81" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="init82" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
  <vehicle id="init83" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="init84" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B1B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init85" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C0C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="init86" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
  <vehicle id="init87" type="car_long" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init88" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init89" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A0B0 B0C0 C0bottom2"/>
    </vehicle>
  <vehicle id="init90" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init91" type="truck" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
  <vehicle id="init92" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
  <vehicle id="init93" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
  <vehicle id="init94" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
  <vehicle id="init95" type="van" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="init96" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
  <vehicle id="init97" type="van" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="B3C3 C3D3 D3right3"/>
    </vehicle>
  <vehicle id="init98" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="D1C1 C1C0 C0D0 D0bottom3"/>
    </vehicle>
  <vehicle id="init99" type="car" depart="0.00" departLane="best" departPos="random_free" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
  <vehicle id="in0" type="van" depart="1.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
  <vehicle id="in1" type="car" depart="1.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
  <vehicle id="in2" type="car" depart="2.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
  <vehicle id="in3" type="car" depart="2.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
  <vehicle id="in4" type="car" depart="3.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
  <vehicle id="in5" type="car" depart="4.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
  <vehicle id="in6" type="car_long" depart="4.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
  <vehicle id="in7" type="car" depart="5.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
  <vehicle id="in8" type="car" depart="5.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
  <vehicle id="in9" type="car_long" depart="6.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
  <vehicle id="in10" type="car" depart="7.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
  <vehicle id="in11" type="car" depart="7.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
  <vehicle id="in12" type="car" depart="8.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
  <vehicle id="in13" type="car" depart="8.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in14" type="car" depart="9.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
  <vehicle id="in15" type="car" depart="10.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
  <vehicle id="in16" type="car" depart="10.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
  <vehicle id="in17" type="van" depart="11.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
  <vehicle id="in18" type="car" depart="11.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in19" type="car" depart="12.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
  <vehicle id="in20" type="car" depart="13.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
  <vehicle id="in21" type="car" depart="13.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
  <vehicle id="in22" type="car" depart="14.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in23" type="car" depart="14.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in24" type="van" depart="15.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
  <vehicle id="in25" type="car_long" depart="16.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3top3"/>
    </vehicle>
  <vehicle id="in26" type="van" depart="16.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="in27" type="car" depart="17.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
  <vehicle id="in28" type="car" depart="17.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
  <vehicle id="in29" type="car" depart="18.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
  <vehicle id="in30" type="car" depart="19.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
  <vehicle id="in31" type="car" depart="19.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
  <vehicle id="in32" type="car_long" depart="20.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
  <vehicle id="in33" type="car" depart="20.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
  <vehicle id="in34" type="truck" depart="21.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
  <vehicle id="in35" type="car" depart="22.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
  <vehicle id="in36" type="car" depart="22.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in37" type="car" depart="23.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
  <vehicle id="in38" type="car" depart="23.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="in39" type="car" depart="24.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="in40" type="car" depart="25.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="in41" type="truck" depart="25.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
  <vehicle id="in42" type="car" depart="26.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
  <vehicle id="in43" type="car" depart="26.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
  <vehicle id="in44" type="car" depart="27.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
  <vehicle id="in45" type="car" depart="28.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
  <vehicle id="in46" type="car" depart="28.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
  <vehicle id="in47" type="car_long" depart="29.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in48" type="car" depart="29.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="in49" type="car" depart="30.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
  <vehicle id="in50" type="car" depart="31.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
  <vehicle id="in51" type="car" depart="31.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="in52" type="car" depart="32.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in53" type="van" depart="32.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
  <vehicle id="in54" type="truck" depart="33.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in55" type="car" depart="34.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
  <vehicle id="in56" type="car" depart="34.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in57" type="car" depart="35.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
  <vehicle id="in58" type="car" depart="35.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
  <vehicle id="in59" type="truck" depart="36.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
  <vehicle id="in60" type="car" depart="37.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
  <vehicle id="in61" type="car" depart="37.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
  <vehicle id="in62" type="car" depart="38.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
  <vehicle id="in63" type="car" depart="38.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
  <vehicle id="in64" type="car" depart="39.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
</routes>
