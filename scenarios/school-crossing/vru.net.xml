<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 12:38:04 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="vru.nod.xml"/>
        <edge-files value="vru.edg.xml"/>
    </input>

    <output>
        <output-file value="vru.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,-200.00,200.00,200.00" origBoundary="-200.00,-200.00,200.00,200.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="-7.15,11.40 -7.40,9.65"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" allow="bicycle" speed="13.89" length="22.80" width="1.50" shape="-7.15,11.40 -7.15,-11.40"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" allow="bicycle" speed="11.00" length="15.59" width="1.50" shape="-7.15,11.40 -5.48,4.81 -1.15,-1.15 0.00,-1.99"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.63" shape="-4.80,11.40 -5.21,8.51 -6.45,6.45 -6.71,6.29"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="22.80" shape="-4.80,11.40 -4.80,-11.40"/>
        <lane id=":C_4_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="22.80" shape="-1.60,11.40 -1.60,-11.40"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" disallow="pedestrian bicycle" speed="9.37" length="5.01" shape="-1.60,11.40 -0.43,6.78 -0.28,6.58"/>
    </edge>
    <edge id=":C_28" function="internal">
        <lane id=":C_28_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="-7.40,9.65 -7.42,9.54 -8.21,8.21 -9.54,7.42 -11.40,7.15"/>
    </edge>
    <edge id=":C_29" function="internal">
        <lane id=":C_29_0" index="0" allow="bicycle" speed="11.00" length="12.74" width="1.50" shape="0.00,-1.99 4.81,-5.48 11.40,-7.15"/>
    </edge>
    <edge id=":C_30" function="internal">
        <lane id=":C_30_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.01" shape="-6.71,6.29 -8.51,5.21 -11.40,4.80"/>
    </edge>
    <edge id=":C_31" function="internal">
        <lane id=":C_31_0" index="0" disallow="pedestrian bicycle" speed="9.37" length="14.84" shape="-0.28,6.58 2.60,2.60 6.78,-0.43 11.40,-1.60"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="11.40,7.15 9.65,7.40"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" allow="bicycle" speed="13.89" length="22.80" width="1.50" shape="11.40,7.15 -11.40,7.15"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" allow="bicycle" speed="11.00" length="15.59" width="1.50" shape="11.40,7.15 4.81,5.48 -1.15,1.15 -1.99,-0.00"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.63" shape="11.40,4.80 8.51,5.21 6.45,6.45 6.29,6.71"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="22.80" shape="11.40,4.80 -11.40,4.80"/>
        <lane id=":C_11_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="22.80" shape="11.40,1.60 -11.40,1.60"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" disallow="pedestrian bicycle" speed="9.37" length="5.01" shape="11.40,1.60 6.78,0.43 6.58,0.28"/>
    </edge>
    <edge id=":C_32" function="internal">
        <lane id=":C_32_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="9.65,7.40 9.54,7.42 8.21,8.21 7.42,9.54 7.15,11.40"/>
    </edge>
    <edge id=":C_33" function="internal">
        <lane id=":C_33_0" index="0" allow="bicycle" speed="11.00" length="12.74" width="1.50" shape="-1.99,-0.00 -5.48,-4.81 -7.15,-11.40"/>
    </edge>
    <edge id=":C_34" function="internal">
        <lane id=":C_34_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.01" shape="6.29,6.71 5.21,8.51 4.80,11.40"/>
    </edge>
    <edge id=":C_35" function="internal">
        <lane id=":C_35_0" index="0" disallow="pedestrian bicycle" speed="9.37" length="14.84" shape="6.58,0.28 2.60,-2.60 -0.43,-6.78 -1.60,-11.40"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="7.15,-11.40 7.40,-9.65"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" allow="bicycle" speed="13.89" length="22.80" width="1.50" shape="7.15,-11.40 7.15,11.40"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" allow="bicycle" speed="11.00" length="15.59" width="1.50" shape="7.15,-11.40 5.48,-4.81 1.15,1.15 -0.00,1.99"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.63" shape="4.80,-11.40 5.21,-8.51 6.45,-6.45 6.71,-6.29"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="22.80" shape="4.80,-11.40 4.80,11.40"/>
        <lane id=":C_18_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="22.80" shape="1.60,-11.40 1.60,11.40"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" disallow="pedestrian bicycle" speed="9.37" length="5.01" shape="1.60,-11.40 0.43,-6.78 0.28,-6.58"/>
    </edge>
    <edge id=":C_36" function="internal">
        <lane id=":C_36_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="7.40,-9.65 7.42,-9.54 8.21,-8.21 9.54,-7.42 11.40,-7.15"/>
    </edge>
    <edge id=":C_37" function="internal">
        <lane id=":C_37_0" index="0" allow="bicycle" speed="11.00" length="12.74" width="1.50" shape="-0.00,1.99 -4.81,5.48 -11.40,7.15"/>
    </edge>
    <edge id=":C_38" function="internal">
        <lane id=":C_38_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.01" shape="6.71,-6.29 8.51,-5.21 11.40,-4.80"/>
    </edge>
    <edge id=":C_39" function="internal">
        <lane id=":C_39_0" index="0" disallow="pedestrian bicycle" speed="9.37" length="14.84" shape="0.28,-6.58 -2.60,-2.60 -6.78,0.43 -11.40,1.60"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="-11.40,-7.15 -9.65,-7.40"/>
    </edge>
    <edge id=":C_22" function="internal">
        <lane id=":C_22_0" index="0" allow="bicycle" speed="13.89" length="22.80" width="1.50" shape="-11.40,-7.15 11.40,-7.15"/>
    </edge>
    <edge id=":C_23" function="internal">
        <lane id=":C_23_0" index="0" allow="bicycle" speed="11.00" length="15.59" width="1.50" shape="-11.40,-7.15 -4.81,-5.48 1.15,-1.15 1.99,0.00"/>
    </edge>
    <edge id=":C_24" function="internal">
        <lane id=":C_24_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.63" shape="-11.40,-4.80 -8.51,-5.21 -6.45,-6.45 -6.29,-6.71"/>
    </edge>
    <edge id=":C_25" function="internal">
        <lane id=":C_25_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="22.80" shape="-11.40,-4.80 11.40,-4.80"/>
        <lane id=":C_25_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="22.80" shape="-11.40,-1.60 11.40,-1.60"/>
    </edge>
    <edge id=":C_27" function="internal">
        <lane id=":C_27_0" index="0" disallow="pedestrian bicycle" speed="9.37" length="5.01" shape="-11.40,-1.60 -6.78,-0.43 -6.58,-0.28"/>
    </edge>
    <edge id=":C_40" function="internal">
        <lane id=":C_40_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="-9.65,-7.40 -9.54,-7.42 -8.21,-8.21 -7.42,-9.54 -7.15,-11.40"/>
    </edge>
    <edge id=":C_41" function="internal">
        <lane id=":C_41_0" index="0" allow="bicycle" speed="11.00" length="12.74" width="1.50" shape="1.99,0.00 5.48,4.81 7.15,11.40"/>
    </edge>
    <edge id=":C_42" function="internal">
        <lane id=":C_42_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.01" shape="-6.29,-6.71 -5.21,-8.51 -4.80,-11.40"/>
    </edge>
    <edge id=":C_43" function="internal">
        <lane id=":C_43_0" index="0" disallow="pedestrian bicycle" speed="9.37" length="14.84" shape="-6.58,-0.28 -2.60,2.60 0.43,6.78 1.60,11.40"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="CN NC">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="1.00" length="15.80" width="4.00" shape="7.90,9.40 -7.90,9.40"/>
    </edge>
    <edge id=":C_c1" function="crossing" crossingEdges="CE EC">
        <lane id=":C_c1_0" index="0" allow="pedestrian" speed="1.00" length="15.80" width="4.00" shape="9.40,-7.90 9.40,7.90"/>
    </edge>
    <edge id=":C_c2" function="crossing" crossingEdges="CS SC">
        <lane id=":C_c2_0" index="0" allow="pedestrian" speed="1.00" length="15.80" width="4.00" shape="-7.90,-9.40 7.90,-9.40"/>
    </edge>
    <edge id=":C_c3" function="crossing" crossingEdges="CW WC">
        <lane id=":C_c3_0" index="0" allow="pedestrian" speed="1.00" length="15.80" width="4.00" shape="-9.40,7.90 -9.40,-7.90"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="-11.40,7.90 -11.40,9.90 -9.90,11.40 -7.90,11.40 -8.00,10.33 -8.29,9.46 -8.77,8.78 -9.46,8.29 -10.33,8.00"/>
    </edge>
    <edge id=":C_w1" function="walkingarea">
        <lane id=":C_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="7.90,11.40 9.90,11.40 11.40,9.90 11.40,7.90 10.33,8.00 9.46,8.29 8.78,8.77 8.29,9.46 8.00,10.33"/>
    </edge>
    <edge id=":C_w2" function="walkingarea">
        <lane id=":C_w2_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="11.40,-7.90 11.40,-9.90 9.90,-11.40 7.90,-11.40 8.00,-10.33 8.29,-9.46 8.77,-8.78 9.46,-8.29 10.33,-8.00"/>
    </edge>
    <edge id=":C_w3" function="walkingarea">
        <lane id=":C_w3_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="-7.90,-11.40 -9.90,-11.40 -11.40,-9.90 -11.40,-7.90 -10.33,-8.00 -9.46,-8.29 -8.78,-8.77 -8.29,-9.46 -8.00,-10.33"/>
    </edge>
    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="1.00" length="17.80" width="2.00" shape="200.00,7.90 200.00,9.90 200.00,-9.90 200.00,-7.90"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="1.00" length="17.80" width="2.00" shape="-7.90,200.00 -9.90,200.00 9.90,200.00 7.90,200.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="1.00" length="17.80" width="2.00" shape="7.90,-200.00 9.90,-200.00 -9.90,-200.00 -7.90,-200.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="1.00" length="17.80" width="2.00" shape="-200.00,-7.90 -200.00,-9.90 -200.00,9.90 -200.00,7.90"/>
    </edge>

    <edge id="CE" from="C" to="E" priority="-1">
        <lane id="CE_0" index="0" allow="pedestrian" speed="13.89" length="188.60" width="2.00" shape="11.40,-8.90 200.00,-8.90"/>
        <lane id="CE_1" index="1" allow="bicycle" speed="13.89" length="188.60" width="1.50" shape="11.40,-7.15 200.00,-7.15"/>
        <lane id="CE_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="11.40,-4.80 200.00,-4.80"/>
        <lane id="CE_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="11.40,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="CN" from="C" to="N" priority="-1">
        <lane id="CN_0" index="0" allow="pedestrian" speed="13.89" length="188.60" width="2.00" shape="8.90,11.40 8.90,200.00"/>
        <lane id="CN_1" index="1" allow="bicycle" speed="13.89" length="188.60" width="1.50" shape="7.15,11.40 7.15,200.00"/>
        <lane id="CN_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="4.80,11.40 4.80,200.00"/>
        <lane id="CN_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="1.60,11.40 1.60,200.00"/>
    </edge>
    <edge id="CS" from="C" to="S" priority="-1">
        <lane id="CS_0" index="0" allow="pedestrian" speed="13.89" length="188.60" width="2.00" shape="-8.90,-11.40 -8.90,-200.00"/>
        <lane id="CS_1" index="1" allow="bicycle" speed="13.89" length="188.60" width="1.50" shape="-7.15,-11.40 -7.15,-200.00"/>
        <lane id="CS_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="-4.80,-11.40 -4.80,-200.00"/>
        <lane id="CS_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="-1.60,-11.40 -1.60,-200.00"/>
    </edge>
    <edge id="CW" from="C" to="W" priority="-1">
        <lane id="CW_0" index="0" allow="pedestrian" speed="13.89" length="188.60" width="2.00" shape="-11.40,8.90 -200.00,8.90"/>
        <lane id="CW_1" index="1" allow="bicycle" speed="13.89" length="188.60" width="1.50" shape="-11.40,7.15 -200.00,7.15"/>
        <lane id="CW_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="-11.40,4.80 -200.00,4.80"/>
        <lane id="CW_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="-11.40,1.60 -200.00,1.60"/>
    </edge>
    <edge id="EC" from="E" to="C" priority="-1">
        <lane id="EC_0" index="0" allow="pedestrian" speed="13.89" length="188.60" width="2.00" shape="200.00,8.90 11.40,8.90"/>
        <lane id="EC_1" index="1" allow="bicycle" speed="13.89" length="188.60" width="1.50" shape="200.00,7.15 11.40,7.15"/>
        <lane id="EC_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="200.00,4.80 11.40,4.80"/>
        <lane id="EC_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="200.00,1.60 11.40,1.60"/>
    </edge>
    <edge id="NC" from="N" to="C" priority="-1">
        <lane id="NC_0" index="0" allow="pedestrian" speed="13.89" length="188.60" width="2.00" shape="-8.90,200.00 -8.90,11.40"/>
        <lane id="NC_1" index="1" allow="bicycle" speed="13.89" length="188.60" width="1.50" shape="-7.15,200.00 -7.15,11.40"/>
        <lane id="NC_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="-4.80,200.00 -4.80,11.40"/>
        <lane id="NC_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="-1.60,200.00 -1.60,11.40"/>
    </edge>
    <edge id="SC" from="S" to="C" priority="-1">
        <lane id="SC_0" index="0" allow="pedestrian" speed="13.89" length="188.60" width="2.00" shape="8.90,-200.00 8.90,-11.40"/>
        <lane id="SC_1" index="1" allow="bicycle" speed="13.89" length="188.60" width="1.50" shape="7.15,-200.00 7.15,-11.40"/>
        <lane id="SC_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="4.80,-200.00 4.80,-11.40"/>
        <lane id="SC_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="1.60,-200.00 1.60,-11.40"/>
    </edge>
    <edge id="WC" from="W" to="C" priority="-1">
        <lane id="WC_0" index="0" allow="pedestrian" speed="13.89" length="188.60" width="2.00" shape="-200.00,-8.90 -11.40,-8.90"/>
        <lane id="WC_1" index="1" allow="bicycle" speed="13.89" length="188.60" width="1.50" shape="-200.00,-7.15 -11.40,-7.15"/>
        <lane id="WC_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="-200.00,-4.80 -11.40,-4.80"/>
        <lane id="WC_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="188.60" shape="-200.00,-1.60 -11.40,-1.60"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="37" state="gGggGGgrrrrrrrgGggGGgrrrrrrrrGrG"/>
        <phase duration="5"  state="gGggGGgrrrrrrrgGggGGgrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyyyrrrrrrryyyyyyyrrrrrrrrrrr"/>
        <phase duration="37" state="rrrrrrrgGggGGgrrrrrrrgGggGGgGrGr"/>
        <phase duration="5"  state="rrrrrrrgGggGGgrrrrrrrgGggGGgrrrr"/>
        <phase duration="3"  state="rrrrrrryyyyyyyrrrrrrryyyyyyyrrrr"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="0.00" y="0.00" incLanes="NC_0 NC_1 NC_2 NC_3 EC_0 EC_1 EC_2 EC_3 SC_0 SC_1 SC_2 SC_3 WC_0 WC_1 WC_2 WC_3 :C_w1_0 :C_w2_0 :C_w3_0 :C_w0_0" intLanes=":C_28_0 :C_1_0 :C_29_0 :C_30_0 :C_4_0 :C_4_1 :C_31_0 :C_32_0 :C_8_0 :C_33_0 :C_34_0 :C_11_0 :C_11_1 :C_35_0 :C_36_0 :C_15_0 :C_37_0 :C_38_0 :C_18_0 :C_18_1 :C_39_0 :C_40_0 :C_22_0 :C_41_0 :C_42_0 :C_25_0 :C_25_1 :C_43_0 :C_c0_0 :C_c1_0 :C_c2_0 :C_c3_0" shape="-9.90,11.40 9.90,11.40 10.07,10.57 10.28,10.27 10.57,10.07 10.94,9.94 11.40,9.90 11.40,-9.90 10.57,-10.07 10.27,-10.28 10.07,-10.57 9.94,-10.94 9.90,-11.40 -9.90,-11.40 -10.07,-10.57 -10.28,-10.27 -10.57,-10.07 -10.94,-9.94 -11.40,-9.90 -11.40,9.90 -10.57,10.07 -10.27,10.28 -10.07,10.57 -9.94,10.94">
        <request index="0"  response="10010000000000000000000000000000" foes="10010000000000010000000100000000" cont="1"/>
        <request index="1"  response="01011001101000000000001000000000" foes="01011111111100010001101100001000" cont="0"/>
        <request index="2"  response="00111000100111111110001000110000" foes="00111110110111111111101100111000" cont="1"/>
        <request index="3"  response="10010000000000000000000000000110" foes="10010000000100010001100100000110" cont="1"/>
        <request index="4"  response="01011001100000000010001000000000" foes="01011111110100010011101100000100" cont="0"/>
        <request index="5"  response="01011001100000000010001000000000" foes="01011111110100010011101100000100" cont="0"/>
        <request index="6"  response="00111000100011101010001000000000" foes="00111110100011101011101100000000" cont="1"/>
        <request index="7"  response="00110000000000001000000000000000" foes="00110000100000001000000000000000" cont="1"/>
        <request index="8"  response="10100000000011011000000001111111" foes="10101000100011011000010001111111" cont="0"/>
        <request index="9"  response="01101111111111011001100001110110" foes="01101111111111011001110001110110" cont="1"/>
        <request index="10" response="00110000000011001000001100000000" foes="00111000100011001000001100000000" cont="1"/>
        <request index="11" response="10100000000111011000000001111110" foes="10101000100111011000001001111110" cont="0"/>
        <request index="12" response="10100000000111011000000001111110" foes="10101000100111011000001001111110" cont="0"/>
        <request index="13" response="01100111010111011000000001110100" foes="01100111010111011000000001110100" cont="1"/>
        <request index="14" response="01100000000000000000000000000000" foes="01100000010000000000000000000100" cont="1"/>
        <request index="15" response="01010000100000000010011010000000" foes="01010110110000100011111111000100" cont="0"/>
        <request index="16" response="11001000100011000010001000111011" foes="11001110110011100011101101111111" cont="1"/>
        <request index="17" response="01100000000000011000000000000000" foes="01100110010000011000000001000100" cont="1"/>
        <request index="18" response="01011000100000000010011000000000" foes="01011110110000010011111101000100" cont="0"/>
        <request index="19" response="01011000100000000010011000000000" foes="01011110110000010011111101000100" cont="0"/>
        <request index="20" response="11001000100000000010001000111010" foes="11001110110000000011101000111010" cont="1"/>
        <request index="21" response="11000000000000000000000000000010" foes="11000000000000000000001000000010" cont="1"/>
        <request index="22" response="10100000000111111100000000110110" foes="10100001000111111110001000110110" cont="0"/>
        <request index="23" response="10010110000111011001110111110110" foes="10010111000111011011111111110110" cont="1"/>
        <request index="24" response="11000000110000000000000000110010" foes="11000000110000000010001000110010" cont="1"/>
        <request index="25" response="10100000000111111000000001110110" foes="10100000100111111010001001110110" cont="0"/>
        <request index="26" response="10100000000111111000000001110110" foes="10100000100111111010001001110110" cont="0"/>
        <request index="27" response="10010000000111010001110101110110" foes="10010000000111010001110101110110" cont="1"/>
        <request index="28" response="00000000000000000000000000000000" foes="00001000100011001000010011111111" cont="0"/>
        <request index="29" response="00000000000000000000000000000000" foes="00000110010000100111111111000100" cont="0"/>
        <request index="30" response="00000000000000000000000000000000" foes="00000001001111111110001000110010" cont="0"/>
        <request index="31" response="00000000000000000000000000000000" foes="00001111111100010001100100001001" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="200.00" y="0.00" incLanes="CE_0 CE_1 CE_2 CE_3" intLanes="" shape="200.00,0.00 200.00,-9.90 200.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="200.00" incLanes="CN_0 CN_1 CN_2 CN_3" intLanes="" shape="0.00,200.00 9.90,200.00 0.00,200.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-200.00" incLanes="CS_0 CS_1 CS_2 CS_3" intLanes="" shape="0.00,-200.00 -9.90,-200.00 0.00,-200.00"/>
    <junction id="W" type="dead_end" x="-200.00" y="0.00" incLanes="CW_0 CW_1 CW_2 CW_3" intLanes="" shape="-200.00,0.00 -200.00,9.90 -200.00,0.00"/>

    <junction id=":C_28_0" type="internal" x="-7.40" y="9.65" incLanes=":C_0_0" intLanes=":C_8_0 :C_11_0 :C_11_1 :C_16_0 :C_20_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_29_0" type="internal" x="0.00" y="-1.99" incLanes=":C_2_0 :C_16_0 SC_1 SC_2 SC_3" intLanes=":C_37_0 :C_4_0 :C_4_1 :C_8_0 :C_9_0 :C_11_0 :C_11_1 :C_13_0 :C_14_0 :C_15_0 :C_16_0 :C_17_0 :C_18_0 :C_18_1 :C_22_0 :C_23_0 :C_25_0 :C_25_1 :C_27_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_30_0" type="internal" x="-6.71" y="6.29" incLanes=":C_3_0 NC_1" intLanes=":C_1_0 :C_2_0 :C_8_0 :C_11_0 :C_11_1 :C_16_0 :C_20_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_31_0" type="internal" x="-0.28" y="6.58" incLanes=":C_6_0 :C_16_0 SC_1 SC_2 SC_3" intLanes=":C_37_0 :C_8_0 :C_9_0 :C_11_0 :C_11_1 :C_13_0 :C_14_0 :C_15_0 :C_16_0 :C_17_0 :C_18_0 :C_18_1 :C_22_0 :C_23_0 :C_25_0 :C_25_1 :C_27_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_32_0" type="internal" x="9.65" y="7.40" incLanes=":C_7_0" intLanes=":C_15_0 :C_18_0 :C_18_1 :C_23_0 :C_27_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_33_0" type="internal" x="-1.99" y="-0.00" incLanes=":C_9_0 WC_1 WC_2 WC_3" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_4_1 :C_6_0 :C_11_0 :C_11_1 :C_15_0 :C_16_0 :C_18_0 :C_18_1 :C_20_0 :C_21_0 :C_22_0 :C_23_0 :C_24_0 :C_25_0 :C_25_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_34_0" type="internal" x="6.29" y="6.71" incLanes=":C_10_0 EC_1" intLanes=":C_8_0 :C_9_0 :C_15_0 :C_18_0 :C_18_1 :C_23_0 :C_27_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_35_0" type="internal" x="6.58" y="0.28" incLanes=":C_13_0 WC_1 WC_2 WC_3" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_4_1 :C_6_0 :C_15_0 :C_16_0 :C_18_0 :C_18_1 :C_20_0 :C_21_0 :C_22_0 :C_23_0 :C_24_0 :C_25_0 :C_25_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_36_0" type="internal" x="7.40" y="-9.65" incLanes=":C_14_0" intLanes=":C_2_0 :C_6_0 :C_22_0 :C_25_0 :C_25_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_37_0" type="internal" x="-0.00" y="1.99" incLanes=":C_16_0 NC_1 NC_2 NC_3" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_4_1 :C_8_0 :C_9_0 :C_11_0 :C_11_1 :C_13_0 :C_18_0 :C_18_1 :C_22_0 :C_23_0 :C_25_0 :C_25_1 :C_27_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_38_0" type="internal" x="6.71" y="-6.29" incLanes=":C_17_0 SC_1" intLanes=":C_2_0 :C_6_0 :C_15_0 :C_16_0 :C_22_0 :C_25_0 :C_25_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_39_0" type="internal" x="0.28" y="-6.58" incLanes=":C_20_0 NC_1 NC_2 NC_3" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_4_1 :C_8_0 :C_9_0 :C_11_0 :C_11_1 :C_13_0 :C_22_0 :C_23_0 :C_25_0 :C_25_1 :C_27_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_40_0" type="internal" x="-9.65" y="-7.40" incLanes=":C_21_0" intLanes=":C_1_0 :C_4_0 :C_4_1 :C_9_0 :C_13_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_41_0" type="internal" x="1.99" y="0.00" incLanes=":C_23_0 EC_1 EC_2 EC_3" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_4_1 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_11_0 :C_11_1 :C_15_0 :C_16_0 :C_18_0 :C_18_1 :C_20_0 :C_25_0 :C_25_1 :C_c0_0 :C_c3_0"/>
    <junction id=":C_42_0" type="internal" x="-6.29" y="-6.71" incLanes=":C_24_0 WC_1" intLanes=":C_1_0 :C_4_0 :C_4_1 :C_9_0 :C_13_0 :C_22_0 :C_23_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_43_0" type="internal" x="-6.58" y="-0.28" incLanes=":C_27_0 EC_1 EC_2 EC_3" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_4_1 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_11_0 :C_11_1 :C_15_0 :C_16_0 :C_18_0 :C_18_1 :C_20_0 :C_c0_0 :C_c3_0"/>

    <connection from="EC" to="CN" fromLane="1" toLane="1" via=":C_7_0" tl="C" linkIndex="7" dir="r" state="o"/>
    <connection from="EC" to="CW" fromLane="1" toLane="1" via=":C_8_0" tl="C" linkIndex="8" dir="s" state="o"/>
    <connection from="EC" to="CS" fromLane="1" toLane="1" via=":C_9_0" tl="C" linkIndex="9" dir="l" state="o"/>
    <connection from="EC" to="CN" fromLane="2" toLane="2" via=":C_10_0" tl="C" linkIndex="10" dir="r" state="o"/>
    <connection from="EC" to="CW" fromLane="2" toLane="2" via=":C_11_0" tl="C" linkIndex="11" dir="s" state="o"/>
    <connection from="EC" to="CW" fromLane="3" toLane="3" via=":C_11_1" tl="C" linkIndex="12" dir="s" state="o"/>
    <connection from="EC" to="CS" fromLane="3" toLane="3" via=":C_13_0" tl="C" linkIndex="13" dir="l" state="o"/>
    <connection from="NC" to="CW" fromLane="1" toLane="1" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from="NC" to="CS" fromLane="1" toLane="1" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="NC" to="CE" fromLane="1" toLane="1" via=":C_2_0" tl="C" linkIndex="2" dir="l" state="o"/>
    <connection from="NC" to="CW" fromLane="2" toLane="2" via=":C_3_0" tl="C" linkIndex="3" dir="r" state="o"/>
    <connection from="NC" to="CS" fromLane="2" toLane="2" via=":C_4_0" tl="C" linkIndex="4" dir="s" state="o"/>
    <connection from="NC" to="CS" fromLane="3" toLane="3" via=":C_4_1" tl="C" linkIndex="5" dir="s" state="o"/>
    <connection from="NC" to="CE" fromLane="3" toLane="3" via=":C_6_0" tl="C" linkIndex="6" dir="l" state="o"/>
    <connection from="SC" to="CE" fromLane="1" toLane="1" via=":C_14_0" tl="C" linkIndex="14" dir="r" state="o"/>
    <connection from="SC" to="CN" fromLane="1" toLane="1" via=":C_15_0" tl="C" linkIndex="15" dir="s" state="o"/>
    <connection from="SC" to="CW" fromLane="1" toLane="1" via=":C_16_0" tl="C" linkIndex="16" dir="l" state="o"/>
    <connection from="SC" to="CE" fromLane="2" toLane="2" via=":C_17_0" tl="C" linkIndex="17" dir="r" state="o"/>
    <connection from="SC" to="CN" fromLane="2" toLane="2" via=":C_18_0" tl="C" linkIndex="18" dir="s" state="o"/>
    <connection from="SC" to="CN" fromLane="3" toLane="3" via=":C_18_1" tl="C" linkIndex="19" dir="s" state="o"/>
    <connection from="SC" to="CW" fromLane="3" toLane="3" via=":C_20_0" tl="C" linkIndex="20" dir="l" state="o"/>
    <connection from="WC" to="CS" fromLane="1" toLane="1" via=":C_21_0" tl="C" linkIndex="21" dir="r" state="o"/>
    <connection from="WC" to="CE" fromLane="1" toLane="1" via=":C_22_0" tl="C" linkIndex="22" dir="s" state="o"/>
    <connection from="WC" to="CN" fromLane="1" toLane="1" via=":C_23_0" tl="C" linkIndex="23" dir="l" state="o"/>
    <connection from="WC" to="CS" fromLane="2" toLane="2" via=":C_24_0" tl="C" linkIndex="24" dir="r" state="o"/>
    <connection from="WC" to="CE" fromLane="2" toLane="2" via=":C_25_0" tl="C" linkIndex="25" dir="s" state="o"/>
    <connection from="WC" to="CE" fromLane="3" toLane="3" via=":C_25_1" tl="C" linkIndex="26" dir="s" state="o"/>
    <connection from="WC" to="CN" fromLane="3" toLane="3" via=":C_27_0" tl="C" linkIndex="27" dir="l" state="o"/>

    <connection from=":C_0" to="CW" fromLane="0" toLane="1" via=":C_28_0" dir="r" state="m"/>
    <connection from=":C_28" to="CW" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_1" to="CS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_2" to="CE" fromLane="0" toLane="1" via=":C_29_0" dir="l" state="m"/>
    <connection from=":C_29" to="CE" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_3" to="CW" fromLane="0" toLane="2" via=":C_30_0" dir="r" state="m"/>
    <connection from=":C_30" to="CW" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C_4" to="CS" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C_4" to="CS" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":C_6" to="CE" fromLane="0" toLane="3" via=":C_31_0" dir="l" state="m"/>
    <connection from=":C_31" to="CE" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":C_7" to="CN" fromLane="0" toLane="1" via=":C_32_0" dir="r" state="m"/>
    <connection from=":C_32" to="CN" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_8" to="CW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_9" to="CS" fromLane="0" toLane="1" via=":C_33_0" dir="l" state="m"/>
    <connection from=":C_33" to="CS" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_10" to="CN" fromLane="0" toLane="2" via=":C_34_0" dir="r" state="m"/>
    <connection from=":C_34" to="CN" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C_11" to="CW" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C_11" to="CW" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":C_13" to="CS" fromLane="0" toLane="3" via=":C_35_0" dir="l" state="m"/>
    <connection from=":C_35" to="CS" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":C_14" to="CE" fromLane="0" toLane="1" via=":C_36_0" dir="r" state="m"/>
    <connection from=":C_36" to="CE" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_15" to="CN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_16" to="CW" fromLane="0" toLane="1" via=":C_37_0" dir="l" state="m"/>
    <connection from=":C_37" to="CW" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_17" to="CE" fromLane="0" toLane="2" via=":C_38_0" dir="r" state="m"/>
    <connection from=":C_38" to="CE" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C_18" to="CN" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C_18" to="CN" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":C_20" to="CW" fromLane="0" toLane="3" via=":C_39_0" dir="l" state="m"/>
    <connection from=":C_39" to="CW" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":C_21" to="CS" fromLane="0" toLane="1" via=":C_40_0" dir="r" state="m"/>
    <connection from=":C_40" to="CS" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_22" to="CE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_23" to="CN" fromLane="0" toLane="1" via=":C_41_0" dir="l" state="m"/>
    <connection from=":C_41" to="CN" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_24" to="CS" fromLane="0" toLane="2" via=":C_42_0" dir="r" state="m"/>
    <connection from=":C_42" to="CS" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C_25" to="CE" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C_25" to="CE" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":C_27" to="CN" fromLane="0" toLane="3" via=":C_43_0" dir="l" state="m"/>
    <connection from=":C_43" to="CN" fromLane="0" toLane="3" dir="l" state="m"/>

    <connection from=":C_c0" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c1" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c2" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c3" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to=":C_c3" fromLane="0" toLane="0" tl="C" linkIndex="31" dir="s" state="M"/>
    <connection from=":C_w0" to="CW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="NC" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w1" to=":C_c0" fromLane="0" toLane="0" tl="C" linkIndex="28" dir="s" state="M"/>
    <connection from=":C_w1" to="CN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EC" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w2" to=":C_c1" fromLane="0" toLane="0" tl="C" linkIndex="29" dir="s" state="M"/>
    <connection from=":C_w2" to="CE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="SC" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w3" to=":C_c2" fromLane="0" toLane="0" tl="C" linkIndex="30" dir="s" state="M"/>
    <connection from=":C_w3" to="CS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="WC" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="EC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CE" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="NC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CN" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="SC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CS" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="WC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CW" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
