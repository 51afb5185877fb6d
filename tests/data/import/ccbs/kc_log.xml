<?xml version="1.0" ?>
<!-- The layout of PathPlanning/Continuous-CBS branch CCBS-kc: its task
     (task.cpp: <agents><defaultparameters/><agent start.x start.y goal.x
     goal.y/>) copied into the log, then (xml_logger.cpp) sections under
     <hplevel> with start.heading/goal.heading (degrees counter-clockwise,
     y up) and `length` the duration (g difference, turns included). -->
<root>
    <agents>
        <defaultparameters size="0.3" movespeed="1" rotationspeed="1" start.heading="0" goal.heading="whatever"/>
        <agent start.x="0" start.y="2" goal.x="2" goal.y="0"/>
    </agents>
    <log>
        <summary time="0.001" flowtime="5" makespan="5"/>
        <agent number="0">
            <path number="0" length="5">
                <hplevel>
                    <section number="0" start.x="0" start.y="2" start.heading="0" goal.x="0" goal.y="2" goal.heading="90" length="0.5"/>
                    <section number="1" start.x="0" start.y="2" start.heading="90" goal.x="0" goal.y="0" goal.heading="90" length="2"/>
                    <section number="2" start.x="0" start.y="0" start.heading="90" goal.x="0" goal.y="0" goal.heading="0" length="0.5"/>
                    <section number="3" start.x="0" start.y="0" start.heading="0" goal.x="2" goal.y="0" goal.heading="0" length="2"/>
                </hplevel>
            </path>
        </agent>
    </log>
</root>
