<?xml version="1.0" ?>
<!-- The layout of PathPlanning/Continuous-CBS branches CCBS_Focal and
     CCBS-graphs (xml_logger.cpp): sections under <hplevel>, start.x/start.y
     (x the column) to finish.x/finish.y, `length` the duration; the first
     section repeats the start with length 0. -->
<root>
    <agent start_i="0" start_j="0" goal_i="0" goal_j="4"/>
    <agent start_i="2" start_j="4" goal_i="2" goal_j="0"/>
    <log>
        <summary time="0.004" flowtime="8" makespan="4"/>
        <agent number="0">
            <path number="0" length="4">
                <hplevel>
                    <section number="0" start.x="0" start.y="0" finish.x="0" finish.y="0" length="0"/>
                    <section number="1" start.x="0" start.y="0" finish.x="4" finish.y="0" length="4"/>
                </hplevel>
            </path>
        </agent>
        <agent number="1">
            <path number="1" length="4">
                <hplevel>
                    <section number="0" start.x="4" start.y="2" finish.x="4" finish.y="2" length="0"/>
                    <section number="1" start.x="4" start.y="2" finish.x="0" finish.y="2" length="4"/>
                </hplevel>
            </path>
        </agent>
    </log>
</root>
