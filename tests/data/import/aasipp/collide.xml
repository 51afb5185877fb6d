<?xml version="1.0" ?>
<root>
    <log>
        <agent id="0" start.x="0" start.y="0" goal.x="4" goal.y="0" size="0.5" movespeed="1" rotationspeed="1">
            <path pathfound="true" duration="4">
                <section id="0" start.x="0" start.y="0" goal.x="4" goal.y="0" duration="4"/>
            </path>
        </agent>
        <agent id="1" start.x="4" start.y="0" goal.x="0" goal.y="0" size="0.5" movespeed="1" rotationspeed="1">
            <path pathfound="true" duration="4">
                <section id="0" start.x="4" start.y="0" goal.x="0" goal.y="0" duration="4"/>
            </path>
        </agent>
    </log>
</root>
