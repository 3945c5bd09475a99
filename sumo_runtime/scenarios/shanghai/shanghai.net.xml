<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-300.00,-300.00,1510.00,750.00" origBoundary="-300.00,-300.00,1510.00,750.00" projParameter="!"/>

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
        <lane id=":J01_0_0" index="0" speed="6.51" length="9.03" shape="215.20,10.40 214.85,7.95 213.80,6.20 212.05,5.15 209.60,4.80"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="9.26" length="19.35" shape="218.40,10.40 219.15,5.15 221.40,1.40 225.15,-0.85 230.40,-1.60"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="6.51" length="9.03" shape="230.40,4.80 227.95,5.15 226.20,6.20 225.15,7.95 224.80,10.40"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="13.90" length="20.80" shape="230.40,4.80 209.60,4.80"/>
        <lane id=":J01_3_1" index="1" speed="13.90" length="20.80" shape="230.40,1.60 209.60,1.60"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="13.90" length="20.80" shape="209.60,-4.80 230.40,-4.80"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="9.26" length="19.35" shape="209.60,-1.60 214.85,-0.85 218.60,1.40 220.85,5.15 221.60,10.40"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.51" length="9.03" shape="525.20,10.40 524.85,7.95 523.80,6.20 522.05,5.15 519.60,4.80"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="13.90" length="20.80" shape="525.20,10.40 525.20,-10.40"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="9.26" length="19.35" shape="528.40,10.40 529.15,5.15 531.40,1.40 535.15,-0.85 540.40,-1.60"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="6.51" length="9.03" shape="540.40,4.80 537.95,5.15 536.20,6.20 535.15,7.95 534.80,10.40"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="13.90" length="20.80" shape="540.40,4.80 519.60,4.80"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" speed="9.26" length="19.35" shape="540.40,1.60 535.15,0.85 531.40,-1.40 529.15,-5.15 528.40,-10.40"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="6.51" length="9.03" shape="534.80,-10.40 535.15,-7.95 536.20,-6.20 537.95,-5.15 540.40,-4.80"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="13.90" length="20.80" shape="534.80,-10.40 534.80,10.40"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="9.26" length="19.35" shape="531.60,-10.40 530.85,-5.15 528.60,-1.40 524.85,0.85 519.60,1.60"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="6.51" length="9.03" shape="519.60,-4.80 522.05,-5.15 523.80,-6.20 524.85,-7.95 525.20,-10.40"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="13.90" length="20.80" shape="519.60,-4.80 540.40,-4.80"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="9.26" length="19.35" shape="519.60,-1.60 524.85,-0.85 528.60,1.40 530.85,5.15 531.60,10.40"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" speed="6.51" length="9.03" shape="705.20,10.40 704.85,7.95 703.80,6.20 702.05,5.15 699.60,4.80"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" speed="9.26" length="19.35" shape="708.40,10.40 709.15,5.15 711.40,1.40 715.15,-0.85 720.40,-1.60"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" speed="6.51" length="9.03" shape="720.40,4.80 717.95,5.15 716.20,6.20 715.15,7.95 714.80,10.40"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" speed="13.90" length="20.80" shape="720.40,4.80 699.60,4.80"/>
        <lane id=":J03_3_1" index="1" speed="13.90" length="20.80" shape="720.40,1.60 699.60,1.60"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" speed="13.90" length="20.80" shape="699.60,-4.80 720.40,-4.80"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" speed="9.26" length="19.35" shape="699.60,-1.60 704.85,-0.85 708.60,1.40 710.85,5.15 711.60,10.40"/>
    </edge>
    <edge id=":J04_0" function="internal">
        <lane id=":J04_0_0" index="0" speed="6.51" length="9.03" shape="965.20,10.40 964.85,7.95 963.80,6.20 962.05,5.15 959.60,4.80"/>
    </edge>
    <edge id=":J04_1" function="internal">
        <lane id=":J04_1_0" index="0" speed="9.26" length="19.35" shape="968.40,10.40 969.15,5.15 971.40,1.40 975.15,-0.85 980.40,-1.60"/>
    </edge>
    <edge id=":J04_2" function="internal">
        <lane id=":J04_2_0" index="0" speed="6.51" length="9.03" shape="980.40,4.80 977.95,5.15 976.20,6.20 975.15,7.95 974.80,10.40"/>
    </edge>
    <edge id=":J04_3" function="internal">
        <lane id=":J04_3_0" index="0" speed="13.90" length="20.80" shape="980.40,4.80 959.60,4.80"/>
        <lane id=":J04_3_1" index="1" speed="13.90" length="20.80" shape="980.40,1.60 959.60,1.60"/>
    </edge>
    <edge id=":J04_5" function="internal">
        <lane id=":J04_5_0" index="0" speed="13.90" length="20.80" shape="959.60,-4.80 980.40,-4.80"/>
    </edge>
    <edge id=":J04_6" function="internal">
        <lane id=":J04_6_0" index="0" speed="9.26" length="19.35" shape="959.60,-1.60 964.85,-0.85 968.60,1.40 970.85,5.15 971.60,10.40"/>
    </edge>
    <edge id=":J05_0" function="internal">
        <lane id=":J05_0_0" index="0" speed="6.51" length="9.03" shape="1205.20,10.40 1204.85,7.95 1203.80,6.20 1202.05,5.15 1199.60,4.80"/>
    </edge>
    <edge id=":J05_1" function="internal">
        <lane id=":J05_1_0" index="0" speed="13.90" length="20.80" shape="1205.20,10.40 1205.20,-10.40"/>
    </edge>
    <edge id=":J05_2" function="internal">
        <lane id=":J05_2_0" index="0" speed="9.26" length="19.35" shape="1208.40,10.40 1209.15,5.15 1211.40,1.40 1215.15,-0.85 1220.40,-1.60"/>
    </edge>
    <edge id=":J05_3" function="internal">
        <lane id=":J05_3_0" index="0" speed="6.51" length="9.03" shape="1220.40,4.80 1217.95,5.15 1216.20,6.20 1215.15,7.95 1214.80,10.40"/>
    </edge>
    <edge id=":J05_4" function="internal">
        <lane id=":J05_4_0" index="0" speed="13.90" length="20.80" shape="1220.40,4.80 1199.60,4.80"/>
    </edge>
    <edge id=":J05_5" function="internal">
        <lane id=":J05_5_0" index="0" speed="9.26" length="19.35" shape="1220.40,1.60 1215.15,0.85 1211.40,-1.40 1209.15,-5.15 1208.40,-10.40"/>
    </edge>
    <edge id=":J05_6" function="internal">
        <lane id=":J05_6_0" index="0" speed="6.51" length="9.03" shape="1214.80,-10.40 1215.15,-7.95 1216.20,-6.20 1217.95,-5.15 1220.40,-4.80"/>
    </edge>
    <edge id=":J05_7" function="internal">
        <lane id=":J05_7_0" index="0" speed="13.90" length="20.80" shape="1214.80,-10.40 1214.80,10.40"/>
    </edge>
    <edge id=":J05_8" function="internal">
        <lane id=":J05_8_0" index="0" speed="9.26" length="19.35" shape="1211.60,-10.40 1210.85,-5.15 1208.60,-1.40 1204.85,0.85 1199.60,1.60"/>
    </edge>
    <edge id=":J05_9" function="internal">
        <lane id=":J05_9_0" index="0" speed="6.51" length="9.03" shape="1199.60,-4.80 1202.05,-5.15 1203.80,-6.20 1204.85,-7.95 1205.20,-10.40"/>
    </edge>
    <edge id=":J05_10" function="internal">
        <lane id=":J05_10_0" index="0" speed="13.90" length="20.80" shape="1199.60,-4.80 1220.40,-4.80"/>
    </edge>
    <edge id=":J05_11" function="internal">
        <lane id=":J05_11_0" index="0" speed="9.26" length="19.35" shape="1199.60,-1.60 1204.85,-0.85 1208.60,1.40 1210.85,5.15 1211.60,10.40"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,263.60 -5.15,261.15 -6.20,259.40 -7.95,258.35 -10.40,258.00"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="13.90" length="27.20" shape="-4.80,263.60 -4.80,236.40"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="9.84" length="21.99" shape="-1.60,263.60 -0.85,256.95 1.40,252.20 5.15,249.35 10.40,248.40"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="6.51" length="9.03" shape="10.40,258.00 7.95,258.35 6.20,259.40 5.15,261.15 4.80,263.60"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="13.90" length="20.80" shape="10.40,258.00 -10.40,258.00"/>
        <lane id=":J10_4_1" index="1" speed="13.90" length="20.80" shape="10.40,254.80 -10.40,254.80"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="9.84" length="21.99" shape="10.40,251.60 5.15,250.65 1.40,247.80 -0.85,243.05 -1.60,236.40"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="6.51" length="9.03" shape="4.80,236.40 5.15,238.85 6.20,240.60 7.95,241.65 10.40,242.00"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="13.90" length="27.20" shape="4.80,236.40 4.80,263.60"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="9.84" length="21.99" shape="1.60,236.40 0.85,243.05 -1.40,247.80 -5.15,250.65 -10.40,251.60"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="6.51" length="9.03" shape="-10.40,242.00 -7.95,241.65 -6.20,240.60 -5.15,238.85 -4.80,236.40"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="13.90" length="20.80" shape="-10.40,242.00 10.40,242.00"/>
        <lane id=":J10_11_1" index="1" speed="13.90" length="20.80" shape="-10.40,245.20 10.40,245.20"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="9.84" length="21.99" shape="-10.40,248.40 -5.15,249.35 -1.40,252.20 0.85,256.95 1.60,263.60"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.51" length="9.03" shape="215.20,263.60 214.85,261.15 213.80,259.40 212.05,258.35 209.60,258.00"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="13.90" length="27.20" shape="215.20,263.60 215.20,236.40"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="9.84" length="21.99" shape="218.40,263.60 219.15,256.95 221.40,252.20 225.15,249.35 230.40,248.40"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="6.51" length="9.03" shape="230.40,258.00 227.95,258.35 226.20,259.40 225.15,261.15 224.80,263.60"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="13.90" length="20.80" shape="230.40,258.00 209.60,258.00"/>
        <lane id=":J11_4_1" index="1" speed="13.90" length="20.80" shape="230.40,254.80 209.60,254.80"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="9.84" length="21.99" shape="230.40,251.60 225.15,250.65 221.40,247.80 219.15,243.05 218.40,236.40"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="6.51" length="9.03" shape="224.80,236.40 225.15,238.85 226.20,240.60 227.95,241.65 230.40,242.00"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="13.90" length="27.20" shape="224.80,236.40 224.80,263.60"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="9.84" length="21.99" shape="221.60,236.40 220.85,243.05 218.60,247.80 214.85,250.65 209.60,251.60"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="6.51" length="9.03" shape="209.60,242.00 212.05,241.65 213.80,240.60 214.85,238.85 215.20,236.40"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="13.90" length="20.80" shape="209.60,242.00 230.40,242.00"/>
        <lane id=":J11_11_1" index="1" speed="13.90" length="20.80" shape="209.60,245.20 230.40,245.20"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" speed="9.84" length="21.99" shape="209.60,248.40 214.85,249.35 218.60,252.20 220.85,256.95 221.60,263.60"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="6.51" length="9.03" shape="525.20,263.60 524.85,261.15 523.80,259.40 522.05,258.35 519.60,258.00"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="13.90" length="27.20" shape="525.20,263.60 525.20,236.40"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="9.84" length="21.99" shape="528.40,263.60 529.15,256.95 531.40,252.20 535.15,249.35 540.40,248.40"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="6.51" length="9.03" shape="540.40,258.00 537.95,258.35 536.20,259.40 535.15,261.15 534.80,263.60"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="13.90" length="20.80" shape="540.40,258.00 519.60,258.00"/>
        <lane id=":J12_4_1" index="1" speed="13.90" length="20.80" shape="540.40,254.80 519.60,254.80"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="9.84" length="21.99" shape="540.40,251.60 535.15,250.65 531.40,247.80 529.15,243.05 528.40,236.40"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="6.51" length="9.03" shape="534.80,236.40 535.15,238.85 536.20,240.60 537.95,241.65 540.40,242.00"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="13.90" length="27.20" shape="534.80,236.40 534.80,263.60"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" speed="9.84" length="21.99" shape="531.60,236.40 530.85,243.05 528.60,247.80 524.85,250.65 519.60,251.60"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="6.51" length="9.03" shape="519.60,242.00 522.05,241.65 523.80,240.60 524.85,238.85 525.20,236.40"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="13.90" length="20.80" shape="519.60,242.00 540.40,242.00"/>
        <lane id=":J12_11_1" index="1" speed="13.90" length="20.80" shape="519.60,245.20 540.40,245.20"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="9.84" length="21.99" shape="519.60,248.40 524.85,249.35 528.60,252.20 530.85,256.95 531.60,263.60"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" speed="6.51" length="9.03" shape="705.20,263.60 704.85,261.15 703.80,259.40 702.05,258.35 699.60,258.00"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" speed="13.90" length="27.20" shape="705.20,263.60 705.20,236.40"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" speed="9.84" length="21.99" shape="708.40,263.60 709.15,256.95 711.40,252.20 715.15,249.35 720.40,248.40"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" speed="6.51" length="9.03" shape="720.40,258.00 717.95,258.35 716.20,259.40 715.15,261.15 714.80,263.60"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" speed="13.90" length="20.80" shape="720.40,258.00 699.60,258.00"/>
        <lane id=":J13_4_1" index="1" speed="13.90" length="20.80" shape="720.40,254.80 699.60,254.80"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" speed="9.84" length="21.99" shape="720.40,251.60 715.15,250.65 711.40,247.80 709.15,243.05 708.40,236.40"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" speed="6.51" length="9.03" shape="714.80,236.40 715.15,238.85 716.20,240.60 717.95,241.65 720.40,242.00"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" speed="13.90" length="27.20" shape="714.80,236.40 714.80,263.60"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" speed="9.84" length="21.99" shape="711.60,236.40 710.85,243.05 708.60,247.80 704.85,250.65 699.60,251.60"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" speed="6.51" length="9.03" shape="699.60,242.00 702.05,241.65 703.80,240.60 704.85,238.85 705.20,236.40"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" speed="13.90" length="20.80" shape="699.60,242.00 720.40,242.00"/>
        <lane id=":J13_11_1" index="1" speed="13.90" length="20.80" shape="699.60,245.20 720.40,245.20"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" speed="9.84" length="21.99" shape="699.60,248.40 704.85,249.35 708.60,252.20 710.85,256.95 711.60,263.60"/>
    </edge>
    <edge id=":J14_0" function="internal">
        <lane id=":J14_0_0" index="0" speed="6.51" length="9.03" shape="965.20,263.60 964.85,261.15 963.80,259.40 962.05,258.35 959.60,258.00"/>
    </edge>
    <edge id=":J14_1" function="internal">
        <lane id=":J14_1_0" index="0" speed="13.90" length="27.20" shape="965.20,263.60 965.20,236.40"/>
    </edge>
    <edge id=":J14_2" function="internal">
        <lane id=":J14_2_0" index="0" speed="9.84" length="21.99" shape="968.40,263.60 969.15,256.95 971.40,252.20 975.15,249.35 980.40,248.40"/>
    </edge>
    <edge id=":J14_3" function="internal">
        <lane id=":J14_3_0" index="0" speed="6.51" length="9.03" shape="980.40,258.00 977.95,258.35 976.20,259.40 975.15,261.15 974.80,263.60"/>
    </edge>
    <edge id=":J14_4" function="internal">
        <lane id=":J14_4_0" index="0" speed="13.90" length="20.80" shape="980.40,258.00 959.60,258.00"/>
        <lane id=":J14_4_1" index="1" speed="13.90" length="20.80" shape="980.40,254.80 959.60,254.80"/>
    </edge>
    <edge id=":J14_6" function="internal">
        <lane id=":J14_6_0" index="0" speed="9.84" length="21.99" shape="980.40,251.60 975.15,250.65 971.40,247.80 969.15,243.05 968.40,236.40"/>
    </edge>
    <edge id=":J14_7" function="internal">
        <lane id=":J14_7_0" index="0" speed="6.51" length="9.03" shape="974.80,236.40 975.15,238.85 976.20,240.60 977.95,241.65 980.40,242.00"/>
    </edge>
    <edge id=":J14_8" function="internal">
        <lane id=":J14_8_0" index="0" speed="13.90" length="27.20" shape="974.80,236.40 974.80,263.60"/>
    </edge>
    <edge id=":J14_9" function="internal">
        <lane id=":J14_9_0" index="0" speed="9.84" length="21.99" shape="971.60,236.40 970.85,243.05 968.60,247.80 964.85,250.65 959.60,251.60"/>
    </edge>
    <edge id=":J14_10" function="internal">
        <lane id=":J14_10_0" index="0" speed="6.51" length="9.03" shape="959.60,242.00 962.05,241.65 963.80,240.60 964.85,238.85 965.20,236.40"/>
    </edge>
    <edge id=":J14_11" function="internal">
        <lane id=":J14_11_0" index="0" speed="13.90" length="20.80" shape="959.60,242.00 980.40,242.00"/>
        <lane id=":J14_11_1" index="1" speed="13.90" length="20.80" shape="959.60,245.20 980.40,245.20"/>
    </edge>
    <edge id=":J14_13" function="internal">
        <lane id=":J14_13_0" index="0" speed="9.84" length="21.99" shape="959.60,248.40 964.85,249.35 968.60,252.20 970.85,256.95 971.60,263.60"/>
    </edge>
    <edge id=":J15_0" function="internal">
        <lane id=":J15_0_0" index="0" speed="6.51" length="9.03" shape="1205.20,263.60 1204.85,261.15 1203.80,259.40 1202.05,258.35 1199.60,258.00"/>
    </edge>
    <edge id=":J15_1" function="internal">
        <lane id=":J15_1_0" index="0" speed="13.90" length="27.20" shape="1205.20,263.60 1205.20,236.40"/>
    </edge>
    <edge id=":J15_2" function="internal">
        <lane id=":J15_2_0" index="0" speed="9.84" length="21.99" shape="1208.40,263.60 1209.15,256.95 1211.40,252.20 1215.15,249.35 1220.40,248.40"/>
    </edge>
    <edge id=":J15_3" function="internal">
        <lane id=":J15_3_0" index="0" speed="6.51" length="9.03" shape="1220.40,258.00 1217.95,258.35 1216.20,259.40 1215.15,261.15 1214.80,263.60"/>
    </edge>
    <edge id=":J15_4" function="internal">
        <lane id=":J15_4_0" index="0" speed="13.90" length="20.80" shape="1220.40,258.00 1199.60,258.00"/>
        <lane id=":J15_4_1" index="1" speed="13.90" length="20.80" shape="1220.40,254.80 1199.60,254.80"/>
    </edge>
    <edge id=":J15_6" function="internal">
        <lane id=":J15_6_0" index="0" speed="9.84" length="21.99" shape="1220.40,251.60 1215.15,250.65 1211.40,247.80 1209.15,243.05 1208.40,236.40"/>
    </edge>
    <edge id=":J15_7" function="internal">
        <lane id=":J15_7_0" index="0" speed="6.51" length="9.03" shape="1214.80,236.40 1215.15,238.85 1216.20,240.60 1217.95,241.65 1220.40,242.00"/>
    </edge>
    <edge id=":J15_8" function="internal">
        <lane id=":J15_8_0" index="0" speed="13.90" length="27.20" shape="1214.80,236.40 1214.80,263.60"/>
    </edge>
    <edge id=":J15_9" function="internal">
        <lane id=":J15_9_0" index="0" speed="9.84" length="21.99" shape="1211.60,236.40 1210.85,243.05 1208.60,247.80 1204.85,250.65 1199.60,251.60"/>
    </edge>
    <edge id=":J15_10" function="internal">
        <lane id=":J15_10_0" index="0" speed="6.51" length="9.03" shape="1199.60,242.00 1202.05,241.65 1203.80,240.60 1204.85,238.85 1205.20,236.40"/>
    </edge>
    <edge id=":J15_11" function="internal">
        <lane id=":J15_11_0" index="0" speed="13.90" length="20.80" shape="1199.60,242.00 1220.40,242.00"/>
        <lane id=":J15_11_1" index="1" speed="13.90" length="20.80" shape="1199.60,245.20 1220.40,245.20"/>
    </edge>
    <edge id=":J15_13" function="internal">
        <lane id=":J15_13_0" index="0" speed="9.84" length="21.99" shape="1199.60,248.40 1204.85,249.35 1208.60,252.20 1210.85,256.95 1211.60,263.60"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,460.40 -5.15,457.95 -6.20,456.20 -7.95,455.15 -10.40,454.80"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="13.90" length="20.80" shape="-4.80,460.40 -4.80,439.60"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" speed="9.26" length="19.35" shape="-1.60,460.40 -0.85,455.15 1.40,451.40 5.15,449.15 10.40,448.40"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="6.51" length="9.03" shape="10.40,454.80 7.95,455.15 6.20,456.20 5.15,457.95 4.80,460.40"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="13.90" length="20.80" shape="10.40,454.80 -10.40,454.80"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" speed="9.26" length="19.35" shape="10.40,451.60 5.15,450.85 1.40,448.60 -0.85,444.85 -1.60,439.60"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" speed="6.51" length="9.03" shape="4.80,439.60 5.15,442.05 6.20,443.80 7.95,444.85 10.40,445.20"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="13.90" length="20.80" shape="4.80,439.60 4.80,460.40"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="9.26" length="19.35" shape="1.60,439.60 0.85,444.85 -1.40,448.60 -5.15,450.85 -10.40,451.60"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" speed="6.51" length="9.03" shape="-10.40,445.20 -7.95,444.85 -6.20,443.80 -5.15,442.05 -4.80,439.60"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" speed="13.90" length="20.80" shape="-10.40,445.20 10.40,445.20"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="9.26" length="19.35" shape="-10.40,448.40 -5.15,449.15 -1.40,451.40 0.85,455.15 1.60,460.40"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="13.90" length="20.80" shape="230.40,454.80 209.60,454.80"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="9.26" length="19.35" shape="230.40,451.60 225.15,450.85 221.40,448.60 219.15,444.85 218.40,439.60"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="6.51" length="9.03" shape="224.80,439.60 225.15,442.05 226.20,443.80 227.95,444.85 230.40,445.20"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="9.26" length="19.35" shape="221.60,439.60 220.85,444.85 218.60,448.60 214.85,450.85 209.60,451.60"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="6.51" length="9.03" shape="209.60,445.20 212.05,444.85 213.80,443.80 214.85,442.05 215.20,439.60"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="13.90" length="20.80" shape="209.60,445.20 230.40,445.20"/>
        <lane id=":J21_5_1" index="1" speed="13.90" length="20.80" shape="209.60,448.40 230.40,448.40"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="13.90" length="20.80" shape="540.40,454.80 519.60,454.80"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="9.26" length="19.35" shape="540.40,451.60 535.15,450.85 531.40,448.60 529.15,444.85 528.40,439.60"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" speed="6.51" length="9.03" shape="534.80,439.60 535.15,442.05 536.20,443.80 537.95,444.85 540.40,445.20"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="9.26" length="19.35" shape="531.60,439.60 530.85,444.85 528.60,448.60 524.85,450.85 519.60,451.60"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="6.51" length="9.03" shape="519.60,445.20 522.05,444.85 523.80,443.80 524.85,442.05 525.20,439.60"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="13.90" length="20.80" shape="519.60,445.20 540.40,445.20"/>
        <lane id=":J22_5_1" index="1" speed="13.90" length="20.80" shape="519.60,448.40 540.40,448.40"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" speed="6.51" length="9.03" shape="705.20,460.40 704.85,457.95 703.80,456.20 702.05,455.15 699.60,454.80"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" speed="13.90" length="20.80" shape="705.20,460.40 705.20,439.60"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" speed="9.26" length="19.35" shape="708.40,460.40 709.15,455.15 711.40,451.40 715.15,449.15 720.40,448.40"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" speed="6.51" length="9.03" shape="720.40,454.80 717.95,455.15 716.20,456.20 715.15,457.95 714.80,460.40"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" speed="13.90" length="20.80" shape="720.40,454.80 699.60,454.80"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" speed="9.26" length="19.35" shape="720.40,451.60 715.15,450.85 711.40,448.60 709.15,444.85 708.40,439.60"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" speed="6.51" length="9.03" shape="714.80,439.60 715.15,442.05 716.20,443.80 717.95,444.85 720.40,445.20"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" speed="13.90" length="20.80" shape="714.80,439.60 714.80,460.40"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" speed="9.26" length="19.35" shape="711.60,439.60 710.85,444.85 708.60,448.60 704.85,450.85 699.60,451.60"/>
    </edge>
    <edge id=":J23_9" function="internal">
        <lane id=":J23_9_0" index="0" speed="6.51" length="9.03" shape="699.60,445.20 702.05,444.85 703.80,443.80 704.85,442.05 705.20,439.60"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" speed="13.90" length="20.80" shape="699.60,445.20 720.40,445.20"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" speed="9.26" length="19.35" shape="699.60,448.40 704.85,449.15 708.60,451.40 710.85,455.15 711.60,460.40"/>
    </edge>
    <edge id=":J24_0" function="internal">
        <lane id=":J24_0_0" index="0" speed="13.90" length="20.80" shape="980.40,454.80 959.60,454.80"/>
    </edge>
    <edge id=":J24_1" function="internal">
        <lane id=":J24_1_0" index="0" speed="9.26" length="19.35" shape="980.40,451.60 975.15,450.85 971.40,448.60 969.15,444.85 968.40,439.60"/>
    </edge>
    <edge id=":J24_2" function="internal">
        <lane id=":J24_2_0" index="0" speed="6.51" length="9.03" shape="974.80,439.60 975.15,442.05 976.20,443.80 977.95,444.85 980.40,445.20"/>
    </edge>
    <edge id=":J24_3" function="internal">
        <lane id=":J24_3_0" index="0" speed="9.26" length="19.35" shape="971.60,439.60 970.85,444.85 968.60,448.60 964.85,450.85 959.60,451.60"/>
    </edge>
    <edge id=":J24_4" function="internal">
        <lane id=":J24_4_0" index="0" speed="6.51" length="9.03" shape="959.60,445.20 962.05,444.85 963.80,443.80 964.85,442.05 965.20,439.60"/>
    </edge>
    <edge id=":J24_5" function="internal">
        <lane id=":J24_5_0" index="0" speed="13.90" length="20.80" shape="959.60,445.20 980.40,445.20"/>
        <lane id=":J24_5_1" index="1" speed="13.90" length="20.80" shape="959.60,448.40 980.40,448.40"/>
    </edge>
    <edge id=":J25_0" function="internal">
        <lane id=":J25_0_0" index="0" speed="6.51" length="9.03" shape="1205.20,460.40 1204.85,457.95 1203.80,456.20 1202.05,455.15 1199.60,454.80"/>
    </edge>
    <edge id=":J25_1" function="internal">
        <lane id=":J25_1_0" index="0" speed="13.90" length="20.80" shape="1205.20,460.40 1205.20,439.60"/>
    </edge>
    <edge id=":J25_2" function="internal">
        <lane id=":J25_2_0" index="0" speed="9.26" length="19.35" shape="1208.40,460.40 1209.15,455.15 1211.40,451.40 1215.15,449.15 1220.40,448.40"/>
    </edge>
    <edge id=":J25_3" function="internal">
        <lane id=":J25_3_0" index="0" speed="6.51" length="9.03" shape="1220.40,454.80 1217.95,455.15 1216.20,456.20 1215.15,457.95 1214.80,460.40"/>
    </edge>
    <edge id=":J25_4" function="internal">
        <lane id=":J25_4_0" index="0" speed="13.90" length="20.80" shape="1220.40,454.80 1199.60,454.80"/>
    </edge>
    <edge id=":J25_5" function="internal">
        <lane id=":J25_5_0" index="0" speed="9.26" length="19.35" shape="1220.40,451.60 1215.15,450.85 1211.40,448.60 1209.15,444.85 1208.40,439.60"/>
    </edge>
    <edge id=":J25_6" function="internal">
        <lane id=":J25_6_0" index="0" speed="6.51" length="9.03" shape="1214.80,439.60 1215.15,442.05 1216.20,443.80 1217.95,444.85 1220.40,445.20"/>
    </edge>
    <edge id=":J25_7" function="internal">
        <lane id=":J25_7_0" index="0" speed="13.90" length="20.80" shape="1214.80,439.60 1214.80,460.40"/>
    </edge>
    <edge id=":J25_8" function="internal">
        <lane id=":J25_8_0" index="0" speed="9.26" length="19.35" shape="1211.60,439.60 1210.85,444.85 1208.60,448.60 1204.85,450.85 1199.60,451.60"/>
    </edge>
    <edge id=":J25_9" function="internal">
        <lane id=":J25_9_0" index="0" speed="6.51" length="9.03" shape="1199.60,445.20 1202.05,444.85 1203.80,443.80 1204.85,442.05 1205.20,439.60"/>
    </edge>
    <edge id=":J25_10" function="internal">
        <lane id=":J25_10_0" index="0" speed="13.90" length="20.80" shape="1199.60,445.20 1220.40,445.20"/>
    </edge>
    <edge id=":J25_11" function="internal">
        <lane id=":J25_11_0" index="0" speed="9.26" length="19.35" shape="1199.60,448.40 1204.85,449.15 1208.60,451.40 1210.85,455.15 1211.60,460.40"/>
    </edge>

    <edge id="F00S_J00" from="F00S" to="J00" priority="-1">
        <lane id="F00S_J00_0" index="0" speed="13.90" length="289.60" shape="4.80,-300.00 4.80,-10.40"/>
        <lane id="F00S_J00_1" index="1" speed="13.90" length="289.60" shape="1.60,-300.00 1.60,-10.40"/>
    </edge>
    <edge id="F00W_J00" from="F00W" to="J00" priority="-1">
        <lane id="F00W_J00_0" index="0" speed="13.90" length="289.60" shape="-300.00,-4.80 -10.40,-4.80"/>
        <lane id="F00W_J00_1" index="1" speed="13.90" length="289.60" shape="-300.00,-1.60 -10.40,-1.60"/>
    </edge>
    <edge id="F02S_J02" from="F02S" to="J02" priority="-1">
        <lane id="F02S_J02_0" index="0" speed="13.90" length="289.60" shape="534.80,-300.00 534.80,-10.40"/>
        <lane id="F02S_J02_1" index="1" speed="13.90" length="289.60" shape="531.60,-300.00 531.60,-10.40"/>
    </edge>
    <edge id="F05E_J05" from="F05E" to="J05" priority="-1">
        <lane id="F05E_J05_0" index="0" speed="13.90" length="289.60" shape="1510.00,4.80 1220.40,4.80"/>
        <lane id="F05E_J05_1" index="1" speed="13.90" length="289.60" shape="1510.00,1.60 1220.40,1.60"/>
    </edge>
    <edge id="F05S_J05" from="F05S" to="J05" priority="-1">
        <lane id="F05S_J05_0" index="0" speed="13.90" length="289.60" shape="1214.80,-300.00 1214.80,-10.40"/>
        <lane id="F05S_J05_1" index="1" speed="13.90" length="289.60" shape="1211.60,-300.00 1211.60,-10.40"/>
    </edge>
    <edge id="F10W_J10" from="F10W" to="J10" priority="-1">
        <lane id="F10W_J10_0" index="0" speed="13.90" length="289.60" shape="-300.00,242.00 -10.40,242.00"/>
        <lane id="F10W_J10_1" index="1" speed="13.90" length="289.60" shape="-300.00,245.20 -10.40,245.20"/>
        <lane id="F10W_J10_2" index="2" speed="13.90" length="289.60" shape="-300.00,248.40 -10.40,248.40"/>
    </edge>
    <edge id="F15E_J15" from="F15E" to="J15" priority="-1">
        <lane id="F15E_J15_0" index="0" speed="13.90" length="289.60" shape="1510.00,258.00 1220.40,258.00"/>
        <lane id="F15E_J15_1" index="1" speed="13.90" length="289.60" shape="1510.00,254.80 1220.40,254.80"/>
        <lane id="F15E_J15_2" index="2" speed="13.90" length="289.60" shape="1510.00,251.60 1220.40,251.60"/>
    </edge>
    <edge id="F20N_J20" from="F20N" to="J20" priority="-1">
        <lane id="F20N_J20_0" index="0" speed="13.90" length="289.60" shape="-4.80,750.00 -4.80,460.40"/>
        <lane id="F20N_J20_1" index="1" speed="13.90" length="289.60" shape="-1.60,750.00 -1.60,460.40"/>
    </edge>
    <edge id="F20W_J20" from="F20W" to="J20" priority="-1">
        <lane id="F20W_J20_0" index="0" speed="13.90" length="289.60" shape="-300.00,445.20 -10.40,445.20"/>
        <lane id="F20W_J20_1" index="1" speed="13.90" length="289.60" shape="-300.00,448.40 -10.40,448.40"/>
    </edge>
    <edge id="F23N_J23" from="F23N" to="J23" priority="-1">
        <lane id="F23N_J23_0" index="0" speed="13.90" length="289.60" shape="705.20,750.00 705.20,460.40"/>
        <lane id="F23N_J23_1" index="1" speed="13.90" length="289.60" shape="708.40,750.00 708.40,460.40"/>
    </edge>
    <edge id="F25E_J25" from="F25E" to="J25" priority="-1">
        <lane id="F25E_J25_0" index="0" speed="13.90" length="289.60" shape="1510.00,454.80 1220.40,454.80"/>
        <lane id="F25E_J25_1" index="1" speed="13.90" length="289.60" shape="1510.00,451.60 1220.40,451.60"/>
    </edge>
    <edge id="F25N_J25" from="F25N" to="J25" priority="-1">
        <lane id="F25N_J25_0" index="0" speed="13.90" length="289.60" shape="1205.20,750.00 1205.20,460.40"/>
        <lane id="F25N_J25_1" index="1" speed="13.90" length="289.60" shape="1208.40,750.00 1208.40,460.40"/>
    </edge>
    <edge id="J00_F00S" from="J00" to="F00S" priority="-1">
        <lane id="J00_F00S_0" index="0" speed="13.90" length="289.60" shape="-4.80,-10.40 -4.80,-300.00"/>
        <lane id="J00_F00S_1" index="1" speed="13.90" length="289.60" shape="-1.60,-10.40 -1.60,-300.00"/>
    </edge>
    <edge id="J00_F00W" from="J00" to="F00W" priority="-1">
        <lane id="J00_F00W_0" index="0" speed="13.90" length="289.60" shape="-10.40,4.80 -300.00,4.80"/>
        <lane id="J00_F00W_1" index="1" speed="13.90" length="289.60" shape="-10.40,1.60 -300.00,1.60"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="-1">
        <lane id="J00_J01_0" index="0" speed="13.90" length="199.20" shape="10.40,-4.80 209.60,-4.80"/>
        <lane id="J00_J01_1" index="1" speed="13.90" length="199.20" shape="10.40,-1.60 209.60,-1.60"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="-1">
        <lane id="J00_J10_0" index="0" speed="13.90" length="226.00" shape="4.80,10.40 4.80,236.40"/>
        <lane id="J00_J10_1" index="1" speed="13.90" length="226.00" shape="1.60,10.40 1.60,236.40"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="-1">
        <lane id="J01_J00_0" index="0" speed="13.90" length="199.20" shape="209.60,4.80 10.40,4.80"/>
        <lane id="J01_J00_1" index="1" speed="13.90" length="199.20" shape="209.60,1.60 10.40,1.60"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="-1">
        <lane id="J01_J02_0" index="0" speed="13.90" length="289.20" shape="230.40,-4.80 519.60,-4.80"/>
        <lane id="J01_J02_1" index="1" speed="13.90" length="289.20" shape="230.40,-1.60 519.60,-1.60"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="-1">
        <lane id="J01_J11_0" index="0" speed="13.90" length="226.00" shape="224.80,10.40 224.80,236.40"/>
        <lane id="J01_J11_1" index="1" speed="13.90" length="226.00" shape="221.60,10.40 221.60,236.40"/>
    </edge>
    <edge id="J02_F02S" from="J02" to="F02S" priority="-1">
        <lane id="J02_F02S_0" index="0" speed="13.90" length="289.60" shape="525.20,-10.40 525.20,-300.00"/>
        <lane id="J02_F02S_1" index="1" speed="13.90" length="289.60" shape="528.40,-10.40 528.40,-300.00"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="-1">
        <lane id="J02_J01_0" index="0" speed="13.90" length="289.20" shape="519.60,4.80 230.40,4.80"/>
        <lane id="J02_J01_1" index="1" speed="13.90" length="289.20" shape="519.60,1.60 230.40,1.60"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="-1">
        <lane id="J02_J03_0" index="0" speed="13.90" length="159.20" shape="540.40,-4.80 699.60,-4.80"/>
        <lane id="J02_J03_1" index="1" speed="13.90" length="159.20" shape="540.40,-1.60 699.60,-1.60"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="-1">
        <lane id="J02_J12_0" index="0" speed="13.90" length="226.00" shape="534.80,10.40 534.80,236.40"/>
        <lane id="J02_J12_1" index="1" speed="13.90" length="226.00" shape="531.60,10.40 531.60,236.40"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="-1">
        <lane id="J03_J02_0" index="0" speed="13.90" length="159.20" shape="699.60,4.80 540.40,4.80"/>
        <lane id="J03_J02_1" index="1" speed="13.90" length="159.20" shape="699.60,1.60 540.40,1.60"/>
    </edge>
    <edge id="J03_J04" from="J03" to="J04" priority="-1">
        <lane id="J03_J04_0" index="0" speed="13.90" length="239.20" shape="720.40,-4.80 959.60,-4.80"/>
        <lane id="J03_J04_1" index="1" speed="13.90" length="239.20" shape="720.40,-1.60 959.60,-1.60"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="-1">
        <lane id="J03_J13_0" index="0" speed="13.90" length="226.00" shape="714.80,10.40 714.80,236.40"/>
        <lane id="J03_J13_1" index="1" speed="13.90" length="226.00" shape="711.60,10.40 711.60,236.40"/>
    </edge>
    <edge id="J04_J03" from="J04" to="J03" priority="-1">
        <lane id="J04_J03_0" index="0" speed="13.90" length="239.20" shape="959.60,4.80 720.40,4.80"/>
        <lane id="J04_J03_1" index="1" speed="13.90" length="239.20" shape="959.60,1.60 720.40,1.60"/>
    </edge>
    <edge id="J04_J05" from="J04" to="J05" priority="-1">
        <lane id="J04_J05_0" index="0" speed="13.90" length="219.20" shape="980.40,-4.80 1199.60,-4.80"/>
        <lane id="J04_J05_1" index="1" speed="13.90" length="219.20" shape="980.40,-1.60 1199.60,-1.60"/>
    </edge>
    <edge id="J04_J14" from="J04" to="J14" priority="-1">
        <lane id="J04_J14_0" index="0" speed="13.90" length="226.00" shape="974.80,10.40 974.80,236.40"/>
        <lane id="J04_J14_1" index="1" speed="13.90" length="226.00" shape="971.60,10.40 971.60,236.40"/>
    </edge>
    <edge id="J05_F05E" from="J05" to="F05E" priority="-1">
        <lane id="J05_F05E_0" index="0" speed="13.90" length="289.60" shape="1220.40,-4.80 1510.00,-4.80"/>
        <lane id="J05_F05E_1" index="1" speed="13.90" length="289.60" shape="1220.40,-1.60 1510.00,-1.60"/>
    </edge>
    <edge id="J05_F05S" from="J05" to="F05S" priority="-1">
        <lane id="J05_F05S_0" index="0" speed="13.90" length="289.60" shape="1205.20,-10.40 1205.20,-300.00"/>
        <lane id="J05_F05S_1" index="1" speed="13.90" length="289.60" shape="1208.40,-10.40 1208.40,-300.00"/>
    </edge>
    <edge id="J05_J04" from="J05" to="J04" priority="-1">
        <lane id="J05_J04_0" index="0" speed="13.90" length="219.20" shape="1199.60,4.80 980.40,4.80"/>
        <lane id="J05_J04_1" index="1" speed="13.90" length="219.20" shape="1199.60,1.60 980.40,1.60"/>
    </edge>
    <edge id="J05_J15" from="J05" to="J15" priority="-1">
        <lane id="J05_J15_0" index="0" speed="13.90" length="226.00" shape="1214.80,10.40 1214.80,236.40"/>
        <lane id="J05_J15_1" index="1" speed="13.90" length="226.00" shape="1211.60,10.40 1211.60,236.40"/>
    </edge>
    <edge id="J10_F10W" from="J10" to="F10W" priority="-1">
        <lane id="J10_F10W_0" index="0" speed="13.90" length="289.60" shape="-10.40,258.00 -300.00,258.00"/>
        <lane id="J10_F10W_1" index="1" speed="13.90" length="289.60" shape="-10.40,254.80 -300.00,254.80"/>
        <lane id="J10_F10W_2" index="2" speed="13.90" length="289.60" shape="-10.40,251.60 -300.00,251.60"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="-1">
        <lane id="J10_J00_0" index="0" speed="13.90" length="226.00" shape="-4.80,236.40 -4.80,10.40"/>
        <lane id="J10_J00_1" index="1" speed="13.90" length="226.00" shape="-1.60,236.40 -1.60,10.40"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="-1">
        <lane id="J10_J11_0" index="0" speed="13.90" length="199.20" shape="10.40,242.00 209.60,242.00"/>
        <lane id="J10_J11_1" index="1" speed="13.90" length="199.20" shape="10.40,245.20 209.60,245.20"/>
        <lane id="J10_J11_2" index="2" speed="13.90" length="199.20" shape="10.40,248.40 209.60,248.40"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="-1">
        <lane id="J10_J20_0" index="0" speed="13.90" length="176.00" shape="4.80,263.60 4.80,439.60"/>
        <lane id="J10_J20_1" index="1" speed="13.90" length="176.00" shape="1.60,263.60 1.60,439.60"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="-1">
        <lane id="J11_J01_0" index="0" speed="13.90" length="226.00" shape="215.20,236.40 215.20,10.40"/>
        <lane id="J11_J01_1" index="1" speed="13.90" length="226.00" shape="218.40,236.40 218.40,10.40"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="-1">
        <lane id="J11_J10_0" index="0" speed="13.90" length="199.20" shape="209.60,258.00 10.40,258.00"/>
        <lane id="J11_J10_1" index="1" speed="13.90" length="199.20" shape="209.60,254.80 10.40,254.80"/>
        <lane id="J11_J10_2" index="2" speed="13.90" length="199.20" shape="209.60,251.60 10.40,251.60"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="-1">
        <lane id="J11_J12_0" index="0" speed="13.90" length="289.20" shape="230.40,242.00 519.60,242.00"/>
        <lane id="J11_J12_1" index="1" speed="13.90" length="289.20" shape="230.40,245.20 519.60,245.20"/>
        <lane id="J11_J12_2" index="2" speed="13.90" length="289.20" shape="230.40,248.40 519.60,248.40"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="-1">
        <lane id="J11_J21_0" index="0" speed="13.90" length="176.00" shape="224.80,263.60 224.80,439.60"/>
        <lane id="J11_J21_1" index="1" speed="13.90" length="176.00" shape="221.60,263.60 221.60,439.60"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="-1">
        <lane id="J12_J02_0" index="0" speed="13.90" length="226.00" shape="525.20,236.40 525.20,10.40"/>
        <lane id="J12_J02_1" index="1" speed="13.90" length="226.00" shape="528.40,236.40 528.40,10.40"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="-1">
        <lane id="J12_J11_0" index="0" speed="13.90" length="289.20" shape="519.60,258.00 230.40,258.00"/>
        <lane id="J12_J11_1" index="1" speed="13.90" length="289.20" shape="519.60,254.80 230.40,254.80"/>
        <lane id="J12_J11_2" index="2" speed="13.90" length="289.20" shape="519.60,251.60 230.40,251.60"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="-1">
        <lane id="J12_J13_0" index="0" speed="13.90" length="159.20" shape="540.40,242.00 699.60,242.00"/>
        <lane id="J12_J13_1" index="1" speed="13.90" length="159.20" shape="540.40,245.20 699.60,245.20"/>
        <lane id="J12_J13_2" index="2" speed="13.90" length="159.20" shape="540.40,248.40 699.60,248.40"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="-1">
        <lane id="J12_J22_0" index="0" speed="13.90" length="176.00" shape="534.80,263.60 534.80,439.60"/>
        <lane id="J12_J22_1" index="1" speed="13.90" length="176.00" shape="531.60,263.60 531.60,439.60"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="-1">
        <lane id="J13_J03_0" index="0" speed="13.90" length="226.00" shape="705.20,236.40 705.20,10.40"/>
        <lane id="J13_J03_1" index="1" speed="13.90" length="226.00" shape="708.40,236.40 708.40,10.40"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="-1">
        <lane id="J13_J12_0" index="0" speed="13.90" length="159.20" shape="699.60,258.00 540.40,258.00"/>
        <lane id="J13_J12_1" index="1" speed="13.90" length="159.20" shape="699.60,254.80 540.40,254.80"/>
        <lane id="J13_J12_2" index="2" speed="13.90" length="159.20" shape="699.60,251.60 540.40,251.60"/>
    </edge>
    <edge id="J13_J14" from="J13" to="J14" priority="-1">
        <lane id="J13_J14_0" index="0" speed="13.90" length="239.20" shape="720.40,242.00 959.60,242.00"/>
        <lane id="J13_J14_1" index="1" speed="13.90" length="239.20" shape="720.40,245.20 959.60,245.20"/>
        <lane id="J13_J14_2" index="2" speed="13.90" length="239.20" shape="720.40,248.40 959.60,248.40"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="-1">
        <lane id="J13_J23_0" index="0" speed="13.90" length="176.00" shape="714.80,263.60 714.80,439.60"/>
        <lane id="J13_J23_1" index="1" speed="13.90" length="176.00" shape="711.60,263.60 711.60,439.60"/>
    </edge>
    <edge id="J14_J04" from="J14" to="J04" priority="-1">
        <lane id="J14_J04_0" index="0" speed="13.90" length="226.00" shape="965.20,236.40 965.20,10.40"/>
        <lane id="J14_J04_1" index="1" speed="13.90" length="226.00" shape="968.40,236.40 968.40,10.40"/>
    </edge>
    <edge id="J14_J13" from="J14" to="J13" priority="-1">
        <lane id="J14_J13_0" index="0" speed="13.90" length="239.20" shape="959.60,258.00 720.40,258.00"/>
        <lane id="J14_J13_1" index="1" speed="13.90" length="239.20" shape="959.60,254.80 720.40,254.80"/>
        <lane id="J14_J13_2" index="2" speed="13.90" length="239.20" shape="959.60,251.60 720.40,251.60"/>
    </edge>
    <edge id="J14_J15" from="J14" to="J15" priority="-1">
        <lane id="J14_J15_0" index="0" speed="13.90" length="219.20" shape="980.40,242.00 1199.60,242.00"/>
        <lane id="J14_J15_1" index="1" speed="13.90" length="219.20" shape="980.40,245.20 1199.60,245.20"/>
        <lane id="J14_J15_2" index="2" speed="13.90" length="219.20" shape="980.40,248.40 1199.60,248.40"/>
    </edge>
    <edge id="J14_J24" from="J14" to="J24" priority="-1">
        <lane id="J14_J24_0" index="0" speed="13.90" length="176.00" shape="974.80,263.60 974.80,439.60"/>
        <lane id="J14_J24_1" index="1" speed="13.90" length="176.00" shape="971.60,263.60 971.60,439.60"/>
    </edge>
    <edge id="J15_F15E" from="J15" to="F15E" priority="-1">
        <lane id="J15_F15E_0" index="0" speed="13.90" length="289.60" shape="1220.40,242.00 1510.00,242.00"/>
        <lane id="J15_F15E_1" index="1" speed="13.90" length="289.60" shape="1220.40,245.20 1510.00,245.20"/>
        <lane id="J15_F15E_2" index="2" speed="13.90" length="289.60" shape="1220.40,248.40 1510.00,248.40"/>
    </edge>
    <edge id="J15_J05" from="J15" to="J05" priority="-1">
        <lane id="J15_J05_0" index="0" speed="13.90" length="226.00" shape="1205.20,236.40 1205.20,10.40"/>
        <lane id="J15_J05_1" index="1" speed="13.90" length="226.00" shape="1208.40,236.40 1208.40,10.40"/>
    </edge>
    <edge id="J15_J14" from="J15" to="J14" priority="-1">
        <lane id="J15_J14_0" index="0" speed="13.90" length="219.20" shape="1199.60,258.00 980.40,258.00"/>
        <lane id="J15_J14_1" index="1" speed="13.90" length="219.20" shape="1199.60,254.80 980.40,254.80"/>
        <lane id="J15_J14_2" index="2" speed="13.90" length="219.20" shape="1199.60,251.60 980.40,251.60"/>
    </edge>
    <edge id="J15_J25" from="J15" to="J25" priority="-1">
        <lane id="J15_J25_0" index="0" speed="13.90" length="176.00" shape="1214.80,263.60 1214.80,439.60"/>
        <lane id="J15_J25_1" index="1" speed="13.90" length="176.00" shape="1211.60,263.60 1211.60,439.60"/>
    </edge>
    <edge id="J20_F20N" from="J20" to="F20N" priority="-1">
        <lane id="J20_F20N_0" index="0" speed="13.90" length="289.60" shape="4.80,460.40 4.80,750.00"/>
        <lane id="J20_F20N_1" index="1" speed="13.90" length="289.60" shape="1.60,460.40 1.60,750.00"/>
    </edge>
    <edge id="J20_F20W" from="J20" to="F20W" priority="-1">
        <lane id="J20_F20W_0" index="0" speed="13.90" length="289.60" shape="-10.40,454.80 -300.00,454.80"/>
        <lane id="J20_F20W_1" index="1" speed="13.90" length="289.60" shape="-10.40,451.60 -300.00,451.60"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="-1">
        <lane id="J20_J10_0" index="0" speed="13.90" length="176.00" shape="-4.80,439.60 -4.80,263.60"/>
        <lane id="J20_J10_1" index="1" speed="13.90" length="176.00" shape="-1.60,439.60 -1.60,263.60"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="-1">
        <lane id="J20_J21_0" index="0" speed="13.90" length="199.20" shape="10.40,445.20 209.60,445.20"/>
        <lane id="J20_J21_1" index="1" speed="13.90" length="199.20" shape="10.40,448.40 209.60,448.40"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="-1">
        <lane id="J21_J11_0" index="0" speed="13.90" length="176.00" shape="215.20,439.60 215.20,263.60"/>
        <lane id="J21_J11_1" index="1" speed="13.90" length="176.00" shape="218.40,439.60 218.40,263.60"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="-1">
        <lane id="J21_J20_0" index="0" speed="13.90" length="199.20" shape="209.60,454.80 10.40,454.80"/>
        <lane id="J21_J20_1" index="1" speed="13.90" length="199.20" shape="209.60,451.60 10.40,451.60"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="-1">
        <lane id="J21_J22_0" index="0" speed="13.90" length="289.20" shape="230.40,445.20 519.60,445.20"/>
        <lane id="J21_J22_1" index="1" speed="13.90" length="289.20" shape="230.40,448.40 519.60,448.40"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="-1">
        <lane id="J22_J12_0" index="0" speed="13.90" length="176.00" shape="525.20,439.60 525.20,263.60"/>
        <lane id="J22_J12_1" index="1" speed="13.90" length="176.00" shape="528.40,439.60 528.40,263.60"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="-1">
        <lane id="J22_J21_0" index="0" speed="13.90" length="289.20" shape="519.60,454.80 230.40,454.80"/>
        <lane id="J22_J21_1" index="1" speed="13.90" length="289.20" shape="519.60,451.60 230.40,451.60"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="-1">
        <lane id="J22_J23_0" index="0" speed="13.90" length="159.20" shape="540.40,445.20 699.60,445.20"/>
        <lane id="J22_J23_1" index="1" speed="13.90" length="159.20" shape="540.40,448.40 699.60,448.40"/>
    </edge>
    <edge id="J23_F23N" from="J23" to="F23N" priority="-1">
        <lane id="J23_F23N_0" index="0" speed="13.90" length="289.60" shape="714.80,460.40 714.80,750.00"/>
        <lane id="J23_F23N_1" index="1" speed="13.90" length="289.60" shape="711.60,460.40 711.60,750.00"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="-1">
        <lane id="J23_J13_0" index="0" speed="13.90" length="176.00" shape="705.20,439.60 705.20,263.60"/>
        <lane id="J23_J13_1" index="1" speed="13.90" length="176.00" shape="708.40,439.60 708.40,263.60"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="-1">
        <lane id="J23_J22_0" index="0" speed="13.90" length="159.20" shape="699.60,454.80 540.40,454.80"/>
        <lane id="J23_J22_1" index="1" speed="13.90" length="159.20" shape="699.60,451.60 540.40,451.60"/>
    </edge>
    <edge id="J23_J24" from="J23" to="J24" priority="-1">
        <lane id="J23_J24_0" index="0" speed="13.90" length="239.20" shape="720.40,445.20 959.60,445.20"/>
        <lane id="J23_J24_1" index="1" speed="13.90" length="239.20" shape="720.40,448.40 959.60,448.40"/>
    </edge>
    <edge id="J24_J14" from="J24" to="J14" priority="-1">
        <lane id="J24_J14_0" index="0" speed="13.90" length="176.00" shape="965.20,439.60 965.20,263.60"/>
        <lane id="J24_J14_1" index="1" speed="13.90" length="176.00" shape="968.40,439.60 968.40,263.60"/>
    </edge>
    <edge id="J24_J23" from="J24" to="J23" priority="-1">
        <lane id="J24_J23_0" index="0" speed="13.90" length="239.20" shape="959.60,454.80 720.40,454.80"/>
        <lane id="J24_J23_1" index="1" speed="13.90" length="239.20" shape="959.60,451.60 720.40,451.60"/>
    </edge>
    <edge id="J24_J25" from="J24" to="J25" priority="-1">
        <lane id="J24_J25_0" index="0" speed="13.90" length="219.20" shape="980.40,445.20 1199.60,445.20"/>
        <lane id="J24_J25_1" index="1" speed="13.90" length="219.20" shape="980.40,448.40 1199.60,448.40"/>
    </edge>
    <edge id="J25_F25E" from="J25" to="F25E" priority="-1">
        <lane id="J25_F25E_0" index="0" speed="13.90" length="289.60" shape="1220.40,445.20 1510.00,445.20"/>
        <lane id="J25_F25E_1" index="1" speed="13.90" length="289.60" shape="1220.40,448.40 1510.00,448.40"/>
    </edge>
    <edge id="J25_F25N" from="J25" to="F25N" priority="-1">
        <lane id="J25_F25N_0" index="0" speed="13.90" length="289.60" shape="1214.80,460.40 1214.80,750.00"/>
        <lane id="J25_F25N_1" index="1" speed="13.90" length="289.60" shape="1211.60,460.40 1211.60,750.00"/>
    </edge>
    <edge id="J25_J15" from="J25" to="J15" priority="-1">
        <lane id="J25_J15_0" index="0" speed="13.90" length="176.00" shape="1205.20,439.60 1205.20,263.60"/>
        <lane id="J25_J15_1" index="1" speed="13.90" length="176.00" shape="1208.40,439.60 1208.40,263.60"/>
    </edge>
    <edge id="J25_J24" from="J25" to="J24" priority="-1">
        <lane id="J25_J24_0" index="0" speed="13.90" length="219.20" shape="1199.60,454.80 980.40,454.80"/>
        <lane id="J25_J24_1" index="1" speed="13.90" length="219.20" shape="1199.60,451.60 980.40,451.60"/>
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
        <phase duration="30" state="grgGGGr"/>
        <phase duration="3"  state="grgyyGr"/>
        <phase duration="20" state="grgrrGG"/>
        <phase duration="3"  state="grgrryy"/>
        <phase duration="20" state="gGgrrrr"/>
        <phase duration="3"  state="gygrrrr"/>
    </tlLogic>
    <tlLogic id="J02" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>
    <tlLogic id="J03" type="static" programID="0" offset="0">
        <phase duration="30" state="grgGGGr"/>
        <phase duration="3"  state="grgyyGr"/>
        <phase duration="20" state="grgrrGG"/>
        <phase duration="3"  state="grgrryy"/>
        <phase duration="20" state="gGgrrrr"/>
        <phase duration="3"  state="gygrrrr"/>
    </tlLogic>
    <tlLogic id="J04" type="static" programID="0" offset="0">
        <phase duration="30" state="grgGGGr"/>
        <phase duration="3"  state="grgyyGr"/>
        <phase duration="20" state="grgrrGG"/>
        <phase duration="3"  state="grgrryy"/>
        <phase duration="20" state="gGgrrrr"/>
        <phase duration="3"  state="gygrrrr"/>
    </tlLogic>
    <tlLogic id="J05" type="static" programID="0" offset="0">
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
        <phase duration="30" state="gGrgrrrgGrgrrr"/>
        <phase duration="3"  state="gyrgrrrgyrgrrr"/>
        <phase duration="20" state="grGgrrrgrGgrrr"/>
        <phase duration="3"  state="grygrrrgrygrrr"/>
        <phase duration="30" state="grrgGGrgrrgGGr"/>
        <phase duration="3"  state="grrgyyrgrrgyyr"/>
        <phase duration="20" state="grrgrrGgrrgrrG"/>
        <phase duration="3"  state="grrgrrygrrgrry"/>
    </tlLogic>
    <tlLogic id="J11" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrrgGrgrrr"/>
        <phase duration="3"  state="gyrgrrrgyrgrrr"/>
        <phase duration="20" state="grGgrrrgrGgrrr"/>
        <phase duration="3"  state="grygrrrgrygrrr"/>
        <phase duration="30" state="grrgGGrgrrgGGr"/>
        <phase duration="3"  state="grrgyyrgrrgyyr"/>
        <phase duration="20" state="grrgrrGgrrgrrG"/>
        <phase duration="3"  state="grrgrrygrrgrry"/>
    </tlLogic>
    <tlLogic id="J12" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrrgGrgrrr"/>
        <phase duration="3"  state="gyrgrrrgyrgrrr"/>
        <phase duration="20" state="grGgrrrgrGgrrr"/>
        <phase duration="3"  state="grygrrrgrygrrr"/>
        <phase duration="30" state="grrgGGrgrrgGGr"/>
        <phase duration="3"  state="grrgyyrgrrgyyr"/>
        <phase duration="20" state="grrgrrGgrrgrrG"/>
        <phase duration="3"  state="grrgrrygrrgrry"/>
    </tlLogic>
    <tlLogic id="J13" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrrgGrgrrr"/>
        <phase duration="3"  state="gyrgrrrgyrgrrr"/>
        <phase duration="20" state="grGgrrrgrGgrrr"/>
        <phase duration="3"  state="grygrrrgrygrrr"/>
        <phase duration="30" state="grrgGGrgrrgGGr"/>
        <phase duration="3"  state="grrgyyrgrrgyyr"/>
        <phase duration="20" state="grrgrrGgrrgrrG"/>
        <phase duration="3"  state="grrgrrygrrgrry"/>
    </tlLogic>
    <tlLogic id="J14" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrrgGrgrrr"/>
        <phase duration="3"  state="gyrgrrrgyrgrrr"/>
        <phase duration="20" state="grGgrrrgrGgrrr"/>
        <phase duration="3"  state="grygrrrgrygrrr"/>
        <phase duration="30" state="grrgGGrgrrgGGr"/>
        <phase duration="3"  state="grrgyyrgrrgyyr"/>
        <phase duration="20" state="grrgrrGgrrgrrG"/>
        <phase duration="3"  state="grrgrrygrrgrry"/>
    </tlLogic>
    <tlLogic id="J15" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrrgGrgrrr"/>
        <phase duration="3"  state="gyrgrrrgyrgrrr"/>
        <phase duration="20" state="grGgrrrgrGgrrr"/>
        <phase duration="3"  state="grygrrrgrygrrr"/>
        <phase duration="30" state="grrgGGrgrrgGGr"/>
        <phase duration="3"  state="grrgyyrgrrgyyr"/>
        <phase duration="20" state="grrgrrGgrrgrrG"/>
        <phase duration="3"  state="grrgrrygrrgrry"/>
    </tlLogic>
    <tlLogic id="J20" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>
    <tlLogic id="J21" type="static" programID="0" offset="0">
        <phase duration="30" state="GrgrgGG"/>
        <phase duration="3"  state="Grgrgyy"/>
        <phase duration="20" state="GGgrgrr"/>
        <phase duration="3"  state="yygrgrr"/>
        <phase duration="20" state="rrgGgrr"/>
        <phase duration="3"  state="rrgygrr"/>
    </tlLogic>
    <tlLogic id="J22" type="static" programID="0" offset="0">
        <phase duration="30" state="GrgrgGG"/>
        <phase duration="3"  state="Grgrgyy"/>
        <phase duration="20" state="GGgrgrr"/>
        <phase duration="3"  state="yygrgrr"/>
        <phase duration="20" state="rrgGgrr"/>
        <phase duration="3"  state="rrgygrr"/>
    </tlLogic>
    <tlLogic id="J23" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>
    <tlLogic id="J24" type="static" programID="0" offset="0">
        <phase duration="30" state="GrgrgGG"/>
        <phase duration="3"  state="Grgrgyy"/>
        <phase duration="20" state="GGgrgrr"/>
        <phase duration="3"  state="yygrgrr"/>
        <phase duration="20" state="rrgGgrr"/>
        <phase duration="3"  state="rrgygrr"/>
    </tlLogic>
    <tlLogic id="J25" type="static" programID="0" offset="0">
        <phase duration="30" state="gGrgrrgGrgrr"/>
        <phase duration="3"  state="gyrgrrgyrgrr"/>
        <phase duration="20" state="grGgrrgrGgrr"/>
        <phase duration="3"  state="grygrrgrygrr"/>
        <phase duration="30" state="grrgGrgrrgGr"/>
        <phase duration="3"  state="grrgyrgrrgyr"/>
        <phase duration="20" state="grrgrGgrrgrG"/>
        <phase duration="3"  state="grrgrygrrgry"/>
    </tlLogic>

    <junction id="F00S" type="dead_end" x="0.00" y="-300.00" incLanes="J00_F00S_0 J00_F00S_1" intLanes="" shape="0.00,-300.00 -6.40,-300.00 0.00,-300.00"/>
    <junction id="F00W" type="dead_end" x="-300.00" y="0.00" incLanes="J00_F00W_0 J00_F00W_1" intLanes="" shape="-300.00,0.00 -300.00,6.40 -300.00,0.00"/>
    <junction id="F02S" type="dead_end" x="530.00" y="-300.00" incLanes="J02_F02S_0 J02_F02S_1" intLanes="" shape="530.00,-300.00 523.60,-300.00 530.00,-300.00"/>
    <junction id="F05E" type="dead_end" x="1510.00" y="0.00" incLanes="J05_F05E_0 J05_F05E_1" intLanes="" shape="1510.00,0.00 1510.00,-6.40 1510.00,0.00"/>
    <junction id="F05S" type="dead_end" x="1210.00" y="-300.00" incLanes="J05_F05S_0 J05_F05S_1" intLanes="" shape="1210.00,-300.00 1203.60,-300.00 1210.00,-300.00"/>
    <junction id="F10W" type="dead_end" x="-300.00" y="250.00" incLanes="J10_F10W_0 J10_F10W_1 J10_F10W_2" intLanes="" shape="-300.00,250.00 -300.00,259.60 -300.00,250.00"/>
    <junction id="F15E" type="dead_end" x="1510.00" y="250.00" incLanes="J15_F15E_0 J15_F15E_1 J15_F15E_2" intLanes="" shape="1510.00,250.00 1510.00,240.40 1510.00,250.00"/>
    <junction id="F20N" type="dead_end" x="0.00" y="750.00" incLanes="J20_F20N_0 J20_F20N_1" intLanes="" shape="0.00,750.00 6.40,750.00 0.00,750.00"/>
    <junction id="F20W" type="dead_end" x="-300.00" y="450.00" incLanes="J20_F20W_0 J20_F20W_1" intLanes="" shape="-300.00,450.00 -300.00,456.40 -300.00,450.00"/>
    <junction id="F23N" type="dead_end" x="710.00" y="750.00" incLanes="J23_F23N_0 J23_F23N_1" intLanes="" shape="710.00,750.00 716.40,750.00 710.00,750.00"/>
    <junction id="F25E" type="dead_end" x="1510.00" y="450.00" incLanes="J25_F25E_0 J25_F25E_1" intLanes="" shape="1510.00,450.00 1510.00,443.60 1510.00,450.00"/>
    <junction id="F25N" type="dead_end" x="1210.00" y="750.00" incLanes="J25_F25N_0 J25_F25N_1" intLanes="" shape="1210.00,750.00 1216.40,750.00 1210.00,750.00"/>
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
    <junction id="J01" type="traffic_light" x="220.00" y="0.00" incLanes="J11_J01_0 J11_J01_1 J02_J01_0 J02_J01_1 J00_J01_0 J00_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_2_0 :J01_3_0 :J01_3_1 :J01_5_0 :J01_6_0" shape="213.60,10.40 226.40,10.40 226.84,8.18 227.40,7.40 228.18,6.84 229.18,6.51 230.40,6.40 230.40,-6.40 209.60,-6.40 209.60,6.40 211.82,6.84 212.60,7.40 213.16,8.18 213.49,9.18">
        <request index="0" response="0011000" foes="0011000" cont="0"/>
        <request index="1" response="1011000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0000000" cont="0"/>
        <request index="3" response="0000000" foes="1000011" cont="0"/>
        <request index="4" response="0000000" foes="1000011" cont="0"/>
        <request index="5" response="0000000" foes="0000000" cont="0"/>
        <request index="6" response="0011000" foes="0011010" cont="0"/>
    </junction>
    <junction id="J02" type="traffic_light" x="530.00" y="0.00" incLanes="J12_J02_0 J12_J02_1 J03_J02_0 J03_J02_1 F02S_J02_0 F02S_J02_1 J01_J02_0 J01_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_5_0 :J02_6_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_11_0" shape="523.60,10.40 536.40,10.40 536.84,8.18 537.40,7.40 538.18,6.84 539.18,6.51 540.40,6.40 540.40,-6.40 538.18,-6.84 537.40,-7.40 536.84,-8.18 536.51,-9.18 536.40,-10.40 523.60,-10.40 523.16,-8.18 522.60,-7.40 521.82,-6.84 520.82,-6.51 519.60,-6.40 519.60,6.40 521.82,6.84 522.60,7.40 523.16,8.18 523.49,9.18">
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
    <junction id="J03" type="traffic_light" x="710.00" y="0.00" incLanes="J13_J03_0 J13_J03_1 J04_J03_0 J04_J03_1 J02_J03_0 J02_J03_1" intLanes=":J03_0_0 :J03_1_0 :J03_2_0 :J03_3_0 :J03_3_1 :J03_5_0 :J03_6_0" shape="703.60,10.40 716.40,10.40 716.84,8.18 717.40,7.40 718.18,6.84 719.18,6.51 720.40,6.40 720.40,-6.40 699.60,-6.40 699.60,6.40 701.82,6.84 702.60,7.40 703.16,8.18 703.49,9.18">
        <request index="0" response="0011000" foes="0011000" cont="0"/>
        <request index="1" response="1011000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0000000" cont="0"/>
        <request index="3" response="0000000" foes="1000011" cont="0"/>
        <request index="4" response="0000000" foes="1000011" cont="0"/>
        <request index="5" response="0000000" foes="0000000" cont="0"/>
        <request index="6" response="0011000" foes="0011010" cont="0"/>
    </junction>
    <junction id="J04" type="traffic_light" x="970.00" y="0.00" incLanes="J14_J04_0 J14_J04_1 J05_J04_0 J05_J04_1 J03_J04_0 J03_J04_1" intLanes=":J04_0_0 :J04_1_0 :J04_2_0 :J04_3_0 :J04_3_1 :J04_5_0 :J04_6_0" shape="963.60,10.40 976.40,10.40 976.84,8.18 977.40,7.40 978.18,6.84 979.18,6.51 980.40,6.40 980.40,-6.40 959.60,-6.40 959.60,6.40 961.82,6.84 962.60,7.40 963.16,8.18 963.49,9.18">
        <request index="0" response="0011000" foes="0011000" cont="0"/>
        <request index="1" response="1011000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0000000" cont="0"/>
        <request index="3" response="0000000" foes="1000011" cont="0"/>
        <request index="4" response="0000000" foes="1000011" cont="0"/>
        <request index="5" response="0000000" foes="0000000" cont="0"/>
        <request index="6" response="0011000" foes="0011010" cont="0"/>
    </junction>
    <junction id="J05" type="traffic_light" x="1210.00" y="0.00" incLanes="J15_J05_0 J15_J05_1 F05E_J05_0 F05E_J05_1 F05S_J05_0 F05S_J05_1 J04_J05_0 J04_J05_1" intLanes=":J05_0_0 :J05_1_0 :J05_2_0 :J05_3_0 :J05_4_0 :J05_5_0 :J05_6_0 :J05_7_0 :J05_8_0 :J05_9_0 :J05_10_0 :J05_11_0" shape="1203.60,10.40 1216.40,10.40 1216.84,8.18 1217.40,7.40 1218.18,6.84 1219.18,6.51 1220.40,6.40 1220.40,-6.40 1218.18,-6.84 1217.40,-7.40 1216.84,-8.18 1216.51,-9.18 1216.40,-10.40 1203.60,-10.40 1203.16,-8.18 1202.60,-7.40 1201.82,-6.84 1200.82,-6.51 1199.60,-6.40 1199.60,6.40 1201.82,6.84 1202.60,7.40 1203.16,8.18 1203.49,9.18">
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
    <junction id="J10" type="traffic_light" x="0.00" y="250.00" incLanes="J20_J10_0 J20_J10_1 J11_J10_0 J11_J10_1 J11_J10_2 J00_J10_0 J00_J10_1 F10W_J10_0 F10W_J10_1 F10W_J10_2" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_4_1 :J10_6_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_11_0 :J10_11_1 :J10_13_0" shape="-6.40,263.60 6.40,263.60 6.84,261.38 7.40,260.60 8.18,260.04 9.18,259.71 10.40,259.60 10.40,240.40 8.18,239.96 7.40,239.40 6.84,238.62 6.51,237.62 6.40,236.40 -6.40,236.40 -6.84,238.62 -7.40,239.40 -8.18,239.96 -9.18,240.29 -10.40,240.40 -10.40,259.60 -8.18,260.04 -7.40,260.60 -6.84,261.38 -6.51,262.38">
        <request index="0"  response="00001000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110000110000" foes="11111000110000" cont="0"/>
        <request index="2"  response="10000101110000" foes="10000101110000" cont="0"/>
        <request index="3"  response="10000100000000" foes="00000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100000100" cont="0"/>
        <request index="7"  response="01100000000100" foes="01100000000000" cont="0"/>
        <request index="8"  response="01100001111000" foes="01100001111100" cont="0"/>
        <request index="9"  response="11100001000010" foes="11100001000010" cont="0"/>
        <request index="10" response="00000001000010" foes="00000000000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="13" response="00000000110000" foes="00001000110110" cont="0"/>
    </junction>
    <junction id="J11" type="traffic_light" x="220.00" y="250.00" incLanes="J21_J11_0 J21_J11_1 J12_J11_0 J12_J11_1 J12_J11_2 J01_J11_0 J01_J11_1 J10_J11_0 J10_J11_1 J10_J11_2" intLanes=":J11_0_0 :J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_4_1 :J11_6_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_11_0 :J11_11_1 :J11_13_0" shape="213.60,263.60 226.40,263.60 226.84,261.38 227.40,260.60 228.18,260.04 229.18,259.71 230.40,259.60 230.40,240.40 228.18,239.96 227.40,239.40 226.84,238.62 226.51,237.62 226.40,236.40 213.60,236.40 213.16,238.62 212.60,239.40 211.82,239.96 210.82,240.29 209.60,240.40 209.60,259.60 211.82,260.04 212.60,260.60 213.16,261.38 213.49,262.38">
        <request index="0"  response="00001000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110000110000" foes="11111000110000" cont="0"/>
        <request index="2"  response="10000101110000" foes="10000101110000" cont="0"/>
        <request index="3"  response="10000100000000" foes="00000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100000100" cont="0"/>
        <request index="7"  response="01100000000100" foes="01100000000000" cont="0"/>
        <request index="8"  response="01100001111000" foes="01100001111100" cont="0"/>
        <request index="9"  response="11100001000010" foes="11100001000010" cont="0"/>
        <request index="10" response="00000001000010" foes="00000000000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="13" response="00000000110000" foes="00001000110110" cont="0"/>
    </junction>
    <junction id="J12" type="traffic_light" x="530.00" y="250.00" incLanes="J22_J12_0 J22_J12_1 J13_J12_0 J13_J12_1 J13_J12_2 J02_J12_0 J02_J12_1 J11_J12_0 J11_J12_1 J11_J12_2" intLanes=":J12_0_0 :J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_6_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_11_0 :J12_11_1 :J12_13_0" shape="523.60,263.60 536.40,263.60 536.84,261.38 537.40,260.60 538.18,260.04 539.18,259.71 540.40,259.60 540.40,240.40 538.18,239.96 537.40,239.40 536.84,238.62 536.51,237.62 536.40,236.40 523.60,236.40 523.16,238.62 522.60,239.40 521.82,239.96 520.82,240.29 519.60,240.40 519.60,259.60 521.82,260.04 522.60,260.60 523.16,261.38 523.49,262.38">
        <request index="0"  response="00001000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110000110000" foes="11111000110000" cont="0"/>
        <request index="2"  response="10000101110000" foes="10000101110000" cont="0"/>
        <request index="3"  response="10000100000000" foes="00000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100000100" cont="0"/>
        <request index="7"  response="01100000000100" foes="01100000000000" cont="0"/>
        <request index="8"  response="01100001111000" foes="01100001111100" cont="0"/>
        <request index="9"  response="11100001000010" foes="11100001000010" cont="0"/>
        <request index="10" response="00000001000010" foes="00000000000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="13" response="00000000110000" foes="00001000110110" cont="0"/>
    </junction>
    <junction id="J13" type="traffic_light" x="710.00" y="250.00" incLanes="J23_J13_0 J23_J13_1 J14_J13_0 J14_J13_1 J14_J13_2 J03_J13_0 J03_J13_1 J12_J13_0 J12_J13_1 J12_J13_2" intLanes=":J13_0_0 :J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_4_1 :J13_6_0 :J13_7_0 :J13_8_0 :J13_9_0 :J13_10_0 :J13_11_0 :J13_11_1 :J13_13_0" shape="703.60,263.60 716.40,263.60 716.84,261.38 717.40,260.60 718.18,260.04 719.18,259.71 720.40,259.60 720.40,240.40 718.18,239.96 717.40,239.40 716.84,238.62 716.51,237.62 716.40,236.40 703.60,236.40 703.16,238.62 702.60,239.40 701.82,239.96 700.82,240.29 699.60,240.40 699.60,259.60 701.82,260.04 702.60,260.60 703.16,261.38 703.49,262.38">
        <request index="0"  response="00001000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110000110000" foes="11111000110000" cont="0"/>
        <request index="2"  response="10000101110000" foes="10000101110000" cont="0"/>
        <request index="3"  response="10000100000000" foes="00000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100000100" cont="0"/>
        <request index="7"  response="01100000000100" foes="01100000000000" cont="0"/>
        <request index="8"  response="01100001111000" foes="01100001111100" cont="0"/>
        <request index="9"  response="11100001000010" foes="11100001000010" cont="0"/>
        <request index="10" response="00000001000010" foes="00000000000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="13" response="00000000110000" foes="00001000110110" cont="0"/>
    </junction>
    <junction id="J14" type="traffic_light" x="970.00" y="250.00" incLanes="J24_J14_0 J24_J14_1 J15_J14_0 J15_J14_1 J15_J14_2 J04_J14_0 J04_J14_1 J13_J14_0 J13_J14_1 J13_J14_2" intLanes=":J14_0_0 :J14_1_0 :J14_2_0 :J14_3_0 :J14_4_0 :J14_4_1 :J14_6_0 :J14_7_0 :J14_8_0 :J14_9_0 :J14_10_0 :J14_11_0 :J14_11_1 :J14_13_0" shape="963.60,263.60 976.40,263.60 976.84,261.38 977.40,260.60 978.18,260.04 979.18,259.71 980.40,259.60 980.40,240.40 978.18,239.96 977.40,239.40 976.84,238.62 976.51,237.62 976.40,236.40 963.60,236.40 963.16,238.62 962.60,239.40 961.82,239.96 960.82,240.29 959.60,240.40 959.60,259.60 961.82,260.04 962.60,260.60 963.16,261.38 963.49,262.38">
        <request index="0"  response="00001000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110000110000" foes="11111000110000" cont="0"/>
        <request index="2"  response="10000101110000" foes="10000101110000" cont="0"/>
        <request index="3"  response="10000100000000" foes="00000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100000100" cont="0"/>
        <request index="7"  response="01100000000100" foes="01100000000000" cont="0"/>
        <request index="8"  response="01100001111000" foes="01100001111100" cont="0"/>
        <request index="9"  response="11100001000010" foes="11100001000010" cont="0"/>
        <request index="10" response="00000001000010" foes="00000000000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="13" response="00000000110000" foes="00001000110110" cont="0"/>
    </junction>
    <junction id="J15" type="traffic_light" x="1210.00" y="250.00" incLanes="J25_J15_0 J25_J15_1 F15E_J15_0 F15E_J15_1 F15E_J15_2 J05_J15_0 J05_J15_1 J14_J15_0 J14_J15_1 J14_J15_2" intLanes=":J15_0_0 :J15_1_0 :J15_2_0 :J15_3_0 :J15_4_0 :J15_4_1 :J15_6_0 :J15_7_0 :J15_8_0 :J15_9_0 :J15_10_0 :J15_11_0 :J15_11_1 :J15_13_0" shape="1203.60,263.60 1216.40,263.60 1216.84,261.38 1217.40,260.60 1218.18,260.04 1219.18,259.71 1220.40,259.60 1220.40,240.40 1218.18,239.96 1217.40,239.40 1216.84,238.62 1216.51,237.62 1216.40,236.40 1203.60,236.40 1203.16,238.62 1202.60,239.40 1201.82,239.96 1200.82,240.29 1199.60,240.40 1199.60,259.60 1201.82,260.04 1202.60,260.60 1203.16,261.38 1203.49,262.38">
        <request index="0"  response="00001000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110000110000" foes="11111000110000" cont="0"/>
        <request index="2"  response="10000101110000" foes="10000101110000" cont="0"/>
        <request index="3"  response="10000100000000" foes="00000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10000100000111" cont="0"/>
        <request index="6"  response="01100000000000" foes="01101100000100" cont="0"/>
        <request index="7"  response="01100000000100" foes="01100000000000" cont="0"/>
        <request index="8"  response="01100001111000" foes="01100001111100" cont="0"/>
        <request index="9"  response="11100001000010" foes="11100001000010" cont="0"/>
        <request index="10" response="00000001000010" foes="00000000000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000010" cont="0"/>
        <request index="13" response="00000000110000" foes="00001000110110" cont="0"/>
    </junction>
    <junction id="J20" type="traffic_light" x="0.00" y="450.00" incLanes="F20N_J20_0 F20N_J20_1 J21_J20_0 J21_J20_1 J10_J20_0 J10_J20_1 F20W_J20_0 F20W_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_2_0 :J20_3_0 :J20_4_0 :J20_5_0 :J20_6_0 :J20_7_0 :J20_8_0 :J20_9_0 :J20_10_0 :J20_11_0" shape="-6.40,460.40 6.40,460.40 6.84,458.18 7.40,457.40 8.18,456.84 9.18,456.51 10.40,456.40 10.40,443.60 8.18,443.16 7.40,442.60 6.84,441.82 6.51,440.82 6.40,439.60 -6.40,439.60 -6.84,441.82 -7.40,442.60 -8.18,443.16 -9.18,443.49 -10.40,443.60 -10.40,456.40 -8.18,456.84 -7.40,457.40 -6.84,458.18 -6.51,459.18">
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
    <junction id="J21" type="traffic_light" x="220.00" y="450.00" incLanes="J22_J21_0 J22_J21_1 J11_J21_0 J11_J21_1 J20_J21_0 J20_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_5_0 :J21_5_1" shape="230.40,456.40 230.40,443.60 228.18,443.16 227.40,442.60 226.84,441.82 226.51,440.82 226.40,439.60 213.60,439.60 213.16,441.82 212.60,442.60 211.82,443.16 210.82,443.49 209.60,443.60 209.60,456.40">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="1100000" foes="1101000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100010" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000000" cont="0"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="J22" type="traffic_light" x="530.00" y="450.00" incLanes="J23_J22_0 J23_J22_1 J12_J22_0 J12_J22_1 J21_J22_0 J21_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_5_0 :J22_5_1" shape="540.40,456.40 540.40,443.60 538.18,443.16 537.40,442.60 536.84,441.82 536.51,440.82 536.40,439.60 523.60,439.60 523.16,441.82 522.60,442.60 521.82,443.16 520.82,443.49 519.60,443.60 519.60,456.40">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="1100000" foes="1101000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100010" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000000" cont="0"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="J23" type="traffic_light" x="710.00" y="450.00" incLanes="F23N_J23_0 F23N_J23_1 J24_J23_0 J24_J23_1 J13_J23_0 J13_J23_1 J22_J23_0 J22_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_2_0 :J23_3_0 :J23_4_0 :J23_5_0 :J23_6_0 :J23_7_0 :J23_8_0 :J23_9_0 :J23_10_0 :J23_11_0" shape="703.60,460.40 716.40,460.40 716.84,458.18 717.40,457.40 718.18,456.84 719.18,456.51 720.40,456.40 720.40,443.60 718.18,443.16 717.40,442.60 716.84,441.82 716.51,440.82 716.40,439.60 703.60,439.60 703.16,441.82 702.60,442.60 701.82,443.16 700.82,443.49 699.60,443.60 699.60,456.40 701.82,456.84 702.60,457.40 703.16,458.18 703.49,459.18">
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
    <junction id="J24" type="traffic_light" x="970.00" y="450.00" incLanes="J25_J24_0 J25_J24_1 J14_J24_0 J14_J24_1 J23_J24_0 J23_J24_1" intLanes=":J24_0_0 :J24_1_0 :J24_2_0 :J24_3_0 :J24_4_0 :J24_5_0 :J24_5_1" shape="980.40,456.40 980.40,443.60 978.18,443.16 977.40,442.60 976.84,441.82 976.51,440.82 976.40,439.60 963.60,439.60 963.16,441.82 962.60,442.60 961.82,443.16 960.82,443.49 959.60,443.60 959.60,456.40">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="1100000" foes="1101000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100010" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000000" cont="0"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="J25" type="traffic_light" x="1210.00" y="450.00" incLanes="F25N_J25_0 F25N_J25_1 F25E_J25_0 F25E_J25_1 J15_J25_0 J15_J25_1 J24_J25_0 J24_J25_1" intLanes=":J25_0_0 :J25_1_0 :J25_2_0 :J25_3_0 :J25_4_0 :J25_5_0 :J25_6_0 :J25_7_0 :J25_8_0 :J25_9_0 :J25_10_0 :J25_11_0" shape="1203.60,460.40 1216.40,460.40 1216.84,458.18 1217.40,457.40 1218.18,456.84 1219.18,456.51 1220.40,456.40 1220.40,443.60 1218.18,443.16 1217.40,442.60 1216.84,441.82 1216.51,440.82 1216.40,439.60 1203.60,439.60 1203.16,441.82 1202.60,442.60 1201.82,443.16 1200.82,443.49 1199.60,443.60 1199.60,456.40 1201.82,456.84 1202.60,457.40 1203.16,458.18 1203.49,459.18">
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
    <connection from="F02S_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_6_0" tl="J02" linkIndex="6" dir="r" state="O"/>
    <connection from="F02S_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_7_0" tl="J02" linkIndex="7" dir="s" state="O"/>
    <connection from="F02S_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_8_0" tl="J02" linkIndex="8" dir="l" state="o"/>
    <connection from="F05E_J05" to="J05_J15" fromLane="0" toLane="0" via=":J05_3_0" tl="J05" linkIndex="3" dir="r" state="o"/>
    <connection from="F05E_J05" to="J05_J04" fromLane="0" toLane="0" via=":J05_4_0" tl="J05" linkIndex="4" dir="s" state="o"/>
    <connection from="F05E_J05" to="J05_F05S" fromLane="1" toLane="1" via=":J05_5_0" tl="J05" linkIndex="5" dir="l" state="o"/>
    <connection from="F05S_J05" to="J05_F05E" fromLane="0" toLane="0" via=":J05_6_0" tl="J05" linkIndex="6" dir="r" state="O"/>
    <connection from="F05S_J05" to="J05_J15" fromLane="0" toLane="0" via=":J05_7_0" tl="J05" linkIndex="7" dir="s" state="O"/>
    <connection from="F05S_J05" to="J05_J04" fromLane="1" toLane="1" via=":J05_8_0" tl="J05" linkIndex="8" dir="l" state="o"/>
    <connection from="F10W_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_10_0" tl="J10" linkIndex="10" dir="r" state="O"/>
    <connection from="F10W_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_11_0" tl="J10" linkIndex="11" dir="s" state="O"/>
    <connection from="F10W_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_11_1" tl="J10" linkIndex="12" dir="s" state="O"/>
    <connection from="F10W_J10" to="J10_J20" fromLane="2" toLane="1" via=":J10_13_0" tl="J10" linkIndex="13" dir="l" state="o"/>
    <connection from="F15E_J15" to="J15_J25" fromLane="0" toLane="0" via=":J15_3_0" tl="J15" linkIndex="3" dir="r" state="O"/>
    <connection from="F15E_J15" to="J15_J14" fromLane="0" toLane="0" via=":J15_4_0" tl="J15" linkIndex="4" dir="s" state="O"/>
    <connection from="F15E_J15" to="J15_J14" fromLane="1" toLane="1" via=":J15_4_1" tl="J15" linkIndex="5" dir="s" state="O"/>
    <connection from="F15E_J15" to="J15_J05" fromLane="2" toLane="1" via=":J15_6_0" tl="J15" linkIndex="6" dir="l" state="o"/>
    <connection from="F20N_J20" to="J20_F20W" fromLane="0" toLane="0" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="O"/>
    <connection from="F20N_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="O"/>
    <connection from="F20N_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_2_0" tl="J20" linkIndex="2" dir="l" state="o"/>
    <connection from="F20W_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_9_0" tl="J20" linkIndex="9" dir="r" state="o"/>
    <connection from="F20W_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_10_0" tl="J20" linkIndex="10" dir="s" state="o"/>
    <connection from="F20W_J20" to="J20_F20N" fromLane="1" toLane="1" via=":J20_11_0" tl="J20" linkIndex="11" dir="l" state="o"/>
    <connection from="F23N_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_0_0" tl="J23" linkIndex="0" dir="r" state="O"/>
    <connection from="F23N_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_1_0" tl="J23" linkIndex="1" dir="s" state="O"/>
    <connection from="F23N_J23" to="J23_J24" fromLane="1" toLane="1" via=":J23_2_0" tl="J23" linkIndex="2" dir="l" state="o"/>
    <connection from="F25E_J25" to="J25_F25N" fromLane="0" toLane="0" via=":J25_3_0" tl="J25" linkIndex="3" dir="r" state="o"/>
    <connection from="F25E_J25" to="J25_J24" fromLane="0" toLane="0" via=":J25_4_0" tl="J25" linkIndex="4" dir="s" state="o"/>
    <connection from="F25E_J25" to="J25_J15" fromLane="1" toLane="1" via=":J25_5_0" tl="J25" linkIndex="5" dir="l" state="o"/>
    <connection from="F25N_J25" to="J25_J24" fromLane="0" toLane="0" via=":J25_0_0" tl="J25" linkIndex="0" dir="r" state="O"/>
    <connection from="F25N_J25" to="J25_J15" fromLane="0" toLane="0" via=":J25_1_0" tl="J25" linkIndex="1" dir="s" state="O"/>
    <connection from="F25N_J25" to="J25_F25E" fromLane="1" toLane="1" via=":J25_2_0" tl="J25" linkIndex="2" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_5_0" tl="J01" linkIndex="5" dir="s" state="O"/>
    <connection from="J00_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_6_0" tl="J01" linkIndex="6" dir="l" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_7_0" tl="J10" linkIndex="7" dir="r" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_8_0" tl="J10" linkIndex="8" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_F10W" fromLane="1" toLane="2" via=":J10_9_0" tl="J10" linkIndex="9" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_3_0" tl="J00" linkIndex="3" dir="r" state="o"/>
    <connection from="J01_J00" to="J00_F00W" fromLane="0" toLane="0" via=":J00_4_0" tl="J00" linkIndex="4" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_F00S" fromLane="1" toLane="1" via=":J00_5_0" tl="J00" linkIndex="5" dir="l" state="o"/>
    <connection from="J01_J02" to="J02_F02S" fromLane="0" toLane="0" via=":J02_9_0" tl="J02" linkIndex="9" dir="r" state="o"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_10_0" tl="J02" linkIndex="10" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_11_0" tl="J02" linkIndex="11" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_7_0" tl="J11" linkIndex="7" dir="r" state="o"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_8_0" tl="J11" linkIndex="8" dir="s" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="1" toLane="2" via=":J11_9_0" tl="J11" linkIndex="9" dir="l" state="o"/>
    <connection from="J02_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_2_0" tl="J01" linkIndex="2" dir="r" state="O"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_3_0" tl="J01" linkIndex="3" dir="s" state="O"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_3_1" tl="J01" linkIndex="4" dir="s" state="O"/>
    <connection from="J02_J03" to="J03_J04" fromLane="0" toLane="0" via=":J03_5_0" tl="J03" linkIndex="5" dir="s" state="O"/>
    <connection from="J02_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_6_0" tl="J03" linkIndex="6" dir="l" state="o"/>
    <connection from="J02_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_7_0" tl="J12" linkIndex="7" dir="r" state="o"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_8_0" tl="J12" linkIndex="8" dir="s" state="o"/>
    <connection from="J02_J12" to="J12_J11" fromLane="1" toLane="2" via=":J12_9_0" tl="J12" linkIndex="9" dir="l" state="o"/>
    <connection from="J03_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_3_0" tl="J02" linkIndex="3" dir="r" state="o"/>
    <connection from="J03_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_4_0" tl="J02" linkIndex="4" dir="s" state="o"/>
    <connection from="J03_J02" to="J02_F02S" fromLane="1" toLane="1" via=":J02_5_0" tl="J02" linkIndex="5" dir="l" state="o"/>
    <connection from="J03_J04" to="J04_J05" fromLane="0" toLane="0" via=":J04_5_0" tl="J04" linkIndex="5" dir="s" state="O"/>
    <connection from="J03_J04" to="J04_J14" fromLane="1" toLane="1" via=":J04_6_0" tl="J04" linkIndex="6" dir="l" state="o"/>
    <connection from="J03_J13" to="J13_J14" fromLane="0" toLane="0" via=":J13_7_0" tl="J13" linkIndex="7" dir="r" state="o"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_8_0" tl="J13" linkIndex="8" dir="s" state="o"/>
    <connection from="J03_J13" to="J13_J12" fromLane="1" toLane="2" via=":J13_9_0" tl="J13" linkIndex="9" dir="l" state="o"/>
    <connection from="J04_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_2_0" tl="J03" linkIndex="2" dir="r" state="O"/>
    <connection from="J04_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_3_0" tl="J03" linkIndex="3" dir="s" state="O"/>
    <connection from="J04_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_3_1" tl="J03" linkIndex="4" dir="s" state="O"/>
    <connection from="J04_J05" to="J05_F05S" fromLane="0" toLane="0" via=":J05_9_0" tl="J05" linkIndex="9" dir="r" state="o"/>
    <connection from="J04_J05" to="J05_F05E" fromLane="0" toLane="0" via=":J05_10_0" tl="J05" linkIndex="10" dir="s" state="o"/>
    <connection from="J04_J05" to="J05_J15" fromLane="1" toLane="1" via=":J05_11_0" tl="J05" linkIndex="11" dir="l" state="o"/>
    <connection from="J04_J14" to="J14_J15" fromLane="0" toLane="0" via=":J14_7_0" tl="J14" linkIndex="7" dir="r" state="o"/>
    <connection from="J04_J14" to="J14_J24" fromLane="0" toLane="0" via=":J14_8_0" tl="J14" linkIndex="8" dir="s" state="o"/>
    <connection from="J04_J14" to="J14_J13" fromLane="1" toLane="2" via=":J14_9_0" tl="J14" linkIndex="9" dir="l" state="o"/>
    <connection from="J05_J04" to="J04_J14" fromLane="0" toLane="0" via=":J04_2_0" tl="J04" linkIndex="2" dir="r" state="O"/>
    <connection from="J05_J04" to="J04_J03" fromLane="0" toLane="0" via=":J04_3_0" tl="J04" linkIndex="3" dir="s" state="O"/>
    <connection from="J05_J04" to="J04_J03" fromLane="1" toLane="1" via=":J04_3_1" tl="J04" linkIndex="4" dir="s" state="O"/>
    <connection from="J05_J15" to="J15_F15E" fromLane="0" toLane="0" via=":J15_7_0" tl="J15" linkIndex="7" dir="r" state="o"/>
    <connection from="J05_J15" to="J15_J25" fromLane="0" toLane="0" via=":J15_8_0" tl="J15" linkIndex="8" dir="s" state="o"/>
    <connection from="J05_J15" to="J15_J14" fromLane="1" toLane="2" via=":J15_9_0" tl="J15" linkIndex="9" dir="l" state="o"/>
    <connection from="J10_J00" to="J00_F00W" fromLane="0" toLane="0" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="O"/>
    <connection from="J10_J00" to="J00_F00S" fromLane="0" toLane="0" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="O"/>
    <connection from="J10_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_2_0" tl="J00" linkIndex="2" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_10_0" tl="J11" linkIndex="10" dir="r" state="O"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_11_0" tl="J11" linkIndex="11" dir="s" state="O"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_11_1" tl="J11" linkIndex="12" dir="s" state="O"/>
    <connection from="J10_J11" to="J11_J21" fromLane="2" toLane="1" via=":J11_13_0" tl="J11" linkIndex="13" dir="l" state="o"/>
    <connection from="J10_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_6_0" tl="J20" linkIndex="6" dir="r" state="O"/>
    <connection from="J10_J20" to="J20_F20N" fromLane="0" toLane="0" via=":J20_7_0" tl="J20" linkIndex="7" dir="s" state="O"/>
    <connection from="J10_J20" to="J20_F20W" fromLane="1" toLane="1" via=":J20_8_0" tl="J20" linkIndex="8" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_0_0" tl="J01" linkIndex="0" dir="r" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_1_0" tl="J01" linkIndex="1" dir="l" state="o"/>
    <connection from="J11_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_3_0" tl="J10" linkIndex="3" dir="r" state="O"/>
    <connection from="J11_J10" to="J10_F10W" fromLane="0" toLane="0" via=":J10_4_0" tl="J10" linkIndex="4" dir="s" state="O"/>
    <connection from="J11_J10" to="J10_F10W" fromLane="1" toLane="1" via=":J10_4_1" tl="J10" linkIndex="5" dir="s" state="O"/>
    <connection from="J11_J10" to="J10_J00" fromLane="2" toLane="1" via=":J10_6_0" tl="J10" linkIndex="6" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_10_0" tl="J12" linkIndex="10" dir="r" state="O"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_11_0" tl="J12" linkIndex="11" dir="s" state="O"/>
    <connection from="J11_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_11_1" tl="J12" linkIndex="12" dir="s" state="O"/>
    <connection from="J11_J12" to="J12_J22" fromLane="2" toLane="1" via=":J12_13_0" tl="J12" linkIndex="13" dir="l" state="o"/>
    <connection from="J11_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_2_0" tl="J21" linkIndex="2" dir="r" state="o"/>
    <connection from="J11_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_3_0" tl="J21" linkIndex="3" dir="l" state="o"/>
    <connection from="J12_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="O"/>
    <connection from="J12_J02" to="J02_F02S" fromLane="0" toLane="0" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="O"/>
    <connection from="J12_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_2_0" tl="J02" linkIndex="2" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_3_0" tl="J11" linkIndex="3" dir="r" state="O"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_4_0" tl="J11" linkIndex="4" dir="s" state="O"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_4_1" tl="J11" linkIndex="5" dir="s" state="O"/>
    <connection from="J12_J11" to="J11_J01" fromLane="2" toLane="1" via=":J11_6_0" tl="J11" linkIndex="6" dir="l" state="o"/>
    <connection from="J12_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_10_0" tl="J13" linkIndex="10" dir="r" state="O"/>
    <connection from="J12_J13" to="J13_J14" fromLane="0" toLane="0" via=":J13_11_0" tl="J13" linkIndex="11" dir="s" state="O"/>
    <connection from="J12_J13" to="J13_J14" fromLane="1" toLane="1" via=":J13_11_1" tl="J13" linkIndex="12" dir="s" state="O"/>
    <connection from="J12_J13" to="J13_J23" fromLane="2" toLane="1" via=":J13_13_0" tl="J13" linkIndex="13" dir="l" state="o"/>
    <connection from="J12_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_2_0" tl="J22" linkIndex="2" dir="r" state="o"/>
    <connection from="J12_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_3_0" tl="J22" linkIndex="3" dir="l" state="o"/>
    <connection from="J13_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_0_0" tl="J03" linkIndex="0" dir="r" state="o"/>
    <connection from="J13_J03" to="J03_J04" fromLane="1" toLane="1" via=":J03_1_0" tl="J03" linkIndex="1" dir="l" state="o"/>
    <connection from="J13_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_3_0" tl="J12" linkIndex="3" dir="r" state="O"/>
    <connection from="J13_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_4_0" tl="J12" linkIndex="4" dir="s" state="O"/>
    <connection from="J13_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_4_1" tl="J12" linkIndex="5" dir="s" state="O"/>
    <connection from="J13_J12" to="J12_J02" fromLane="2" toLane="1" via=":J12_6_0" tl="J12" linkIndex="6" dir="l" state="o"/>
    <connection from="J13_J14" to="J14_J04" fromLane="0" toLane="0" via=":J14_10_0" tl="J14" linkIndex="10" dir="r" state="O"/>
    <connection from="J13_J14" to="J14_J15" fromLane="0" toLane="0" via=":J14_11_0" tl="J14" linkIndex="11" dir="s" state="O"/>
    <connection from="J13_J14" to="J14_J15" fromLane="1" toLane="1" via=":J14_11_1" tl="J14" linkIndex="12" dir="s" state="O"/>
    <connection from="J13_J14" to="J14_J24" fromLane="2" toLane="1" via=":J14_13_0" tl="J14" linkIndex="13" dir="l" state="o"/>
    <connection from="J13_J23" to="J23_J24" fromLane="0" toLane="0" via=":J23_6_0" tl="J23" linkIndex="6" dir="r" state="O"/>
    <connection from="J13_J23" to="J23_F23N" fromLane="0" toLane="0" via=":J23_7_0" tl="J23" linkIndex="7" dir="s" state="O"/>
    <connection from="J13_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_8_0" tl="J23" linkIndex="8" dir="l" state="o"/>
    <connection from="J14_J04" to="J04_J03" fromLane="0" toLane="0" via=":J04_0_0" tl="J04" linkIndex="0" dir="r" state="o"/>
    <connection from="J14_J04" to="J04_J05" fromLane="1" toLane="1" via=":J04_1_0" tl="J04" linkIndex="1" dir="l" state="o"/>
    <connection from="J14_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_3_0" tl="J13" linkIndex="3" dir="r" state="O"/>
    <connection from="J14_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_4_0" tl="J13" linkIndex="4" dir="s" state="O"/>
    <connection from="J14_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_4_1" tl="J13" linkIndex="5" dir="s" state="O"/>
    <connection from="J14_J13" to="J13_J03" fromLane="2" toLane="1" via=":J13_6_0" tl="J13" linkIndex="6" dir="l" state="o"/>
    <connection from="J14_J15" to="J15_J05" fromLane="0" toLane="0" via=":J15_10_0" tl="J15" linkIndex="10" dir="r" state="O"/>
    <connection from="J14_J15" to="J15_F15E" fromLane="0" toLane="0" via=":J15_11_0" tl="J15" linkIndex="11" dir="s" state="O"/>
    <connection from="J14_J15" to="J15_F15E" fromLane="1" toLane="1" via=":J15_11_1" tl="J15" linkIndex="12" dir="s" state="O"/>
    <connection from="J14_J15" to="J15_J25" fromLane="2" toLane="1" via=":J15_13_0" tl="J15" linkIndex="13" dir="l" state="o"/>
    <connection from="J14_J24" to="J24_J25" fromLane="0" toLane="0" via=":J24_2_0" tl="J24" linkIndex="2" dir="r" state="o"/>
    <connection from="J14_J24" to="J24_J23" fromLane="1" toLane="1" via=":J24_3_0" tl="J24" linkIndex="3" dir="l" state="o"/>
    <connection from="J15_J05" to="J05_J04" fromLane="0" toLane="0" via=":J05_0_0" tl="J05" linkIndex="0" dir="r" state="O"/>
    <connection from="J15_J05" to="J05_F05S" fromLane="0" toLane="0" via=":J05_1_0" tl="J05" linkIndex="1" dir="s" state="O"/>
    <connection from="J15_J05" to="J05_F05E" fromLane="1" toLane="1" via=":J05_2_0" tl="J05" linkIndex="2" dir="l" state="o"/>
    <connection from="J15_J14" to="J14_J24" fromLane="0" toLane="0" via=":J14_3_0" tl="J14" linkIndex="3" dir="r" state="O"/>
    <connection from="J15_J14" to="J14_J13" fromLane="0" toLane="0" via=":J14_4_0" tl="J14" linkIndex="4" dir="s" state="O"/>
    <connection from="J15_J14" to="J14_J13" fromLane="1" toLane="1" via=":J14_4_1" tl="J14" linkIndex="5" dir="s" state="O"/>
    <connection from="J15_J14" to="J14_J04" fromLane="2" toLane="1" via=":J14_6_0" tl="J14" linkIndex="6" dir="l" state="o"/>
    <connection from="J15_J25" to="J25_F25E" fromLane="0" toLane="0" via=":J25_6_0" tl="J25" linkIndex="6" dir="r" state="O"/>
    <connection from="J15_J25" to="J25_F25N" fromLane="0" toLane="0" via=":J25_7_0" tl="J25" linkIndex="7" dir="s" state="O"/>
    <connection from="J15_J25" to="J25_J24" fromLane="1" toLane="1" via=":J25_8_0" tl="J25" linkIndex="8" dir="l" state="o"/>
    <connection from="J20_J10" to="J10_F10W" fromLane="0" toLane="0" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_J11" fromLane="1" toLane="2" via=":J10_2_0" tl="J10" linkIndex="2" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_4_0" tl="J21" linkIndex="4" dir="r" state="O"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_5_0" tl="J21" linkIndex="5" dir="s" state="O"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_5_1" tl="J21" linkIndex="6" dir="s" state="O"/>
    <connection from="J21_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_0_0" tl="J11" linkIndex="0" dir="r" state="o"/>
    <connection from="J21_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_1_0" tl="J11" linkIndex="1" dir="s" state="o"/>
    <connection from="J21_J11" to="J11_J12" fromLane="1" toLane="2" via=":J11_2_0" tl="J11" linkIndex="2" dir="l" state="o"/>
    <connection from="J21_J20" to="J20_F20N" fromLane="0" toLane="0" via=":J20_3_0" tl="J20" linkIndex="3" dir="r" state="o"/>
    <connection from="J21_J20" to="J20_F20W" fromLane="0" toLane="0" via=":J20_4_0" tl="J20" linkIndex="4" dir="s" state="o"/>
    <connection from="J21_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_5_0" tl="J20" linkIndex="5" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_4_0" tl="J22" linkIndex="4" dir="r" state="O"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_5_0" tl="J22" linkIndex="5" dir="s" state="O"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_5_1" tl="J22" linkIndex="6" dir="s" state="O"/>
    <connection from="J22_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_0_0" tl="J12" linkIndex="0" dir="r" state="o"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_1_0" tl="J12" linkIndex="1" dir="s" state="o"/>
    <connection from="J22_J12" to="J12_J13" fromLane="1" toLane="2" via=":J12_2_0" tl="J12" linkIndex="2" dir="l" state="o"/>
    <connection from="J22_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_0_0" tl="J21" linkIndex="0" dir="s" state="O"/>
    <connection from="J22_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_1_0" tl="J21" linkIndex="1" dir="l" state="o"/>
    <connection from="J22_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_9_0" tl="J23" linkIndex="9" dir="r" state="o"/>
    <connection from="J22_J23" to="J23_J24" fromLane="0" toLane="0" via=":J23_10_0" tl="J23" linkIndex="10" dir="s" state="o"/>
    <connection from="J22_J23" to="J23_F23N" fromLane="1" toLane="1" via=":J23_11_0" tl="J23" linkIndex="11" dir="l" state="o"/>
    <connection from="J23_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_0_0" tl="J13" linkIndex="0" dir="r" state="o"/>
    <connection from="J23_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_1_0" tl="J13" linkIndex="1" dir="s" state="o"/>
    <connection from="J23_J13" to="J13_J14" fromLane="1" toLane="2" via=":J13_2_0" tl="J13" linkIndex="2" dir="l" state="o"/>
    <connection from="J23_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_0_0" tl="J22" linkIndex="0" dir="s" state="O"/>
    <connection from="J23_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_1_0" tl="J22" linkIndex="1" dir="l" state="o"/>
    <connection from="J23_J24" to="J24_J14" fromLane="0" toLane="0" via=":J24_4_0" tl="J24" linkIndex="4" dir="r" state="O"/>
    <connection from="J23_J24" to="J24_J25" fromLane="0" toLane="0" via=":J24_5_0" tl="J24" linkIndex="5" dir="s" state="O"/>
    <connection from="J23_J24" to="J24_J25" fromLane="1" toLane="1" via=":J24_5_1" tl="J24" linkIndex="6" dir="s" state="O"/>
    <connection from="J24_J14" to="J14_J13" fromLane="0" toLane="0" via=":J14_0_0" tl="J14" linkIndex="0" dir="r" state="o"/>
    <connection from="J24_J14" to="J14_J04" fromLane="0" toLane="0" via=":J14_1_0" tl="J14" linkIndex="1" dir="s" state="o"/>
    <connection from="J24_J14" to="J14_J15" fromLane="1" toLane="2" via=":J14_2_0" tl="J14" linkIndex="2" dir="l" state="o"/>
    <connection from="J24_J23" to="J23_F23N" fromLane="0" toLane="0" via=":J23_3_0" tl="J23" linkIndex="3" dir="r" state="o"/>
    <connection from="J24_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_4_0" tl="J23" linkIndex="4" dir="s" state="o"/>
    <connection from="J24_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_5_0" tl="J23" linkIndex="5" dir="l" state="o"/>
    <connection from="J24_J25" to="J25_J15" fromLane="0" toLane="0" via=":J25_9_0" tl="J25" linkIndex="9" dir="r" state="o"/>
    <connection from="J24_J25" to="J25_F25E" fromLane="0" toLane="0" via=":J25_10_0" tl="J25" linkIndex="10" dir="s" state="o"/>
    <connection from="J24_J25" to="J25_F25N" fromLane="1" toLane="1" via=":J25_11_0" tl="J25" linkIndex="11" dir="l" state="o"/>
    <connection from="J25_J15" to="J15_J14" fromLane="0" toLane="0" via=":J15_0_0" tl="J15" linkIndex="0" dir="r" state="o"/>
    <connection from="J25_J15" to="J15_J05" fromLane="0" toLane="0" via=":J15_1_0" tl="J15" linkIndex="1" dir="s" state="o"/>
    <connection from="J25_J15" to="J15_F15E" fromLane="1" toLane="2" via=":J15_2_0" tl="J15" linkIndex="2" dir="l" state="o"/>
    <connection from="J25_J24" to="J24_J23" fromLane="0" toLane="0" via=":J24_0_0" tl="J24" linkIndex="0" dir="s" state="O"/>
    <connection from="J25_J24" to="J24_J14" fromLane="1" toLane="1" via=":J24_1_0" tl="J24" linkIndex="1" dir="l" state="o"/>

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
    <connection from=":J01_1" to="J01_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_2" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_3" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_3" to="J01_J00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_6" to="J01_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_F02S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_3" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_4" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_F02S" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_6" to="J02_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_7" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_8" to="J02_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_9" to="J02_F02S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_10" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_0" to="J03_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_1" to="J03_J04" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_2" to="J03_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_3" to="J03_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_3" to="J03_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_J04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_6" to="J03_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J04_0" to="J04_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J04_1" to="J04_J05" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J04_2" to="J04_J14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J04_3" to="J04_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J04_3" to="J04_J03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J04_5" to="J04_J05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J04_6" to="J04_J14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J05_0" to="J05_J04" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J05_1" to="J05_F05S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J05_2" to="J05_F05E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J05_3" to="J05_J15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J05_4" to="J05_J04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J05_5" to="J05_F05S" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J05_6" to="J05_F05E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J05_7" to="J05_J15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J05_8" to="J05_J04" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J05_9" to="J05_F05S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J05_10" to="J05_F05E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J05_11" to="J05_J15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_F10W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_2" to="J10_J11" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J10_3" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_4" to="J10_F10W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_4" to="J10_F10W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_6" to="J10_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_7" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_8" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_9" to="J10_F10W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J10_10" to="J10_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_11" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_13" to="J10_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_1" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J12" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J11_3" to="J11_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_4" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_4" to="J11_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_6" to="J11_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_7" to="J11_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_8" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_9" to="J11_J10" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J11_10" to="J11_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_11" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_13" to="J11_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_1" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J13" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_4" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_4" to="J12_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_6" to="J12_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_7" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_8" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_9" to="J12_J11" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J12_10" to="J12_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_11" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_0" to="J13_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_1" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J14" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J13_3" to="J13_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_4" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_4" to="J13_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_6" to="J13_J03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_7" to="J13_J14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_8" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_9" to="J13_J12" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J13_10" to="J13_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_11" to="J13_J14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_11" to="J13_J14" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_13" to="J13_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J14_0" to="J14_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J14_1" to="J14_J04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J14_2" to="J14_J15" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J14_3" to="J14_J24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J14_4" to="J14_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J14_4" to="J14_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J14_6" to="J14_J04" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J14_7" to="J14_J15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J14_8" to="J14_J24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J14_9" to="J14_J13" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J14_10" to="J14_J04" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J14_11" to="J14_J15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J14_11" to="J14_J15" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J14_13" to="J14_J24" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J15_0" to="J15_J14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J15_1" to="J15_J05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J15_2" to="J15_F15E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J15_3" to="J15_J25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J15_4" to="J15_J14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J15_4" to="J15_J14" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J15_6" to="J15_J05" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J15_7" to="J15_F15E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J15_8" to="J15_J25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J15_9" to="J15_J14" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J15_10" to="J15_J05" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J15_11" to="J15_F15E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J15_11" to="J15_F15E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J15_13" to="J15_J25" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_F20W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_3" to="J20_F20N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_4" to="J20_F20W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_5" to="J20_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_6" to="J20_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_7" to="J20_F20N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_8" to="J20_F20W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_9" to="J20_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_10" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_11" to="J20_F20N" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_1" to="J21_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_2" to="J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_3" to="J21_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_4" to="J21_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_5" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_5" to="J21_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_0" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_1" to="J22_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_2" to="J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_3" to="J22_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_4" to="J22_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_5" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_0" to="J23_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_1" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_2" to="J23_J24" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_3" to="J23_F23N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_4" to="J23_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_5" to="J23_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_6" to="J23_J24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_7" to="J23_F23N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_8" to="J23_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_9" to="J23_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_10" to="J23_J24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_11" to="J23_F23N" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J24_0" to="J24_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J24_1" to="J24_J14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J24_2" to="J24_J25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J24_3" to="J24_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J24_4" to="J24_J14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J24_5" to="J24_J25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J24_5" to="J24_J25" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J25_0" to="J25_J24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J25_1" to="J25_J15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J25_2" to="J25_F25E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J25_3" to="J25_F25N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J25_4" to="J25_J24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J25_5" to="J25_J15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J25_6" to="J25_F25E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J25_7" to="J25_F25N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J25_8" to="J25_J24" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J25_9" to="J25_J15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J25_10" to="J25_F25E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J25_11" to="J25_F25N" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
