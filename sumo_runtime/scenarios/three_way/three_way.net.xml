<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-300.00,-300.00,300.00,0.00" origBoundary="-300.00,-300.00,300.00,0.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.90" length="27.20" shape="13.60,8.00 -13.60,8.00"/>
        <lane id=":J_0_1" index="1" speed="13.90" length="27.20" shape="13.60,4.80 -13.60,4.80"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" speed="10.36" length="24.51" shape="13.60,1.60 6.95,0.65 2.20,-2.20 -0.65,-6.95 -1.60,-13.60"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" speed="6.51" length="9.03" shape="8.00,-13.60 8.35,-11.15 9.40,-9.40 11.15,-8.35 13.60,-8.00"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" speed="11.36" length="29.67" shape="4.80,-13.60 3.65,-5.55 0.20,0.20 -5.55,3.65 -13.60,4.80"/>
        <lane id=":J_4_1" index="1" speed="10.36" length="24.51" shape="1.60,-13.60 0.65,-6.95 -2.20,-2.20 -6.95,0.65 -13.60,1.60"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" speed="6.51" length="9.03" shape="-13.60,-8.00 -11.15,-8.35 -9.40,-9.40 -8.35,-11.15 -8.00,-13.60"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" speed="13.90" length="27.20" shape="-13.60,-8.00 13.60,-8.00"/>
        <lane id=":J_7_1" index="1" speed="13.90" length="27.20" shape="-13.60,-4.80 13.60,-4.80"/>
        <lane id=":J_7_2" index="2" speed="13.90" length="27.20" shape="-13.60,-1.60 13.60,-1.60"/>
    </edge>

    <edge id="-E1" from="J" to="nE" priority="-1">
        <lane id="-E1_0" index="0" speed="13.90" length="286.40" shape="13.60,-8.00 300.00,-8.00"/>
        <lane id="-E1_1" index="1" speed="13.90" length="286.40" shape="13.60,-4.80 300.00,-4.80"/>
        <lane id="-E1_2" index="2" speed="13.90" length="286.40" shape="13.60,-1.60 300.00,-1.60"/>
    </edge>
    <edge id="-E2" from="J" to="nS" priority="-1">
        <lane id="-E2_0" index="0" speed="13.90" length="286.40" shape="-8.00,-13.60 -8.00,-300.00"/>
        <lane id="-E2_1" index="1" speed="13.90" length="286.40" shape="-4.80,-13.60 -4.80,-300.00"/>
        <lane id="-E2_2" index="2" speed="13.90" length="286.40" shape="-1.60,-13.60 -1.60,-300.00"/>
    </edge>
    <edge id="-E3" from="J" to="nW" priority="-1">
        <lane id="-E3_0" index="0" speed="13.90" length="286.40" shape="-13.60,8.00 -300.00,8.00"/>
        <lane id="-E3_1" index="1" speed="13.90" length="286.40" shape="-13.60,4.80 -300.00,4.80"/>
        <lane id="-E3_2" index="2" speed="13.90" length="286.40" shape="-13.60,1.60 -300.00,1.60"/>
    </edge>
    <edge id="E1" from="nE" to="J" priority="-1">
        <lane id="E1_0" index="0" speed="13.90" length="286.40" shape="300.00,8.00 13.60,8.00"/>
        <lane id="E1_1" index="1" speed="13.90" length="286.40" shape="300.00,4.80 13.60,4.80"/>
        <lane id="E1_2" index="2" speed="13.90" length="286.40" shape="300.00,1.60 13.60,1.60"/>
    </edge>
    <edge id="E2" from="nS" to="J" priority="-1">
        <lane id="E2_0" index="0" speed="13.90" length="286.40" shape="8.00,-300.00 8.00,-13.60"/>
        <lane id="E2_1" index="1" speed="13.90" length="286.40" shape="4.80,-300.00 4.80,-13.60"/>
        <lane id="E2_2" index="2" speed="13.90" length="286.40" shape="1.60,-300.00 1.60,-13.60"/>
    </edge>
    <edge id="E3" from="nW" to="J" priority="-1">
        <lane id="E3_0" index="0" speed="13.90" length="286.40" shape="-300.00,-8.00 -13.60,-8.00"/>
        <lane id="E3_1" index="1" speed="13.90" length="286.40" shape="-300.00,-4.80 -13.60,-4.80"/>
        <lane id="E3_2" index="2" speed="13.90" length="286.40" shape="-300.00,-1.60 -13.60,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="30" state="GGrgrrgGGG"/>
        <phase duration="3"  state="GGrgrrgyyy"/>
        <phase duration="20" state="GGGgrrgrrr"/>
        <phase duration="3"  state="yyygrrgrrr"/>
        <phase duration="20" state="rrrgGGgrrr"/>
        <phase duration="3"  state="rrrgyygrrr"/>
    </tlLogic>

    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="E1_0 E1_1 E1_2 E2_0 E2_1 E2_2 E3_0 E3_1 E3_2" intLanes=":J_0_0 :J_0_1 :J_2_0 :J_3_0 :J_4_0 :J_4_1 :J_6_0 :J_7_0 :J_7_1 :J_7_2" shape="13.60,9.60 13.60,-9.60 11.38,-10.04 10.60,-10.60 10.04,-11.38 9.71,-12.38 9.60,-13.60 -9.60,-13.60 -10.04,-11.38 -10.60,-10.60 -11.38,-10.04 -12.38,-9.71 -13.60,-9.60 -13.60,9.60">
        <request index="0" response="0000000000" foes="0000110000" cont="0"/>
        <request index="1" response="0000000000" foes="0000110000" cont="0"/>
        <request index="2" response="1110000000" foes="1110110000" cont="0"/>
        <request index="3" response="1110000000" foes="1110000000" cont="0"/>
        <request index="4" response="1110000111" foes="1110000111" cont="0"/>
        <request index="5" response="1110000111" foes="1110000111" cont="0"/>
        <request index="6" response="0000000000" foes="0000000000" cont="0"/>
        <request index="7" response="0000000000" foes="0000111100" cont="0"/>
        <request index="8" response="0000000000" foes="0000111100" cont="0"/>
        <request index="9" response="0000000000" foes="0000111100" cont="0"/>
    </junction>
    <junction id="nE" type="dead_end" x="300.00" y="0.00" incLanes="-E1_0 -E1_1 -E1_2" intLanes="" shape="300.00,0.00 300.00,-9.60 300.00,0.00"/>
    <junction id="nS" type="dead_end" x="0.00" y="-300.00" incLanes="-E2_0 -E2_1 -E2_2" intLanes="" shape="0.00,-300.00 -9.60,-300.00 0.00,-300.00"/>
    <junction id="nW" type="dead_end" x="-300.00" y="0.00" incLanes="-E3_0 -E3_1 -E3_2" intLanes="" shape="-300.00,0.00 -300.00,9.60 -300.00,0.00"/>

    <connection from="E1" to="-E3" fromLane="0" toLane="0" via=":J_0_0" tl="J" linkIndex="0" dir="s" state="O"/>
    <connection from="E1" to="-E3" fromLane="1" toLane="1" via=":J_0_1" tl="J" linkIndex="1" dir="s" state="O"/>
    <connection from="E1" to="-E2" fromLane="2" toLane="2" via=":J_2_0" tl="J" linkIndex="2" dir="l" state="o"/>
    <connection from="E2" to="-E1" fromLane="0" toLane="0" via=":J_3_0" tl="J" linkIndex="3" dir="r" state="o"/>
    <connection from="E2" to="-E3" fromLane="1" toLane="1" via=":J_4_0" tl="J" linkIndex="4" dir="l" state="o"/>
    <connection from="E2" to="-E3" fromLane="2" toLane="2" via=":J_4_1" tl="J" linkIndex="5" dir="l" state="o"/>
    <connection from="E3" to="-E2" fromLane="0" toLane="0" via=":J_6_0" tl="J" linkIndex="6" dir="r" state="O"/>
    <connection from="E3" to="-E1" fromLane="0" toLane="0" via=":J_7_0" tl="J" linkIndex="7" dir="s" state="O"/>
    <connection from="E3" to="-E1" fromLane="1" toLane="1" via=":J_7_1" tl="J" linkIndex="8" dir="s" state="O"/>
    <connection from="E3" to="-E1" fromLane="2" toLane="2" via=":J_7_2" tl="J" linkIndex="9" dir="s" state="O"/>

    <connection from=":J_0" to="-E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_0" to="-E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_2" to="-E2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J_3" to="-E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_4" to="-E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_4" to="-E3" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J_6" to="-E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_7" to="-E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_7" to="-E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_7" to="-E1" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
