<?xml version="1.0" ?>
<root>
    <log>
        <taskfilename>task_example.xml</taskfilename>
        <mapfilename>map_example.xml</mapfilename>
        <configfilename>config_example.xml</configfilename>
        <obstaclesfilename>obstacles_example.xml</obstaclesfilename>
        <summary runtime="0.038355745" tries="1" agentssolved="7 (100.000000%)" flowtime="923.69995" makespan="279.6441"/>
        <path>
            <row number="0">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="1">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="2">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="3">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="4">0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="5">0 0 0 0 0 0 0 0 0 0 0 0 * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="6">0 0 0 0 0 0 0 0 0 0 0 0 * 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="7">0 0 0 0 0 0 0 0 0 0 0 0 * 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="8">0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="9">0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="10">0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="11">0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="12">0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="13">* 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="14">0 * 0 0 0 0 0 0 0 0 0 0 * 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 * * 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="15">0 * 0 0 0 0 0 0 0 0 0 0 * 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 * * 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="16">0 * 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="17">0 0 * 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="18">0 0 * 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="19">0 0 * 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="20">0 0 * 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 * * * * * * * 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="21">0 0 0 * 0 0 0 0 0 0 0 0 * * * * * * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="22">0 0 0 * 0 0 0 0 0 0 0 * 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 * 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="23">0 0 0 * 0 0 0 0 0 * * * 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 * 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="24">0 0 0 0 * 0 0 0 * 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="25">0 0 0 0 * 0 0 * 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="26">0 0 0 0 * * * 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="27">0 0 0 0 * * 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="28">0 0 0 * 0 * 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="29">0 * * 0 0 * 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="30">* 0 0 0 0 * 0 0 0 0 0 * 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 * 0 * 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="31">0 0 0 0 0 0 * 0 0 0 0 * 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 * 0 * 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="32">0 0 0 0 0 0 * 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="33">0 0 0 0 0 0 * 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="34">0 0 0 0 0 0 0 * 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="35">0 0 0 0 0 0 0 * 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="36">0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 </row>
            <row number="37">0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * 0 0 0 </row>
            <row number="38">0 0 0 0 0 0 0 0 0 0 0 0 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 * 0 0 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 0 0 0 * * 0 0 0 0 0 0 </row>
            <row number="39">0 0 0 0 0 0 0 0 0 0 0 0 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 * 0 0 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 0 0 * * * 0 0 0 0 0 0 0 0 </row>
            <row number="40">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * * * * * * 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="41">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * 0 0 0 0 0 * * * * * * * * * * * * * * 0 0 0 0 0 0 0 * * * * * 0 0 0 0 0 0 0 0 </row>
            <row number="42">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * * * * * * * * * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * 0 0 0 0 0 0 </row>
            <row number="43">0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * * * * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * 0 0 0 0 0 </row>
            <row number="44">0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 * * * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
            <row number="45">0 0 0 0 0 0 0 0 0 0 0 0 0 * * 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </row>
        </path>
        <agent id="0" start.x="7" start.y="35" start.heading="180" goal.x="0" goal.y="12" goal.heading="90" size="0.5" movespeed="0.25" rotationspeed="0.2">
            <path pathfound="true" runtime="0.00069752545" duration="98.666519">
                <section id="0" start.x="7" start.y="35" start.heading="180" goal.x="7" goal.y="35" goal.heading="106.92751" duration="2.0297914"/>
                <section id="1" start.x="7" start.y="35" start.heading="106.92751" goal.x="0" goal.y="12" goal.heading="106.92751" duration="96.166519"/>
                <section id="2" start.x="0" start.y="12" start.heading="106.92751" goal.x="0" goal.y="12" goal.heading="90" duration="0.4702087"/>
            </path>
        </agent>
        <agent id="1" start.x="0" start.y="30" start.heading="180" goal.x="28" goal.y="20" goal.heading="0" size="0.40000001" movespeed="0.25" rotationspeed="0.2">
            <path pathfound="true" runtime="0.0021545051" duration="129.12488">
                <section id="0" start.x="0" start.y="30" start.heading="180" goal.x="0" goal.y="30" goal.heading="36.869896" duration="3.9758363"/>
                <section id="1" start.x="0" start.y="30" start.heading="36.869896" goal.x="12" goal.y="21" goal.heading="36.869896" duration="60"/>
                <section id="2" start.x="12" start.y="21" start.heading="36.869896" goal.x="12" goal.y="21" goal.heading="3.5763345" duration="0.9248212"/>
                <section id="3" start.x="12" start.y="21" start.heading="3.5763345" goal.x="28" goal.y="20" goal.heading="3.5763345" duration="64.124878"/>
                <section id="4" start.x="28" start.y="20" start.heading="3.5763345" goal.x="28" goal.y="20" goal.heading="0" duration="0.099342622"/>
            </path>
        </agent>
        <agent id="2" start.x="13" start.y="43" start.heading="40" goal.x="68" goal.y="36" goal.heading="40" size="0.40000001" movespeed="0.25" rotationspeed="0.2">
            <path pathfound="true" runtime="0.0038571605" duration="225.23294">
                <section id="0" start.x="13" start.y="43" start.heading="40" goal.x="13" goal.y="43" goal.heading="3.9004939" duration="1.0027641"/>
                <section id="1" start.x="13" start.y="43" start.heading="3.9004939" goal.x="57" goal.y="40" goal.heading="3.9004939" duration="176.40862"/>
                <section id="2" start.x="57" start.y="40" start.heading="3.9004939" goal.x="57" goal.y="40" goal.heading="19.983107" duration="0.44673926"/>
                <section id="3" start.x="57" start.y="40" start.heading="19.983107" goal.x="68" goal.y="36" goal.heading="19.983107" duration="46.818798"/>
                <section id="4" start.x="68" start.y="36" start.heading="19.983107" goal.x="68" goal.y="36" goal.heading="40" duration="0.55602479"/>
            </path>
        </agent>
        <agent id="3" start.x="28" start.y="1" start.heading="180" goal.x="11" goal.y="38" goal.heading="90" size="0.40000001" movespeed="3" rotationspeed="2">
            <path pathfound="true" runtime="0.0079752877" duration="17.664902">
                <section id="0" start.x="28" start.y="1" start.heading="180" goal.x="28" goal.y="1" goal.heading="345.96375" duration="0.46101043"/>
                <section id="1" start.x="28" start.y="1" start.heading="345.96375" goal.x="12" goal.y="5" goal.heading="345.96375" duration="5.4974742"/>
                <section id="2" start.x="12" start.y="5" start.heading="345.96375" goal.x="12" goal.y="5" goal.heading="271.73572" duration="0.20618904"/>
                <section id="3" start.x="12" start.y="5" start.heading="271.73572" goal.x="11" goal.y="38" goal.heading="271.73572" duration="11.00505"/>
                <section id="4" start.x="11" start.y="38" start.heading="271.73572" goal.x="11" goal.y="38" goal.heading="90" duration="0.49517861"/>
            </path>
        </agent>
        <agent id="4" start.x="53" start.y="9" start.heading="180" goal.x="12" goal.y="45" goal.heading="90" size="0.40000001" movespeed="0.25" rotationspeed="0.2">
            <path pathfound="true" runtime="0.019410934" duration="279.6441">
                <section id="0" start.x="53" start.y="9" start.heading="180" goal.x="53" goal.y="9" goal.heading="349.99203" duration="4.7220006"/>
                <section id="1" start.x="53" start.y="9" start.heading="349.99203" goal.x="36" goal.y="12" goal.heading="349.99203" duration="69.050705"/>
                <section id="2" start.x="36" start.y="12" start.heading="349.99203" goal.x="36" goal.y="12" goal.heading="276.11551" duration="2.0521255"/>
                <section id="3" start.x="36" start.y="12" start.heading="276.11551" goal.x="33" goal.y="40" goal.heading="276.11551" duration="112.64102"/>
                <section id="4" start.x="33" start.y="40" start.heading="276.11551" goal.x="33" goal.y="40" goal.heading="346.60751" duration="1.958111"/>
                <section id="5" start.x="33" start.y="40" start.heading="346.60751" goal.x="12" goal.y="45" goal.heading="346.60751" duration="86.348129"/>
                <section id="6" start.x="12" start.y="45" start.heading="346.60751" goal.x="12" goal.y="45" goal.heading="90" duration="2.8720138"/>
            </path>
        </agent>
        <agent id="5" start.x="37" start.y="37" start.heading="180" goal.x="39" goal.y="11" goal.heading="90" size="0.40000001" movespeed="0.25" rotationspeed="0.2">
            <path pathfound="true" runtime="0.0026591087" duration="119.83047">
                <section id="0" start.x="37" start.y="37" start.heading="180" goal.x="37" goal.y="37" goal.heading="99.462318" duration="2.2371578"/>
                <section id="1" start.x="37" start.y="37" start.heading="99.462318" goal.x="36" goal.y="31" goal.heading="99.462318" duration="24.331051"/>
                <section id="2" start.x="36" start.y="31" start.heading="99.462318" goal.x="36" goal.y="31" goal.heading="97.594643" duration="0.051879968"/>
                <section id="3" start.x="36" start.y="31" start.heading="97.594643" goal.x="34" goal.y="16" goal.heading="97.594643" duration="60.530983"/>
                <section id="4" start.x="34" start.y="16" start.heading="97.594643" goal.x="34" goal.y="16" goal.heading="53.130104" duration="1.2351261"/>
                <section id="5" start.x="34" start.y="16" start.heading="53.130104" goal.x="37" goal.y="12" goal.heading="53.130104" duration="20"/>
                <section id="6" start.x="37" start.y="12" start.heading="53.130104" goal.x="37" goal.y="12" goal.heading="26.565052" duration="0.73791808"/>
                <section id="7" start.x="37" start.y="12" start.heading="26.565052" goal.x="39" goal.y="11" goal.heading="26.565052" duration="8.944272"/>
                <section id="8" start.x="39" start.y="11" start.heading="26.565052" goal.x="39" goal.y="11" goal.heading="90" duration="1.7620819"/>
            </path>
        </agent>
        <agent id="6" start.x="53" start.y="40" start.heading="180" goal.x="65" goal.y="43" goal.heading="90" size="0.40000001" movespeed="0.25" rotationspeed="0.2">
            <path pathfound="true" runtime="0.0005943111" duration="53.536121">
                <section id="0" start.x="53" start.y="40" start.heading="180" goal.x="53" goal.y="40" goal.heading="188.1301" duration="0.22583617"/>
                <section id="1" start.x="53" start.y="40" start.heading="188.1301" goal.x="60" goal.y="41" goal.heading="188.1301" duration="28.284271"/>
                <section id="2" start.x="60" start.y="41" start.heading="188.1301" goal.x="60" goal.y="41" goal.heading="201.80141" duration="0.37975854"/>
                <section id="3" start.x="60" start.y="41" start.heading="201.80141" goal.x="65" goal.y="43" goal.heading="201.80141" duration="21.540659"/>
                <section id="4" start.x="65" start.y="43" start.heading="201.80141" goal.x="65" goal.y="43" goal.heading="90" duration="3.1055946"/>
            </path>
        </agent>
    </log>
</root>
