<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T14:47:41.941181+00:00 by Eclipse SUMO netconvert 1.29.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="/work/main/.venv/lib/python3.11/site-packages/sumo/tools/game/bs3d/bs.net.xml"/>
    </input>

    <output>
        <output-file value="bscut_541,509,801,769.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <edge_removal>
        <keep-edges.in-boundary value="541,509,801,769"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="0"/>
        <junctions.limit-turn-speed value="-1.00"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604099.60,-5792153.74" convBoundary="283.05,460.99,903.77,865.03" origBoundary="10.525796,52.269679,10.549189,52.288860" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":1356130728_0" function="internal">
        <lane id=":1356130728_0_0" index="0" allow="delivery" speed="9.72" length="5.07" shape="590.13,617.44 590.28,618.84 590.83,619.87 591.76,620.53 593.07,620.83"/>
    </edge>
    <edge id=":1356130728_1" function="internal">
        <lane id=":1356130728_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="590.13,617.44 589.30,618.62 588.49,619.00 587.70,618.58 586.93,617.36"/>
    </edge>
    <edge id=":1356130728_2" function="internal">
        <lane id=":1356130728_2_0" index="0" allow="delivery" speed="9.72" length="5.00" shape="583.76,620.39 585.12,620.23 586.10,619.67 586.70,618.71 586.93,617.36"/>
    </edge>
    <edge id=":1356130728_3" function="internal">
        <lane id=":1356130728_3_0" index="0" speed="13.89" length="9.25" shape="583.76,620.39 593.07,620.83"/>
        <lane id=":1356130728_3_1" index="1" speed="13.89" length="9.25" shape="583.68,623.59 592.84,624.02"/>
    </edge>
    <edge id=":1356130749_0" function="internal">
        <lane id=":1356130749_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="590.71,579.41 591.57,578.25 592.39,577.89 593.17,578.33 593.91,579.57"/>
    </edge>
    <edge id=":1356130757_0" function="internal">
        <lane id=":1356130757_0_0" index="0" allow="pedestrian" speed="8.33" length="5.03" shape="546.00,571.83 545.77,570.46 545.16,569.51 544.16,568.97 542.79,568.84"/>
    </edge>
    <edge id=":1356130757_1" function="internal">
        <lane id=":1356130757_1_0" index="0" speed="8.33" length="9.42" shape="546.00,571.83 545.72,562.41"/>
    </edge>
    <edge id=":1356130757_2" function="internal">
        <lane id=":1356130757_2_0" index="0" speed="8.33" length="1.44" shape="546.00,571.83 546.77,570.61"/>
    </edge>
    <edge id=":1356130757_9" function="internal">
        <lane id=":1356130757_9_0" index="0" speed="8.33" length="3.23" shape="546.77,570.61 547.56,570.19 548.37,570.57 549.19,571.75"/>
    </edge>
    <edge id=":1356130757_3" function="internal">
        <lane id=":1356130757_3_0" index="0" speed="8.33" length="9.45" shape="548.92,562.30 549.19,571.75"/>
    </edge>
    <edge id=":1356130757_4" function="internal">
        <lane id=":1356130757_4_0" index="0" allow="pedestrian" speed="8.33" length="3.27" shape="548.92,562.30 548.62,565.05 548.37,565.49"/>
    </edge>
    <edge id=":1356130757_5" function="internal">
        <lane id=":1356130757_5_0" index="0" speed="8.33" length="1.44" shape="548.92,562.30 548.16,563.53"/>
    </edge>
    <edge id=":1356130757_10" function="internal">
        <lane id=":1356130757_10_0" index="0" allow="pedestrian" speed="8.33" length="6.92" shape="548.37,565.49 547.49,567.06 545.55,568.32 542.79,568.84"/>
    </edge>
    <edge id=":1356130757_11" function="internal">
        <lane id=":1356130757_11_0" index="0" speed="8.33" length="3.23" shape="548.16,563.53 547.38,563.96 546.56,563.59 545.72,562.41"/>
    </edge>
    <edge id=":1356130757_6" function="internal">
        <lane id=":1356130757_6_0" index="0" allow="pedestrian" speed="8.33" length="5.07" shape="542.64,565.64 544.03,565.38 545.00,564.76 545.57,563.77 545.72,562.41"/>
    </edge>
    <edge id=":1356130757_7" function="internal">
        <lane id=":1356130757_7_0" index="0" allow="pedestrian" speed="8.33" length="10.27" shape="542.64,565.64 545.45,565.91 547.48,567.02 548.73,568.97 549.19,571.75"/>
    </edge>
    <edge id=":1356130757_8" function="internal">
        <lane id=":1356130757_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="542.64,565.64 543.88,566.38 544.31,567.16 543.95,567.98 542.79,568.84"/>
    </edge>
    <edge id=":1356130762_0" function="internal">
        <lane id=":1356130762_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="529.49,569.53 528.25,568.80 527.80,568.02 528.16,567.20 529.31,566.33"/>
    </edge>
    <edge id=":1356130767_0" function="internal">
        <lane id=":1356130767_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="650.75,563.76 649.85,562.63 649.70,561.75 650.32,561.11 651.71,560.70"/>
    </edge>
    <edge id=":1356130769_0" function="internal">
        <lane id=":1356130769_0_0" index="0" allow="delivery" speed="9.72" length="5.18" shape="684.31,570.91 685.76,571.17 686.94,570.94 687.85,570.23 688.49,569.03"/>
    </edge>
    <edge id=":1356130769_1" function="internal">
        <lane id=":1356130769_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="684.31,570.91 685.22,572.03 685.36,572.92 684.74,573.56 683.36,573.97"/>
    </edge>
    <edge id=":1356130769_2" function="internal">
        <lane id=":1356130769_2_0" index="0" allow="delivery" speed="9.72" length="5.06" shape="685.29,577.90 685.58,576.53 685.36,575.42 684.61,574.57 683.36,573.97"/>
    </edge>
    <edge id=":1356130769_3" function="internal">
        <lane id=":1356130769_3_0" index="0" speed="13.89" length="9.44" shape="685.29,577.90 688.49,569.03"/>
        <lane id=":1356130769_3_1" index="1" speed="13.89" length="9.44" shape="688.30,579.00 691.51,570.10"/>
    </edge>
    <edge id=":1367507446_0" function="internal">
        <lane id=":1367507446_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="588.24,674.17 589.47,674.92 589.90,675.71 589.53,676.52 588.36,677.37"/>
    </edge>
    <edge id=":1367507447_0" function="internal">
        <lane id=":1367507447_0_0" index="0" speed="8.33" length="9.40" shape="549.28,681.96 548.91,672.57"/>
    </edge>
    <edge id=":1367507447_1" function="internal">
        <lane id=":1367507447_1_0" index="0" allow="delivery" speed="6.95" length="3.27" shape="549.28,681.96 549.56,679.19 549.79,678.77"/>
    </edge>
    <edge id=":1367507447_2" function="internal">
        <lane id=":1367507447_2_0" index="0" speed="8.33" length="1.44" shape="549.28,681.96 550.03,680.73"/>
    </edge>
    <edge id=":1367507447_9" function="internal">
        <lane id=":1367507447_9_0" index="0" allow="delivery" speed="6.95" length="6.90" shape="549.79,678.77 550.67,677.18 552.59,675.92 555.33,675.42"/>
    </edge>
    <edge id=":1367507447_10" function="internal">
        <lane id=":1367507447_10_0" index="0" speed="8.33" length="3.23" shape="550.03,680.73 550.81,680.30 551.63,680.67 552.47,681.84"/>
    </edge>
    <edge id=":1367507447_3" function="internal">
        <lane id=":1367507447_3_0" index="0" allow="delivery" speed="6.95" length="5.00" shape="555.45,678.62 554.10,678.87 553.16,679.48 552.61,680.47 552.47,681.84"/>
    </edge>
    <edge id=":1367507447_4" function="internal">
        <lane id=":1367507447_4_0" index="0" allow="delivery" speed="6.95" length="10.16" shape="555.45,678.62 552.68,678.33 550.67,677.23 549.41,675.31 548.91,672.57"/>
    </edge>
    <edge id=":1367507447_5" function="internal">
        <lane id=":1367507447_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="555.45,678.62 554.22,677.87 553.79,677.08 554.16,676.27 555.33,675.42"/>
    </edge>
    <edge id=":1367507447_6" function="internal">
        <lane id=":1367507447_6_0" index="0" allow="delivery" speed="6.95" length="5.01" shape="552.10,672.45 552.35,673.79 552.97,674.74 553.96,675.28 555.33,675.42"/>
    </edge>
    <edge id=":1367507447_7" function="internal">
        <lane id=":1367507447_7_0" index="0" speed="8.33" length="9.40" shape="552.10,672.45 552.47,681.84"/>
    </edge>
    <edge id=":1367507447_8" function="internal">
        <lane id=":1367507447_8_0" index="0" speed="8.33" length="1.44" shape="552.10,672.45 551.35,673.68"/>
    </edge>
    <edge id=":1367507447_11" function="internal">
        <lane id=":1367507447_11_0" index="0" speed="8.33" length="3.23" shape="551.35,673.68 550.57,674.11 549.75,673.74 548.91,672.57"/>
    </edge>
    <edge id=":1778997184_0" function="internal">
        <lane id=":1778997184_0_0" index="0" speed="13.89" length="0.29" shape="698.97,584.05 698.87,584.34"/>
        <lane id=":1778997184_0_1" index="1" speed="13.89" length="0.29" shape="695.92,583.06 695.84,583.31"/>
    </edge>
    <edge id=":1778997188_0" function="internal">
        <lane id=":1778997188_0_0" index="0" speed="13.89" length="0.27" shape="752.49,676.28 752.28,676.20"/>
        <lane id=":1778997188_0_1" index="1" speed="13.89" length="0.27" shape="753.60,673.28 753.31,673.17"/>
    </edge>
    <edge id=":1835408176_0" function="internal">
        <lane id=":1835408176_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="564.72,803.94 563.51,803.17 563.09,802.37 563.47,801.57 564.66,800.74"/>
    </edge>
    <edge id=":26154200_0" function="internal">
        <lane id=":26154200_0_0" index="0" speed="11.11" length="9.04" shape="700.13,536.55 700.65,534.09 700.21,532.13 698.84,530.67 696.51,529.71"/>
    </edge>
    <edge id=":26154200_1" function="internal">
        <lane id=":26154200_1_0" index="0" speed="13.89" length="11.24" shape="700.13,536.55 703.93,525.99"/>
        <lane id=":26154200_1_1" index="1" speed="13.89" length="11.24" shape="703.14,537.64 706.94,527.06"/>
    </edge>
    <edge id=":264778809_0" function="internal">
        <lane id=":264778809_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="542.58,473.05 541.41,472.21 541.03,471.40 541.45,470.61 542.68,469.85"/>
    </edge>
    <edge id=":264778811_0" function="internal">
        <lane id=":264778811_0_0" index="0" speed="8.33" length="9.34" shape="590.48,520.14 581.15,519.76"/>
    </edge>
    <edge id=":264778811_1" function="internal">
        <lane id=":264778811_1_0" index="0" allow="delivery" speed="6.95" length="7.75" shape="590.48,520.14 587.74,519.78 585.81,519.09 584.69,518.05 584.38,516.67"/>
    </edge>
    <edge id=":264778811_2" function="internal">
        <lane id=":264778811_2_0" index="0" allow="delivery" speed="6.95" length="7.73" shape="587.57,516.86 587.10,518.18 585.88,519.10 583.89,519.63 581.15,519.76"/>
    </edge>
    <edge id=":264778811_3" function="internal">
        <lane id=":264778811_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="587.57,516.86 586.70,518.01 585.88,518.36 585.11,517.92 584.38,516.67"/>
    </edge>
    <edge id=":276419026_0" function="internal">
        <lane id=":276419026_0_0" index="0" speed="8.33" length="11.05" shape="544.44,524.85 543.89,513.81"/>
    </edge>
    <edge id=":276419026_1" function="internal">
        <lane id=":276419026_1_0" index="0" speed="8.33" length="4.67" shape="544.44,524.85 545.20,523.62 545.98,523.20 546.80,523.57 547.64,524.74"/>
    </edge>
    <edge id=":276419026_2" function="internal">
        <lane id=":276419026_2_0" index="0" speed="8.33" length="9.04" shape="553.13,519.17 550.65,519.48 548.91,520.51 547.91,522.26 547.64,524.74"/>
    </edge>
    <edge id=":276419026_3" function="internal">
        <lane id=":276419026_3_0" index="0" speed="8.33" length="11.77" shape="553.13,519.17 549.22,518.77 546.37,517.74 544.60,516.09 543.89,513.81"/>
    </edge>
    <edge id=":276419026_4" function="internal">
        <lane id=":276419026_4_0" index="0" speed="8.33" length="11.15" shape="547.08,513.60 547.64,524.74"/>
    </edge>
    <edge id=":276419026_5" function="internal">
        <lane id=":276419026_5_0" index="0" speed="8.33" length="4.67" shape="547.08,513.60 546.36,514.85 545.59,515.30 544.77,514.96 543.89,513.81"/>
    </edge>
    <edge id=":28142772_0" function="internal">
        <lane id=":28142772_0_0" index="0" speed="11.11" length="9.03" shape="719.38,539.38 716.94,538.89 714.95,539.31 713.41,540.64 712.32,542.87"/>
    </edge>
    <edge id=":28142772_1" function="internal">
        <lane id=":28142772_1_0" index="0" speed="8.33" length="4.67" shape="719.38,539.38 718.51,538.22 718.40,537.34 719.04,536.72 720.44,536.36"/>
    </edge>
    <edge id=":28142772_2" function="internal">
        <lane id=":28142772_2_0" index="0" speed="11.11" length="9.13" shape="716.84,529.18 716.40,531.61 716.85,533.62 718.20,535.20 720.44,536.36"/>
    </edge>
    <edge id=":28142772_3" function="internal">
        <lane id=":28142772_3_0" index="0" speed="13.89" length="14.44" shape="716.84,529.18 712.32,542.87"/>
        <lane id=":28142772_3_1" index="1" speed="13.89" length="14.44" shape="713.81,528.16 709.27,541.88"/>
    </edge>
    <edge id=":291185192_0" function="internal">
        <lane id=":291185192_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="716.75,840.85 715.66,841.81 714.79,841.99 714.12,841.39 713.65,840.03"/>
    </edge>
    <edge id=":291185409_0" function="internal">
        <lane id=":291185409_0_0" index="0" allow="delivery" speed="5.56" length="7.87" shape="782.30,774.68 781.34,776.62 779.99,777.77 778.26,778.13 776.14,777.71"/>
    </edge>
    <edge id=":291185409_1" function="internal">
        <lane id=":291185409_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="782.30,774.68 781.17,775.57 780.28,775.70 779.65,775.07 779.26,773.68"/>
    </edge>
    <edge id=":291185409_2" function="internal">
        <lane id=":291185409_2_0" index="0" allow="delivery" speed="5.56" length="2.62" shape="777.21,774.69 777.91,774.83 778.49,774.71 778.94,774.33 779.26,773.68"/>
    </edge>
    <edge id=":291185409_3" function="internal">
        <lane id=":291185409_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="777.21,774.69 778.07,775.84 778.18,776.73 777.54,777.35 776.14,777.71"/>
    </edge>
    <edge id=":296924344_0" function="internal">
        <lane id=":296924344_0_0" index="0" allow="pedestrian" speed="11.11" length="13.83" shape="614.91,770.71 617.52,768.51 619.98,766.66 622.05,764.25 623.51,760.36"/>
    </edge>
    <edge id=":296924344_1" function="internal">
        <lane id=":296924344_1_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="614.91,770.71 616.32,770.41 617.17,770.68 617.46,771.52 617.20,772.94"/>
    </edge>
    <edge id=":296924344_2" function="internal">
        <lane id=":296924344_2_0" index="0" allow="pedestrian" speed="11.11" length="7.86" shape="620.68,774.75 620.95,772.11 620.46,770.93 619.21,771.21 617.20,772.94"/>
    </edge>
    <edge id=":296924344_3" function="internal">
        <lane id=":296924344_3_0" index="0" speed="13.89" length="14.63" shape="620.68,774.75 623.51,760.36"/>
        <lane id=":296924344_3_1" index="1" speed="13.89" length="14.63" shape="623.83,775.36 626.63,761.04"/>
    </edge>
    <edge id=":34677659_0" function="internal">
        <lane id=":34677659_0_0" index="0" speed="8.33" length="4.67" shape="555.94,769.63 555.19,770.86 554.40,771.29 553.59,770.92 552.74,769.75"/>
    </edge>
    <edge id=":35651461_0" function="internal">
        <lane id=":35651461_0_0" index="0" speed="8.33" length="4.67" shape="543.19,503.39 543.91,502.14 544.68,501.68 545.51,502.03 546.39,503.17"/>
    </edge>
    <edge id=":36854116_0" function="internal">
        <lane id=":36854116_0_0" index="0" speed="8.33" length="4.67" shape="904.30,601.10 905.17,602.25 905.28,603.14 904.64,603.76 903.24,604.12"/>
    </edge>
    <edge id=":442839527_0" function="internal">
        <lane id=":442839527_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="820.37,751.75 821.23,752.91 821.33,753.79 820.69,754.41 819.29,754.75"/>
    </edge>
    <edge id=":467011002_0" function="internal">
        <lane id=":467011002_0_0" index="0" speed="8.33" length="9.45" shape="548.67,666.54 548.32,657.10"/>
    </edge>
    <edge id=":467011002_1" function="internal">
        <lane id=":467011002_1_0" index="0" allow="pedestrian" speed="8.33" length="3.36" shape="548.67,666.54 548.97,663.62 549.18,663.26"/>
    </edge>
    <edge id=":467011002_2" function="internal">
        <lane id=":467011002_2_0" index="0" speed="8.33" length="1.44" shape="548.67,666.54 549.42,665.31"/>
    </edge>
    <edge id=":467011002_9" function="internal">
        <lane id=":467011002_9_0" index="0" allow="pedestrian" speed="8.33" length="7.23" shape="549.18,663.26 550.15,661.58 552.20,660.41 555.12,660.12"/>
    </edge>
    <edge id=":467011002_10" function="internal">
        <lane id=":467011002_10_0" index="0" speed="8.33" length="3.23" shape="549.42,665.31 550.20,664.88 551.02,665.25 551.87,666.41"/>
    </edge>
    <edge id=":467011002_3" function="internal">
        <lane id=":467011002_3_0" index="0" allow="pedestrian" speed="8.33" length="5.10" shape="554.97,663.32 553.57,663.46 552.58,664.02 552.01,665.01 551.87,666.41"/>
    </edge>
    <edge id=":467011002_4" function="internal">
        <lane id=":467011002_4_0" index="0" allow="pedestrian" speed="8.33" length="10.21" shape="554.97,663.32 552.14,662.82 550.08,661.62 548.81,659.71 548.32,657.10"/>
    </edge>
    <edge id=":467011002_5" function="internal">
        <lane id=":467011002_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="554.97,663.32 553.81,662.47 553.45,661.65 553.88,660.87 555.12,660.12"/>
    </edge>
    <edge id=":467011002_6" function="internal">
        <lane id=":467011002_6_0" index="0" allow="pedestrian" speed="8.33" length="5.34" shape="551.52,656.99 551.78,658.30 552.47,659.26 553.58,659.87 555.12,660.12"/>
    </edge>
    <edge id=":467011002_7" function="internal">
        <lane id=":467011002_7_0" index="0" speed="8.33" length="9.43" shape="551.52,656.99 551.87,666.41"/>
    </edge>
    <edge id=":467011002_8" function="internal">
        <lane id=":467011002_8_0" index="0" speed="8.33" length="1.44" shape="551.52,656.99 550.76,658.22"/>
    </edge>
    <edge id=":467011002_11" function="internal">
        <lane id=":467011002_11_0" index="0" speed="8.33" length="3.23" shape="550.76,658.22 549.97,658.64 549.16,658.27 548.32,657.10"/>
    </edge>
    <edge id=":467011004_0" function="internal">
        <lane id=":467011004_0_0" index="0" allow="pedestrian" speed="11.11" length="5.86" shape="647.72,668.14 649.54,668.22 650.97,667.89 652.01,667.17 652.67,666.05"/>
    </edge>
    <edge id=":467011004_1" function="internal">
        <lane id=":467011004_1_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="647.72,668.14 648.80,669.09 649.08,669.94 648.58,670.68 647.28,671.31"/>
    </edge>
    <edge id=":467011004_2" function="internal">
        <lane id=":467011004_2_0" index="0" allow="pedestrian" speed="11.11" length="5.24" shape="649.58,675.03 649.85,673.58 649.55,672.47 648.70,671.72 647.28,671.31"/>
    </edge>
    <edge id=":467011004_3" function="internal">
        <lane id=":467011004_3_0" index="0" speed="13.89" length="9.47" shape="649.58,675.03 652.67,666.05"/>
        <lane id=":467011004_3_1" index="1" speed="13.89" length="9.47" shape="652.61,676.05 655.69,667.12"/>
    </edge>
    <edge id=":62004677_0" function="internal">
        <lane id=":62004677_0_0" index="0" speed="8.33" length="10.20" shape="662.68,524.88 652.53,523.90"/>
    </edge>
    <edge id=":62004677_1" function="internal">
        <lane id=":62004677_1_0" index="0" speed="8.33" length="8.49" shape="658.42,519.05 657.70,521.28 656.48,522.84 654.76,523.71 652.53,523.90"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_0" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_0_0" index="0" speed="13.89" length="12.03" shape="681.10,651.64 678.30,651.22 675.85,652.02 673.74,654.04 671.97,657.29"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_1" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_1_0" index="0" speed="13.89" length="28.27" shape="681.10,651.64 674.27,649.42 667.72,647.61 661.08,646.11 654.02,644.80"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_1_1" index="1" speed="13.89" length="28.27" shape="682.24,648.65 675.31,646.40 668.55,644.54 661.72,642.98 654.56,641.65"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_3" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_3_0" index="0" speed="13.89" length="17.10" shape="682.24,648.65 676.68,644.61 672.86,637.96 672.31,635.46"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_4" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_4_0" index="0" speed="13.89" length="13.37" shape="682.24,648.65 679.22,644.42 678.90,641.21 681.27,639.03 682.96,638.65"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_20" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_20_0" index="0" speed="13.89" length="12.42" shape="672.31,635.46 671.19,630.30 672.07,623.22"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_21" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_21_0" index="0" speed="13.89" length="3.46" shape="682.96,638.65 686.33,637.87"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_5" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_5_0" index="0" speed="13.89" length="9.06" shape="684.09,627.63 683.62,630.06 684.03,632.09 685.31,633.69 687.47,634.88"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_6" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_0" index="0" speed="13.89" length="31.97" shape="684.09,627.63 671.97,657.29"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_1" index="1" speed="13.89" length="31.97" shape="681.08,626.53 669.01,656.06"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_8" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_8_0" index="0" speed="13.89" length="18.25" shape="681.08,626.53 677.00,632.52 670.07,637.68 667.90,638.59"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_9" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_9_0" index="0" speed="13.89" length="10.65" shape="681.08,626.53 677.59,629.08 674.92,629.38 673.08,627.43 672.86,626.50"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_22" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_22_0" index="0" speed="13.89" length="13.86" shape="667.90,638.59 662.01,641.05 654.56,641.65"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_23" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_23_0" index="0" speed="13.89" length="3.37" shape="672.86,626.50 672.07,623.22"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_10" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_10_0" index="0" speed="13.89" length="14.72" shape="656.88,628.02 661.25,628.07 664.73,627.10 667.34,625.11 669.07,622.11"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_11" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_0" index="0" speed="13.89" length="31.11" shape="656.88,628.02 664.54,629.08 672.40,630.55 680.14,632.47 687.47,634.88"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_1" index="1" speed="13.89" length="31.11" shape="656.34,631.18 663.91,632.21 671.56,633.62 679.10,635.49 686.33,637.87"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_13" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_13_0" index="0" speed="13.89" length="16.95" shape="656.34,631.18 662.53,634.34 667.26,640.92 667.82,642.73"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_14" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_14_0" index="0" speed="13.89" length="12.13" shape="656.34,631.18 659.82,634.47 660.68,637.31 658.93,639.70 657.64,640.27"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_24" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_24_0" index="0" speed="13.89" length="13.65" shape="667.82,642.73 669.71,648.85 669.01,656.06"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_25" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_25_0" index="0" speed="13.89" length="3.37" shape="657.64,640.27 654.56,641.65"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_15" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_15_0" index="0" speed="13.89" length="9.12" shape="657.84,651.43 658.35,648.90 657.88,646.95 656.44,645.59 654.02,644.80"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_16" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_16_0" index="0" speed="13.89" length="31.46" shape="657.84,651.43 669.07,622.11"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_16_1" index="1" speed="13.89" length="31.46" shape="660.80,652.66 672.07,623.22"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_18" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_18_0" index="0" speed="13.89" length="18.51" shape="660.80,652.66 664.90,646.38 671.64,640.97 673.83,640.05"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_19" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_19_0" index="0" speed="13.89" length="9.58" shape="660.80,652.66 664.13,650.43 666.61,650.26 668.24,652.13 668.35,652.73"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_26" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_26_0" index="0" speed="13.89" length="12.98" shape="673.83,640.05 679.35,637.71 686.33,637.87"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_27" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_27_0" index="0" speed="13.89" length="3.40" shape="668.35,652.73 669.01,656.06"/>
    </edge>
    <edge id=":cluster_26153648_34043448_0" function="internal">
        <lane id=":cluster_26153648_34043448_0_0" index="0" speed="13.89" length="9.64" shape="622.27,864.49 620.52,866.90 618.84,867.65 617.22,866.76 615.68,864.22"/>
    </edge>
    <edge id=":cluster_26153656_34673725_0" function="internal">
        <lane id=":cluster_26153656_34673725_0_0" index="0" speed="11.11" length="9.52" shape="547.74,639.66 547.29,637.10 546.13,635.28 544.26,634.20 541.68,633.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_1" function="internal">
        <lane id=":cluster_26153656_34673725_1_0" index="0" speed="8.33" length="25.58" shape="547.74,639.66 547.02,614.09"/>
    </edge>
    <edge id=":cluster_26153656_34673725_2" function="internal">
        <lane id=":cluster_26153656_34673725_2_0" index="0" speed="11.11" length="20.13" shape="547.74,639.66 548.38,634.37 550.35,628.90 553.26,624.63 556.70,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_3" function="internal">
        <lane id=":cluster_26153656_34673725_3_0" index="0" speed="8.33" length="4.67" shape="547.74,639.66 548.50,638.43 549.28,638.01 550.10,638.38 550.94,639.55"/>
    </edge>
    <edge id=":cluster_26153656_34673725_4" function="internal">
        <lane id=":cluster_26153656_34673725_4_0" index="0" speed="11.11" length="9.02" shape="556.44,634.05 553.96,634.31 552.22,635.32 551.21,637.07 550.94,639.55"/>
    </edge>
    <edge id=":cluster_26153656_34673725_5" function="internal">
        <lane id=":cluster_26153656_34673725_5_0" index="0" speed="13.89" length="14.81" shape="556.44,634.05 541.68,633.86"/>
        <lane id=":cluster_26153656_34673725_5_1" index="1" speed="13.89" length="14.81" shape="556.51,630.85 541.65,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_7" function="internal">
        <lane id=":cluster_26153656_34673725_7_0" index="0" speed="11.11" length="9.22" shape="556.51,630.85 553.13,629.06 550.12,624.81 550.05,624.64"/>
    </edge>
    <edge id=":cluster_26153656_34673725_8" function="internal">
        <lane id=":cluster_26153656_34673725_8_0" index="0" speed="13.89" length="8.08" shape="556.51,630.85 553.60,628.80 552.66,626.81 553.69,624.86 553.79,624.80"/>
    </edge>
    <edge id=":cluster_26153656_34673725_18" function="internal">
        <lane id=":cluster_26153656_34673725_18_0" index="0" speed="11.11" length="11.03" shape="550.05,624.64 547.93,619.40 547.02,614.09"/>
    </edge>
    <edge id=":cluster_26153656_34673725_19" function="internal">
        <lane id=":cluster_26153656_34673725_19_0" index="0" speed="13.89" length="3.44" shape="553.79,624.80 556.70,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_9" function="internal">
        <lane id=":cluster_26153656_34673725_9_0" index="0" speed="11.11" length="9.82" shape="550.22,614.02 550.68,616.47 551.92,618.25 553.96,619.34 556.77,619.76"/>
    </edge>
    <edge id=":cluster_26153656_34673725_10" function="internal">
        <lane id=":cluster_26153656_34673725_10_0" index="0" speed="8.33" length="25.55" shape="550.22,614.02 550.94,639.55"/>
    </edge>
    <edge id=":cluster_26153656_34673725_11" function="internal">
        <lane id=":cluster_26153656_34673725_11_0" index="0" speed="11.11" length="19.78" shape="550.22,614.02 549.57,619.24 547.67,624.66 544.90,628.92 541.65,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_12" function="internal">
        <lane id=":cluster_26153656_34673725_12_0" index="0" speed="8.33" length="4.67" shape="550.22,614.02 549.45,615.24 548.66,615.65 547.85,615.27 547.02,614.09"/>
    </edge>
    <edge id=":cluster_26153656_34673725_13" function="internal">
        <lane id=":cluster_26153656_34673725_13_0" index="0" speed="11.11" length="9.08" shape="541.54,619.94 543.99,619.46 545.72,618.33 546.73,616.54 547.02,614.09"/>
    </edge>
    <edge id=":cluster_26153656_34673725_14" function="internal">
        <lane id=":cluster_26153656_34673725_14_0" index="0" speed="13.89" length="15.18" shape="541.54,619.94 556.77,619.76"/>
        <lane id=":cluster_26153656_34673725_14_1" index="1" speed="13.89" length="15.18" shape="541.57,623.14 556.70,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_16" function="internal">
        <lane id=":cluster_26153656_34673725_16_0" index="0" speed="11.11" length="9.03" shape="541.57,623.14 544.86,624.72 547.83,628.90 547.92,629.14"/>
    </edge>
    <edge id=":cluster_26153656_34673725_17" function="internal">
        <lane id=":cluster_26153656_34673725_17_0" index="0" speed="13.89" length="7.59" shape="541.57,623.14 544.41,624.99 545.37,626.86 544.45,628.75"/>
    </edge>
    <edge id=":cluster_26153656_34673725_20" function="internal">
        <lane id=":cluster_26153656_34673725_20_0" index="0" speed="11.11" length="10.90" shape="547.92,629.14 550.00,634.30 550.94,639.55"/>
    </edge>
    <edge id=":cluster_26153656_34673725_21" function="internal">
        <lane id=":cluster_26153656_34673725_21_0" index="0" speed="13.89" length="3.39" shape="544.45,628.75 541.65,630.66"/>
    </edge>

    <edge id="-121068757" from="1356130762" to="1356130757" priority="-1" type="highway.footway" shape="529.40,567.93 536.29,567.53 547.48,567.02">
        <lane id="-121068757_0" index="0" allow="pedestrian" speed="8.33" length="13.35" shape="529.31,566.33 536.21,565.93 542.64,565.64"/>
    </edge>
    <edge id="-121068763" from="1356130769" to="1356130767" priority="-1" type="highway.service">
        <lane id="-121068763_0" index="0" allow="delivery" speed="5.56" length="34.16" shape="683.36,573.97 650.75,563.76"/>
    </edge>
    <edge id="-121068764" from="1356130749" to="1356130728" priority="-1" type="highway.service" shape="592.31,579.49 592.00,585.50 589.16,590.01 588.42,622.10">
        <lane id="-121068764_0" index="0" allow="delivery" speed="5.56" length="38.70" shape="593.91,579.57 593.58,586.00 590.75,590.49 590.13,617.44"/>
    </edge>
    <edge id="-122351619" from="1367507446" to="1367507447" priority="-1" type="highway.service">
        <lane id="-122351619_0" index="0" allow="delivery" speed="5.56" length="32.93" shape="588.36,677.37 555.45,678.62"/>
    </edge>
    <edge id="-24396404" from="264778811" to="264778809" priority="-1" type="highway.service" shape="585.79,519.86 588.61,472.85 542.63,471.45">
        <lane id="-24396404_0" index="0" allow="delivery" speed="5.56" length="86.70" shape="584.38,516.67 586.91,474.40 542.58,473.05"/>
    </edge>
    <edge id="-25363135#0" from="276419026" to="35651461" priority="-1" type="highway.residential">
        <lane id="-25363135#0_0" index="0" speed="8.33" length="10.45" shape="543.89,513.81 543.19,503.39"/>
    </edge>
    <edge id="-25363135#1" from="1356130757" to="276419026" priority="-1" type="highway.residential">
        <lane id="-25363135#1_0" index="0" speed="8.33" length="37.59" shape="545.72,562.41 544.44,524.85"/>
    </edge>
    <edge id="-25363135#2" from="cluster_26153656_34673725" to="1356130757" priority="-1" type="highway.residential" shape="548.79,621.17 547.48,567.02">
        <lane id="-25363135#2_0" index="0" speed="8.33" length="42.28" shape="547.02,614.09 546.00,571.83"/>
    </edge>
    <edge id="-25952467" from="296924344" to="1835408176" priority="-1" type="highway.footway" shape="624.56,763.06 604.45,783.79 590.81,801.77 564.69,802.34">
        <lane id="-25952467_0" index="0" allow="pedestrian" speed="8.33" length="66.71" shape="617.20,772.94 605.67,784.83 591.62,803.35 564.72,803.94"/>
    </edge>
    <edge id="-26562389#4" from="291185409" to="291185192" priority="-1" type="highway.service" shape="779.76,777.29 732.21,760.46 724.64,762.24 714.46,795.70 717.21,832.89 715.20,840.44">
        <lane id="-26562389#4_0" index="0" allow="delivery" speed="5.56" length="132.18" shape="776.14,777.71 732.12,762.13 725.90,763.59 716.08,795.88 718.83,833.04 716.75,840.85"/>
    </edge>
    <edge id="-26562404#0" from="442839527" to="291185409" priority="-1" type="highway.service" shape="819.83,753.25 801.58,746.65 786.83,755.73 779.76,777.29">
        <lane id="-26562404#0_0" index="0" allow="delivery" speed="5.56" length="53.43" shape="819.29,754.75 801.76,748.42 788.17,756.79 782.30,774.68"/>
    </edge>
    <edge id="-39085064" from="467011004" to="467011002" priority="-1" type="highway.footway" shape="652.81,670.46 606.60,664.03 550.07,661.50">
        <lane id="-39085064_0" index="0" allow="pedestrian" speed="8.33" length="92.75" shape="647.28,671.31 606.45,665.63 554.97,663.32"/>
    </edge>
    <edge id="-5237595" from="36854116" to="28142772" priority="-1" type="highway.residential">
        <lane id="-5237595_0" index="0" speed="8.33" length="194.93" shape="903.24,604.12 719.38,539.38"/>
    </edge>
    <edge id="-8034799#4" from="1367507447" to="34677659" priority="-1" type="highway.residential">
        <lane id="-8034799#4_0" index="0" speed="8.33" length="87.86" shape="552.47,681.84 555.94,769.63"/>
    </edge>
    <edge id="-8034799#5" from="467011002" to="1367507447" priority="-1" type="highway.residential">
        <lane id="-8034799#5_0" index="0" speed="8.33" length="6.04" shape="551.87,666.41 552.10,672.45"/>
    </edge>
    <edge id="-8034799#6" from="cluster_26153656_34673725" to="467011002" priority="-1" type="highway.residential" shape="549.09,632.18 550.07,661.50">
        <lane id="-8034799#6_0" index="0" speed="8.33" length="17.45" shape="550.94,639.55 551.52,656.99"/>
    </edge>
    <edge id="121068757" from="1356130757" to="1356130762" priority="-1" type="highway.footway" shape="547.48,567.02 536.29,567.53 529.40,567.93">
        <lane id="121068757_0" index="0" allow="pedestrian" speed="8.33" length="13.31" shape="542.79,568.84 536.37,569.13 529.49,569.53"/>
    </edge>
    <edge id="121068763" from="1356130767" to="1356130769" priority="-1" type="highway.service">
        <lane id="121068763_0" index="0" allow="delivery" speed="5.56" length="34.16" shape="651.71,560.70 684.31,570.91"/>
    </edge>
    <edge id="121068764" from="1356130728" to="1356130749" priority="-1" type="highway.service" shape="588.42,622.10 589.16,590.01 592.00,585.50 592.31,579.49">
        <lane id="121068764_0" index="0" allow="delivery" speed="5.56" length="38.79" shape="586.93,617.36 587.57,589.53 590.42,585.00 590.71,579.41"/>
    </edge>
    <edge id="122351619" from="1367507447" to="1367507446" priority="-1" type="highway.service">
        <lane id="122351619_0" index="0" allow="delivery" speed="5.56" length="32.93" shape="555.33,675.42 588.24,674.17"/>
    </edge>
    <edge id="166445405" from="1778997184" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="697.40,583.69 680.27,633.86">
        <lane id="166445405_0" index="0" speed="13.89" length="45.70" shape="698.87,584.34 684.09,627.63"/>
        <lane id="166445405_1" index="1" speed="13.89" length="45.70" shape="695.84,583.31 681.08,626.53"/>
    </edge>
    <edge id="166445406" from="28142772" to="1778997184" priority="-1" type="highway.primary" spreadType="center">
        <lane id="166445406_0" index="0" speed="13.89" length="43.29" shape="712.32,542.87 698.97,584.05"/>
        <lane id="166445406_1" index="1" speed="13.89" length="43.29" shape="709.27,541.88 695.92,583.06"/>
    </edge>
    <edge id="166445407" from="1778997188" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.secondary" spreadType="center" shape="752.92,674.73 713.92,661.39 674.26,647.56">
        <lane id="166445407_0" index="0" speed="13.89" length="75.24" shape="752.28,676.20 713.40,662.90 681.10,651.64"/>
        <lane id="166445407_1" index="1" speed="13.89" length="75.24" shape="753.31,673.17 714.44,659.88 682.24,648.65"/>
    </edge>
    <edge id="166445412" from="1356130728" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="588.42,622.10 609.49,623.60 628.17,626.33 667.56,630.86">
        <lane id="166445412_0" index="0" speed="13.89" length="64.08" shape="593.07,620.83 609.66,622.01 628.38,624.74 656.88,628.02"/>
        <lane id="166445412_1" index="1" speed="13.89" length="64.08" shape="592.84,624.02 609.32,625.19 627.96,627.92 656.34,631.18"/>
    </edge>
    <edge id="23204862" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153648_34043448" priority="-1" type="highway.tertiary" spreadType="center" shape="674.26,647.56 662.72,675.46 651.89,705.60 641.50,738.62 634.88,764.84 629.77,793.01 626.81,816.32 623.84,865.03">
        <lane id="23204862_0" index="0" speed="13.89" length="214.50" shape="671.97,657.29 664.21,676.04 653.41,706.11 643.04,739.06 636.44,765.18 631.35,793.25 628.40,816.47 625.46,864.69"/>
        <lane id="23204862_1" index="1" speed="13.89" length="214.50" shape="669.01,656.06 661.23,674.88 650.37,705.09 639.96,738.18 633.32,764.50 628.19,792.77 625.22,816.17 622.27,864.49"/>
    </edge>
    <edge id="23207363#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_269964112_269964114" priority="-1" type="highway.secondary" spreadType="center" shape="680.27,633.86 795.92,677.81 869.52,707.34">
        <lane id="23207363#0_0" index="0" speed="13.89" length="196.41" shape="687.47,634.88 796.50,676.32 870.56,706.03"/>
        <lane id="23207363#0_1" index="1" speed="13.89" length="196.41" shape="686.33,637.87 795.34,679.30 869.37,709.00"/>
    </edge>
    <edge id="23209601#2" from="289047459" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="283.05,629.49 415.34,626.76 482.62,624.52 548.79,621.17">
        <lane id="23209601#2_0" index="0" speed="13.89" length="258.64" shape="283.02,627.89 415.30,625.16 482.55,622.92 541.54,619.94"/>
        <lane id="23209601#2_1" index="1" speed="13.89" length="258.64" shape="283.08,631.09 415.38,628.36 482.69,626.12 541.57,623.14"/>
    </edge>
    <edge id="23209601#3" from="cluster_26153656_34673725" to="1356130728" priority="-1" type="highway.primary" spreadType="center" shape="548.79,621.17 588.42,622.10">
        <lane id="23209601#3_0" index="0" speed="13.89" length="26.99" shape="556.77,619.76 583.76,620.39"/>
        <lane id="23209601#3_1" index="1" speed="13.89" length="26.99" shape="556.70,622.96 583.68,623.59"/>
    </edge>
    <edge id="24396404" from="264778809" to="264778811" priority="-1" type="highway.service" shape="542.63,471.45 588.61,472.85 585.79,519.86">
        <lane id="24396404_0" index="0" allow="delivery" speed="5.56" length="93.29" shape="542.68,469.85 590.31,471.30 587.57,516.86"/>
    </edge>
    <edge id="25363135#0" from="35651461" to="276419026" priority="-1" type="highway.residential">
        <lane id="25363135#0_0" index="0" speed="8.33" length="10.45" shape="546.39,503.17 547.08,513.60"/>
    </edge>
    <edge id="25363135#1" from="276419026" to="1356130757" priority="-1" type="highway.residential">
        <lane id="25363135#1_0" index="0" speed="8.33" length="37.59" shape="547.64,524.74 548.92,562.30"/>
    </edge>
    <edge id="25363135#2" from="1356130757" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="547.48,567.02 548.79,621.17">
        <lane id="25363135#2_0" index="0" speed="8.33" length="42.28" shape="549.19,571.75 550.22,614.02"/>
    </edge>
    <edge id="25952467" from="1835408176" to="296924344" priority="-1" type="highway.footway" shape="564.69,802.34 590.81,801.77 604.45,783.79 624.56,763.06">
        <lane id="25952467_0" index="0" allow="pedestrian" speed="8.33" length="64.01" shape="564.66,800.74 590.00,800.19 603.23,782.75 614.91,770.71"/>
    </edge>
    <edge id="26562389#4" from="291185192" to="291185409" priority="-1" type="highway.service" shape="715.20,840.44 717.21,832.89 714.46,795.70 724.64,762.24 732.21,760.46 779.76,777.29">
        <lane id="26562389#4_0" index="0" allow="delivery" speed="5.56" length="137.86" shape="713.65,840.03 715.59,832.74 712.84,795.52 723.38,760.89 732.30,758.79 777.21,774.69"/>
    </edge>
    <edge id="26562404#0" from="291185409" to="442839527" priority="-1" type="highway.service" shape="779.76,777.29 786.83,755.73 801.58,746.65 819.83,753.25">
        <lane id="26562404#0_0" index="0" allow="delivery" speed="5.56" length="58.86" shape="779.26,773.68 785.49,754.67 801.40,744.88 820.37,751.75"/>
    </edge>
    <edge id="29136063#0" from="cluster_104171179_28142770_28298581_28298587" to="1356130769" priority="-1" type="highway.primary" spreadType="center" shape="667.56,630.86 688.47,573.89">
        <lane id="29136063#0_0" index="0" speed="13.89" length="47.10" shape="669.07,622.11 685.29,577.90"/>
        <lane id="29136063#0_1" index="1" speed="13.89" length="47.10" shape="672.07,623.22 688.30,579.00"/>
    </edge>
    <edge id="29136063#1" from="1356130769" to="26154200" priority="-1" type="highway.primary" spreadType="center" shape="688.47,573.89 695.78,553.24 703.66,531.53">
        <lane id="29136063#1_0" index="0" speed="13.89" length="34.49" shape="688.49,569.03 694.27,552.70 700.13,536.55"/>
        <lane id="29136063#1_1" index="1" speed="13.89" length="34.49" shape="691.51,570.10 697.29,553.78 703.14,537.64"/>
    </edge>
    <edge id="29136063#2" from="26154200" to="43242035" priority="-1" type="highway.primary" spreadType="center">
        <lane id="29136063#2_0" index="0" speed="13.89" length="69.53" shape="703.93,525.99 727.17,460.46"/>
        <lane id="29136063#2_1" index="1" speed="13.89" length="69.53" shape="706.94,527.06 730.19,461.52"/>
    </edge>
    <edge id="30425847#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="661.98,644.53 632.34,639.49 603.95,635.34 576.06,633.15 549.09,632.18">
        <lane id="30425847#0_0" index="0" speed="13.89" length="98.53" shape="654.02,644.80 632.09,641.07 603.77,636.93 575.97,634.75 556.44,634.05"/>
        <lane id="30425847#0_1" index="1" speed="13.89" length="98.53" shape="654.56,641.65 632.59,637.91 604.13,633.75 576.15,631.55 556.51,630.85"/>
    </edge>
    <edge id="30425847#1" from="cluster_26153656_34673725" to="271359580" priority="-1" type="highway.primary" spreadType="center" shape="549.09,632.18 525.25,632.43 421.04,634.48">
        <lane id="30425847#1_0" index="0" speed="13.89" length="120.64" shape="541.68,633.86 525.27,634.03 421.07,636.08"/>
        <lane id="30425847#1_1" index="1" speed="13.89" length="120.64" shape="541.65,630.66 525.23,630.83 421.01,632.88"/>
    </edge>
    <edge id="33049438#1" from="43242043" to="28142772" priority="-1" type="highway.primary" spreadType="center">
        <lane id="33049438#1_0" index="0" speed="13.89" length="68.92" shape="738.86,463.87 716.84,529.18"/>
        <lane id="33049438#1_1" index="1" speed="13.89" length="68.92" shape="735.82,462.85 713.81,528.16"/>
    </edge>
    <edge id="39085064" from="467011002" to="467011004" priority="-1" type="highway.footway" shape="550.07,661.50 606.60,664.03 652.81,670.46">
        <lane id="39085064_0" index="0" allow="pedestrian" speed="8.33" length="93.05" shape="555.12,660.12 606.75,662.43 647.72,668.14"/>
    </edge>
    <edge id="4314834#1" from="cluster_26153648_34043448" to="296924344" priority="-1" type="highway.tertiary" spreadType="center" shape="614.09,863.55 614.80,829.64 617.57,799.45 624.56,763.06">
        <lane id="4314834#1_0" index="0" speed="13.89" length="89.71" shape="612.48,864.15 613.20,829.55 615.98,799.23 620.68,774.75"/>
        <lane id="4314834#1_1" index="1" speed="13.89" length="89.71" shape="615.68,864.22 616.40,829.73 619.16,799.67 623.83,775.36"/>
    </edge>
    <edge id="4314834#2" from="296924344" to="467011004" priority="-1" type="highway.tertiary" spreadType="center" shape="624.56,763.06 626.41,754.49 629.48,741.42 637.86,714.57 642.56,700.88 652.81,670.46">
        <lane id="4314834#2_0" index="0" speed="13.89" length="89.12" shape="623.51,760.36 624.85,754.14 627.94,741.00 636.34,714.07 641.05,700.36 649.58,675.03"/>
        <lane id="4314834#2_1" index="1" speed="13.89" length="89.12" shape="626.63,761.04 627.97,754.84 631.02,741.84 639.38,715.07 644.07,701.40 652.61,676.05"/>
    </edge>
    <edge id="4314834#3" from="467011004" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.tertiary" spreadType="center" shape="652.81,670.46 661.98,644.53">
        <lane id="4314834#3_0" index="0" speed="13.89" length="15.42" shape="652.67,666.05 657.84,651.43"/>
        <lane id="4314834#3_1" index="1" speed="13.89" length="15.42" shape="655.69,667.12 660.80,652.66"/>
    </edge>
    <edge id="5237595" from="28142772" to="36854116" priority="-1" type="highway.residential">
        <lane id="5237595_0" index="0" speed="8.33" length="194.93" shape="720.44,536.36 904.30,601.10"/>
    </edge>
    <edge id="61734682#3" from="440696683" to="1778997188" priority="-1" type="highway.secondary" spreadType="center" shape="829.97,703.98 792.62,689.48 752.92,674.73">
        <lane id="61734682#3_0" index="0" speed="13.89" length="82.28" shape="829.39,705.47 792.05,690.98 752.49,676.28"/>
        <lane id="61734682#3_1" index="1" speed="13.89" length="82.28" shape="830.55,702.49 793.19,687.98 753.60,673.28"/>
    </edge>
    <edge id="7745711#0" from="26154200" to="62004677" priority="-1" type="highway.residential" spreadType="center" shape="703.66,531.53 693.11,528.84 657.49,524.20">
        <lane id="7745711#0_0" index="0" speed="8.33" length="34.20" shape="696.51,529.71 693.11,528.84 662.68,524.88"/>
    </edge>
    <edge id="7745711#1" from="62004677" to="264778811" priority="-1" type="highway.residential" spreadType="center">
        <lane id="7745711#1_0" index="0" speed="8.33" length="62.16" shape="652.53,523.90 590.48,520.14"/>
    </edge>
    <edge id="7745711#2" from="264778811" to="276419026" priority="-1" type="highway.residential" spreadType="center">
        <lane id="7745711#2_0" index="0" speed="8.33" length="28.03" shape="581.15,519.76 553.13,519.17"/>
    </edge>
    <edge id="8034799#4" from="34677659" to="1367507447" priority="-1" type="highway.residential">
        <lane id="8034799#4_0" index="0" speed="8.33" length="87.86" shape="552.74,769.75 549.28,681.96"/>
    </edge>
    <edge id="8034799#5" from="1367507447" to="467011002" priority="-1" type="highway.residential">
        <lane id="8034799#5_0" index="0" speed="8.33" length="6.04" shape="548.91,672.57 548.67,666.54"/>
    </edge>
    <edge id="8034799#6" from="467011002" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="550.07,661.50 549.09,632.18">
        <lane id="8034799#6_0" index="0" speed="8.33" length="17.45" shape="548.32,657.10 547.74,639.66"/>
    </edge>
    <edge id="9363503#1" from="1356130740" to="62004677" priority="-1" type="highway.residential" spreadType="center">
        <lane id="9363503#1_0" index="0" speed="8.33" length="29.07" shape="663.60,490.45 658.42,519.05"/>
    </edge>

    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="0" offset="0">
        <phase duration="4"  state="rrryyuuuuurrryyuuuuu"/>
        <phase duration="2"  state="rrrrruuuuurrrrruuuuu"/>
        <phase duration="1000" state="rrrrrGGGggrrrrrGGGgg"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="1" offset="0">
        <phase duration="4"  state="rrrrryyyuurrrrryyyuu"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="1000" state="rrrrrrrrGGrrrrrrrrGG"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="2" offset="0">
        <phase duration="4"  state="uuuuurrryyuuuuurrryy"/>
        <phase duration="2"  state="uuuuurrrrruuuuurrrrr"/>
        <phase duration="1000" state="GGGggrrrrrGGGggrrrrr"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="3" offset="0">
        <phase duration="4"  state="yyyuurrrrryyyuurrrrr"/>
        <phase duration="2"  state="rrruurrrrrrrruurrrrr"/>
        <phase duration="1000" state="rrrGGrrrrrrrrGGrrrrr"/>
    </tlLogic>

    <junction id="1356130728" type="priority" x="588.42" y="622.10" incLanes="-121068764_0 23209601#3_0 23209601#3_1" intLanes=":1356130728_0_0 :1356130728_1_0 :1356130728_2_0 :1356130728_3_0 :1356130728_3_1" shape="592.73,625.62 593.19,619.23 591.73,617.47 585.33,617.33 583.80,618.79 583.64,625.19">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="1356130740" type="dead_end" x="663.60" y="490.45" incLanes="" intLanes="" shape="662.03,490.16 665.17,490.74"/>
    <junction id="1356130749" type="priority" x="592.31" y="579.49" incLanes="121068764_0" intLanes=":1356130749_0_0" shape="592.31,579.49 589.11,579.33 592.31,579.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130757" type="priority" x="547.48" y="567.02" incLanes="-25363135#2_0 25363135#1_0 -121068757_0" intLanes=":1356130757_0_0 :1356130757_1_0 :1356130757_9_0 :1356130757_3_0 :1356130757_10_0 :1356130757_11_0 :1356130757_6_0 :1356130757_7_0 :1356130757_8_0" shape="544.40,571.87 550.79,571.71 550.52,562.25 544.12,562.47 542.57,564.04 542.86,570.43">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="1356130762" type="priority" x="529.40" y="567.93" incLanes="121068757_0" intLanes=":1356130762_0_0" shape="529.40,567.93 529.59,571.12 529.40,567.93">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130767" type="priority" x="651.23" y="562.23" incLanes="-121068763_0" intLanes=":1356130767_0_0" shape="651.23,562.23 650.27,565.28 651.23,562.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130769" type="priority" x="688.47" y="573.89" incLanes="121068763_0 29136063#0_0 29136063#0_1" intLanes=":1356130769_0_0 :1356130769_1_0 :1356130769_2_0 :1356130769_3_0 :1356130769_3_1" shape="693.02,570.64 686.98,568.50 684.79,569.38 682.88,575.49 683.79,577.35 689.80,579.55">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="1367507446" type="priority" x="588.30" y="675.77" incLanes="122351619_0" intLanes=":1367507446_0_0" shape="588.30,675.77 588.18,672.57 588.30,675.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1367507447" type="priority" x="550.69" y="677.20" incLanes="8034799#4_0 -122351619_0 -8034799#5_0" intLanes=":1367507447_0_0 :1367507447_9_0 :1367507447_10_0 :1367507447_3_0 :1367507447_4_0 :1367507447_5_0 :1367507447_6_0 :1367507447_7_0 :1367507447_11_0" shape="547.68,682.03 554.07,681.77 555.51,680.22 555.27,673.82 553.70,672.38 547.31,672.63">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1778997184" type="priority" x="697.40" y="583.69" incLanes="166445406_0 166445406_1" intLanes=":1778997184_0_0 :1778997184_0_1" shape="700.49,584.54 694.40,582.57 694.33,582.79 700.38,584.86">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1778997188" type="priority" x="752.92" y="674.73" incLanes="61734682#3_0 61734682#3_1" intLanes=":1778997188_0_0 :1778997188_0_1" shape="751.93,677.78 754.16,671.78 753.83,671.66 751.76,677.71">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1835408176" type="priority" x="564.69" y="802.34" incLanes="-25952467_0" intLanes=":1835408176_0_0" shape="564.69,802.34 564.76,805.54 564.69,802.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26154200" type="priority" x="703.66" y="531.53" incLanes="29136063#1_0 29136063#1_1" intLanes=":26154200_0_0 :26154200_1_0 :26154200_1_1" shape="708.45,527.59 702.42,525.45 696.91,528.16 696.12,531.26 698.63,536.01 704.65,538.19">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="264778809" type="priority" x="542.63" y="471.45" incLanes="-24396404_0" intLanes=":264778809_0_0" shape="542.63,471.45 542.53,474.65 542.63,471.45">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="264778811" type="priority" x="585.79" y="519.86" incLanes="7745711#1_0 24396404_0" intLanes=":264778811_0_0 :264778811_1_0 :264778811_2_0 :264778811_3_0" shape="590.38,521.74 590.58,518.55 589.17,516.96 582.78,516.58 581.18,518.16 581.12,521.36">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="271359580" type="dead_end" x="421.04" y="634.48" incLanes="30425847#1_0 30425847#1_1" intLanes="" shape="421.10,637.68 420.98,631.28"/>
    <junction id="276419026" type="right_before_left" x="545.84" y="519.02" incLanes="-25363135#1_0 7745711#2_0 25363135#0_0" intLanes=":276419026_0_0 :276419026_1_0 :276419026_2_0 :276419026_3_0 :276419026_4_0 :276419026_5_0" shape="542.84,524.91 549.24,524.69 553.10,520.77 553.17,517.57 548.68,513.49 542.29,513.92">
        <request index="0" response="000000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="0"/>
        <request index="2" response="000000" foes="010010" cont="0"/>
        <request index="3" response="000001" foes="110001" cont="0"/>
        <request index="4" response="001100" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="0"/>
    </junction>
    <junction id="28142772" type="priority" x="713.04" y="535.45" incLanes="-5237595_0 33049438#1_0 33049438#1_1" intLanes=":28142772_0_0 :28142772_1_0 :28142772_2_0 :28142772_3_0 :28142772_3_1" shape="718.85,540.89 720.97,534.85 718.36,529.69 712.29,527.65 707.75,541.39 713.84,543.36">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="289047459" type="dead_end" x="283.05" y="629.49" incLanes="" intLanes="" shape="283.12,632.69 282.98,626.29"/>
    <junction id="291185192" type="right_before_left" x="715.20" y="840.44" incLanes="-26562389#4_0" intLanes=":291185192_0_0" shape="715.20,840.44 718.29,841.26 715.20,840.44">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="291185409" type="right_before_left" x="779.76" y="777.29" incLanes="-26562404#0_0 26562389#4_0" intLanes=":291185409_0_0 :291185409_1_0 :291185409_2_0 :291185409_3_0" shape="783.82,775.17 777.74,773.18 775.60,779.21">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="296924344" type="priority" x="624.56" y="763.06" incLanes="25952467_0 4314834#1_0 4314834#1_1" intLanes=":296924344_0_0 :296924344_1_0 :296924344_2_0 :296924344_3_0 :296924344_3_1" shape="628.20,761.37 621.94,760.02 613.76,769.60 618.35,774.06 619.11,774.45 625.40,775.66">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="34677659" type="priority" x="554.34" y="769.69" incLanes="-8034799#4_0" intLanes=":34677659_0_0" shape="554.34,769.69 557.54,769.56 554.34,769.69">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="35651461" type="right_before_left" x="544.79" y="503.28" incLanes="-25363135#0_0" intLanes=":35651461_0_0" shape="544.79,503.28 541.60,503.49 544.79,503.28">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="36854116" type="right_before_left" x="903.77" y="602.61" incLanes="5237595_0" intLanes=":36854116_0_0" shape="903.77,602.61 904.83,599.59 903.77,602.61">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="43242035" type="dead_end" x="728.68" y="460.99" incLanes="29136063#2_0 29136063#2_1" intLanes="" shape="725.66,459.92 731.70,462.06"/>
    <junction id="43242043" type="dead_end" x="737.34" y="463.36" incLanes="" intLanes="" shape="734.31,462.34 740.37,464.38"/>
    <junction id="440696683" type="dead_end" x="829.97" y="703.98" incLanes="" intLanes="" shape="831.13,701.00 828.81,706.96"/>
    <junction id="442839527" type="right_before_left" x="819.83" y="753.25" incLanes="26562404#0_0" intLanes=":442839527_0_0" shape="819.83,753.25 820.92,750.24 819.83,753.25">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="467011002" type="priority" x="550.07" y="661.50" incLanes="8034799#5_0 -39085064_0 -8034799#6_0" intLanes=":467011002_0_0 :467011002_9_0 :467011002_10_0 :467011002_3_0 :467011002_4_0 :467011002_5_0 :467011002_6_0 :467011002_7_0 :467011002_11_0" shape="547.07,666.60 553.46,666.35 554.90,664.92 555.19,658.53 553.12,656.94 546.72,657.15">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="467011004" type="priority" x="652.81" y="670.46" incLanes="39085064_0 4314834#2_0 4314834#2_1" intLanes=":467011004_0_0 :467011004_1_0 :467011004_2_0 :467011004_3_0 :467011004_3_1" shape="657.20,667.65 651.16,665.52 647.94,666.55 647.06,672.89 648.07,674.52 654.13,676.56">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="62004677" type="right_before_left" x="657.49" y="524.20" incLanes="7745711#0_0 9363503#1_0" intLanes=":62004677_0_0 :62004677_1_0" shape="662.47,526.46 662.89,523.29 660.00,519.34 656.85,518.77 652.62,522.30 652.43,525.50">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="cluster_104171179_28142770_28298581_28298587" type="traffic_light" x="671.02" y="639.20" incLanes="166445407_0 166445407_1 166445405_0 166445405_1 166445412_0 166445412_1 4314834#3_0 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_20_0 :cluster_104171179_28142770_28298581_28298587_21_0 :cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_22_0 :cluster_104171179_28142770_28298581_28298587_23_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_24_0 :cluster_104171179_28142770_28298581_28298587_25_0 :cluster_104171179_28142770_28298581_28298587_15_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_26_0 :cluster_104171179_28142770_28298581_28298587_27_0" shape="680.53,653.14 688.04,633.39 685.59,628.18 667.56,621.56 657.15,626.44 653.75,646.38 656.36,650.82 673.45,657.90">
        <request index="0"  response="00000000000011000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100111000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000000000000001000" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110010000000001000" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00110000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01110000000111000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000010000000000000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000010000011001000" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cluster_26153648_34043448" type="priority" x="618.97" y="864.29" incLanes="23204862_0 23204862_1" intLanes=":cluster_26153648_34043448_0_0" shape="617.28,864.25 610.88,864.12 627.06,864.78 620.67,864.39">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_26153656_34673725" type="priority" x="548.94" y="626.67" incLanes="8034799#6_0 30425847#0_0 30425847#0_1 25363135#2_0 23209601#2_0 23209601#2_1" intLanes=":cluster_26153656_34673725_0_0 :cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_3_0 :cluster_26153656_34673725_4_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_18_0 :cluster_26153656_34673725_19_0 :cluster_26153656_34673725_9_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_13_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1 :cluster_26153656_34673725_20_0 :cluster_26153656_34673725_21_0" shape="546.14,639.71 552.54,639.50 556.40,635.64 556.81,618.16 551.82,613.98 545.42,614.13 541.52,618.33 541.69,635.46">
        <request index="0"  response="000000000001100000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="011110000011100000" foes="011111100011100000" cont="0"/>
        <request index="2"  response="011100010011100000" foes="011100010111100000" cont="0"/>
        <request index="3"  response="010000010000010000" foes="010000010000010000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="010000010000001000" cont="0"/>
        <request index="5"  response="000000000000000000" foes="110000110000000111" cont="0"/>
        <request index="6"  response="000000000000000000" foes="110000110000000111" cont="0"/>
        <request index="7"  response="001110000000000000" foes="001111110000000110" cont="1"/>
        <request index="8"  response="001100000000000100" foes="001100000000000100" cont="1"/>
        <request index="9"  response="001100000000000000" foes="001100000000000000" cont="0"/>
        <request index="10" response="011100000011110000" foes="011100000011111100" cont="0"/>
        <request index="11" response="011100000011100010" foes="111100000011100010" cont="0"/>
        <request index="12" response="000010000010000010" foes="000010000010000010" cont="0"/>
        <request index="13" response="000000000000000000" foes="000001000010000010" cont="0"/>
        <request index="14" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="15" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="16" response="000000000001110000" foes="000000110001111110" cont="1"/>
        <request index="17" response="000000100001100000" foes="000000100001100000" cont="1"/>
    </junction>
    <junction id="cluster_269964112_269964114" type="dead_end" x="867.78" y="712.97" incLanes="23207363#0_0 23207363#0_1" intLanes="" shape="871.16,704.55 868.78,710.49"/>

    <junction id=":1356130757_9_0" type="internal" x="546.77" y="570.61" incLanes=":1356130757_2_0 -121068757_0 25363135#1_0" intLanes=":1356130757_3_0 :1356130757_7_0"/>
    <junction id=":1356130757_10_0" type="internal" x="548.37" y="565.49" incLanes=":1356130757_4_0 -25363135#2_0" intLanes=":1356130757_0_0 :1356130757_1_0 :1356130757_7_0 :1356130757_8_0"/>
    <junction id=":1356130757_11_0" type="internal" x="548.16" y="563.53" incLanes=":1356130757_5_0 -121068757_0 -25363135#2_0" intLanes=":1356130757_1_0 :1356130757_6_0"/>
    <junction id=":1367507447_9_0" type="internal" x="549.79" y="678.77" incLanes=":1367507447_1_0 -8034799#5_0" intLanes=":1367507447_4_0 :1367507447_5_0 :1367507447_6_0 :1367507447_7_0"/>
    <junction id=":1367507447_10_0" type="internal" x="550.03" y="680.73" incLanes=":1367507447_2_0 -122351619_0 -8034799#5_0" intLanes=":1367507447_3_0 :1367507447_7_0"/>
    <junction id=":1367507447_11_0" type="internal" x="551.35" y="673.68" incLanes=":1367507447_8_0 -122351619_0 8034799#4_0" intLanes=":1367507447_0_0 :1367507447_4_0"/>
    <junction id=":467011002_9_0" type="internal" x="549.18" y="663.26" incLanes=":467011002_1_0 -8034799#6_0" intLanes=":467011002_4_0 :467011002_5_0 :467011002_6_0 :467011002_7_0"/>
    <junction id=":467011002_10_0" type="internal" x="549.42" y="665.31" incLanes=":467011002_2_0 -39085064_0 -8034799#6_0" intLanes=":467011002_3_0 :467011002_7_0"/>
    <junction id=":467011002_11_0" type="internal" x="550.76" y="658.22" incLanes=":467011002_8_0 -39085064_0 8034799#5_0" intLanes=":467011002_0_0 :467011002_4_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_20_0" type="internal" x="672.31" y="635.46" incLanes=":cluster_104171179_28142770_28298581_28298587_3_0 166445412_0 166445412_1" intLanes=":cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_9_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_18_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_21_0" type="internal" x="682.96" y="638.65" incLanes=":cluster_104171179_28142770_28298581_28298587_4_0 166445405_0 166445412_0 166445412_1 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_18_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_22_0" type="internal" x="667.90" y="638.59" incLanes=":cluster_104171179_28142770_28298581_28298587_8_0 4314834#3_0 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_13_0 :cluster_104171179_28142770_28298581_28298587_14_0 :cluster_104171179_28142770_28298581_28298587_15_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_23_0" type="internal" x="672.86" y="626.50" incLanes=":cluster_104171179_28142770_28298581_28298587_9_0 166445407_1 166445412_0 4314834#3_0 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_24_0" type="internal" x="667.82" y="642.73" incLanes=":cluster_104171179_28142770_28298581_28298587_13_0 166445407_0 166445407_1" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_18_0 :cluster_104171179_28142770_28298581_28298587_19_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_25_0" type="internal" x="657.64" y="640.27" incLanes=":cluster_104171179_28142770_28298581_28298587_14_0 166445405_1 166445407_0 166445407_1 4314834#3_0" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_15_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_26_0" type="internal" x="673.83" y="640.05" incLanes=":cluster_104171179_28142770_28298581_28298587_18_0 166445405_0 166445405_1" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_4_0 :cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_13_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_27_0" type="internal" x="668.35" y="652.73" incLanes=":cluster_104171179_28142770_28298581_28298587_19_0 166445405_0 166445405_1 166445407_0 166445412_1" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_13_0"/>
    <junction id=":cluster_26153656_34673725_18_0" type="internal" x="550.05" y="624.64" incLanes=":cluster_26153656_34673725_7_0 23209601#2_0 23209601#2_1" intLanes=":cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_13_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1"/>
    <junction id=":cluster_26153656_34673725_19_0" type="internal" x="553.79" y="624.80" incLanes=":cluster_26153656_34673725_8_0 23209601#2_0 23209601#2_1 25363135#2_0 8034799#6_0" intLanes=":cluster_26153656_34673725_2_0 :cluster_26153656_34673725_9_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1"/>
    <junction id=":cluster_26153656_34673725_20_0" type="internal" x="547.92" y="629.14" incLanes=":cluster_26153656_34673725_16_0 30425847#0_0 30425847#0_1" intLanes=":cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_3_0 :cluster_26153656_34673725_4_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0"/>
    <junction id=":cluster_26153656_34673725_21_0" type="internal" x="544.45" y="628.75" incLanes=":cluster_26153656_34673725_17_0 25363135#2_0 30425847#0_0 30425847#0_1 8034799#6_0" intLanes=":cluster_26153656_34673725_0_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_11_0"/>

    <connection from="-121068757" to="-25363135#1" fromLane="0" toLane="0" via=":1356130757_6_0" dir="r" state="m"/>
    <connection from="-121068757" to="25363135#2" fromLane="0" toLane="0" via=":1356130757_7_0" dir="l" state="m"/>
    <connection from="-121068757" to="121068757" fromLane="0" toLane="0" via=":1356130757_8_0" dir="t" state="m"/>
    <connection from="-121068763" to="121068763" fromLane="0" toLane="0" via=":1356130767_0_0" dir="t" state="M"/>
    <connection from="-121068764" to="166445412" fromLane="0" toLane="0" via=":1356130728_0_0" dir="r" state="m"/>
    <connection from="-121068764" to="121068764" fromLane="0" toLane="0" via=":1356130728_1_0" dir="t" state="m"/>
    <connection from="-122351619" to="-8034799#4" fromLane="0" toLane="0" via=":1367507447_3_0" dir="r" state="m"/>
    <connection from="-122351619" to="8034799#5" fromLane="0" toLane="0" via=":1367507447_4_0" dir="l" state="m"/>
    <connection from="-122351619" to="122351619" fromLane="0" toLane="0" via=":1367507447_5_0" dir="t" state="m"/>
    <connection from="-24396404" to="24396404" fromLane="0" toLane="0" via=":264778809_0_0" dir="t" state="M"/>
    <connection from="-25363135#0" to="25363135#0" fromLane="0" toLane="0" via=":35651461_0_0" dir="t" state="M"/>
    <connection from="-25363135#1" to="-25363135#0" fromLane="0" toLane="0" via=":276419026_0_0" dir="s" state="M"/>
    <connection from="-25363135#1" to="25363135#1" fromLane="0" toLane="0" via=":276419026_1_0" dir="t" state="="/>
    <connection from="-25363135#2" to="121068757" fromLane="0" toLane="0" via=":1356130757_0_0" dir="r" state="M"/>
    <connection from="-25363135#2" to="-25363135#1" fromLane="0" toLane="0" via=":1356130757_1_0" dir="s" state="M"/>
    <connection from="-25363135#2" to="25363135#2" fromLane="0" toLane="0" via=":1356130757_2_0" dir="t" state="m"/>
    <connection from="-25952467" to="25952467" fromLane="0" toLane="0" via=":1835408176_0_0" dir="t" state="M"/>
    <connection from="-26562389#4" to="26562389#4" fromLane="0" toLane="0" via=":291185192_0_0" dir="t" state="M"/>
    <connection from="-26562404#0" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_0_0" dir="l" state="M"/>
    <connection from="-26562404#0" to="26562404#0" fromLane="0" toLane="0" via=":291185409_1_0" dir="t" state="="/>
    <connection from="-39085064" to="-8034799#5" fromLane="0" toLane="0" via=":467011002_3_0" dir="r" state="m"/>
    <connection from="-39085064" to="8034799#6" fromLane="0" toLane="0" via=":467011002_4_0" dir="l" state="m"/>
    <connection from="-39085064" to="39085064" fromLane="0" toLane="0" via=":467011002_5_0" dir="t" state="m"/>
    <connection from="-5237595" to="166445406" fromLane="0" toLane="0" via=":28142772_0_0" dir="r" state="m"/>
    <connection from="-5237595" to="5237595" fromLane="0" toLane="0" via=":28142772_1_0" dir="t" state="m"/>
    <connection from="-8034799#4" to="8034799#4" fromLane="0" toLane="0" via=":34677659_0_0" dir="t" state="M"/>
    <connection from="-8034799#5" to="122351619" fromLane="0" toLane="0" via=":1367507447_6_0" dir="r" state="M"/>
    <connection from="-8034799#5" to="-8034799#4" fromLane="0" toLane="0" via=":1367507447_7_0" dir="s" state="M"/>
    <connection from="-8034799#5" to="8034799#5" fromLane="0" toLane="0" via=":1367507447_8_0" dir="t" state="m"/>
    <connection from="-8034799#6" to="39085064" fromLane="0" toLane="0" via=":467011002_6_0" dir="r" state="M"/>
    <connection from="-8034799#6" to="-8034799#5" fromLane="0" toLane="0" via=":467011002_7_0" dir="s" state="M"/>
    <connection from="-8034799#6" to="8034799#6" fromLane="0" toLane="0" via=":467011002_8_0" dir="t" state="m"/>
    <connection from="121068757" to="-121068757" fromLane="0" toLane="0" via=":1356130762_0_0" dir="t" state="M"/>
    <connection from="121068763" to="29136063#1" fromLane="0" toLane="0" via=":1356130769_0_0" dir="r" state="m"/>
    <connection from="121068763" to="-121068763" fromLane="0" toLane="0" via=":1356130769_1_0" dir="t" state="m"/>
    <connection from="121068764" to="-121068764" fromLane="0" toLane="0" via=":1356130749_0_0" dir="t" state="M"/>
    <connection from="122351619" to="-122351619" fromLane="0" toLane="0" via=":1367507446_0_0" dir="t" state="M"/>
    <connection from="166445405" to="23207363#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_5_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="5" dir="r" state="O"/>
    <connection from="166445405" to="23204862" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_6_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="6" dir="s" state="O"/>
    <connection from="166445405" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_6_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="7" dir="s" state="O"/>
    <connection from="166445405" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_8_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="8" dir="l" state="o"/>
    <connection from="166445405" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_9_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="9" dir="t" state="o"/>
    <connection from="166445406" to="166445405" fromLane="0" toLane="0" via=":1778997184_0_0" dir="s" state="M"/>
    <connection from="166445406" to="166445405" fromLane="1" toLane="1" via=":1778997184_0_1" dir="s" state="M"/>
    <connection from="166445407" to="23204862" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_0_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="0" dir="r" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_1_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="1" dir="s" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_1_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="2" dir="s" state="o"/>
    <connection from="166445407" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_3_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="3" dir="l" state="o"/>
    <connection from="166445407" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_4_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="4" dir="t" state="o"/>
    <connection from="166445412" to="29136063#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_10_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="10" dir="r" state="o"/>
    <connection from="166445412" to="23207363#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_11_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="11" dir="s" state="o"/>
    <connection from="166445412" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_11_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="12" dir="s" state="o"/>
    <connection from="166445412" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_13_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="13" dir="l" state="o"/>
    <connection from="166445412" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_14_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="14" dir="t" state="o"/>
    <connection from="23204862" to="4314834#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_0_0" dir="t" state="M"/>
    <connection from="23209601#2" to="-25363135#2" fromLane="0" toLane="0" via=":cluster_26153656_34673725_13_0" dir="r" state="M"/>
    <connection from="23209601#2" to="23209601#3" fromLane="0" toLane="0" via=":cluster_26153656_34673725_14_0" dir="s" state="M"/>
    <connection from="23209601#2" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_14_1" dir="s" state="M"/>
    <connection from="23209601#2" to="-8034799#6" fromLane="1" toLane="0" via=":cluster_26153656_34673725_16_0" dir="l" state="m"/>
    <connection from="23209601#2" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_17_0" dir="t" state="m"/>
    <connection from="23209601#3" to="121068764" fromLane="0" toLane="0" via=":1356130728_2_0" dir="r" state="M"/>
    <connection from="23209601#3" to="166445412" fromLane="0" toLane="0" via=":1356130728_3_0" dir="s" state="M"/>
    <connection from="23209601#3" to="166445412" fromLane="1" toLane="1" via=":1356130728_3_1" dir="s" state="M"/>
    <connection from="24396404" to="7745711#2" fromLane="0" toLane="0" via=":264778811_2_0" dir="l" state="m"/>
    <connection from="24396404" to="-24396404" fromLane="0" toLane="0" via=":264778811_3_0" dir="t" state="m"/>
    <connection from="25363135#0" to="25363135#1" fromLane="0" toLane="0" via=":276419026_4_0" dir="s" state="="/>
    <connection from="25363135#0" to="-25363135#0" fromLane="0" toLane="0" via=":276419026_5_0" dir="t" state="="/>
    <connection from="25363135#1" to="25363135#2" fromLane="0" toLane="0" via=":1356130757_3_0" dir="s" state="M"/>
    <connection from="25363135#1" to="121068757" fromLane="0" toLane="0" via=":1356130757_4_0" dir="l" state="m"/>
    <connection from="25363135#1" to="-25363135#1" fromLane="0" toLane="0" via=":1356130757_5_0" dir="t" state="m"/>
    <connection from="25363135#2" to="23209601#3" fromLane="0" toLane="0" via=":cluster_26153656_34673725_9_0" dir="r" state="m"/>
    <connection from="25363135#2" to="-8034799#6" fromLane="0" toLane="0" via=":cluster_26153656_34673725_10_0" dir="s" state="m"/>
    <connection from="25363135#2" to="30425847#1" fromLane="0" toLane="1" via=":cluster_26153656_34673725_11_0" dir="l" state="m"/>
    <connection from="25363135#2" to="-25363135#2" fromLane="0" toLane="0" via=":cluster_26153656_34673725_12_0" dir="t" state="m"/>
    <connection from="25952467" to="4314834#2" fromLane="0" toLane="0" via=":296924344_0_0" dir="s" state="m"/>
    <connection from="25952467" to="-25952467" fromLane="0" toLane="0" via=":296924344_1_0" dir="t" state="m"/>
    <connection from="26562389#4" to="26562404#0" fromLane="0" toLane="0" via=":291185409_2_0" dir="r" state="M"/>
    <connection from="26562389#4" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_3_0" dir="t" state="="/>
    <connection from="26562404#0" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_0_0" dir="t" state="M"/>
    <connection from="29136063#0" to="-121068763" fromLane="0" toLane="0" via=":1356130769_2_0" dir="r" state="M"/>
    <connection from="29136063#0" to="29136063#1" fromLane="0" toLane="0" via=":1356130769_3_0" dir="s" state="M"/>
    <connection from="29136063#0" to="29136063#1" fromLane="1" toLane="1" via=":1356130769_3_1" dir="s" state="M"/>
    <connection from="29136063#1" to="7745711#0" fromLane="0" toLane="0" via=":26154200_0_0" dir="r" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="0" toLane="0" via=":26154200_1_0" dir="s" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="1" toLane="1" via=":26154200_1_1" dir="s" state="M"/>
    <connection from="30425847#0" to="-8034799#6" fromLane="0" toLane="0" via=":cluster_26153656_34673725_4_0" dir="r" state="M"/>
    <connection from="30425847#0" to="30425847#1" fromLane="0" toLane="0" via=":cluster_26153656_34673725_5_0" dir="s" state="M"/>
    <connection from="30425847#0" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_5_1" dir="s" state="M"/>
    <connection from="30425847#0" to="-25363135#2" fromLane="1" toLane="0" via=":cluster_26153656_34673725_7_0" dir="l" state="m"/>
    <connection from="30425847#0" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_8_0" dir="t" state="m"/>
    <connection from="33049438#1" to="5237595" fromLane="0" toLane="0" via=":28142772_2_0" dir="r" state="M"/>
    <connection from="33049438#1" to="166445406" fromLane="0" toLane="0" via=":28142772_3_0" dir="s" state="M"/>
    <connection from="33049438#1" to="166445406" fromLane="1" toLane="1" via=":28142772_3_1" dir="s" state="M"/>
    <connection from="39085064" to="4314834#3" fromLane="0" toLane="0" via=":467011004_0_0" dir="r" state="m"/>
    <connection from="39085064" to="-39085064" fromLane="0" toLane="0" via=":467011004_1_0" dir="t" state="m"/>
    <connection from="4314834#1" to="-25952467" fromLane="0" toLane="0" via=":296924344_2_0" dir="r" state="M"/>
    <connection from="4314834#1" to="4314834#2" fromLane="0" toLane="0" via=":296924344_3_0" dir="s" state="M"/>
    <connection from="4314834#1" to="4314834#2" fromLane="1" toLane="1" via=":296924344_3_1" dir="s" state="M"/>
    <connection from="4314834#2" to="-39085064" fromLane="0" toLane="0" via=":467011004_2_0" dir="r" state="M"/>
    <connection from="4314834#2" to="4314834#3" fromLane="0" toLane="0" via=":467011004_3_0" dir="s" state="M"/>
    <connection from="4314834#2" to="4314834#3" fromLane="1" toLane="1" via=":467011004_3_1" dir="s" state="M"/>
    <connection from="4314834#3" to="30425847#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_15_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="15" dir="r" state="O"/>
    <connection from="4314834#3" to="29136063#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_16_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="16" dir="s" state="O"/>
    <connection from="4314834#3" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_16_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="17" dir="s" state="O"/>
    <connection from="4314834#3" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_18_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="18" dir="l" state="o"/>
    <connection from="4314834#3" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_19_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="19" dir="t" state="o"/>
    <connection from="5237595" to="-5237595" fromLane="0" toLane="0" via=":36854116_0_0" dir="t" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="0" toLane="0" via=":1778997188_0_0" dir="s" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="1" toLane="1" via=":1778997188_0_1" dir="s" state="M"/>
    <connection from="7745711#0" to="7745711#1" fromLane="0" toLane="0" via=":62004677_0_0" dir="s" state="M"/>
    <connection from="7745711#1" to="7745711#2" fromLane="0" toLane="0" via=":264778811_0_0" dir="s" state="M"/>
    <connection from="7745711#1" to="-24396404" fromLane="0" toLane="0" via=":264778811_1_0" dir="l" state="M"/>
    <connection from="7745711#2" to="25363135#1" fromLane="0" toLane="0" via=":276419026_2_0" dir="r" state="M"/>
    <connection from="7745711#2" to="-25363135#0" fromLane="0" toLane="0" via=":276419026_3_0" dir="l" state="="/>
    <connection from="8034799#4" to="8034799#5" fromLane="0" toLane="0" via=":1367507447_0_0" dir="s" state="M"/>
    <connection from="8034799#4" to="122351619" fromLane="0" toLane="0" via=":1367507447_1_0" dir="l" state="m"/>
    <connection from="8034799#4" to="-8034799#4" fromLane="0" toLane="0" via=":1367507447_2_0" dir="t" state="m"/>
    <connection from="8034799#5" to="8034799#6" fromLane="0" toLane="0" via=":467011002_0_0" dir="s" state="M"/>
    <connection from="8034799#5" to="39085064" fromLane="0" toLane="0" via=":467011002_1_0" dir="l" state="m"/>
    <connection from="8034799#5" to="-8034799#5" fromLane="0" toLane="0" via=":467011002_2_0" dir="t" state="m"/>
    <connection from="8034799#6" to="30425847#1" fromLane="0" toLane="0" via=":cluster_26153656_34673725_0_0" dir="r" state="m"/>
    <connection from="8034799#6" to="-25363135#2" fromLane="0" toLane="0" via=":cluster_26153656_34673725_1_0" dir="s" state="m"/>
    <connection from="8034799#6" to="23209601#3" fromLane="0" toLane="1" via=":cluster_26153656_34673725_2_0" dir="l" state="m"/>
    <connection from="8034799#6" to="-8034799#6" fromLane="0" toLane="0" via=":cluster_26153656_34673725_3_0" dir="t" state="m"/>
    <connection from="9363503#1" to="7745711#1" fromLane="0" toLane="0" via=":62004677_1_0" dir="l" state="="/>

    <connection from=":1356130728_0" to="166445412" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130728_1" to="121068764" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130728_2" to="121068764" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130728_3" to="166445412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130728_3" to="166445412" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1356130749_0" to="-121068764" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130757_0" to="121068757" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130757_1" to="-25363135#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_2" to="25363135#2" fromLane="0" toLane="0" via=":1356130757_9_0" dir="t" state="m"/>
    <connection from=":1356130757_9" to="25363135#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130757_3" to="25363135#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_4" to="121068757" fromLane="0" toLane="0" via=":1356130757_10_0" dir="l" state="m"/>
    <connection from=":1356130757_10" to="121068757" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356130757_5" to="-25363135#1" fromLane="0" toLane="0" via=":1356130757_11_0" dir="t" state="m"/>
    <connection from=":1356130757_11" to="-25363135#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130757_6" to="-25363135#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130757_7" to="25363135#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356130757_8" to="121068757" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130762_0" to="-121068757" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130767_0" to="121068763" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130769_0" to="29136063#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130769_1" to="-121068763" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130769_2" to="-121068763" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1367507446_0" to="-122351619" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1367507447_0" to="8034799#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_1" to="122351619" fromLane="0" toLane="0" via=":1367507447_9_0" dir="l" state="m"/>
    <connection from=":1367507447_9" to="122351619" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1367507447_2" to="-8034799#4" fromLane="0" toLane="0" via=":1367507447_10_0" dir="t" state="m"/>
    <connection from=":1367507447_10" to="-8034799#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1367507447_3" to="-8034799#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1367507447_4" to="8034799#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1367507447_5" to="122351619" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1367507447_6" to="122351619" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1367507447_7" to="-8034799#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_8" to="8034799#5" fromLane="0" toLane="0" via=":1367507447_11_0" dir="t" state="m"/>
    <connection from=":1367507447_11" to="8034799#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1835408176_0" to="25952467" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26154200_0" to="7745711#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26154200_1" to="29136063#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154200_1" to="29136063#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_0" to="24396404" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":264778811_0" to="7745711#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778811_1" to="-24396404" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":264778811_2" to="7745711#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":264778811_3" to="-24396404" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":276419026_0" to="-25363135#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_1" to="25363135#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":276419026_2" to="25363135#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":276419026_3" to="-25363135#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":276419026_4" to="25363135#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_5" to="-25363135#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":28142772_0" to="166445406" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":28142772_1" to="5237595" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":28142772_2" to="5237595" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":28142772_3" to="166445406" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_3" to="166445406" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":291185192_0" to="26562389#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185409_0" to="-26562389#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185409_1" to="26562404#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185409_2" to="26562404#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185409_3" to="-26562389#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":296924344_0" to="4314834#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296924344_1" to="-25952467" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":296924344_2" to="-25952467" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":296924344_3" to="4314834#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296924344_3" to="4314834#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":34677659_0" to="8034799#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":35651461_0" to="25363135#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":36854116_0" to="-5237595" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839527_0" to="-26562404#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011002_0" to="8034799#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_1" to="39085064" fromLane="0" toLane="0" via=":467011002_9_0" dir="l" state="m"/>
    <connection from=":467011002_9" to="39085064" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":467011002_2" to="-8034799#5" fromLane="0" toLane="0" via=":467011002_10_0" dir="t" state="m"/>
    <connection from=":467011002_10" to="-8034799#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011002_3" to="-8034799#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011002_4" to="8034799#6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":467011002_5" to="39085064" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011002_6" to="39085064" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011002_7" to="-8034799#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_8" to="8034799#6" fromLane="0" toLane="0" via=":467011002_11_0" dir="t" state="m"/>
    <connection from=":467011002_11" to="8034799#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011004_0" to="4314834#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011004_1" to="-39085064" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011004_2" to="-39085064" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011004_3" to="4314834#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011004_3" to="4314834#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":62004677_0" to="7745711#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62004677_1" to="7745711#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_0" to="23204862" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_1" to="30425847#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_1" to="30425847#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_3" to="29136063#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_20_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_20" to="29136063#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_4" to="23207363#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_21_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_21" to="23207363#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_5" to="23207363#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="23204862" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="23204862" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_8" to="30425847#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_22_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_22" to="30425847#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_9" to="29136063#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_23_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_23" to="29136063#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_10" to="29136063#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="23207363#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="23207363#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_13" to="23204862" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_24_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_24" to="23204862" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_14" to="30425847#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_25_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_25" to="30425847#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_15" to="30425847#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_16" to="29136063#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_16" to="29136063#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_18" to="23207363#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_26_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_26" to="23207363#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_19" to="23204862" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_27_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_27" to="23204862" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_26153648_34043448_0" to="4314834#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_0" to="30425847#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_1" to="-25363135#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_2" to="23209601#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_3" to="-8034799#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_4" to="-8034799#6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_5" to="30425847#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_5" to="30425847#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_7" to="-25363135#2" fromLane="0" toLane="0" via=":cluster_26153656_34673725_18_0" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_18" to="-25363135#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_8" to="23209601#3" fromLane="0" toLane="1" via=":cluster_26153656_34673725_19_0" dir="t" state="m"/>
    <connection from=":cluster_26153656_34673725_19" to="23209601#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_9" to="23209601#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_10" to="-8034799#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_11" to="30425847#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_12" to="-25363135#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_13" to="-25363135#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_14" to="23209601#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_14" to="23209601#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_16" to="-8034799#6" fromLane="0" toLane="0" via=":cluster_26153656_34673725_20_0" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_20" to="-8034799#6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_17" to="30425847#1" fromLane="0" toLane="1" via=":cluster_26153656_34673725_21_0" dir="t" state="m"/>
    <connection from=":cluster_26153656_34673725_21" to="30425847#1" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
