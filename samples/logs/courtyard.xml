<?xml version="1.0" encoding="UTF-8"?>
<!-- A short hand-written cooperative session on Freedoom's MAP01 that uses every part of the
     session log format: two players, a monster, items, zone changes through a door and up
     stairs, a fight, a kill, pickups, a power-up that shields, and a three-line conversation. -->
<gamelog format="gamecomic-log" version="1" tickrate="35">
    <world engine="doom" wad="freedoom2.wad" map="MAP01"/>
    <zone id="z1" name="the start room"/>
    <zone id="z2" name="the long hall"/>
    <zone id="z3" name="the courtyard" outdoor="1"/>
    <entity id="green" class="player" name="Green" color="green" x="-192" y="-160" z="0" angle="0" health="100" armor="0" weapon="pistol" zone="z1"/>
    <entity id="blue" class="player" name="Blue" color="blue" x="-192" y="-208" z="0" angle="0" health="100" armor="0" weapon="pistol" zone="z1"/>
    <entity id="m1" class="monster" kind="zombieman" x="352" y="224" z="0" angle="90" health="20" armor="0" zone="z3"/>
    <entity id="i1" class="item" kind="shotgun" x="448" y="-224" z="0" angle="0" health="0" armor="0" zone="z2"/>
    <entity id="i2" class="item" kind="invulnerability" x="208" y="-128" z="0" angle="0" health="0" armor="0" zone="z2"/>
    <tick t="35">
        <event kind="say" a="green" b="blue" text="Stay close. Something is moving out there."/>
    </tick>
    <tick t="70">
        <event kind="say" a="blue" b="green" text="Right behind you!"/>
    </tick>
    <tick t="105">
        <event kind="say" a="green" b="blue" text="Through the door, then up the stairs."/>
        <set e="green" x="-96" y="-160"/>
        <set e="blue" x="-104" y="-200"/>
    </tick>
    <tick t="140">
        <set e="green" x="16" y="-160" zone="z2"/>
        <event kind="enter" a="green" zone="z2" from="z1" via="door"/>
        <event kind="door" a="green" on="1"/>
    </tick>
    <tick t="150">
        <set e="blue" x="8" y="-200" zone="z2"/>
        <event kind="enter" a="blue" zone="z2" from="z1" via="door"/>
    </tick>
    <tick t="175">
        <set e="green" x="208" y="-128"/>
        <set e="i2" present="0"/>
        <set e="green" shielded="1"/>
        <event kind="pickup" a="green" b="i2"/>
        <event kind="shield" a="green" on="1"/>
    </tick>
    <tick t="210">
        <set e="blue" x="448" y="-224" weapon="shotgun"/>
        <set e="i1" present="0"/>
        <event kind="pickup" a="blue" b="i1"/>
    </tick>
    <tick t="245">
        <set e="green" x="352" y="96" z="24" angle="90" zone="z3"/>
        <event kind="enter" a="green" zone="z3" from="z2" via="stairs"/>
        <event kind="see" a="green" b="m1" on="1"/>
        <event kind="see" a="m1" b="green" on="1"/>
        <set e="m1" angle="270"/>
    </tick>
    <tick t="252">
        <event kind="shoot" a="m1" b="green" weapon="pistol"/>
        <event kind="hit" a="m1" b="green" damage="0"/>
    </tick>
    <tick t="260">
        <event kind="shoot" a="green" b="m1" weapon="pistol"/>
        <event kind="hit" a="green" b="m1" damage="12"/>
        <set e="m1" health="8"/>
    </tick>
    <tick t="280">
        <set e="blue" x="360" y="64" z="24" angle="90" zone="z3"/>
        <event kind="enter" a="blue" zone="z3" from="z2" via="stairs"/>
        <event kind="see" a="blue" b="m1" on="1"/>
        <event kind="say" a="blue" b="m1" text="Eat this!"/>
    </tick>
    <tick t="284">
        <event kind="shoot" a="blue" b="m1" weapon="shotgun"/>
        <event kind="hit" a="blue" b="m1" damage="35"/>
        <set e="m1" health="-27"/>
        <event kind="kill" a="blue" b="m1" weapon="shotgun"/>
        <event kind="die" a="m1" b="blue"/>
    </tick>
    <tick t="300">
        <event kind="see" a="green" b="m1" on="0"/>
        <event kind="see" a="blue" b="m1" on="0"/>
        <event kind="see" a="m1" b="green" on="0"/>
    </tick>
    <tick t="315">
        <event kind="door" a="green" on="0"/>
    </tick>
    <tick t="350">
        <set e="green" shielded="0"/>
        <event kind="shield" a="green" on="0"/>
    </tick>
</gamelog>
