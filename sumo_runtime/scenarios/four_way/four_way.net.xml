<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-300.00,-300.00,300.00,300.00" origBoundary="-300.00,-300.00,300.00,300.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="6.51" length="9.03" shape="-8.00,13.60 -8.35,11.15 -9.40,9.40 -11.15,8.35 -13.60,8.00"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="13.90" length="27.20" shape="-8.00,13.60 -8.00,-13.60"/>
        <lane id=":J_1_1" index="1" speed="13.90" length="27.20" shape="-4.80,13.60 -4.80,-13.60"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" speed="10.36" length="24.51" shape="-1.60,13.60 -0.65,6.95 2.20,2.20 6.95,-0.65 13.60,-1.60"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" speed="6.51" length="9.03" shape="13.60,8.00 11.15,8.35 9.40,9.40 8.35,11.15 8.00,13.60"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" speed="13.90" length="27.20" shape="13.60,8.00 -13.60,8.00"/>
        <lane id=":J_5_1" index="1" speed="13.90" length="27.20" shape="13.60,4.80 -13.60,4.80"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" speed="10.36" length="24.51" shape="13.60,1.60 6.95,0.65 2.20,-2.20 -0.65,-6.95 -1.60,-13.60"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" speed="6.51" length="9.03" shape="8.00,-13.60 8.35,-11.15 9.40,-9.40 11.15,-8.35 13.60,-8.00"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" speed="13.90" length="27.20" shape="8.00,-13.60 8.00,13.60"/>
        <lane id=":J_9_1" index="1" speed="13.90" length="27.20" shape="4.80,-13.60 4.80,13.60"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" speed="10.36" length="24.51" shape="1.60,-13.60 0.65,-6.95 -2.20,-2.20 -6.95,0.65 -13.60,1.60"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" speed="6.51" length="9.03" shape="-13.60,-8.00 -11.15,-8.35 -9.40,-9.40 -8.35,-11.15 -8.00,-13.60"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" speed="13.90" length="27.20" shape="-13.60,-8.00 13.60,-8.00"/>
        <lane id=":J_13_1" index="1" speed="13.90" length="27.20" shape="-13.60,-4.80 13.60,-4.80"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" speed="10.36" length="24.51" shape="-13.60,-1.60 -6.95,-0.65 -2.20,2.20 0.65,6.95 1.60,13.60"/>
    </edge>

    <edge id="-E1" from="J" to="nN" priority="-1">
        <lane id="-E1_0" index="0" speed="13.90" length="286.40" shape="8.00,13.60 8.00,300.00"/>
        <lane id="-E1_1" index="1" speed="13.90" length="286.40" shape="4.80,13.60 4.80,300.00"/>
        <lane id="-E1_2" index="2" speed="13.90" length="286.40" shape="1.60,13.60 1.60,300.00"/>
    </edge>
    <edge id="-E2" from="J" to="nE" priority="-1">
        <lane id="-E2_0" index="0" speed="13.90" length="286.40" shape="13.60,-8.00 300.00,-8.00"/>
        <lane id="-E2_1" index="1" speed="13.90" length="286.40" shape="13.60,-4.80 300.00,-4.80"/>
        <lane id="-E2_2" index="2" speed="13.90" length="286.40" shape="13.60,-1.60 300.00,-1.60"/>
    </edge>
    <edge id="-E3" from="J" to="nS" priority="-1">
        <lane id="-E3_0" index="0" speed="13.90" length="286.40" shape="-8.00,-13.60 -8.00,-300.00"/>
        <lane id="-E3_1" index="1" speed="13.90" length="286.40" shape="-4.80,-13.60 -4.80,-300.00"/>
        <lane id="-E3_2" index="2" speed="13.90" length="286.40" shape="-1.60,-13.60 -1.60,-300.00"/>
    </edge>
    <edge id="-E4" from="J" to="nW" priority="-1">
        <lane id="-E4_0" index="0" speed="13.90" length="286.40" shape="-13.60,8.00 -300.00,8.00"/>
        <lane id="-E4_1" index="1" speed="13.90" length="286.40" shape="-13.60,4.80 -300.00,4.80"/>
        <lane id="-E4_2" index="2" speed="13.90" length="286.40" shape="-13.60,1.60 -300.00,1.60"/>
    </edge>
    <edge id="E1" from="nN" to="J" priority="-1">
        <lane id="E1_0" index="0" speed="13.90" length="286.40" shape="-8.00,300.00 -8.00,13.60"/>
        <lane id="E1_1" index="1" speed="13.90" length="286.40" shape="-4.80,300.00 -4.80,13.60"/>
        <lane id="E1_2" index="2" speed="13.90" length="286.40" shape="-1.60,300.00 -1.60,13.60"/>
    </edge>
    <edge id="E2" from="nE" to="J" priority="-1">
        <lane id="E2_0" index="0" speed="13.90" length="286.40" shape="300.00,8.00 13.60,8.00"/>
        <lane id="E2_1" index="1" speed="13.90" length="286.40" shape="300.00,4.80 13.60,4.80"/>
        <lane id="E2_2" index="2" speed="13.90" length="286.40" shape="300.00,1.60 13.60,1.60"/>
    </edge>
    <edge id="E3" from="nS" to="J" priority="-1">
        <lane id="E3_0" index="0" speed="13.90" length="286.40" shape="8.00,-300.00 8.00,-13.60"/>
        <lane id="E3_1" index="1" speed="13.90" length="286.40" shape="4.80,-300.00 4.80,-13.60"/>
        <lane id="E3_2" index="2" speed="13.90" length="286.40" shape="1.60,-300.00 1.60,-13.60"/>
    </edge>
    <edge id="E4" from="nW" to="J" priority="-1">
        <lane id="E4_0" index="0" speed="13.90" length="286.40" shape="-300.00,-8.00 -13.60,-8.00"/>
        <lane id="E4_1" index="1" speed="13.90" length="286.40" shape="-300.00,-4.80 -13.60,-4.80"/>
        <lane id="E4_2" index="2" speed="13.90" length="286.40" shape="-300.00,-1.60 -13.60,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="30" state="gGGrgrrrgGGrgrrr"/>
        <phase duration="3"  state="gyyrgrrrgyyrgrrr"/>
        <phase duration="20" state="grrGgrrrgrrGgrrr"/>
        <phase duration="3"  state="grrygrrrgrrygrrr"/>
        <phase duration="30" state="grrrgGGrgrrrgGGr"/>
        <phase duration="3"  state="grrrgyyrgrrrgyyr"/>
        <phase duration="20" state="grrrgrrGgrrrgrrG"/>
        <phase duration="3"  state="grrrgrrygrrrgrry"/>
    </tlLogic>

    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="E1_0 E1_1 E1_2 E2_0 E2_1 E2_2 E3_0 E3_1 E3_2 E4_0 E4_1 E4_2" intLanes=":J_0_0 :J_1_0 :J_1_1 :J_3_0 :J_4_0 :J_5_0 :J_5_1 :J_7_0 :J_8_0 :J_9_0 :J_9_1 :J_11_0 :J_12_0 :J_13_0 :J_13_1 :J_15_0" shape="-9.60,13.60 9.60,13.60 10.04,11.38 10.60,10.60 11.38,10.04 12.38,9.71 13.60,9.60 13.60,-9.60 11.38,-10.04 10.60,-10.60 10.04,-11.38 9.71,-12.38 9.60,-13.60 -9.60,-13.60 -10.04,-11.38 -10.60,-10.60 -11.38,-10.04 -12.38,-9.71 -13.60,-9.60 -13.60,9.60 -11.38,10.04 -10.60,10.60 -10.04,11.38 -9.71,12.38">
        <request index="0"  response="0000100001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100001100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100001100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1000011011100000" cont="0"/>
        <request index="4"  response="1000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000011000001111" foes="1000011000001111" cont="0"/>
        <request index="6"  response="0000011000001111" foes="1000011000001111" cont="0"/>
        <request index="7"  response="0110111000001000" foes="0110111000001000" cont="0"/>
        <request index="8"  response="0110000000001000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="0110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000010000110" cont="0"/>
        <request index="12" response="0000000010000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100000110" foes="0000111110000110" cont="0"/>
        <request index="14" response="0000111100000110" foes="0000111110000110" cont="0"/>
        <request index="15" response="0000100001101110" foes="0000100001101110" cont="0"/>
    </junction>
    <junction id="nE" type="dead_end" x="300.00" y="0.00" incLanes="-E2_0 -E2_1 -E2_2" intLanes="" shape="300.00,0.00 300.00,-9.60 300.00,0.00"/>
    <junction id="nN" type="dead_end" x="0.00" y="300.00" incLanes="-E1_0 -E1_1 -E1_2" intLanes="" shape="0.00,300.00 9.60,300.00 0.00,300.00"/>
    <junction id="nS" type="dead_end" x="0.00" y="-300.00" incLanes="-E3_0 -E3_1 -E3_2" intLanes="" shape="0.00,-300.00 -9.60,-300.00 0.00,-300.00"/>
    <junction id="nW" type="dead_end" x="-300.00" y="0.00" incLanes="-E4_0 -E4_1 -E4_2" intLanes="" shape="-300.00,0.00 -300.00,9.60 -300.00,0.00"/>

    <connection from="E1" to="-E4" fromLane="0" toLane="0" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="O"/>
    <connection from="E1" to="-E3" fromLane="0" toLane="0" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="O"/>
    <connection from="E1" to="-E3" fromLane="1" toLane="1" via=":J_1_1" tl="J" linkIndex="2" dir="s" state="O"/>
    <connection from="E1" to="-E2" fromLane="2" toLane="2" via=":J_3_0" tl="J" linkIndex="3" dir="l" state="o"/>
    <connection from="E2" to="-E1" fromLane="0" toLane="0" via=":J_4_0" tl="J" linkIndex="4" dir="r" state="o"/>
    <connection from="E2" to="-E4" fromLane="0" toLane="0" via=":J_5_0" tl="J" linkIndex="5" dir="s" state="o"/>
    <connection from="E2" to="-E4" fromLane="1" toLane="1" via=":J_5_1" tl="J" linkIndex="6" dir="s" state="o"/>
    <connection from="E2" to="-E3" fromLane="2" toLane="2" via=":J_7_0" tl="J" linkIndex="7" dir="l" state="o"/>
    <connection from="E3" to="-E2" fromLane="0" toLane="0" via=":J_8_0" tl="J" linkIndex="8" dir="r" state="O"/>
    <connection from="E3" to="-E1" fromLane="0" toLane="0" via=":J_9_0" tl="J" linkIndex="9" dir="s" state="O"/>
    <connection from="E3" to="-E1" fromLane="1" toLane="1" via=":J_9_1" tl="J" linkIndex="10" dir="s" state="O"/>
    <connection from="E3" to="-E4" fromLane="2" toLane="2" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>
    <connection from="E4" to="-E3" fromLane="0" toLane="0" via=":J_12_0" tl="J" linkIndex="12" dir="r" state="o"/>
    <connection from="E4" to="-E2" fromLane="0" toLane="0" via=":J_13_0" tl="J" linkIndex="13" dir="s" state="o"/>
    <connection from="E4" to="-E2" fromLane="1" toLane="1" via=":J_13_1" tl="J" linkIndex="14" dir="s" state="o"/>
    <connection from="E4" to="-E1" fromLane="2" toLane="2" via=":J_15_0" tl="J" linkIndex="15" dir="l" state="o"/>

    <connection from=":J_0" to="-E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_1" to="-E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_1" to="-E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_3" to="-E2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J_4" to="-E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_5" to="-E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_5" to="-E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_7" to="-E3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J_8" to="-E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_9" to="-E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_9" to="-E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_11" to="-E4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J_12" to="-E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_13" to="-E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_13" to="-E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_15" to="-E1" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
