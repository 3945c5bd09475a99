<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-250.00,-250.00,250.00,250.00" origBoundary="-250.00,-250.00,250.00,250.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,10.40 -5.15,7.95 -6.20,6.20 -7.95,5.15 -10.40,4.80"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="13.90" length="20.80" shape="-4.80,10.40 -4.80,-10.40"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" speed="9.26" length="19.35" shape="-1.60,10.40 -0.85,5.15 1.40,1.40 5.15,-0.85 10.40,-1.60"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" speed="6.51" length="9.03" shape="10.40,4.80 7.95,5.15 6.20,6.20 5.15,7.95 4.80,10.40"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" speed="13.90" length="20.80" shape="10.40,4.80 -10.40,4.80"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" speed="9.26" length="19.35" shape="10.40,1.60 5.15,0.85 1.40,-1.40 -0.85,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" speed="6.51" length="9.03" shape="4.80,-10.40 5.15,-7.95 6.20,-6.20 7.95,-5.15 10.40,-4.80"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" speed="13.90" length="20.80" shape="4.80,-10.40 4.80,10.40"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" speed="9.26" length="19.35" shape="1.60,-10.40 0.85,-5.15 -1.40,-1.40 -5.15,0.85 -10.40,1.60"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" speed="6.51" length="9.03" shape="-10.40,-4.80 -7.95,-5.15 -6.20,-6.20 -5.15,-7.95 -4.80,-10.40"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" speed="13.90" length="20.80" shape="-10.40,-4.80 10.40,-4.80"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" speed="9.26" length="19.35" shape="-10.40,-1.60 -5.15,-0.85 -1.40,1.40 0.85,5.15 1.60,10.40"/>
    </edge>

    <edge id="-E1" from="J" to="nN" priority="-1">
        <lane id="-E1_0" index="0" speed="13.90" length="239.60" shape="4.80,10.40 4.80,250.00"/>
        <lane id="-E1_1" index="1" speed="13.90" length="239.60" shape="1.60,10.40 1.60,250.00"/>
    </edge>
    <edge id="-E2" from="J" to="nE" priority="-1">
        <lane id="-E2_0" index="0" speed="13.90" length="239.60" shape="10.40,-4.80 250.00,-4.80"/>
        <lane id="-E2_1" index="1" speed="13.90" length="239.60" shape="10.40,-1.60 250.00,-1.60"/>
    </edge>
    <edge id="-E3" from="J" to="nS" priority="-1">
        <lane id="-E3_0" index="0" speed="13.90" length="239.60" shape="-4.80,-10.40 -4.80,-250.00"/>
        <lane id="-E3_1" index="1" speed="13.90" length="239.60" shape="-1.60,-10.40 -1.60,-250.00"/>
    </edge>
    <edge id="-E4" from="J" to="nW" priority="-1">
        <lane id="-E4_0" index="0" speed="13.90" length="239.60" shape="-10.40,4.80 -250.00,4.80"/>
        <lane id="-E4_1" index="1" speed="13.90" length="239.60" shape="-10.40,1.60 -250.00,1.60"/>
    </edge>
    <edge id="E1" from="nN" to="J" priority="-1">
        <lane id="E1_0" index="0" speed="13.90" length="239.60" shape="-4.80,250.00 -4.80,10.40"/>
        <lane id="E1_1" index="1" speed="13.90" length="239.60" shape="-1.60,250.00 -1.60,10.40"/>
    </edge>
    <edge id="E2" from="nE" to="J" priority="-1">
        <lane id="E2_0" index="0" speed="13.90" length="239.60" shape="250.00,4.80 10.40,4.80"/>
        <lane id="E2_1" index="1" speed="13.90" length="239.60" shape="250.00,1.60 10.40,1.60"/>
    </edge>
    <edge id="E3" from="nS" to="J" priority="-1">
        <lane id="E3_0" index="0" speed="13.90" length="239.60" shape="4.80,-250.00 4.80,-10.40"/>
        <lane id="E3_1" index="1" speed="13.90" length="239.60" shape="1.60,-250.00 1.60,-10.40"/>
    </edge>
    <edge id="E4" from="nW" to="J" priority="-1">
        <lane id="E4_0" index="0" speed="13.90" length="239.60" shape="-250.00,-4.80 -10.40,-4.80"/>
        <lane id="E4_1" index="1" speed="13.90" length="239.60" shape="-250.00,-1.60 -10.40,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>

    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="E1_0 E1_1 E2_0 E2_1 E3_0 E3_1 E4_0 E4_1" intLanes=":J_0_0 :J_1_0 :J_2_0 :J_3_0 :J_4_0 :J_5_0 :J_6_0 :J_7_0 :J_8_0 :J_9_0 :J_10_0 :J_11_0" shape="-6.40,10.40 6.40,10.40 6.84,8.18 7.40,7.40 8.18,6.84 9.18,6.51 10.40,6.40 10.40,-6.40 8.18,-6.84 7.40,-7.40 6.84,-8.18 6.51,-9.18 6.40,-10.40 -6.40,-10.40 -6.84,-8.18 -7.40,-7.40 -8.18,-6.84 -9.18,-6.51 -10.40,-6.40 -10.40,6.40 -8.18,6.84 -7.40,7.40 -6.84,8.18 -6.51,9.18">
        <request index="0"  response="000100010000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="0"/>
        <request index="3"  response="100010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000100010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="nE" type="dead_end" x="250.00" y="0.00" incLanes="-E2_0 -E2_1" intLanes="" shape="250.00,0.00 250.00,-6.40 250.00,0.00"/>
    <junction id="nN" type="dead_end" x="0.00" y="250.00" incLanes="-E1_0 -E1_1" intLanes="" shape="0.00,250.00 6.40,250.00 0.00,250.00"/>
    <junction id="nS" type="dead_end" x="0.00" y="-250.00" incLanes="-E3_0 -E3_1" intLanes="" shape="0.00,-250.00 -6.40,-250.00 0.00,-250.00"/>
    <junction id="nW" type="dead_end" x="-250.00" y="0.00" incLanes="-E4_0 -E4_1" intLanes="" shape="-250.00,0.00 -250.00,6.40 -250.00,0.00"/>

    <connection from="E1" to="-E4" fromLane="0" toLane="0" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="O"/>
    <connection from="E1" to="-E3" fromLane="0" toLane="0" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="O"/>
    <connection from="E1" to="-E2" fromLane="1" toLane="1" via=":J_2_0" tl="J" linkIndex="2" dir="l" state="o"/>
    <connection from="E2" to="-E1" fromLane="0" toLane="0" via=":J_3_0" tl="J" linkIndex="3" dir="r" state="o"/>
    <connection from="E2" to="-E4" fromLane="0" toLane="0" via=":J_4_0" tl="J" linkIndex="4" dir="s" state="o"/>
    <connection from="E2" to="-E3" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="l" state="o"/>
    <connection from="E3" to="-E2" fromLane="0" toLane="0" via=":J_6_0" tl="J" linkIndex="6" dir="r" state="O"/>
    <connection from="E3" to="-E1" fromLane="0" toLane="0" via=":J_7_0" tl="J" linkIndex="7" dir="s" state="O"/>
    <connection from="E3" to="-E4" fromLane="1" toLane="1" via=":J_8_0" tl="J" linkIndex="8" dir="l" state="o"/>
    <connection from="E4" to="-E3" fromLane="0" toLane="0" via=":J_9_0" tl="J" linkIndex="9" dir="r" state="o"/>
    <connection from="E4" to="-E2" fromLane="0" toLane="0" via=":J_10_0" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="E4" to="-E1" fromLane="1" toLane="1" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>

    <connection from=":J_0" to="-E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_1" to="-E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_2" to="-E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_3" to="-E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_4" to="-E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_5" to="-E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_6" to="-E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_7" to="-E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_8" to="-E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_9" to="-E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_10" to="-E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_11" to="-E1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
