<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>nss::gui::CandidatePlot</name>
    <message numerus="yes">
        <source>DoF of %n candidate(s)</source>
        <translation>
            <numerusform>DoF of %n candidate</numerusform>
            <numerusform>DoF of %n candidates</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::ConstraintPanel</name>
    <message numerus="yes">
        <source>Nullspace: %1, %n DoF</source>
        <translation>
            <numerusform>Nullspace: %1, %n DoF</numerusform>
            <numerusform>Nullspace: %1, %n DoF</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::DemonstrationsPanel</name>
    <message numerus="yes">
        <source>Left out: %n hold(s)</source>
        <translation>
            <numerusform>Left out: %n hold</numerusform>
            <numerusform>Left out: %n holds</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::MainWindow</name>
    <message numerus="yes">
        <source>Rigid body %1 built from %n marker(s), saved in %2</source>
        <translation>
            <numerusform>Rigid body %1 built from %n marker, saved in %2</numerusform>
            <numerusform>Rigid body %1 built from %n markers, saved in %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Marker %1: %n marker(s) selected (Shift+click adds one; three or more make a rigid body: Edit ▸ Make Rigid Body from Markers)</source>
        <translation>
            <numerusform>Marker %1: %n marker selected (Shift+click adds one; three or more make a rigid body: Edit ▸ Make Rigid Body from Markers)</numerusform>
            <numerusform>Marker %1: %n markers selected (Shift+click adds one; three or more make a rigid body: Edit ▸ Make Rigid Body from Markers)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Kept the skill as edited: the new fit has no place for %n edit(s).</source>
        <translation>
            <numerusform>Kept the skill as edited: the new fit has no place for %n edit.</numerusform>
            <numerusform>Kept the skill as edited: the new fit has no place for %n edits.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>; %n edited constraint(s) kept</source>
        <translation>
            <numerusform>; %n edited constraint kept</numerusform>
            <numerusform>; %n edited constraints kept</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>; %n edit(s) replaced by the fit</source>
        <translation>
            <numerusform>; %n edit replaced by the fit</numerusform>
            <numerusform>; %n edits replaced by the fit</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::TakesPanel</name>
    <message numerus="yes">
        <source>%n marker(s)</source>
        <translation>
            <numerusform>%n marker</numerusform>
            <numerusform>%n markers</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Make a Rigid Body of %n Marker(s)…</source>
        <translation>
            <numerusform>Make a Rigid Body of %n Marker…</numerusform>
            <numerusform>Make a Rigid Body of %n Markers…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::TimelineWidget</name>
    <message numerus="yes">
        <source>frame %1 · %2 s · %n demonstration(s)</source>
        <translation>
            <numerusform>frame %1 · %2 s · %n demonstration</numerusform>
            <numerusform>frame %1 · %2 s · %n demonstrations</numerusform>
        </translation>
    </message>
</context>
</TS>
