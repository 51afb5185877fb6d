<?xml version="1.0" ?>
<!-- The layout of PathPlanning/AA-SIPP-m branch different_agent_sizes: the
     task inside <map> (map.cpp: <startx> <starty> <finishx> <finishy> per
     agent, a <size> for the agent whose <finishy> has not come yet), and
     (xmlLogger.cpp) <agent number> with <path pathfound length> whose
     sections sit under <hplevel>, start.x/start.y to finish.x/finish.y,
     `length` the duration; the first section repeats the start. -->
<root>
    <map>
        <width>5</width>
        <height>3</height>
        <agents>2</agents>
        <startx>0</startx>
        <starty>0</starty>
        <finishx>4</finishx>
        <finishy>0</finishy>
        <size>0.3</size>
        <startx>4</startx>
        <starty>2</starty>
        <finishx>0</finishx>
        <finishy>2</finishy>
        <grid>
            <row>0 0 0 0 0 </row>
            <row>0 1 0 1 0 </row>
            <row>0 0 0 0 0 </row>
        </grid>
    </map>
    <log>
        <mapfilename>old.xml</mapfilename>
        <summary tries="1" agentssolved="1.000000" makespan="5" time="0.001"/>
        <agent number="0">
            <summary solved="true" pathsfound="1" sumlength="4" avglength="4" time="0.0001"/>
            <path number="0" pathfound="true" length="4" totalnodescreated="5" time="0.0001">
                <hplevel>
                    <section number="0" start.x="0" start.y="0" finish.x="0" finish.y="0" length="0.000000"/>
                    <section number="1" start.x="0" start.y="0" finish.x="4" finish.y="0" length="4.000000"/>
                </hplevel>
            </path>
        </agent>
        <agent number="1">
            <summary solved="true" pathsfound="1" sumlength="5" avglength="5" time="0.0001"/>
            <path number="0" pathfound="true" length="5" totalnodescreated="6" time="0.0001">
                <hplevel>
                    <section number="0" start.x="4" start.y="2" finish.x="4" finish.y="2" length="0.000000"/>
                    <section number="1" start.x="4" start.y="2" finish.x="4" finish.y="2" length="1.000000"/>
                    <section number="2" start.x="4" start.y="2" finish.x="0" finish.y="2" length="4.000000"/>
                </hplevel>
            </path>
        </agent>
    </log>
</root>
