<?xml version="1.0" ?>
<root>
    <log>
        <agent number="0">
            <path duration="2">
    </log>
</root>
