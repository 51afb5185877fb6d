<?xml version="1.0" ?>
<root>
    <log>
        <agent id="0" start.x="0" start.y="0" goal.x="1" goal.y="0" size="0.5" movespeed="fast" rotationspeed="1">
            <path pathfound="true" duration="1"/>
        </agent>
    </log>
</root>
