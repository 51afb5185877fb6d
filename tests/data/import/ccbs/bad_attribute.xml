<?xml version="1.0" ?>
<root>
    <log>
        <agent number="0">
            <path>
                <section number="0" start_i="0" start_j="0" goal_i="0" goal_j="2"/>
            </path>
        </agent>
    </log>
</root>
