<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 16:02:36 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="street.nod.xml"/>
        <edge-files value="street.edg.xml"/>
        <connection-files value="street.con.xml"/>
    </input>

    <output>
        <output-file value="street.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-260.00,0.00,260.00,0.00" origBoundary="-260.00,0.00,260.00,0.00" projParameter="!"/>

    <edge id=":N0_0" function="internal">
        <lane id=":N0_0_0" index="0" speed="11.11" length="8.00" width="3.50" shape="-196.00,1.75 -204.00,1.75"/>
    </edge>
    <edge id=":N0_1" function="internal">
        <lane id=":N0_1_0" index="0" speed="11.11" length="8.00" width="3.50" shape="-204.00,-1.75 -196.00,-1.75"/>
    </edge>
    <edge id=":N1_0" function="internal">
        <lane id=":N1_0_0" index="0" speed="11.11" length="0.10" width="3.50" shape="-100.00,1.75 -100.00,1.75"/>
    </edge>
    <edge id=":N1_1" function="internal">
        <lane id=":N1_1_0" index="0" speed="11.11" length="0.10" width="3.50" shape="-100.00,-1.75 -100.00,-1.75"/>
    </edge>
    <edge id=":N2_0" function="internal">
        <lane id=":N2_0_0" index="0" speed="11.11" length="0.10" width="3.50" shape="0.00,1.75 0.00,1.75"/>
    </edge>
    <edge id=":N2_1" function="internal">
        <lane id=":N2_1_0" index="0" speed="11.11" length="0.10" width="3.50" shape="0.00,-1.75 0.00,-1.75"/>
    </edge>
    <edge id=":N3_0" function="internal">
        <lane id=":N3_0_0" index="0" speed="11.11" length="0.10" width="3.50" shape="100.00,1.75 100.00,1.75"/>
    </edge>
    <edge id=":N3_1" function="internal">
        <lane id=":N3_1_0" index="0" speed="11.11" length="0.10" width="3.50" shape="100.00,-1.75 100.00,-1.75"/>
    </edge>
    <edge id=":N4_0" function="internal">
        <lane id=":N4_0_0" index="0" speed="11.11" length="8.00" width="3.50" shape="204.00,1.75 196.00,1.75"/>
    </edge>
    <edge id=":N4_1" function="internal">
        <lane id=":N4_1_0" index="0" speed="11.11" length="8.00" width="3.50" shape="196.00,-1.75 204.00,-1.75"/>
    </edge>

    <edge id="E_N4" from="E" to="N4" priority="-1">
        <lane id="E_N4_0" index="0" speed="11.11" length="56.00" width="3.50" shape="260.00,1.75 204.00,1.75"/>
    </edge>
    <edge id="N0_N1" from="N0" to="N1" priority="-1">
        <lane id="N0_N1_0" index="0" allow="taxi" speed="11.11" length="96.00" width="2.50" shape="-196.00,-4.75 -100.00,-4.75"/>
        <lane id="N0_N1_1" index="1" speed="11.11" length="96.00" width="3.50" shape="-196.00,-1.75 -100.00,-1.75"/>
    </edge>
    <edge id="N0_W" from="N0" to="W" priority="-1">
        <lane id="N0_W_0" index="0" speed="11.11" length="56.00" width="3.50" shape="-204.00,1.75 -260.00,1.75"/>
    </edge>
    <edge id="N1_N0" from="N1" to="N0" priority="-1">
        <lane id="N1_N0_0" index="0" allow="taxi" speed="11.11" length="96.00" width="2.50" shape="-100.00,4.75 -196.00,4.75"/>
        <lane id="N1_N0_1" index="1" speed="11.11" length="96.00" width="3.50" shape="-100.00,1.75 -196.00,1.75"/>
    </edge>
    <edge id="N1_N2" from="N1" to="N2" priority="-1">
        <lane id="N1_N2_0" index="0" allow="taxi" speed="11.11" length="100.00" width="2.50" shape="-100.00,-4.75 0.00,-4.75"/>
        <lane id="N1_N2_1" index="1" speed="11.11" length="100.00" width="3.50" shape="-100.00,-1.75 0.00,-1.75"/>
    </edge>
    <edge id="N2_N1" from="N2" to="N1" priority="-1">
        <lane id="N2_N1_0" index="0" allow="taxi" speed="11.11" length="100.00" width="2.50" shape="0.00,4.75 -100.00,4.75"/>
        <lane id="N2_N1_1" index="1" speed="11.11" length="100.00" width="3.50" shape="0.00,1.75 -100.00,1.75"/>
    </edge>
    <edge id="N2_N3" from="N2" to="N3" priority="-1">
        <lane id="N2_N3_0" index="0" allow="taxi" speed="11.11" length="100.00" width="2.50" shape="0.00,-4.75 100.00,-4.75"/>
        <lane id="N2_N3_1" index="1" speed="11.11" length="100.00" width="3.50" shape="0.00,-1.75 100.00,-1.75"/>
    </edge>
    <edge id="N3_N2" from="N3" to="N2" priority="-1">
        <lane id="N3_N2_0" index="0" allow="taxi" speed="11.11" length="100.00" width="2.50" shape="100.00,4.75 0.00,4.75"/>
        <lane id="N3_N2_1" index="1" speed="11.11" length="100.00" width="3.50" shape="100.00,1.75 0.00,1.75"/>
    </edge>
    <edge id="N3_N4" from="N3" to="N4" priority="-1">
        <lane id="N3_N4_0" index="0" allow="taxi" speed="11.11" length="96.00" width="2.50" shape="100.00,-4.75 196.00,-4.75"/>
        <lane id="N3_N4_1" index="1" speed="11.11" length="96.00" width="3.50" shape="100.00,-1.75 196.00,-1.75"/>
    </edge>
    <edge id="N4_E" from="N4" to="E" priority="-1">
        <lane id="N4_E_0" index="0" speed="11.11" length="56.00" width="3.50" shape="204.00,-1.75 260.00,-1.75"/>
    </edge>
    <edge id="N4_N3" from="N4" to="N3" priority="-1">
        <lane id="N4_N3_0" index="0" allow="taxi" speed="11.11" length="96.00" width="2.50" shape="196.00,4.75 100.00,4.75"/>
        <lane id="N4_N3_1" index="1" speed="11.11" length="96.00" width="3.50" shape="196.00,1.75 100.00,1.75"/>
    </edge>
    <edge id="W_N0" from="W" to="N0" priority="-1">
        <lane id="W_N0_0" index="0" speed="11.11" length="56.00" width="3.50" shape="-260.00,-1.75 -204.00,-1.75"/>
    </edge>

    <junction id="E" type="dead_end" x="260.00" y="0.00" incLanes="N4_E_0" intLanes="" shape="260.00,0.00 260.00,-3.50 260.00,0.00"/>
    <junction id="N0" type="right_before_left" x="-200.00" y="0.00" incLanes="N1_N0_0 N1_N0_1 W_N0_0" intLanes=":N0_0_0 :N0_1_0" shape="-196.00,6.00 -196.00,-6.00 -199.01,-5.35 -200.99,-4.15 -202.24,-3.69 -204.00,-3.50 -204.00,3.50 -200.99,4.15 -199.01,5.35 -197.76,5.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="N1" type="priority" x="-100.00" y="0.00" incLanes="N2_N1_0 N2_N1_1 N0_N1_0 N0_N1_1" intLanes=":N1_0_0 :N1_1_0" shape="-100.00,6.00 -100.00,-6.00 -100.00,6.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="N2" type="priority" x="0.00" y="0.00" incLanes="N3_N2_0 N3_N2_1 N1_N2_0 N1_N2_1" intLanes=":N2_0_0 :N2_1_0" shape="0.00,6.00 0.00,-6.00 0.00,6.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="N3" type="priority" x="100.00" y="0.00" incLanes="N4_N3_0 N4_N3_1 N2_N3_0 N2_N3_1" intLanes=":N3_0_0 :N3_1_0" shape="100.00,6.00 100.00,-6.00 100.00,6.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="N4" type="right_before_left" x="200.00" y="0.00" incLanes="E_N4_0 N3_N4_0 N3_N4_1" intLanes=":N4_0_0 :N4_1_0" shape="204.00,3.50 204.00,-3.50 200.99,-4.15 199.01,-5.35 197.76,-5.81 196.00,-6.00 196.00,6.00 199.01,5.35 200.99,4.15 202.24,3.69">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="-260.00" y="0.00" incLanes="N0_W_0" intLanes="" shape="-260.00,0.00 -260.00,3.50 -260.00,0.00"/>

    <connection from="E_N4" to="N4_N3" fromLane="0" toLane="1" via=":N4_0_0" dir="s" state="M"/>
    <connection from="N0_N1" to="N1_N2" fromLane="1" toLane="1" via=":N1_1_0" dir="s" state="M"/>
    <connection from="N1_N0" to="N0_W" fromLane="1" toLane="0" via=":N0_0_0" dir="s" state="M"/>
    <connection from="N1_N2" to="N2_N3" fromLane="1" toLane="1" via=":N2_1_0" dir="s" state="M"/>
    <connection from="N2_N1" to="N1_N0" fromLane="1" toLane="1" via=":N1_0_0" dir="s" state="M"/>
    <connection from="N2_N3" to="N3_N4" fromLane="1" toLane="1" via=":N3_1_0" dir="s" state="M"/>
    <connection from="N3_N2" to="N2_N1" fromLane="1" toLane="1" via=":N2_0_0" dir="s" state="M"/>
    <connection from="N3_N4" to="N4_E" fromLane="1" toLane="0" via=":N4_1_0" dir="s" state="M"/>
    <connection from="N4_N3" to="N3_N2" fromLane="1" toLane="1" via=":N3_0_0" dir="s" state="M"/>
    <connection from="W_N0" to="N0_N1" fromLane="0" toLane="1" via=":N0_1_0" dir="s" state="M"/>

    <connection from=":N0_0" to="N0_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N0_1" to="N0_N1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":N1_0" to="N1_N0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":N1_1" to="N1_N2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":N2_0" to="N2_N1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":N2_1" to="N2_N3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":N3_0" to="N3_N2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":N3_1" to="N3_N4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":N4_0" to="N4_N3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":N4_1" to="N4_E" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
