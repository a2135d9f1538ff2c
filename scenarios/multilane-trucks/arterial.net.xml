<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 15:14:14 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="arterial.nod.xml"/>
        <edge-files value="arterial.edg.xml"/>
    </input>

    <output>
        <output-file value="arterial.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-400.00,0.00,400.00,0.00" origBoundary="-400.00,0.00,400.00,0.00" projParameter="!"/>

    <edge id="EW" from="E" to="W" priority="-1">
        <lane id="EW_0" index="0" speed="16.67" length="800.00" shape="400.00,8.00 -400.00,8.00"/>
        <lane id="EW_1" index="1" speed="16.67" length="800.00" shape="400.00,4.80 -400.00,4.80"/>
        <lane id="EW_2" index="2" speed="16.67" length="800.00" shape="400.00,1.60 -400.00,1.60"/>
    </edge>
    <edge id="WE" from="W" to="E" priority="-1">
        <lane id="WE_0" index="0" speed="16.67" length="800.00" shape="-400.00,-8.00 400.00,-8.00"/>
        <lane id="WE_1" index="1" speed="16.67" length="800.00" shape="-400.00,-4.80 400.00,-4.80"/>
        <lane id="WE_2" index="2" speed="16.67" length="800.00" shape="-400.00,-1.60 400.00,-1.60"/>
    </edge>

    <junction id="E" type="dead_end" x="400.00" y="0.00" incLanes="WE_0 WE_1 WE_2" intLanes="" shape="400.00,0.00 400.00,-9.60 400.00,0.00"/>
    <junction id="W" type="dead_end" x="-400.00" y="0.00" incLanes="EW_0 EW_1 EW_2" intLanes="" shape="-400.00,0.00 -400.00,9.60 -400.00,0.00"/>

</net>
