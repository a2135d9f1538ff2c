<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 15:15:36 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout.nod.xml"/>
        <edge-files value="roundabout.edg.xml"/>
    </input>

    <output>
        <output-file value="roundabout.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-230.00,-230.00,230.00,230.00" origBoundary="-230.00,-230.00,230.00,230.00" projParameter="!"/>

    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" speed="7.45" length="9.25" width="4.00" shape="29.57,1.75 27.29,2.09 25.41,3.10 23.95,4.78 22.89,7.14"/>
    </edge>
    <edge id=":rE_1" function="internal">
        <lane id=":rE_1_0" index="0" speed="7.50" length="9.25" width="3.50" shape="22.89,-7.14 23.95,-4.78 25.41,-3.10 27.29,-2.09 29.57,-1.75"/>
    </edge>
    <edge id=":rE_2" function="internal">
        <lane id=":rE_2_0" index="0" speed="8.33" length="14.50" width="4.00" shape="22.89,-7.14 23.74,-3.57 24.02,0.00 23.74,3.57 22.89,7.14"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" speed="7.45" length="9.25" width="4.00" shape="-1.75,29.57 -2.09,27.29 -3.10,25.41 -4.78,23.95 -7.14,22.89"/>
    </edge>
    <edge id=":rN_1" function="internal">
        <lane id=":rN_1_0" index="0" speed="7.50" length="9.25" width="3.50" shape="7.14,22.89 4.78,23.95 3.10,25.41 2.09,27.29 1.75,29.57"/>
    </edge>
    <edge id=":rN_2" function="internal">
        <lane id=":rN_2_0" index="0" speed="8.33" length="14.50" width="4.00" shape="7.14,22.89 3.57,23.74 -0.00,24.02 -3.57,23.74 -7.14,22.89"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" speed="7.45" length="9.25" width="4.00" shape="1.75,-29.57 2.09,-27.29 3.10,-25.41 4.78,-23.95 7.14,-22.89"/>
    </edge>
    <edge id=":rS_1" function="internal">
        <lane id=":rS_1_0" index="0" speed="7.50" length="9.25" width="3.50" shape="-7.14,-22.89 -4.78,-23.95 -3.10,-25.41 -2.09,-27.29 -1.75,-29.57"/>
    </edge>
    <edge id=":rS_2" function="internal">
        <lane id=":rS_2_0" index="0" speed="8.33" length="14.50" width="4.00" shape="-7.14,-22.89 -3.57,-23.74 0.00,-24.02 3.57,-23.74 7.14,-22.89"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" speed="7.50" length="9.25" width="3.50" shape="-22.89,7.14 -23.95,4.78 -25.41,3.10 -27.29,2.09 -29.57,1.75"/>
    </edge>
    <edge id=":rW_1" function="internal">
        <lane id=":rW_1_0" index="0" speed="8.33" length="14.50" width="4.00" shape="-22.89,7.14 -23.74,3.57 -24.02,-0.00 -23.74,-3.57 -22.89,-7.14"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" speed="7.45" length="9.25" width="4.00" shape="-29.57,-1.75 -27.29,-2.09 -25.41,-3.10 -23.95,-4.78 -22.89,-7.14"/>
    </edge>

    <edge id="E_in" from="E" to="rE" priority="-1">
        <lane id="E_in_0" index="0" speed="13.89" length="200.43" width="3.50" shape="230.00,1.75 29.57,1.75"/>
    </edge>
    <edge id="E_out" from="rE" to="E" priority="-1">
        <lane id="E_out_0" index="0" speed="13.89" length="200.43" width="3.50" shape="29.57,-1.75 230.00,-1.75"/>
    </edge>
    <edge id="N_in" from="N" to="rN" priority="-1">
        <lane id="N_in_0" index="0" speed="13.89" length="200.43" width="3.50" shape="-1.75,230.00 -1.75,29.57"/>
    </edge>
    <edge id="N_out" from="rN" to="N" priority="-1">
        <lane id="N_out_0" index="0" speed="13.89" length="200.43" width="3.50" shape="1.75,29.57 1.75,230.00"/>
    </edge>
    <edge id="S_in" from="S" to="rS" priority="-1">
        <lane id="S_in_0" index="0" speed="13.89" length="200.43" width="3.50" shape="1.75,-230.00 1.75,-29.57"/>
    </edge>
    <edge id="S_out" from="rS" to="S" priority="-1">
        <lane id="S_out_0" index="0" speed="13.89" length="200.43" width="3.50" shape="-1.75,-29.57 -1.75,-230.00"/>
    </edge>
    <edge id="W_in" from="W" to="rW" priority="-1">
        <lane id="W_in_0" index="0" speed="13.89" length="200.43" width="3.50" shape="-230.00,-1.75 -29.57,-1.75"/>
    </edge>
    <edge id="W_out" from="rW" to="W" priority="-1">
        <lane id="W_out_0" index="0" speed="13.89" length="200.43" width="3.50" shape="-29.57,1.75 -230.00,1.75"/>
    </edge>
    <edge id="rE_rN" from="rE" to="rN" priority="-1" shape="22.00,0.00 21.92,1.92 21.67,3.82 21.25,5.69 20.67,7.52 19.94,9.30 19.05,11.00 18.02,12.62 16.85,14.14 15.56,15.56 14.14,16.85 12.62,18.02 11.00,19.05 9.30,19.94 7.52,20.67 5.69,21.25 3.82,21.67 1.92,21.92 0.00,22.00">
        <lane id="rE_rN_0" index="0" speed="8.33" length="23.18" width="4.00" shape="22.89,7.14 22.55,8.21 21.75,10.14 20.79,12.00 19.66,13.77 18.39,15.43 16.97,16.97 15.43,18.39 13.77,19.66 12.00,20.79 10.14,21.75 8.21,22.55 7.14,22.89"/>
    </edge>
    <edge id="rN_rW" from="rN" to="rW" priority="-1" shape="0.00,22.00 -1.92,21.92 -3.82,21.67 -5.69,21.25 -7.52,20.67 -9.30,19.94 -11.00,19.05 -12.62,18.02 -14.14,16.85 -15.56,15.56 -16.85,14.14 -18.02,12.62 -19.05,11.00 -19.94,9.30 -20.67,7.52 -21.25,5.69 -21.67,3.82 -21.92,1.92 -22.00,0.00">
        <lane id="rN_rW_0" index="0" speed="8.33" length="23.18" width="4.00" shape="-7.14,22.89 -8.21,22.55 -10.14,21.75 -12.00,20.79 -13.77,19.66 -15.43,18.39 -16.97,16.97 -18.39,15.43 -19.66,13.77 -20.79,12.00 -21.75,10.14 -22.55,8.21 -22.89,7.14"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" priority="-1" shape="0.00,-22.00 1.92,-21.92 3.82,-21.67 5.69,-21.25 7.52,-20.67 9.30,-19.94 11.00,-19.05 12.62,-18.02 14.14,-16.85 15.56,-15.56 16.85,-14.14 18.02,-12.62 19.05,-11.00 19.94,-9.30 20.67,-7.52 21.25,-5.69 21.67,-3.82 21.92,-1.92 22.00,0.00">
        <lane id="rS_rE_0" index="0" speed="8.33" length="23.18" width="4.00" shape="7.14,-22.89 8.21,-22.55 10.14,-21.75 12.00,-20.79 13.77,-19.66 15.43,-18.39 16.97,-16.97 18.39,-15.43 19.66,-13.77 20.79,-12.00 21.75,-10.14 22.55,-8.21 22.89,-7.14"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" priority="-1" shape="-22.00,0.00 -21.92,-1.92 -21.67,-3.82 -21.25,-5.69 -20.67,-7.52 -19.94,-9.30 -19.05,-11.00 -18.02,-12.62 -16.85,-14.14 -15.56,-15.56 -14.14,-16.85 -12.62,-18.02 -11.00,-19.05 -9.30,-19.94 -7.52,-20.67 -5.69,-21.25 -3.82,-21.67 -1.92,-21.92 0.00,-22.00">
        <lane id="rW_rS_0" index="0" speed="8.33" length="23.18" width="4.00" shape="-22.89,-7.14 -22.55,-8.21 -21.75,-10.14 -20.79,-12.00 -19.66,-13.77 -18.39,-15.43 -16.97,-16.97 -15.43,-18.39 -13.77,-19.66 -12.00,-20.79 -10.14,-21.75 -8.21,-22.55 -7.14,-22.89"/>
    </edge>

    <junction id="E" type="dead_end" x="230.00" y="0.00" incLanes="E_out_0" intLanes="" shape="230.00,0.00 230.00,-3.50 230.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="230.00" incLanes="N_out_0" intLanes="" shape="0.00,230.00 3.50,230.00 0.00,230.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-230.00" incLanes="S_out_0" intLanes="" shape="0.00,-230.00 -3.50,-230.00 0.00,-230.00"/>
    <junction id="W" type="dead_end" x="-230.00" y="0.00" incLanes="W_out_0" intLanes="" shape="-230.00,0.00 -230.00,3.50 -230.00,0.00"/>
    <junction id="rE" type="priority" x="22.00" y="0.00" incLanes="E_in_0 rS_rE_0" intLanes=":rE_0_0 :rE_1_0 :rE_2_0" shape="29.57,3.50 29.57,-3.50 27.53,-3.92 26.70,-4.44 25.99,-5.16 25.41,-6.10 24.96,-7.24 20.83,-7.04 21.71,-4.13 22.24,-1.90 22.41,0.00 22.24,1.90 21.71,4.13 20.83,7.04 24.96,7.24 25.99,5.16 26.70,4.44 27.53,3.92 28.49,3.60">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="0.00" y="22.00" incLanes="N_in_0 rE_rN_0" intLanes=":rN_0_0 :rN_1_0 :rN_2_0" shape="-3.50,29.57 3.50,29.57 3.92,27.53 4.44,26.70 5.16,25.99 6.10,25.41 7.24,24.96 7.04,20.83 4.13,21.71 1.90,22.24 -0.00,22.41 -1.90,22.24 -4.13,21.71 -7.04,20.83 -7.24,24.96 -5.16,25.99 -4.44,26.70 -3.92,27.53 -3.60,28.49">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="0.00" y="-22.00" incLanes="S_in_0 rW_rS_0" intLanes=":rS_0_0 :rS_1_0 :rS_2_0" shape="7.04,-20.83 7.24,-24.96 5.16,-25.99 4.44,-26.70 3.92,-27.53 3.60,-28.49 3.50,-29.57 -3.50,-29.57 -3.92,-27.53 -4.44,-26.70 -5.16,-25.99 -6.10,-25.41 -7.24,-24.96 -7.04,-20.83 -4.13,-21.71 -1.90,-22.24 0.00,-22.41 1.90,-22.24 4.13,-21.71">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="-22.00" y="0.00" incLanes="rN_rW_0 W_in_0" intLanes=":rW_0_0 :rW_1_0 :rW_2_0" shape="-24.96,7.24 -20.83,7.04 -21.71,4.13 -22.24,1.90 -22.41,-0.00 -22.24,-1.90 -21.71,-4.13 -20.83,-7.04 -24.96,-7.24 -25.99,-5.16 -26.70,-4.44 -27.53,-3.92 -28.49,-3.60 -29.57,-3.50 -29.57,3.50 -27.53,3.92 -26.70,4.44 -25.99,5.16 -25.41,6.10">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>

    <connection from="E_in" to="rE_rN" fromLane="0" toLane="0" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="N_in" to="rN_rW" fromLane="0" toLane="0" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="S_in" to="rS_rE" fromLane="0" toLane="0" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="W_in" to="rW_rS" fromLane="0" toLane="0" via=":rW_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="rE_rN" to="N_out" fromLane="0" toLane="0" via=":rN_1_0" dir="r" state="M"/>
    <connection from="rE_rN" to="rN_rW" fromLane="0" toLane="0" via=":rN_2_0" dir="s" state="M"/>
    <connection from="rN_rW" to="W_out" fromLane="0" toLane="0" via=":rW_0_0" dir="r" state="M"/>
    <connection from="rN_rW" to="rW_rS" fromLane="0" toLane="0" via=":rW_1_0" dir="s" state="M"/>
    <connection from="rS_rE" to="E_out" fromLane="0" toLane="0" via=":rE_1_0" dir="r" state="M"/>
    <connection from="rS_rE" to="rE_rN" fromLane="0" toLane="0" via=":rE_2_0" dir="s" state="M"/>
    <connection from="rW_rS" to="S_out" fromLane="0" toLane="0" via=":rS_1_0" dir="r" state="M"/>
    <connection from="rW_rS" to="rS_rE" fromLane="0" toLane="0" via=":rS_2_0" dir="s" state="M"/>

    <connection from=":rE_0" to="rE_rN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_1" to="E_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_2" to="rE_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_1" to="N_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_2" to="rN_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_1" to="S_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_2" to="rS_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_0" to="W_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW_1" to="rW_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_2" to="rW_rS" fromLane="0" toLane="0" dir="r" state="M"/>

    <roundabout nodes="rE rN rS rW" edges="rE_rN rN_rW rS_rE rW_rS"/>

</net>
