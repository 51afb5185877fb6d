<?xml version="1.0" ?>
<root>
    <map>
        <width>6</width>
        <height>4</height>
        <grid width="6" height="4">
            <row>0 0 0 0 0 0</row>
            <row>0 0 0 0 0 0</row>
            <row>0 0 0 0 0 0</row>
            <row>0 0 0 0 0 1</row>
        </grid>
    </map>
    <agent start_i="0" start_j="0" goal_i="0" goal_j="5"/>
    <agent start_i="3" start_j="0" goal_i="2" goal_j="4"/>
    <log>
        <summary time="0.001" flowtime="10.236" makespan="5.236"/>
        <agent number="0">
            <path duration="5">
                <section number="0" start_i="0" start_j="0" goal_i="0" goal_j="3" duration="3"/>
                <section number="1" start_i="0" start_j="3" goal_i="0" goal_j="5" duration="2"/>
            </path>
        </agent>
        <agent number="1">
            <path duration="5.2360679774997898">
                <section number="0" start_i="3" start_j="0" goal_i="3" goal_j="0" duration="1"/>
                <section number="1" start_i="3" start_j="0" goal_i="2" goal_j="2" duration="2.2360679774997898"/>
                <section number="2" start_i="2" start_j="2" goal_i="2" goal_j="4" duration="2"/>
            </path>
        </agent>
    </log>
</root>
