<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T05:22:23.550465+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="intersection.nod.xml"/>
        <edge-files value="intersection.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_net/allway_stop/intersection.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.lanewidth value="3.2"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.internal-link-detail value="20"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" junctionLinkDetail="20" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,-200.00,200.00,200.00" origBoundary="-200.00,-200.00,200.00,200.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="9.86" length="22.07" width="3.20" shape="-1.60,15.20 -1.64,13.81 -1.75,12.49 -1.94,11.24 -2.20,10.08 -2.54,8.98 -2.96,7.97 -3.45,7.02 -4.01,6.16 -4.65,5.37 -5.37,4.65 -6.16,4.01 -7.02,3.45 -7.97,2.96 -8.98,2.54 -10.08,2.20 -11.24,1.94 -12.49,1.75 -13.81,1.64 -15.20,1.60"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.90" length="30.40" width="3.20" shape="-1.60,15.20 -1.60,-15.20"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="10.91" length="27.26" width="3.20" shape="-1.60,15.20 -1.55,13.48 -1.41,11.85 -1.18,10.31 -0.86,8.87 -0.44,7.52 0.08,6.26 0.68,5.10 1.38,4.03 2.17,3.05 3.05,2.17 4.03,1.38 5.10,0.68 6.26,0.08 7.52,-0.44 8.87,-0.86 10.31,-1.18 11.85,-1.41 13.48,-1.55 15.20,-1.60"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="9.86" length="22.07" width="3.20" shape="15.20,1.60 13.81,1.64 12.49,1.75 11.24,1.94 10.08,2.20 8.98,2.54 7.97,2.96 7.02,3.45 6.16,4.01 5.37,4.65 4.65,5.37 4.01,6.16 3.45,7.02 2.96,7.97 2.54,8.98 2.20,10.08 1.94,11.24 1.75,12.49 1.64,13.81 1.60,15.20"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="13.90" length="30.40" width="3.20" shape="15.20,1.60 -15.20,1.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="10.91" length="27.26" width="3.20" shape="15.20,1.60 13.48,1.55 11.85,1.41 10.31,1.18 8.87,0.86 7.52,0.44 6.26,-0.08 5.10,-0.68 4.03,-1.38 3.05,-2.17 2.17,-3.05 1.38,-4.03 0.68,-5.10 0.08,-6.26 -0.44,-7.52 -0.86,-8.87 -1.18,-10.31 -1.41,-11.85 -1.55,-13.48 -1.60,-15.20"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="9.86" length="22.07" width="3.20" shape="1.60,-15.20 1.64,-13.81 1.75,-12.49 1.94,-11.24 2.20,-10.08 2.54,-8.98 2.96,-7.97 3.45,-7.02 4.01,-6.16 4.65,-5.37 5.37,-4.65 6.16,-4.01 7.02,-3.45 7.97,-2.96 8.98,-2.54 10.08,-2.20 11.24,-1.94 12.49,-1.75 13.81,-1.64 15.20,-1.60"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="13.90" length="30.40" width="3.20" shape="1.60,-15.20 1.60,15.20"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="10.91" length="27.26" width="3.20" shape="1.60,-15.20 1.55,-13.48 1.41,-11.85 1.18,-10.31 0.86,-8.87 0.44,-7.52 -0.08,-6.26 -0.68,-5.10 -1.38,-4.03 -2.17,-3.05 -3.05,-2.17 -4.03,-1.38 -5.10,-0.68 -6.26,-0.08 -7.52,0.44 -8.87,0.86 -10.31,1.18 -11.85,1.41 -13.48,1.55 -15.20,1.60"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="9.86" length="22.07" width="3.20" shape="-15.20,-1.60 -13.81,-1.64 -12.49,-1.75 -11.24,-1.94 -10.08,-2.20 -8.98,-2.54 -7.97,-2.96 -7.02,-3.45 -6.16,-4.01 -5.37,-4.65 -4.65,-5.37 -4.01,-6.16 -3.45,-7.02 -2.96,-7.97 -2.54,-8.98 -2.20,-10.08 -1.94,-11.24 -1.75,-12.49 -1.64,-13.81 -1.60,-15.20"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" speed="13.90" length="30.40" width="3.20" shape="-15.20,-1.60 15.20,-1.60"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="10.91" length="27.26" width="3.20" shape="-15.20,-1.60 -13.48,-1.55 -11.85,-1.41 -10.31,-1.18 -8.87,-0.86 -7.52,-0.44 -6.26,0.08 -5.10,0.68 -4.03,1.38 -3.05,2.17 -2.17,3.05 -1.38,4.03 -0.68,5.10 -0.08,6.26 0.44,7.52 0.86,8.87 1.18,10.31 1.41,11.85 1.55,13.48 1.60,15.20"/>
    </edge>

    <edge id="C2E" from="C" to="E" priority="1">
        <lane id="C2E_0" index="0" speed="13.90" length="184.80" width="3.20" shape="15.20,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="C2N" from="C" to="N" priority="1">
        <lane id="C2N_0" index="0" speed="13.90" length="184.80" width="3.20" shape="1.60,15.20 1.60,200.00"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="1">
        <lane id="C2S_0" index="0" speed="13.90" length="184.80" width="3.20" shape="-1.60,-15.20 -1.60,-200.00"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="1">
        <lane id="C2W_0" index="0" speed="13.90" length="184.80" width="3.20" shape="-15.20,1.60 -200.00,1.60"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="1">
        <lane id="E2C_0" index="0" speed="13.90" length="184.80" width="3.20" shape="200.00,1.60 15.20,1.60"/>
    </edge>
    <edge id="N2C" from="N" to="C" priority="1">
        <lane id="N2C_0" index="0" speed="13.90" length="184.80" width="3.20" shape="-1.60,200.00 -1.60,15.20"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="1">
        <lane id="S2C_0" index="0" speed="13.90" length="184.80" width="3.20" shape="1.60,-200.00 1.60,-15.20"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="1">
        <lane id="W2C_0" index="0" speed="13.90" length="184.80" width="3.20" shape="-200.00,-1.60 -15.20,-1.60"/>
    </edge>

    <junction id="C" type="allway_stop" x="0.00" y="0.00" incLanes="N2C_0 E2C_0 S2C_0 W2C_0" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_5_0 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_11_0" shape="-3.20,15.20 3.20,15.20 3.53,11.53 4.53,8.53 6.20,6.20 8.53,4.53 11.53,3.53 15.20,3.20 15.20,-3.20 11.53,-3.53 8.53,-4.53 6.20,-6.20 4.53,-8.53 3.53,-11.53 3.20,-15.20 -3.20,-15.20 -3.53,-11.53 -4.53,-8.53 -6.20,-6.20 -8.53,-4.53 -11.53,-3.53 -15.20,-3.20 -15.20,3.20 -11.53,3.53 -8.53,4.53 -6.20,6.20 -4.53,8.53 -3.53,11.53" radius="12.00">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="200.00" y="0.00" incLanes="C2E_0" intLanes="" shape="200.00,0.00 200.00,-3.20 200.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="200.00" incLanes="C2N_0" intLanes="" shape="0.00,200.00 3.20,200.00 0.00,200.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-200.00" incLanes="C2S_0" intLanes="" shape="0.00,-200.00 -3.20,-200.00 0.00,-200.00"/>
    <junction id="W" type="dead_end" x="-200.00" y="0.00" incLanes="C2W_0" intLanes="" shape="-200.00,0.00 -200.00,3.20 -200.00,0.00"/>

    <connection from="E2C" to="C2N" fromLane="0" toLane="0" via=":C_3_0" dir="r" state="w"/>
    <connection from="E2C" to="C2W" fromLane="0" toLane="0" via=":C_4_0" dir="s" state="w"/>
    <connection from="E2C" to="C2S" fromLane="0" toLane="0" via=":C_5_0" dir="l" state="w"/>
    <connection from="N2C" to="C2W" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="w"/>
    <connection from="N2C" to="C2S" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="w"/>
    <connection from="N2C" to="C2E" fromLane="0" toLane="0" via=":C_2_0" dir="l" state="w"/>
    <connection from="S2C" to="C2E" fromLane="0" toLane="0" via=":C_6_0" dir="r" state="w"/>
    <connection from="S2C" to="C2N" fromLane="0" toLane="0" via=":C_7_0" dir="s" state="w"/>
    <connection from="S2C" to="C2W" fromLane="0" toLane="0" via=":C_8_0" dir="l" state="w"/>
    <connection from="W2C" to="C2S" fromLane="0" toLane="0" via=":C_9_0" dir="r" state="w"/>
    <connection from="W2C" to="C2E" fromLane="0" toLane="0" via=":C_10_0" dir="s" state="w"/>
    <connection from="W2C" to="C2N" fromLane="0" toLane="0" via=":C_11_0" dir="l" state="w"/>

    <connection from=":C_0" to="C2W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_2" to="C2E" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="C2N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_4" to="C2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="C2S" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_6" to="C2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_7" to="C2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_8" to="C2W" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_9" to="C2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_10" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_11" to="C2N" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
