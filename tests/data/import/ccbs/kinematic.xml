<?xml version="1.0" ?>
<root>
    <log>
        <agent number="0">
            <path duration="4">
                <section number="0" start.x="0" start.y="2" start.heading="90" goal.x="0" goal.y="0" goal.heading="90" duration="2"/>
                <section number="1" start.x="0" start.y="0" start.heading="0" goal.x="2" goal.y="0" goal.heading="0" duration="2"/>
            </path>
        </agent>
    </log>
</root>
