<?xml version="1.0" ?>
<root>
    <map>
        <grid width="7" height="5">
            <row>0 0 0 0 0 0 1</row>
            <row>0 0 0 0 0 0 0</row>
            <row>0 0 0 0 0 0 0</row>
            <row>0 0 0 0 0 0 0</row>
            <row>0 0 0 0 0 0 0</row>
        </grid>
    </map>
    <log>
        <taskfilename>task.xml</taskfilename>
        <summary runtime="0.001" tries="1" agentssolved="2 (66.666667%)" flowtime="9.38" makespan="6"/>
        <agent id="0" start.x="0" start.y="2" start.heading="0" goal.x="3" goal.y="0" goal.heading="90" size="0.3" movespeed="1" rotationspeed="0.5">
            <path pathfound="true" runtime="0.0001" duration="6">
                <section id="0" start.x="0" start.y="2" start.heading="0" goal.x="3" goal.y="2" goal.heading="0" duration="3"/>
                <section id="1" start.x="3" start.y="2" start.heading="0" goal.x="3" goal.y="2" goal.heading="90" duration="1"/>
                <section id="2" start.x="3" start.y="2" start.heading="90" goal.x="3" goal.y="0" goal.heading="90" duration="2"/>
            </path>
        </agent>
        <agent id="1" start.x="6" start.y="4" start.heading="180" goal.x="0" goal.y="2" goal.heading="whatever" size="0.4" movespeed="2" rotationspeed="1">
            <path pathfound="true" runtime="0.0001" duration="3.386068">
                <section id="0" start.x="6" start.y="4" start.heading="180" goal.x="4" goal.y="4" goal.heading="180" duration="1"/>
                <section id="1" start.x="4" start.y="4" start.heading="180" goal.x="4" goal.y="4" goal.heading="153.43495" duration="0.15"/>
                <section id="2" start.x="4" start.y="4" start.heading="153.43495" goal.x="0" goal.y="2" goal.heading="153.43495" duration="2.236068"/>
            </path>
        </agent>
        <agent id="2" start.x="0" start.y="4" start.heading="0" goal.x="6" goal.y="2" goal.heading="0" size="0.3" movespeed="1" rotationspeed="0.5">
            <path pathfound="false" runtime="0.0002" duration="0"/>
        </agent>
    </log>
</root>
