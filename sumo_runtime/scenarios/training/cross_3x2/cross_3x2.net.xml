<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-250.00,-250.00,250.00,250.00" origBoundary="-250.00,-250.00,250.00,250.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="6.51" length="9.03" shape="-8.00,10.40 -8.35,7.95 -9.40,6.20 -11.15,5.15 -13.60,4.80"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="13.90" length="20.80" shape="-8.00,10.40 -8.00,-10.40"/>
        <lane id=":J_1_1" index="1" speed="13.90" length="20.80" shape="-4.80,10.40 -4.80,-10.40"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" speed="9.84" length="21.99" shape="-1.60,10.40 -0.65,5.15 2.20,1.40 6.95,-0.85 13.60,-1.60"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" speed="6.51" length="9.03" shape="13.60,4.80 11.15,5.15 9.40,6.20 8.35,7.95 8.00,10.40"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" speed="13.90" length="27.20" shape="13.60,4.80 -13.60,4.80"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" speed="9.84" length="21.99" shape="13.60,1.60 6.95,0.85 2.20,-1.40 -0.65,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" speed="6.51" length="9.03" shape="8.00,-10.40 8.35,-7.95 9.40,-6.20 11.15,-5.15 13.60,-4.80"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" speed="13.90" length="20.80" shape="8.00,-10.40 8.00,10.40"/>
        <lane id=":J_8_1" index="1" speed="13.90" length="20.80" shape="4.80,-10.40 4.80,10.40"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" speed="9.84" length="21.99" shape="1.60,-10.40 0.65,-5.15 -2.20,-1.40 -6.95,0.85 -13.60,1.60"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" speed="6.51" length="9.03" shape="-13.60,-4.80 -11.15,-5.15 -9.40,-6.20 -8.35,-7.95 -8.00,-10.40"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" speed="13.90" length="27.20" shape="-13.60,-4.80 13.60,-4.80"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" speed="9.84" length="21.99" shape="-13.60,-1.60 -6.95,-0.85 -2.20,1.40 0.65,5.15 1.60,10.40"/>
    </edge>

    <edge id="-E1" from="J" to="nN" priority="-1">
        <lane id="-E1_0" index="0" speed="13.90" length="239.60" shape="8.00,10.40 8.00,250.00"/>
        <lane id="-E1_1" index="1" speed="13.90" length="239.60" shape="4.80,10.40 4.80,250.00"/>
        <lane id="-E1_2" index="2" speed="13.90" length="239.60" shape="1.60,10.40 1.60,250.00"/>
    </edge>
    <edge id="-E2" from="J" to="nE" priority="-1">
        <lane id="-E2_0" index="0" speed="13.90" length="236.40" shape="13.60,-4.80 250.00,-4.80"/>
        <lane id="-E2_1" index="1" speed="13.90" length="236.40" shape="13.60,-1.60 250.00,-1.60"/>
    </edge>
    <edge id="-E3" from="J" to="nS" priority="-1">
        <lane id="-E3_0" index="0" speed="13.90" length="239.60" shape="-8.00,-10.40 -8.00,-250.00"/>
        <lane id="-E3_1" index="1" speed="13.90" length="239.60" shape="-4.80,-10.40 -4.80,-250.00"/>
        <lane id="-E3_2" index="2" speed="13.90" length="239.60" shape="-1.60,-10.40 -1.60,-250.00"/>
    </edge>
    <edge id="-E4" from="J" to="nW" priority="-1">
        <lane id="-E4_0" index="0" speed="13.90" length="236.40" shape="-13.60,4.80 -250.00,4.80"/>
        <lane id="-E4_1" index="1" speed="13.90" length="236.40" shape="-13.60,1.60 -250.00,1.60"/>
    </edge>
    <edge id="E1" from="nN" to="J" priority="-1">
        <lane id="E1_0" index="0" speed="13.90" length="239.60" shape="-8.00,250.00 -8.00,10.40"/>
        <lane id="E1_1" index="1" speed="13.90" length="239.60" shape="-4.80,250.00 -4.80,10.40"/>
        <lane id="E1_2" index="2" speed="13.90" length="239.60" shape="-1.60,250.00 -1.60,10.40"/>
    </edge>
    <edge id="E2" from="nE" to="J" priority="-1">
        <lane id="E2_0" index="0" speed="13.90" length="236.40" shape="250.00,4.80 13.60,4.80"/>
        <lane id="E2_1" index="1" speed="13.90" length="236.40" shape="250.00,1.60 13.60,1.60"/>
    </edge>
    <edge id="E3" from="nS" to="J" priority="-1">
        <lane id="E3_0" index="0" speed="13.90" length="239.60" shape="8.00,-250.00 8.00,-10.40"/>
        <lane id="E3_1" index="1" speed="13.90" length="239.60" shape="4.80,-250.00 4.80,-10.40"/>
        <lane id="E3_2" index="2" speed="13.90" length="239.60" shape="1.60,-250.00 1.60,-10.40"/>
    </edge>
    <edge id="E4" from="nW" to="J" priority="-1">
        <lane id="E4_0" index="0" speed="13.90" length="236.40" shape="-250.00,-4.80 -13.60,-4.80"/>
        <lane id="E4_1" index="1" speed="13.90" length="236.40" shape="-250.00,-1.60 -13.60,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="30" state="gGGrgrrgGGrgrr"/>
        <phase duration="3"  state="gyyrgrrgyyrgrr"/>
        <phase duration="20" state="grrGgrrgrrGgrr"/>
        <phase duration="3"  state="grrygrrgrrygrr"/>
        <phase duration="30" state="grrrgGrgrrrgGr"/>
        <phase duration="3"  state="grrrgyrgrrrgyr"/>
        <phase duration="20" state="grrrgrGgrrrgrG"/>
        <phase duration="3"  state="grrrgrygrrrgry"/>
    </tlLogic>

    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="E1_0 E1_1 E1_2 E2_0 E2_1 E3_0 E3_1 E3_2 E4_0 E4_1" intLanes=":J_0_0 :J_1_0 :J_1_1 :J_3_0 :J_4_0 :J_5_0 :J_6_0 :J_7_0 :J_8_0 :J_8_1 :J_10_0 :J_11_0 :J_12_0 :J_13_0" shape="-9.60,10.40 9.60,10.40 10.04,8.18 10.60,7.40 11.38,6.84 12.38,6.51 13.60,6.40 13.60,-6.40 11.38,-6.84 10.60,-7.40 10.04,-8.18 9.71,-9.18 9.60,-10.40 -9.60,-10.40 -10.04,-8.18 -10.60,-7.40 -11.38,-6.84 -12.38,-6.51 -13.60,-6.40 -13.60,6.40 -11.38,6.84 -10.60,7.40 -10.04,8.18 -9.71,9.18">
        <request index="0"  response="00010000100000" foes="00000000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110000100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110000100000" cont="0"/>
        <request index="3"  response="00001100000000" foes="10001101100000" cont="0"/>
        <request index="4"  response="10001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00001100001111" foes="10001100001111" cont="0"/>
        <request index="6"  response="01011100001000" foes="01011100001000" cont="0"/>
        <request index="7"  response="01000000001000" foes="01000000000000" cont="0"/>
        <request index="8"  response="00000000000000" foes="01000001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="01000001111000" cont="0"/>
        <request index="10" response="00000000000110" foes="11000001000110" cont="0"/>
        <request index="11" response="00000001000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110000110" foes="00011111000110" cont="0"/>
        <request index="13" response="00010000101110" foes="00010000101110" cont="0"/>
    </junction>
    <junction id="nE" type="dead_end" x="250.00" y="0.00" incLanes="-E2_0 -E2_1" intLanes="" shape="250.00,0.00 250.00,-6.40 250.00,0.00"/>
    <junction id="nN" type="dead_end" x="0.00" y="250.00" incLanes="-E1_0 -E1_1 -E1_2" intLanes="" shape="0.00,250.00 9.60,250.00 0.00,250.00"/>
    <junction id="nS" type="dead_end" x="0.00" y="-250.00" incLanes="-E3_0 -E3_1 -E3_2" intLanes="" shape="0.00,-250.00 -9.60,-250.00 0.00,-250.00"/>
    <junction id="nW" type="dead_end" x="-250.00" y="0.00" incLanes="-E4_0 -E4_1" intLanes="" shape="-250.00,0.00 -250.00,6.40 -250.00,0.00"/>

    <connection from="E1" to="-E4" fromLane="0" toLane="0" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="O"/>
    <connection from="E1" to="-E3" fromLane="0" toLane="0" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="O"/>
    <connection from="E1" to="-E3" fromLane="1" toLane="1" via=":J_1_1" tl="J" linkIndex="2" dir="s" state="O"/>
    <connection from="E1" to="-E2" fromLane="2" toLane="1" via=":J_3_0" tl="J" linkIndex="3" dir="l" state="o"/>
    <connection from="E2" to="-E1" fromLane="0" toLane="0" via=":J_4_0" tl="J" linkIndex="4" dir="r" state="o"/>
    <connection from="E2" to="-E4" fromLane="0" toLane="0" via=":J_5_0" tl="J" linkIndex="5" dir="s" state="o"/>
    <connection from="E2" to="-E3" fromLane="1" toLane="2" via=":J_6_0" tl="J" linkIndex="6" dir="l" state="o"/>
    <connection from="E3" to="-E2" fromLane="0" toLane="0" via=":J_7_0" tl="J" linkIndex="7" dir="r" state="O"/>
    <connection from="E3" to="-E1" fromLane="0" toLane="0" via=":J_8_0" tl="J" linkIndex="8" dir="s" state="O"/>
    <connection from="E3" to="-E1" fromLane="1" toLane="1" via=":J_8_1" tl="J" linkIndex="9" dir="s" state="O"/>
    <connection from="E3" to="-E4" fromLane="2" toLane="1" via=":J_10_0" tl="J" linkIndex="10" dir="l" state="o"/>
    <connection from="E4" to="-E3" fromLane="0" toLane="0" via=":J_11_0" tl="J" linkIndex="11" dir="r" state="o"/>
    <connection from="E4" to="-E2" fromLane="0" toLane="0" via=":J_12_0" tl="J" linkIndex="12" dir="s" state="o"/>
    <connection from="E4" to="-E1" fromLane="1" toLane="2" via=":J_13_0" tl="J" linkIndex="13" dir="l" state="o"/>

    <connection from=":J_0" to="-E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_1" to="-E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_1" to="-E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_3" to="-E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_4" to="-E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_5" to="-E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_6" to="-E3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J_7" to="-E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_8" to="-E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_8" to="-E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_10" to="-E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_11" to="-E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_12" to="-E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_13" to="-E1" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
