<?xml version="1.0" ?>
<!-- PathPlanning/Continuous-CBS master layout with the task's third agent
     left out of <log>: it must come back without a path, not vanish. -->
<root>
    <agent start_i="0" start_j="0" goal_i="0" goal_j="4"/>
    <agent start_i="2" start_j="0" goal_i="2" goal_j="4"/>
    <agent start_i="1" start_j="0" goal_i="1" goal_j="2"/>
    <log>
        <agent number="0">
            <path duration="4">
                <section number="0" start_i="0" start_j="0" goal_i="0" goal_j="4" duration="4"/>
            </path>
        </agent>
        <agent number="1">
            <path duration="4">
                <section number="0" start_i="2" start_j="0" goal_i="2" goal_j="4" duration="4"/>
            </path>
        </agent>
    </log>
</root>
