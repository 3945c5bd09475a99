<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,-200.00,400.00,400.00" origBoundary="-200.00,-200.00,400.00,400.00" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,10.40 -5.15,7.95 -6.20,6.20 -7.95,5.15 -10.40,4.80"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="13.90" length="20.80" shape="-4.80,10.40 -4.80,-10.40"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" speed="9.26" length="19.35" shape="-1.60,10.40 -0.85,5.15 1.40,1.40 5.15,-0.85 10.40,-1.60"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="6.51" length="9.03" shape="10.40,4.80 7.95,5.15 6.20,6.20 5.15,7.95 4.80,10.40"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="13.90" length="20.80" shape="10.40,4.80 -10.40,4.80"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" speed="9.26" length="19.35" shape="10.40,1.60 5.15,0.85 1.40,-1.40 -0.85,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="6.51" length="9.03" shape="4.80,-10.40 5.15,-7.95 6.20,-6.20 7.95,-5.15 10.40,-4.80"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="13.90" length="20.80" shape="4.80,-10.40 4.80,10.40"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" speed="9.26" length="19.35" shape="1.60,-10.40 0.85,-5.15 -1.40,-1.40 -5.15,0.85 -10.40,1.60"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" speed="6.51" length="9.03" shape="-10.40,-4.80 -7.95,-5.15 -6.20,-6.20 -5.15,-7.95 -4.80,-10.40"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" speed="13.90" length="20.80" shape="-10.40,-4.80 10.40,-4.80"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" speed="9.26" length="19.35" shape="-10.40,-1.60 -5.15,-0.85 -1.40,1.40 0.85,5.15 1.60,10.40"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="6.51" length="9.03" shape="195.20,10.40 194.85,7.95 193.80,6.20 192.05,5.15 189.60,4.80"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="13.90" length="20.80" shape="195.20,10.40 195.20,-10.40"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="9.26" length="19.35" shape="198.40,10.40 199.15,5.15 201.40,1.40 205.15,-0.85 210.40,-1.60"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="6.51" length="9.03" shape="210.40,4.80 207.95,5.15 206.20,6.20 205.15,7.95 204.80,10.40"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="13.90" length="20.80" shape="210.40,4.80 189.60,4.80"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="9.26" length="19.35" shape="210.40,1.60 205.15,0.85 201.40,-1.40 199.15,-5.15 198.40,-10.40"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="6.51" length="9.03" shape="204.80,-10.40 205.15,-7.95 206.20,-6.20 207.95,-5.15 210.40,-4.80"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="13.90" length="20.80" shape="204.80,-10.40 204.80,10.40"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="9.26" length="19.35" shape="201.60,-10.40 200.85,-5.15 198.60,-1.40 194.85,0.85 189.60,1.60"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="6.51" length="9.03" shape="189.60,-4.80 192.05,-5.15 193.80,-6.20 194.85,-7.95 195.20,-10.40"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="13.90" length="20.80" shape="189.60,-4.80 210.40,-4.80"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="9.26" length="19.35" shape="189.60,-1.60 194.85,-0.85 198.60,1.40 200.85,5.15 201.60,10.40"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,210.40 -5.15,207.95 -6.20,206.20 -7.95,205.15 -10.40,204.80"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="13.90" length="20.80" shape="-4.80,210.40 -4.80,189.60"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="9.26" length="19.35" shape="-1.60,210.40 -0.85,205.15 1.40,201.40 5.15,199.15 10.40,198.40"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="6.51" length="9.03" shape="10.40,204.80 7.95,205.15 6.20,206.20 5.15,207.95 4.80,210.40"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="13.90" length="20.80" shape="10.40,204.80 -10.40,204.80"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="9.26" length="19.35" shape="10.40,201.60 5.15,200.85 1.40,198.60 -0.85,194.85 -1.60,189.60"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="6.51" length="9.03" shape="4.80,189.60 5.15,192.05 6.20,193.80 7.95,194.85 10.40,195.20"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="13.90" length="20.80" shape="4.80,189.60 4.80,210.40"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="9.26" length="19.35" shape="1.60,189.60 0.85,194.85 -1.40,198.60 -5.15,200.85 -10.40,201.60"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="6.51" length="9.03" shape="-10.40,195.20 -7.95,194.85 -6.20,193.80 -5.15,192.05 -4.80,189.60"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="13.90" length="20.80" shape="-10.40,195.20 10.40,195.20"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="9.26" length="19.35" shape="-10.40,198.40 -5.15,199.15 -1.40,201.40 0.85,205.15 1.60,210.40"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="13.90" length="20.80" shape="195.20,210.40 195.20,189.60"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="9.26" length="19.35" shape="198.40,210.40 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="13.90" length="20.80" shape="210.40,204.80 189.60,204.80"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="9.26" length="19.35" shape="210.40,201.60 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="13.90" length="20.80" shape="204.80,189.60 204.80,210.40"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="9.26" length="19.35" shape="201.60,189.60 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="13.90" length="20.80" shape="189.60,195.20 210.40,195.20"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="9.26" length="19.35" shape="189.60,198.40 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>

    <edge id="F00S_J00" from="F00S" to="J00" priority="-1">
        <lane id="F00S_J00_0" index="0" speed="13.90" length="189.60" shape="4.80,-200.00 4.80,-10.40"/>
        <lane id="F00S_J00_1" index="1" speed="13.90" length="189.60" shape="1.60,-200.00 1.60,-10.40"/>
    </edge>
    <edge id="F00W_J00" from="F00W" to="J00" priority="-1">
        <lane id="F00W_J00_0" index="0" speed="13.90" length="189.60" shape="-200.00,-4.80 -10.40,-4.80"/>
        <lane id="F00W_J00_1" index="1" speed="13.90" length="189.60" shape="-200.00,-1.60 -10.40,-1.60"/>
    </edge>
    <edge id="F01E_J01" from="F01E" to="J01" priority="-1">
        <lane id="F01E_J01_0" index="0" speed="13.90" length="189.60" shape="400.00,4.80 210.40,4.80"/>
        <lane id="F01E_J01_1" index="1" speed="13.90" length="189.60" shape="400.00,1.60 210.40,1.60"/>
    </edge>
    <edge id="F01S_J01" from="F01S" to="J01" priority="-1">
        <lane id="F01S_J01_0" index="0" speed="13.90" length="189.60" shape="204.80,-200.00 204.80,-10.40"/>
        <lane id="F01S_J01_1" index="1" speed="13.90" length="189.60" shape="201.60,-200.00 201.60,-10.40"/>
    </edge>
    <edge id="F10N_J10" from="F10N" to="J10" priority="-1">
        <lane id="F10N_J10_0" index="0" speed="13.90" length="189.60" shape="-4.80,400.00 -4.80,210.40"/>
        <lane id="F10N_J10_1" index="1" speed="13.90" length="189.60" shape="-1.60,400.00 -1.60,210.40"/>
    </edge>
    <edge id="F10W_J10" from="F10W" to="J10" priority="-1">
        <lane id="F10W_J10_0" index="0" speed="13.90" length="189.60" shape="-200.00,195.20 -10.40,195.20"/>
        <lane id="F10W_J10_1" index="1" speed="13.90" length="189.60" shape="-200.00,198.40 -10.40,198.40"/>
    </edge>
    <edge id="F11E_J11" from="F11E" to="J11" priority="-1">
        <lane id="F11E_J11_0" index="0" speed="13.90" length="189.60" shape="400.00,204.80 210.40,204.80"/>
        <lane id="F11E_J11_1" index="1" speed="13.90" length="189.60" shape="400.00,201.60 210.40,201.60"/>
    </edge>
    <edge id="F11N_J11" from="F11N" to="J11" priority="-1">
        <lane id="F11N_J11_0" index="0" speed="13.90" length="189.60" shape="195.20,400.00 195.20,210.40"/>
        <lane id="F11N_J11_1" index="1" speed="13.90" length="189.60" shape="198.40,400.00 198.40,210.40"/>
    </edge>
    <edge id="J00_F00S" from="J00" to="F00S" priority="-1">
        <lane id="J00_F00S_0" index="0" speed="13.90" length="189.60" shape="-4.80,-10.40 -4.80,-200.00"/>
        <lane id="J00_F00S_1" index="1" speed="13.90" length="189.60" shape="-1.60,-10.40 -1.60,-200.00"/>
    </edge>
    <edge id="J00_F00W" from="J00" to="F00W" priority="-1">
        <lane id="J00_F00W_0" index="0" speed="13.90" length="189.60" shape="-10.40,4.80 -200.00,4.80"/>
        <lane id="J00_F00W_1" index="1" speed="13.90" length="189.60" shape="-10.40,1.60 -200.00,1.60"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="-1">
        <lane id="J00_J01_0" index="0" speed="13.90" length="179.20" shape="10.40,-4.80 189.60,-4.80"/>
        <lane id="J00_J01_1" index="1" speed="13.90" length="179.20" shape="10.40,-1.60 189.60,-1.60"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="-1">
        <lane id="J00_J10_0" index="0" speed="13.90" length="179.20" shape="4.80,10.40 4.80,189.60"/>
        <lane id="J00_J10_1" index="1" speed="13.90" length="179.20" shape="1.60,10.40 1.60,189.60"/>
    </edge>
    <edge id="J01_F01E" from="J01" to="F01E" priority="-1">
        <lane id="J01_F01E_0" index="0" speed="13.90" length="189.60" shape="210.40,-4.80 400.00,-4.80"/>
        <lane id="J01_F01E_1" index="1" speed="13.90" length="189.60" shape="210.40,-1.60 400.00,-1.60"/>
    </edge>
    <edge id="J01_F01S" from="J01" to="F01S" priority="-1">
        <lane id="J01_F01S_0" index="0" speed="13.90" length="189.60" shape="195.20,-10.40 195.20,-200.00"/>
        <lane id="J01_F01S_1" index="1" speed="13.90" length="189.60" shape="198.40,-10.40 198.40,-200.00"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="-1">
        <lane id="J01_J00_0" index="0" speed="13.90" length="179.20" shape="189.60,4.80 10.40,4.80"/>
        <lane id="J01_J00_1" index="1" speed="13.90" length="179.20" shape="189.60,1.60 10.40,1.60"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="-1">
        <lane id="J01_J11_0" index="0" speed="13.90" length="179.20" shape="204.80,10.40 204.80,189.60"/>
        <lane id="J01_J11_1" index="1" speed="13.90" length="179.20" shape="201.60,10.40 201.60,189.60"/>
    </edge>
    <edge id="J10_F10N" from="J10" to="F10N" priority="-1">
        <lane id="J10_F10N_0" index="0" speed="13.90" length="189.60" shape="4.80,210.40 4.80,400.00"/>
        <lane id="J10_F10N_1" index="1" speed="13.90" length="189.60" shape="1.60,210.40 1.60,400.00"/>
    </edge>
    <edge id="J10_F10W" from="J10" to="F10W" priority="-1">
        <lane id="J10_F10W_0" index="0" speed="13.90" length="189.60" shape="-10.40,204.80 -200.00,204.80"/>
        <lane id="J10_F10W_1" index="1" speed="13.90" length="189.60" shape="-10.40,201.60 -200.00,201.60"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="-1">
        <lane id="J10_J00_0" index="0" speed="13.90" length="179.20" shape="-4.80,189.60 -4.80,10.40"/>
        <lane id="J10_J00_1" index="1" speed="13.90" length="179.20" shape="-1.60,189.60 -1.60,10.40"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="-1">
        <lane id="J10_J11_0" index="0" speed="13.90" length="179.20" shape="10.40,195.20 189.60,195.20"/>
        <lane id="J10_J11_1" index="1" speed="13.90" length="179.20" shape="10.40,198.40 189.60,198.40"/>
    </edge>
    <edge id="J11_F11E" from="J11" to="F11E" priority="-1">
        <lane id="J11_F11E_0" index="0" speed="13.90" length="189.60" shape="210.40,195.20 400.00,195.20"/>
        <lane id="J11_F11E_1" index="1" speed="13.90" length="189.60" shape="210.40,198.40 400.00,198.40"/>
    </edge>
    <edge id="J11_F11N" from="J11" to="F11N" priority="-1">
        <lane id="J11_F11N_0" index="0" speed="13.90" length="189.60" shape="204.80,210.40 204.80,400.00"/>
        <lane id="J11_F11N_1" index="1" speed="13.90" length="189.60" shape="201.60,210.40 201.60,400.00"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="-1">
        <lane id="J11_J01_0" index="0" speed="13.90" length="179.20" shape="195.20,189.60 195.20,10.40"/>
        <lane id="J11_J01_1" index="1" speed="13.90" length="179.20" shape="198.40,189.60 198.40,10.40"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="-1">
        <lane id="J11_J10_0" index="0" speed="13.90" length="179.20" shape="189.60,204.80 10.40,204.80"/>
        <lane id="J11_J10_1" index="1" speed="13.90" length="179.20" shape="189.60,201.60 10.40,201.60"/>
    </edge>

    <tlLogic id="J00" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>
    <tlLogic id="J01" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>
    <tlLogic id="J10" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>
    <tlLogic id="J11" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>

    <junction id="F00S" type="dead_end" x="0.00" y="-200.00" incLanes="J00_F00S_0 J00_F00S_1" intLanes="" shape="0.00,-200.00 -6.40,-200.00 0.00,-200.00"/>
    <junction id="F00W" type="dead_end" x="-200.00" y="0.00" incLanes="J00_F00W_0 J00_F00W_1" intLanes="" shape="-200.00,0.00 -200.00,6.40 -200.00,0.00"/>
    <junction id="F01E" type="dead_end" x="400.00" y="0.00" incLanes="J01_F01E_0 J01_F01E_1" intLanes="" shape="400.00,0.00 400.00,-6.40 400.00,0.00"/>
    <junction id="F01S" type="dead_end" x="200.00" y="-200.00" incLanes="J01_F01S_0 J01_F01S_1" intLanes="" shape="200.00,-200.00 193.60,-200.00 200.00,-200.00"/>
    <junction id="F10N" type="dead_end" x="0.00" y="400.00" incLanes="J10_F10N_0 J10_F10N_1" intLanes="" shape="0.00,400.00 6.40,400.00 0.00,400.00"/>
    <junction id="F10W" type="dead_end" x="-200.00" y="200.00" incLanes="J10_F10W_0 J10_F10W_1" intLanes="" shape="-200.00,200.00 -200.00,206.40 -200.00,200.00"/>
    <junction id="F11E" type="dead_end" x="400.00" y="200.00" incLanes="J11_F11E_0 J11_F11E_1" intLanes="" shape="400.00,200.00 400.00,193.60 400.00,200.00"/>
    <junction id="F11N" type="dead_end" x="200.00" y="400.00" incLanes="J11_F11N_0 J11_F11N_1" intLanes="" shape="200.00,400.00 206.40,400.00 200.00,400.00"/>
    <junction id="J00" type="traffic_light" x="0.00" y="0.00" incLanes="J10_J00_0 J10_J00_1 J01_J00_0 J01_J00_1 F00S_J00_0 F00S_J00_1 F00W_J00_0 F00W_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_2_0 :J00_3_0 :J00_4_0 :J00_5_0 :J00_6_0 :J00_7_0 :J00_8_0 :J00_9_0 :J00_10_0 :J00_11_0" shape="-6.40,10.40 6.40,10.40 6.84,8.18 7.40,7.40 8.18,6.84 9.18,6.51 10.40,6.40 10.40,-6.40 8.18,-6.84 7.40,-7.40 6.84,-8.18 6.51,-9.18 6.40,-10.40 -6.40,-10.40 -6.84,-8.18 -7.40,-7.40 -8.18,-6.84 -9.18,-6.51 -10.40,-6.40 -10.40,6.40 -8.18,6.84 -7.40,7.40 -6.84,8.18 -6.51,9.18">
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
    <junction id="J01" type="traffic_light" x="200.00" y="0.00" incLanes="J11_J01_0 J11_J01_1 F01E_J01_0 F01E_J01_1 F01S_J01_0 F01S_J01_1 J00_J01_0 J00_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0 :J01_11_0" shape="193.60,10.40 206.40,10.40 206.84,8.18 207.40,7.40 208.18,6.84 209.18,6.51 210.40,6.40 210.40,-6.40 208.18,-6.84 207.40,-7.40 206.84,-8.18 206.51,-9.18 206.40,-10.40 193.60,-10.40 193.16,-8.18 192.60,-7.40 191.82,-6.84 190.82,-6.51 189.60,-6.40 189.60,6.40 191.82,6.84 192.60,7.40 193.16,8.18 193.49,9.18">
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
    <junction id="J10" type="traffic_light" x="0.00" y="200.00" incLanes="F10N_J10_0 F10N_J10_1 J11_J10_0 J11_J10_1 J00_J10_0 J00_J10_1 F10W_J10_0 F10W_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_5_0 :J10_6_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_11_0" shape="-6.40,210.40 6.40,210.40 6.84,208.18 7.40,207.40 8.18,206.84 9.18,206.51 10.40,206.40 10.40,193.60 8.18,193.16 7.40,192.60 6.84,191.82 6.51,190.82 6.40,189.60 -6.40,189.60 -6.84,191.82 -7.40,192.60 -8.18,193.16 -9.18,193.49 -10.40,193.60 -10.40,206.40 -8.18,206.84 -7.40,207.40 -6.84,208.18 -6.51,209.18">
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
    <junction id="J11" type="traffic_light" x="200.00" y="200.00" incLanes="F11N_J11_0 F11N_J11_1 F11E_J11_0 F11E_J11_1 J01_J11_0 J01_J11_1 J10_J11_0 J10_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_11_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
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

    <connection from="F00S_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_6_0" tl="J00" linkIndex="6" dir="r" state="O"/>
    <connection from="F00S_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_7_0" tl="J00" linkIndex="7" dir="s" state="O"/>
    <connection from="F00S_J00" to="J00_F00W" fromLane="1" toLane="1" via=":J00_8_0" tl="J00" linkIndex="8" dir="l" state="o"/>
    <connection from="F00W_J00" to="J00_F00S" fromLane="0" toLane="0" via=":J00_9_0" tl="J00" linkIndex="9" dir="r" state="o"/>
    <connection from="F00W_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_10_0" tl="J00" linkIndex="10" dir="s" state="o"/>
    <connection from="F00W_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_11_0" tl="J00" linkIndex="11" dir="l" state="o"/>
    <connection from="F01E_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_3_0" tl="J01" linkIndex="3" dir="r" state="o"/>
    <connection from="F01E_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_4_0" tl="J01" linkIndex="4" dir="s" state="o"/>
    <connection from="F01E_J01" to="J01_F01S" fromLane="1" toLane="1" via=":J01_5_0" tl="J01" linkIndex="5" dir="l" state="o"/>
    <connection from="F01S_J01" to="J01_F01E" fromLane="0" toLane="0" via=":J01_6_0" tl="J01" linkIndex="6" dir="r" state="O"/>
    <connection from="F01S_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_7_0" tl="J01" linkIndex="7" dir="s" state="O"/>
    <connection from="F01S_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_8_0" tl="J01" linkIndex="8" dir="l" state="o"/>
    <connection from="F10N_J10" to="J10_F10W" fromLane="0" toLane="0" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="O"/>
    <connection from="F10N_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="O"/>
    <connection from="F10N_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_2_0" tl="J10" linkIndex="2" dir="l" state="o"/>
    <connection from="F10W_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_9_0" tl="J10" linkIndex="9" dir="r" state="o"/>
    <connection from="F10W_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_10_0" tl="J10" linkIndex="10" dir="s" state="o"/>
    <connection from="F10W_J10" to="J10_F10N" fromLane="1" toLane="1" via=":J10_11_0" tl="J10" linkIndex="11" dir="l" state="o"/>
    <connection from="F11E_J11" to="J11_F11N" fromLane="0" toLane="0" via=":J11_3_0" tl="J11" linkIndex="3" dir="r" state="o"/>
    <connection from="F11E_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_4_0" tl="J11" linkIndex="4" dir="s" state="o"/>
    <connection from="F11E_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_5_0" tl="J11" linkIndex="5" dir="l" state="o"/>
    <connection from="F11N_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_0_0" tl="J11" linkIndex="0" dir="r" state="O"/>
    <connection from="F11N_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_1_0" tl="J11" linkIndex="1" dir="s" state="O"/>
    <connection from="F11N_J11" to="J11_F11E" fromLane="1" toLane="1" via=":J11_2_0" tl="J11" linkIndex="2" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_F01S" fromLane="0" toLane="0" via=":J01_9_0" tl="J01" linkIndex="9" dir="r" state="o"/>
    <connection from="J00_J01" to="J01_F01E" fromLane="0" toLane="0" via=":J01_10_0" tl="J01" linkIndex="10" dir="s" state="o"/>
    <connection from="J00_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_11_0" tl="J01" linkIndex="11" dir="l" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_6_0" tl="J10" linkIndex="6" dir="r" state="O"/>
    <connection from="J00_J10" to="J10_F10N" fromLane="0" toLane="0" via=":J10_7_0" tl="J10" linkIndex="7" dir="s" state="O"/>
    <connection from="J00_J10" to="J10_F10W" fromLane="1" toLane="1" via=":J10_8_0" tl="J10" linkIndex="8" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_3_0" tl="J00" linkIndex="3" dir="r" state="o"/>
    <connection from="J01_J00" to="J00_F00W" fromLane="0" toLane="0" via=":J00_4_0" tl="J00" linkIndex="4" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_F00S" fromLane="1" toLane="1" via=":J00_5_0" tl="J00" linkIndex="5" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_F11E" fromLane="0" toLane="0" via=":J11_6_0" tl="J11" linkIndex="6" dir="r" state="O"/>
    <connection from="J01_J11" to="J11_F11N" fromLane="0" toLane="0" via=":J11_7_0" tl="J11" linkIndex="7" dir="s" state="O"/>
    <connection from="J01_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_8_0" tl="J11" linkIndex="8" dir="l" state="o"/>
    <connection from="J10_J00" to="J00_F00W" fromLane="0" toLane="0" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="O"/>
    <connection from="J10_J00" to="J00_F00S" fromLane="0" toLane="0" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="O"/>
    <connection from="J10_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_2_0" tl="J00" linkIndex="2" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_9_0" tl="J11" linkIndex="9" dir="r" state="o"/>
    <connection from="J10_J11" to="J11_F11E" fromLane="0" toLane="0" via=":J11_10_0" tl="J11" linkIndex="10" dir="s" state="o"/>
    <connection from="J10_J11" to="J11_F11N" fromLane="1" toLane="1" via=":J11_11_0" tl="J11" linkIndex="11" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_0_0" tl="J01" linkIndex="0" dir="r" state="O"/>
    <connection from="J11_J01" to="J01_F01S" fromLane="0" toLane="0" via=":J01_1_0" tl="J01" linkIndex="1" dir="s" state="O"/>
    <connection from="J11_J01" to="J01_F01E" fromLane="1" toLane="1" via=":J01_2_0" tl="J01" linkIndex="2" dir="l" state="o"/>
    <connection from="J11_J10" to="J10_F10N" fromLane="0" toLane="0" via=":J10_3_0" tl="J10" linkIndex="3" dir="r" state="o"/>
    <connection from="J11_J10" to="J10_F10W" fromLane="0" toLane="0" via=":J10_4_0" tl="J10" linkIndex="4" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_5_0" tl="J10" linkIndex="5" dir="l" state="o"/>

    <connection from=":J00_0" to="J00_F00W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_1" to="J00_F00S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_2" to="J00_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_3" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_4" to="J00_F00W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_F00S" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_6" to="J00_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_7" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_8" to="J00_F00W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_9" to="J00_F00S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_10" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_11" to="J00_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_F01S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_F01E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_3" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_4" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_F01S" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_6" to="J01_F01E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_7" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_9" to="J01_F01S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_10" to="J01_F01E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_F10W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_2" to="J10_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_3" to="J10_F10N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_4" to="J10_F10W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_6" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_7" to="J10_F10N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_8" to="J10_F10W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_9" to="J10_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_10" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_F10N" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_1" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_F11E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_3" to="J11_F11N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_4" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_5" to="J11_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_6" to="J11_F11E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_7" to="J11_F11N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_8" to="J11_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_9" to="J11_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_10" to="J11_F11E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_F11N" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
